// examples/closed_rim.fish, run as a user runs it: the rim of the hole through the anchor's
// slanted lug (data/anchor_remeshed.off, aliased) sharpened all round by a closed backbone, an
// annulus grid and sharp(). Checked against the ground truth anchor_dense.off: the result keeps
// the part's genus and is closed; near the rim the faces' normals are compared with the normal
// of the ground truth's face nearest to each face's centroid.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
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

// The rim in anchor_dense.off: its 36 vertices lie on the circle of radius 0.0975 about the
// axis (1, 0, 1) / sqrt 2 through their centroid, in the lug's face x + z = 0.52171.
const Vec3 kCentre(0.2348351666666667, 0, 0.2868721111111112);
const Vec3 kAxis(std::sqrt(0.5), 0, std::sqrt(0.5));
constexpr double kRadius = 0.0975;

// Distance from p to the rim circle.
double rim_distance(const Vec3& p) {
  const Vec3 d = p - kCentre;
  const double h = OpenMesh::dot(d, kAxis);
  return std::hypot(h, (d - h * kAxis).norm() - kRadius);
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denominator = 1 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

struct Faces {
  std::vector<std::array<Vec3, 3>> corners;
  std::vector<Vec3> normals;
  std::vector<double> areas;
};

// The faces whose centroid is within `band` of the rim.
Faces near_rim(const Mesh& mesh, double band) {
  Faces faces;
  for (const FaceHandle f : mesh.faces()) {
    const auto c = face_corners(mesh, f);
    const std::array<Vec3, 3> p{mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2])};
    if (rim_distance((p[0] + p[1] + p[2]) / 3) > band) continue;
    const Vec3 n = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
    faces.corners.push_back(p);
    faces.normals.push_back(n / n.norm());
    faces.areas.push_back(0.5 * n.norm());
  }
  return faces;
}

struct Errors {
  double mean_degrees = 0;       // area-weighted mean angle to the ground truth's normal
  double within_one_degree = 0;  // area fraction within 1 degree
};

// Each face's normal against that of the ground truth's face nearest to its centroid, over the
// faces whose nearest ground-truth face is on the lug's face (its normal along the axis) or on
// the hole's wall.
Errors angular_errors(const Faces& faces, const Faces& truth, bool lug_side) {
  double area = 0, weighted = 0, good = 0;
  for (std::size_t k = 0; k < faces.corners.size(); ++k) {
    const auto& p = faces.corners[k];
    const Vec3 centroid = (p[0] + p[1] + p[2]) / 3;
    double nearest = 1e300;
    std::size_t best = 0;
    for (std::size_t t = 0; t < truth.corners.size(); ++t) {
      const auto& q = truth.corners[t];
      const double d = (closest_on_triangle(centroid, q[0], q[1], q[2]) - centroid).sqrnorm();
      if (d < nearest) {
        nearest = d;
        best = t;
      }
    }
    if ((std::abs(OpenMesh::dot(truth.normals[best], kAxis)) > 0.99) != lug_side) continue;
    const double cosine =
        std::clamp(OpenMesh::dot(faces.normals[k], truth.normals[best]), -1.0, 1.0);
    const double angle = std::acos(cosine) * 180 / M_PI;
    area += faces.areas[k];
    weighted += faces.areas[k] * angle;
    if (angle < 1) good += faces.areas[k];
  }
  return {weighted / area, good / area};
}

Mesh read(const std::string& path) {
  auto loaded = read_mesh(path);
  return std::move(loaded.mesh);
}

}  // namespace

TEST_CASE("examples: closed_rim sharpens the anchor's hole rim all round, closed, genus 4") {
  const ScratchFolder folder("example-closed-rim");
  const auto run =
      run_fishbone("run '" FISHBONE_SOURCE_DIR
                   "/examples/closed_rim.fish' --allow-path '" FISHBONE_DATA_DIR "' --out out -q",
                   folder.path());
  INFO(run.err);
  REQUIRE(run.status == 0);
  const Mesh result = read((folder / "out/closed_rim.off").string());
  const Mesh input = read(FISHBONE_DATA_DIR "/anchor_remeshed.off");
  const Mesh truth = read(FISHBONE_DATA_DIR "/anchor_dense.off");
  const ValidationReport report = validate(result);
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.components == 1);
  CHECK(report.genus == validate(input).genus);
  CHECK(report.genus == 4);
  CHECK(report.degenerate_faces == 0);

  // Within half the grid's half-width (0.0125) of the rim.
  const Faces ground = near_rim(truth, 0.08);
  const Faces before = near_rim(input, 0.0125), after = near_rim(result, 0.0125);
  const Errors lug_before = angular_errors(before, ground, true);
  const Errors lug_after = angular_errors(after, ground, true);
  const Errors wall_before = angular_errors(before, ground, false);
  const Errors wall_after = angular_errors(after, ground, false);
  std::printf(
      "closed_rim: lug side mean %.3f -> %.3f deg, within 1 deg %.1f%% -> %.1f%%; wall "
      "mean %.3f -> %.3f deg\n",
      lug_before.mean_degrees, lug_after.mean_degrees, 100 * lug_before.within_one_degree,
      100 * lug_after.within_one_degree, wall_before.mean_degrees, wall_after.mean_degrees);
  // Measured: lug side 8.69 -> 0.001 degrees (51% -> 100% of the area within 1 degree); the
  // wall 12.8 -> 3.5 (the ground truth's wall is a 36-gon, 10 degrees a facet, the ribs 5 apart).
  CHECK(lug_before.mean_degrees > 5);
  // Every vertex near the rim on the lug's side (outside the hole, within 0.001 of the lug's
  // plane: the wall's vertices lie below it) is on that plane within 1e-6 x the bounding-box
  // diagonal (the ground truth's coordinates have 6 digits).
  std::size_t on_lug = 0;
  double farthest = 0;
  for (const VertexHandle v : result.vertices()) {
    const Vec3 d = result.point(v) - kCentre;
    const double h = OpenMesh::dot(d, kAxis);
    const double radial = (d - h * kAxis).norm();
    if (rim_distance(result.point(v)) > 0.025 || radial < kRadius + 1e-4 || h < -1e-3) continue;
    ++on_lug;
    farthest = std::max(farthest, std::abs(h));
  }
  CHECK(on_lug > 72);
  CHECK(farthest <= 1e-6 * std::sqrt(1 + 0.625 * 0.625 + 0.856586 * 0.856586));
  CHECK(lug_after.mean_degrees < 0.05);
  CHECK(lug_after.within_one_degree > 0.99);
  CHECK(wall_after.mean_degrees < 0.3 * wall_before.mean_degrees);

  // -D radius rounds the rim instead, every rib with that radius; still closed, genus 4.
  const auto rounded = run_fishbone("run '" FISHBONE_SOURCE_DIR
                                    "/examples/closed_rim.fish' --allow-path '" FISHBONE_DATA_DIR
                                    "' --out round -D radius=0.01",
                                    folder.path());
  INFO(rounded.err);
  REQUIRE(rounded.status == 0);
  CHECK_THAT(rounded.out, Catch::Contains("radius_min              0.01") &&
                              Catch::Contains("radius_max              0.01"));
  const ValidationReport round_report = validate(read((folder / "round/closed_rim.off").string()));
  CHECK(round_report.closed);
  CHECK(round_report.genus == 4);
}

TEST_CASE("script: what cannot be closed is an error that says so, at the call") {
  const ScratchFolder folder("script-closed-errors");
  const auto run_script = [&](const std::string& name, const std::string& text) {
    fishbone::test::write_file(folder / name, text);
    return run_fishbone("run " + name + " --out out", folder.path());
  };
  const std::string part = "part = curved_blend()\n";
  const std::string four =
      "[(1.912, 0, 0.412), (0, 1.912, 0.412), (-1.912, 0, 0.412), (0, -1.912, 0.412)]";
  {
    const auto run = run_script(
        "two.fish", part +
                        "spine = backbone(part, through = [(1.9, 0, 0.4), (0, 1.9, 0.4)], "
                        "closed = true)\nreport spine\n");
    CHECK(run.status == 1);
    CHECK_THAT(run.err,
               Catch::Contains(
                   "two.fish:2:9: error: backbone: a closed backbone needs at least 3 distinct "
                   "points, got 2"));
  }
  {
    // Five picks over half the rim: the closing segment is the diameter.
    const auto run =
        run_script("half.fish",
                   part +
                       "spine = backbone(part, through = [(1.912, 0, 0.412), (1.35, 1.35, 0.412), "
                       "(0, 1.912, 0.412), (-1.35, 1.35, 0.412), (-1.912, 0, 0.412)], closed = "
                       "true)\nreport spine\n");
    CHECK(run.status == 1);
    CHECK_THAT(run.err, Catch::Contains("half.fish:2:9: error: backbone: the picks do not go round "
                                        "the loop") &&
                            Catch::Contains("add picks between through[4] and through[0]"));
  }
  {
    const auto run = run_script("count.fish", part + "spine = backbone(part, through = " + four +
                                                  ", closed = true)\nribs = cut(part, spine, "
                                                  "count = 2, reach = 0.7)\nreport ribs\n");
    CHECK(run.status == 1);
    CHECK_THAT(run.err,
               Catch::Contains("count.fish:3:33: error: stations: count must be at least 3 "
                               "on a closed backbone, got 2"));
  }
  {
    // A closed backbone round the rim: its record says so, the ribs and the grid are loops.
    const auto run = run_script(
        "fields.fish", part + "spine = backbone(part, through = " + four +
                           ", closed = true)\nribs = cut(part, spine, count = 24, reach = 0.7)\n"
                           "crest = trajectory(ribs, crest())\ngrid = resample(ribs, "
                           "trajectory(ribs, offset(-0.4, from = crest)), trajectory(ribs, "
                           "offset(0.4, from = crest)), samples = 9)\n"
                           "report spine.closed, ribs.loop, ribs.count, grid.loop\n");
    INFO(run.err);
    CHECK(run.status == 0);
    CHECK_THAT(run.out, Catch::Contains("true") && Catch::Contains("24"));
    CHECK_THAT(run.out, !Catch::Contains("false"));
  }
}

TEST_CASE("script: the repair module sharpens the detected closed rims all round") {
  // features() finds eight rims of anchor_remeshed as closed loops (the two ends of the lug's
  // hole and the rims of the smaller holes in the plate, the end face and the beam, five of
  // which were traced open before: stopped a step short of closing, or twice round); repair.fish
  // gives each a closed backbone.
  const ScratchFolder folder("script-closed-features");
  fishbone::test::write_file(folder / "rims.fish",
                             "use \"repair\"\npart = load(\"" FISHBONE_DATA_DIR
                             "/anchor_remeshed.off\")\n"
                             "rims = filter(features(part, min_angle = 60), f => f.closed)\n"
                             "repaired = fold(rims, part, (m, f) => sharpen(m, f))\n"
                             "report len(rims)\nsave repaired to \"rims.off\"\n");
  const auto run =
      run_fishbone("run rims.fish --allow-path '" FISHBONE_DATA_DIR "' --out out", folder.path());
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.out, Catch::Contains("len(rims)  8"));
  const Mesh result = read((folder / "out/rims.off").string());
  const ValidationReport report = validate(result);
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.genus == 4);
  // The lug's face round the outer rim of its hole: planar all round (measured: 0.001 degrees
  // mean, every face within 1 degree).
  const Faces ground = near_rim(read(FISHBONE_DATA_DIR "/anchor_dense.off"), 0.08);
  const Errors lug = angular_errors(near_rim(result, 0.0125), ground, true);
  std::printf("repaired rims: lug side mean %.4f deg, within 1 deg %.1f%%\n", lug.mean_degrees,
              100 * lug.within_one_degree);
  CHECK(lug.mean_degrees < 0.05);
  CHECK(lug.within_one_degree > 0.99);
}
