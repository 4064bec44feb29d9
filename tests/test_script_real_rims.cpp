// examples/anchor_rims.fish (issue 10, closed features on a real part): four rims of holes of
// data/anchor_remeshed.off (aliased, genus 4) sharpened all round, each by a closed backbone, an
// annulus grid and sharp() with the reach a user tries first (twice the grid's half-width w),
// measured against the clean original data/anchor_dense.off within half the grid's width of the
// rim. Each rim has a plane on one side (the lug's face, the hole's bottom, the plate's faces)
// and the hole's cylindrical wall on the other. Checked: every result a closed 2-manifold of
// genus 4; the band's mean angle down; on the plane side at least 99% of the faces within 1
// degree of the ground truth's normal and every vertex on the plane within 1e-6 x the diagonal;
// on the wall the mean angle down; the four stitched into one part closed, of genus 4. Then the
// same over reach 1.5, 3 and 4 times w and with the picks moved by a quarter of w. (The wall does
// not reach 1 degree: the ground truth's own wall is an irregular tessellation of the cylinder
// whose faces next to a rim lie 2 degrees off it on average; docs/real-meshes.md, "Closed rims".)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "geom/mesh/io.h"
#include "geom/mesh/validate.h"
#include "geom/metrics/metrics_detail.h"
#include "tests/cli_support.h"

using fishbone::test::json_numbers;
using fishbone::test::read_file;
using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;
using namespace fishbone::geom;

namespace {

constexpr double kHalfWidth = 0.04;  // the script's w
constexpr double kBand = 0.5 * kHalfWidth;

// A rim of the ground truth: the circle of `radius` about `axis` (unit) through `centre`, which
// lies in the plane on the rim's flat side (the centroid of the ground truth's rim vertices).
struct Rim {
  std::string mesh;  // the script's result
  Vec3 centre;
  Vec3 axis;
  double radius = 0;
};

const double kRoot = std::sqrt(0.5);
const std::vector<Rim> rims{
    {"anchor_lug_rim.off", Vec3(0.23483516666666665, 0, 0.28687211111111105), Vec3(kRoot, 0, kRoot),
     0.0975},
    {"anchor_lug_bottom.off", Vec3(0.05805828722222222, 0, 0.11009525833333333),
     Vec3(kRoot, 0, kRoot), 0.0975},
    {"anchor_plate_lower.off", Vec3(-0.375, -0.1875, -0.103293), Vec3(0, 0, 1), 0.06},
    {"anchor_plate_upper.off", Vec3(-0.375, -0.1875, 0.0217069), Vec3(0, 0, 1), 0.06}};

// Height over the rim's plane and distance from its axis.
struct Cylindrical {
  double height = 0, radial = 0;
};
Cylindrical cylindrical(const Rim& rim, const Vec3& p) {
  const Vec3 d = p - rim.centre;
  const double h = OpenMesh::dot(d, rim.axis);
  return {h, (d - h * rim.axis).norm()};
}
double rim_distance(const Rim& rim, const Vec3& p) {
  const Cylindrical c = cylindrical(rim, p);
  return std::hypot(c.height, c.radial - rim.radius);
}

struct Face {
  metrics_detail::Triangle corners;
  Vec3 normal;
  double area = 0;
};

// The faces whose centroid lies within `band` of the rim.
std::vector<Face> near_rim(const Mesh& mesh, const Rim& rim, double band) {
  std::vector<Face> faces;
  for (const FaceHandle f : mesh.faces()) {
    const auto p = metrics_detail::corners(mesh, f);
    if (rim_distance(rim, (p[0] + p[1] + p[2]) / 3) > band) continue;
    const Vec3 n = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
    if (!(n.norm() > 0)) continue;
    faces.push_back({{p[0], p[1], p[2]}, n / n.norm(), 0.5 * n.norm()});
  }
  return faces;
}

struct Side {
  int faces = 0;
  double mean_degrees = 0;     // area-weighted angle to the ground truth's normal
  double within_fraction = 0;  // of the faces, by count, within 1 degree of it
};
struct Sides {
  Side plane, wall;
};

// Each face against the ground truth's face nearest to its centroid (ties: the normal nearest
// the face's, as compare() does), grouped by that face: on the rim's plane (its normal along the
// axis) or on the hole's wall.
Sides sides(const std::vector<Face>& faces, const std::vector<Face>& truth, const Rim& rim) {
  double area[2] = {0, 0}, weighted[2] = {0, 0};
  int count[2] = {0, 0}, good[2] = {0, 0};
  for (const Face& face : faces) {
    const Vec3 c = (face.corners.a + face.corners.b + face.corners.c) / 3;
    double nearest = 1e300, angle = 180;
    const Face* best = nullptr;
    for (const Face& t : truth) {
      const double d = std::sqrt(metrics_detail::squared_triangle_distance(c, t.corners));
      const double a = std::atan2(OpenMesh::cross(face.normal, t.normal).norm(),
                                  OpenMesh::dot(face.normal, t.normal)) *
                       180 / M_PI;
      if (d < nearest - 1e-12 || (d <= nearest + 1e-12 && a < angle)) {
        nearest = std::min(nearest, d);
        angle = a;
        best = &t;
      }
    }
    if (best == nullptr) continue;
    const int k = std::abs(OpenMesh::dot(best->normal, rim.axis)) > 0.99 ? 0 : 1;
    area[k] += face.area;
    weighted[k] += face.area * angle;
    ++count[k];
    if (angle <= 1) ++good[k];
  }
  const auto side = [&](int k) {
    return Side{count[k], area[k] > 0 ? weighted[k] / area[k] : 0,
                count[k] > 0 ? static_cast<double>(good[k]) / count[k] : 0};
  };
  return {side(0), side(1)};
}

Mesh read(const std::string& path) {
  auto loaded = read_mesh(path);
  return std::move(loaded.mesh);
}

// `off_plane`: how far (x the bounding-box diagonal) a vertex on a rim's plane side may lie off
// the plane.
void check_rims(const std::string& reach_factor, const std::string& shift = "(0, 0, 0)",
                double off_plane = 1e-6) {
  ScratchFolder folder("real-rims");
  const auto run = run_fishbone(
      "run '" FISHBONE_SOURCE_DIR "/examples/anchor_rims.fish' -D reach_factor=" + reach_factor +
          " -D 'pick_shift=" + shift + "' --allow-path '" FISHBONE_DATA_DIR "' --out out -q",
      folder.path());
  INFO("anchor_rims.fish with reach_factor " << reach_factor << ", pick_shift " << shift << ": "
                                             << run.err);
  REQUIRE(run.status == 0);
  const std::string json = read_file(folder / "out" / "anchor_rims.json");
  const auto before = json_numbers(json, "angle_mean_before");
  const auto after = json_numbers(json, "angle_mean_after");
  const auto faces = json_numbers(json, "faces_after");
  REQUIRE(before.size() == rims.size());
  REQUIRE(after.size() == rims.size());
  REQUIRE(faces.size() == rims.size());

  const Mesh input = read(FISHBONE_DATA_DIR "/anchor_remeshed.off");
  const Mesh truth = read(FISHBONE_DATA_DIR "/anchor_dense.off");
  const double diagonal = std::sqrt(1 + 0.625 * 0.625 + 0.856586 * 0.856586);
  for (std::size_t k = 0; k < rims.size(); ++k) {
    const Rim& rim = rims[k];
    const Mesh result = read((folder / "out" / rim.mesh).string());
    const ValidationReport report = validate(result);
    INFO("rim " << k << " (" << rim.mesh << "): band mean " << before[k] << " -> " << after[k]);
    CHECK(report.closed);
    CHECK(report.manifold);
    CHECK(report.components == 1);
    CHECK(report.genus == 4);
    CHECK(report.degenerate_faces == 0);
    // compare()'s band round the rim (a closed `near`): measured 2.0-4.3 times lower.
    CHECK(faces[k] >= 200);
    CHECK(before[k] >= 1.8 * after[k]);

    const std::vector<Face> ground = near_rim(truth, rim, kBand + 0.05);
    const Sides was = sides(near_rim(input, rim, kBand), ground, rim);
    const Sides now = sides(near_rim(result, rim, kBand), ground, rim);
    INFO("plane side: " << was.plane.mean_degrees << " -> " << now.plane.mean_degrees
                        << " degrees, within 1 degree " << was.plane.within_fraction << " -> "
                        << now.plane.within_fraction << "; wall: " << was.wall.mean_degrees
                        << " -> " << now.wall.mean_degrees << ", within 1 degree "
                        << now.wall.within_fraction);
    // The plane side: aliased before (mean 3.2-8.0 degrees), within 1 degree after (measured:
    // every face, mean below 0.002 degrees).
    CHECK(was.plane.mean_degrees > 2);
    CHECK(now.plane.faces >= 100);
    CHECK(now.plane.within_fraction >= 0.99);
    CHECK(now.plane.mean_degrees < 0.05);
    // The wall: the mean angle down (measured 4.7-15.4 -> 3.1-6.7 degrees; the plate's upper
    // rim 7.2 -> 5.6-6.1).
    CHECK(now.wall.faces >= 100);
    CHECK(now.wall.mean_degrees < 0.9 * was.wall.mean_degrees);
    std::printf(
        "anchor_rims (reach %s x w, shift %s) %s: band %.3f -> %.3f deg; plane side %.3f "
        "-> %.4f deg, within 1 deg %.1f%% -> %.1f%% (%d faces); wall %.2f -> %.2f deg, "
        "within 1 deg %.1f%% -> %.1f%% (%d faces)\n",
        reach_factor.c_str(), shift.c_str(), rim.mesh.c_str(), before[k], after[k],
        was.plane.mean_degrees, now.plane.mean_degrees, 100 * was.plane.within_fraction,
        100 * now.plane.within_fraction, now.plane.faces, was.wall.mean_degrees,
        now.wall.mean_degrees, 100 * was.wall.within_fraction, 100 * now.wall.within_fraction,
        now.wall.faces);
    // Every vertex within w of the rim on its plane side (within 1e-3 of the plane, off the
    // wall's cylinder) lies on the plane within off_plane x the bounding-box diagonal.
    std::size_t on_plane = 0;
    double farthest = 0;
    for (const VertexHandle v : result.vertices()) {
      const Cylindrical c = cylindrical(rim, result.point(v));
      if (rim_distance(rim, result.point(v)) > kHalfWidth || std::abs(c.height) > 1e-3 ||
          std::abs(c.radial - rim.radius) < 1e-4)
        continue;
      ++on_plane;
      farthest = std::max(farthest, std::abs(c.height));
    }
    CHECK(on_plane > 72);
    CHECK(farthest <= off_plane * diagonal);
  }
  // The four stitched into one part, each into the result of the one before.
  const ValidationReport all = validate(read((folder / "out" / "anchor_rims_all.off").string()));
  CHECK(all.closed);
  CHECK(all.manifold);
  CHECK(all.components == 1);
  CHECK(all.genus == 4);
  CHECK(all.degenerate_faces == 0);
}

}  // namespace

TEST_CASE("examples: anchor_rims sharpens four hole rims all round, closed, genus 4 (reach 2 w)") {
  // Every vertex on a plane side within 1e-6 x the diagonal of the plane (the ground truth's
  // coordinates have 6 digits).
  check_rims("2");
}

TEST_CASE("examples: property: anchor_rims, the same quality with reach 1.5, 3 and 4 times w") {
  // The plate's upper rim leaves 2-3 vertices on its plane side 1e-5 to 3.6e-5 off the plane
  // (2.5e-5 x the diagonal), at 83-85 degrees round the hole, where the ground truth's rim is a
  // chord over 37 degrees (up to 3e-3 inside the circle); its faces stay within 1 degree.
  for (const char* factor : {"1.5", "3", "4"}) check_rims(factor, "(0, 0, 0)", 3e-5);
}

TEST_CASE("examples: property: anchor_rims with the picks moved by a quarter of w (0.01)") {
  // The three shifts of docs/real-meshes.md (+-0.0058 on each axis, 0.01 long).
  for (const char* shift :
       {"(0.0058, -0.0058, -0.0058)", "(-0.0058, 0.0058, 0.0058)", "(0.0058, 0.0058, -0.0058)"})
    check_rims("2", shift, 3e-5);
}
