// Sharpened edges meeting at a corner (docs/corners.md), run as a user runs them:
// examples/box_corner.fish sharpens the three edges of a rounded box's corner one after the
// other, each stitched into the previous result, with the last ribs of each edge turned to the
// corner's mitre plane (cut's end_normal). Exact answer: the box's three planes and its edge
// lines, up to the corner's rounding (blend 0.05) that the end ribs keep.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "geom/mesh/io.h"
#include "geom/mesh/surface_point.h"
#include "geom/mesh/validate.h"
#include "tests/cli_support.h"

using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;
using namespace fishbone::geom;

namespace {

const Vec3 kCorner(1, 1, 1);
constexpr double kWidth = 0.2;  // the example's grid half-width
constexpr double kBlend = 0.05;

Mesh run_box(const ScratchFolder& folder, const std::string& out, const std::string& args) {
  const auto result = run_fishbone(
      "run '" FISHBONE_SOURCE_DIR "/examples/box_corner.fish' --out " + out + " -q " + args,
      folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  CHECK(result.err.find("warning") == std::string::npos);
  auto loaded = read_mesh(folder / (out + "/box_corner.off"));
  return std::move(loaded.mesh);
}

// |p_i - 1| for the three coordinates, sorted: the distance to the nearest face plane, to the
// nearest edge line (in the plane's terms: the second smallest), and the largest.
std::array<double, 3> plane_offsets(const Vec3& p) {
  std::array<double, 3> offsets{std::abs(p[0] - 1), std::abs(p[1] - 1), std::abs(p[2] - 1)};
  std::sort(offsets.begin(), offsets.end());
  return offsets;
}

// Near the corner (within 0.5) and within a grid's half-width of one of its edges.
bool in_corner_region(const Vec3& p) {
  return (p - kCorner).norm() < 0.5 && plane_offsets(p)[1] < kWidth;
}

struct CornerFigures {
  std::size_t vertices = 0;          // in the region
  std::size_t off_planes = 0;        // farther than 1e-12 from every box plane
  double off_planes_farthest = 0;    // their largest distance from the corner
  std::size_t on_edges = 0;          // on two planes (an edge line) within 1e-12
  double edge_nearest_corner = 1e9;  // nearest of those to the corner
  double off_axis_area = 0;          // faces more than 1 degree off every axis ...
  double off_axis_farthest = 0;      // ... and their farthest vertex from the corner
  double area = 0;
};

CornerFigures corner_figures(const Mesh& mesh) {
  CornerFigures figures;
  for (const VertexHandle v : mesh.vertices()) {
    const Vec3 p = mesh.point(v);
    if (!in_corner_region(p)) continue;
    ++figures.vertices;
    const auto offsets = plane_offsets(p);
    const double to_corner = (p - kCorner).norm();
    if (offsets[0] > 1e-12) {
      ++figures.off_planes;
      figures.off_planes_farthest = std::max(figures.off_planes_farthest, to_corner);
    }
    if (offsets[1] <= 1e-12) {
      ++figures.on_edges;
      figures.edge_nearest_corner = std::min(figures.edge_nearest_corner, to_corner);
    }
  }
  for (const FaceHandle f : mesh.faces()) {
    const auto c = face_corners(mesh, f);
    const std::array<Vec3, 3> p{mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2])};
    if (!in_corner_region((p[0] + p[1] + p[2]) / 3)) continue;
    const Vec3 n = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
    const double area = 0.5 * n.norm();
    figures.area += area;
    const double along = std::max({std::abs(n[0]), std::abs(n[1]), std::abs(n[2])}) / n.norm();
    if (along < std::cos(M_PI / 180)) {
      figures.off_axis_area += area;
      for (const Vec3& q : p)
        figures.off_axis_farthest = std::max(figures.off_axis_farthest, (q - kCorner).norm());
    }
  }
  return figures;
}

}  // namespace

TEST_CASE("corners: three sharpened edges meet at the box's corner, on its three planes") {
  const ScratchFolder folder("script-box-corner");
  for (const std::string order : {"", "-D reverse=true"}) {
    INFO("order: " << (order.empty() ? "A, B, C" : "C, B, A"));
    const Mesh result = run_box(folder, order.empty() ? "abc" : "cba", order);
    const ValidationReport report = validate(result);
    CHECK(report.closed);
    CHECK(report.manifold);
    CHECK(report.genus == 0);
    CHECK(report.degenerate_faces == 0);
    const CornerFigures figures = corner_figures(result);
    // Measured (either order): 428-431 vertices, 12-15 off the planes, all within 0.055 of the
    // corner (the rounded corner the end ribs keep); 48 on the edge lines, the nearest 0.0296
    // from the corner (the last sharpened rib's crest); 1.7% of the area more than 1 degree off
    // every axis, all within 0.12 of the corner.
    CHECK(figures.vertices > 400);
    CHECK(figures.off_planes <= 20);
    CHECK(figures.off_planes_farthest < 1.2 * kBlend);
    CHECK(figures.on_edges >= 45);
    CHECK(figures.edge_nearest_corner < 0.03);
    CHECK(figures.off_axis_area < 0.02 * figures.area);
    CHECK(figures.off_axis_farthest < 2.5 * kBlend);
  }
}

TEST_CASE("corners: the first edge alone leaves the other two edges' faces as they were") {
  // The mitre plane's fan keeps the first grid off the other two edges: every vertex the
  // first repair moved or added within the corner region lies on the planes x = 1 or y = 1
  // (edge A's two faces), none of them on the face z = 1 beyond the corner's rounding.
  const ScratchFolder folder("script-box-corner-first");
  const auto result = run_fishbone(
      "run '" FISHBONE_SOURCE_DIR "/examples/box_corner.fish' --out out -q", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  const Mesh input =
      std::move(read_mesh(folder / "out/box_corner_1.off").mesh);  // after edge A only
  std::size_t on_top = 0;
  for (const VertexHandle v : input.vertices()) {
    const Vec3 p = input.point(v);
    // A's patch vertices: on both planes x = 1 and y = 1 (its sharp edge) ...
    if (std::abs(p[0] - 1) <= 1e-12 && std::abs(p[1] - 1) <= 1e-12) CHECK(p[2] <= 1 + 1e-12);
    // ... and the face z = 1 near the corner: only the box's own (rounded) vertices, none on
    // the rebuilt planes' intersection with it.
    if (std::abs(p[2] - 1) <= 1e-12 && (p - kCorner).norm() < kWidth &&
        (std::abs(p[0] - 1) <= 1e-12 || std::abs(p[1] - 1) <= 1e-12))
      ++on_top;
  }
  CHECK(on_top == 0);
}

TEST_CASE("corners: an end plane that does not cross the backbone is an error naming it") {
  const ScratchFolder folder("script-corner-errors");
  fishbone::test::write_file(
      folder / "bad.fish",
      "part = blend_box(faces = 2000)\n"
      "spine = backbone(part, through = [(-1, 1, 1), (1, 1, 1)])\n"
      "ribs = cut(part, spine, count = 10, reach = 0.5, end_normal = (0, 1, 0))\n"
      "report ribs\n");
  const auto run = run_fishbone("run bad.fish --out out", folder.path());
  CHECK(run.status != 0);
  CHECK_THAT(run.err, Catch::Contains("end_normal") && Catch::Contains("must cross the backbone"));
  fishbone::test::write_file(
      folder / "closed.fish",
      "part = curved_blend()\n"
      "spine = backbone(part, through = [(1.912, 0, 0.412), (0, 1.912, 0.412), (-1.912, 0, 0.412), "
      "(0, -1.912, 0.412)], closed = true)\n"
      "ribs = cut(part, spine, count = 40, reach = 0.5, start_normal = (1, 0, 0))\n"
      "report ribs\n");
  const auto closed = run_fishbone("run closed.fish --out out", folder.path());
  CHECK(closed.status != 0);
  CHECK_THAT(closed.err, Catch::Contains("closed backbone has no ends"));
}

namespace {

// The values of "key": in the order they appear.
std::vector<double> numbers_of(const std::string& json, const std::string& key) {
  std::vector<double> values;
  const std::string needle = "\"" + key + "\": ";
  for (std::size_t at = json.find(needle); at != std::string::npos; at = json.find(needle, at + 1))
    values.push_back(std::stod(json.substr(at + needle.size())));
  return values;
}

}  // namespace

TEST_CASE("corners: fandisk_remeshed's two pairs of edges sharing a corner, sharpened to it") {
  const ScratchFolder folder("script-fandisk-corners");
  const std::string script = "'" FISHBONE_SOURCE_DIR "/examples/fandisk_corners.fish'";
  const auto run = run_fishbone(
      "run " + script + " --allow-path '" FISHBONE_DATA_DIR "' --out out -q", folder.path());
  INFO(run.err);
  REQUIRE(run.status == 0);
  const ValidationReport report =
      validate(std::move(read_mesh(folder / "out/fandisk_corners.off").mesh));
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.genus == 0);
  const std::string json = fishbone::test::read_file(folder / "out/fandisk_corners.json");
  const auto within = numbers_of(json, "within_1_degree_after");
  const auto gain = numbers_of(json, "reduction");
  REQUIRE(within.size() == 8);
  REQUIRE(gain.size() == 8);
  // Along each edge (the first four): measured 100% within 1 degree, gains 40, 150, 32, 27.
  for (std::size_t k = 0; k < 4; ++k) {
    INFO("edge " << k);
    CHECK(within[k] >= 0.99);
    CHECK(gain[k] >= 10);
  }
  // Along the last 0.05 before each corner (up to 0.02 from it; the band there also holds the
  // corner's third, unrepaired edge): measured 100%, 71%, 100%, 100% within 1 degree, gains 71,
  // 2.4, 36, 43 (the step's edge stops 0.01 short of its corner: picked up to it, its grid
  // folds).
  for (std::size_t k = 4; k < 8; ++k) {
    INFO("near the corner, edge " << k - 4);
    CHECK(within[k] >= 0.7);
    CHECK(gain[k] >= 2);
  }

  // With the last ribs orthogonal to the backbone, the first edge's last rib, at the corner,
  // lies beside the back face and meets no surface within its reach.
  const auto orthogonal = run_fishbone(
      "run " + script + " --allow-path '" FISHBONE_DATA_DIR "' --out plain -q -D mitred=false",
      folder.path());
  CHECK(orthogonal.status != 0);
  CHECK_THAT(orthogonal.err, Catch::Contains("station 47") && Catch::Contains("meets no surface"));
}
