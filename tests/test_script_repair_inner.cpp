// Where sharpen() (stdlib/repair.fish) rebuilds a crease's middle from: by default its tangents
// are read 1.3 mesh spacings from the crest (sharp_inner), just past an aliased crease's
// staircase, instead of 0.75 of the half-width. Beside a curved side the straight side then
// misses less of the side's turn: on an aliased crease between a plane and a cylinder the mean
// angle to the exact surface near the crease falls measurably, and on two planes it stays as
// exact (measured: 4.77 -> 2.24 degrees with inner = 0.75, 0.81 by default, cylinder radius 25
// spacings; two planes 11.8 -> 1e-13 either way).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "geom/features/features.h"
#include "geom/mesh/io.h"
#include "geom/mesh/mesh.h"
#include "geom/mesh/validate.h"
#include "stdlib/feature_record.h"
#include "tests/cli_support.h"
#include "tests/feature_fixtures.h"
#include "tests/mesh_fixtures.h"

using fishbone::geom::Mesh;
using fishbone::geom::Vec3;
using fishbone::geom::VertexHandle;
using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;
using fishbone::test::write_file;

namespace {

constexpr double pi = std::numbers::pi;

// The plane x = 0 (y <= 0) meeting the cylinder of radius r about the axis (0, -r, z) along the
// z axis, a convex 90-degree crease (the cylinder leaves it along +x). Parameter domain (s, z),
// s the arc length across the crease; the vertices lie on a sheared grid of spacing h,
// s = (i + 0.37 j) h, so the crease s = 0 cuts the rows at a different place on each: a
// staircase of triangles straddling it (aliased), every vertex on the exact surface.
Vec3 on_surface(double s, double z, double r) {
  if (s <= 0) return {0, s, z};
  const double angle = pi / 2 - s / r;
  return {r * std::cos(angle), -r + r * std::sin(angle), z};
}

Mesh aliased_plane_cylinder(double r, double h, double across, double length) {
  const int n = static_cast<int>(std::ceil(across / h));
  const int rows = static_cast<int>(std::ceil(length / h));
  Mesh mesh;
  std::vector<std::vector<VertexHandle>> v(rows + 1);
  for (int j = 0; j <= rows; ++j)
    for (int i = -n; i <= n; ++i) {
      const double shift = 0.37 * j - std::floor(0.37 * j);
      v[j].push_back(mesh.add_vertex(on_surface((i + shift) * h, -0.5 * length + j * h, r)));
    }
  for (int j = 0; j < rows; ++j) {
    // The shift wraps by one column where floor(0.37 j) steps: keep the cells parallelograms.
    const int step = static_cast<int>(std::floor(0.37 * (j + 1)) - std::floor(0.37 * j));
    for (int i = 0; i + 1 < 2 * n + 1; ++i) {
      const int up = i - step;
      if (up < 0 || up + 1 >= 2 * n + 1) continue;
      mesh.add_face(v[j][i], v[j][i + 1], v[j + 1][up + 1]);
      mesh.add_face(v[j][i], v[j + 1][up + 1], v[j + 1][up]);
    }
  }
  return mesh;
}

// The exact unit normal (up to sign) at the point of the plane-and-cylinder surface nearest p.
Vec3 exact_normal(const Vec3& p, double r) {
  const double to_plane = p[1] <= 0 ? std::abs(p[0]) : std::hypot(p[0], p[1]);
  const double angle = std::atan2(p[1] + r, p[0]);
  const double to_cylinder =
      angle <= pi / 2 ? std::abs(std::hypot(p[0], p[1] + r) - r) : std::hypot(p[0], p[1]);
  if (to_plane <= to_cylinder) return {1, 0, 0};
  return Vec3(p[0], p[1] + r, 0).normalized();
}

// Area-weighted mean angle (degrees) between the faces whose centroid c lies within `band` of the
// crease line, away from the sheet's ends (|c[along]| <= half_length), and the normal `exact(c)`
// (up to sign).
template <typename Exact>
double band_error(const Mesh& mesh, int along, double band, double half_length, Exact exact) {
  const auto error = fishbone::test::angle_to_exact(
      mesh,
      [&](const Vec3& c) {
        const Vec3 off = c - c[along] * Vec3(along == 0, along == 1, along == 2);
        return off.norm() <= band && std::abs(c[along]) <= half_length;
      },
      exact);
  REQUIRE(error.area > 0);
  return error.mean;
}

}  // namespace

TEST_CASE("repair: sharpen reads a curved side's tangent near the crease, past the staircase") {
  ScratchFolder folder("repair-inner");
  const double r = 0.5, h = 0.02;
  const Mesh part = aliased_plane_cylinder(r, h, 0.5, 1.6);
  REQUIRE(fishbone::geom::validate(part).manifold);
  fishbone::geom::write_mesh(part, folder / "part.off");
  write_file(folder / "inner.fish", R"(use "repair"
part  = load("part.off")
found = features(part, min_angle = 60)
f     = found[0]
save sharpen(part, f) to "near.off"
save sharpen(part, f, inner = 0.75) to "far.off"
report len(found), f.angle, f.spacing, f.width, sharp_inner(f, f.width, 0)
)");
  const auto result = run_fishbone("run inner.fish --out out", folder.path());
  INFO(result.out << result.err);
  REQUIRE(result.status == 0);
  const auto near = fishbone::geom::read_mesh(folder / "out/near.off");
  const auto far = fishbone::geom::read_mesh(folder / "out/far.off");
  // The band: the grid's middle and a little beyond (a half-width is three spacings).
  const auto exact = [&](const Vec3& c) { return exact_normal(c, r); };
  const double before = band_error(part, 2, 0.05, 0.5, exact);
  const double near_error = band_error(near.mesh, 2, 0.05, 0.5, exact);
  const double far_error = band_error(far.mesh, 2, 0.05, 0.5, exact);
  WARN("aliased plane / cylinder r = " << r << ", h = " << h << ": " << before << " -> "
                                       << far_error << " (inner 0.75) and " << near_error
                                       << " deg (default)");
  CHECK(far_error < 0.5 * before);
  CHECK(near_error < 0.5 * far_error);
  CHECK(fishbone::geom::validate(near.mesh).manifold);
}

TEST_CASE("repair: on two planes the default inner fraction is as good as 0.75") {
  // crease(): the x axis, its sides (0, -+sin(45), -cos(45)) away from it.
  ScratchFolder folder("repair-inner-planes");
  write_file(folder / "planes.fish", R"(use "repair"
part  = crease(angle = 90, aliased = true, faces = 20000)
found = features(part, min_angle = 60)
save part to "part.off"
save sharpen(part, found[0]) to "near.off"
save sharpen(part, found[0], inner = 0.75) to "far.off"
report len(found), found[0].spacing, found[0].width
)");
  const auto result = run_fishbone("run planes.fish --out out", folder.path());
  INFO(result.out << result.err);
  REQUIRE(result.status == 0);
  const double side = std::sqrt(0.5);
  const auto exact = [&](const Vec3& c) { return Vec3(0, c[1] >= 0 ? side : -side, side); };
  const auto error = [&](const char* name) {
    return band_error(fishbone::geom::read_mesh(folder / "out" / name).mesh, 0, 0.05, 0.5, exact);
  };
  const double before = error("part.off"), near_error = error("near.off"),
               far_error = error("far.off");
  WARN("aliased 90-degree crease: " << before << " -> " << far_error << " (inner 0.75) and "
                                    << near_error << " deg (default)");
  // Both exact (measured 1e-13 and 3e-14 degrees against 11.8 before).
  CHECK(far_error < 1e-9 * before);
  CHECK(near_error < 1e-9 * before);
}

TEST_CASE("repair: the written script falls back to inner = 0.75, and to a grid of 0.5 x") {
  // `fishbone features --fish` tries each repair; a crease whose repair fails with the default
  // inner fraction is tried again as found with inner = 0.75, and written so after a comment.
  const fishbone::geom::Feature crease = fishbone::test::straight_crease_record();
  fishbone::geom::Feature mitred = crease;
  mitred.end.corner = true;
  mitred.end.mitre = {1, 0, 0};
  const std::map<std::size_t, fishbone::stdlib::FallbackRepair> fallbacks = {
      {0, {fishbone::stdlib::Fallback::tangents_outside, "sharp: the tangents do not meet"}},
      {1, {fishbone::stdlib::Fallback::tangents_outside, "sharp: the tangents do not meet"}},
      {2, {fishbone::stdlib::Fallback::narrowest, "ribs 3 and 4 overlap"}}};
  const std::string script =
      fishbone::stdlib::repair_script("part.off", "", {crease, mitred, mitred}, fallbacks);
  INFO(script);
  CHECK(script.find("\nrepaired_0 = sharpen(part, found[0], inner = 0.75)   #") !=
        std::string::npos);
  CHECK(script.find("\nrepaired_1 = sharpen(repaired_0, found[1], mitred = true, inner = 0.75)") !=
        std::string::npos);
  CHECK(script.find("with the default `inner` it\n# failed when fishbone wrote this script (sharp: "
                    "the tangents do not meet).\nrepaired_0") != std::string::npos);
  // The second narrower grid: 0.5 x the half-width, still mitred.
  CHECK(script.find("\nrepaired_2 = sharpen(repaired_1, found[2], mitred = true, width = 0.5 * "
                    "found[2].width)") != std::string::npos);
}
