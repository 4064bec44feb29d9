// Free ends (stdlib/repair.fish, `free_ends = true`): where a crease fades out, its angle falling
// below the detection's min_angle, the record ends there (a free end) and the default repair stops
// a grid half-width short of it, leaving that stretch of staircase as it was. With free_ends the
// backbone runs on to the end point and the last ribs are sharpened with their own sides'
// tangents, so the profile's angle follows the crease's as it fades. Shown on an aliased ridge
// whose angle goes from 90 degrees to 0 along it.
// (A free end at the mesh's boundary is no fade: the end rib's plane runs along the boundary,
// and the repair up to it fails; `fishbone features --fish` then falls back to stopping short.)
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

// The ridge z = -a(x) |y| along the x axis: its sides turn by 2 atan(a) across it, 90 degrees
// (a = 1) at x = 0, less and less to 0 at |x| = 0.8 (the angle linear in |x|), flat beyond: it
// fades out at both ends, inside the mesh. Its angle, slope a(x) and a'(x).
constexpr double full = 0, faded = 0.8;
double ridge_angle(double x) {
  const double t = std::clamp((std::abs(x) - full) / (faded - full), 0.0, 1.0);
  return pi / 2 * (1 - t);
}
double slope(double x) {
  return std::tan(ridge_angle(x) / 2);
}
double slope_derivative(double x) {
  if (std::abs(x) <= full || std::abs(x) >= faded) return 0;
  const double half = ridge_angle(x) / 2;
  const double turn = -(pi / 2) / (faded - full) * (x < 0 ? -1 : 1);  // d angle / dx
  return turn / 2 / (std::cos(half) * std::cos(half));
}

// The unit normal of the ridge at (x, y): the surface's gradient (-a'(x) |y|, -a(x) sign(y)).
Vec3 exact_normal(double x, double y) {
  const double sign = y < 0 ? -1 : 1;
  return Vec3(slope_derivative(x) * std::abs(y), slope(x) * sign, 1).normalized();
}

// The ridge over |x| <= 0.9, |y| <= across, sampled on a sheared grid of
// spacing h whose columns cut the crease y = 0 at a different place on every row (the vertices
// lie on the exact surface, the triangles straddling the crease make a staircase: aliased).
Mesh aliased_fading_ridge(double h, double across) {
  const int n = static_cast<int>(std::ceil(across / h));
  const int rows = static_cast<int>(std::ceil(1.8 / h));
  Mesh mesh;
  std::vector<std::vector<VertexHandle>> v(rows + 1);
  for (int j = 0; j <= rows; ++j)
    for (int i = -n; i <= n; ++i) {
      const double shift = 0.37 * j - std::floor(0.37 * j);
      const double x = -0.9 + j * h, y = (i + shift) * h;
      v[j].push_back(mesh.add_vertex(Vec3(x, y, -slope(x) * std::abs(y))));
    }
  for (int j = 0; j < rows; ++j) {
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

// Area-weighted mean angle (degrees) between the faces whose centroid lies within `band` of the
// crease (|y| <= band) with x in [x0, x1], and the ridge's exact normal there.
double band_error(const Mesh& mesh, double band, double x0, double x1) {
  const auto error = fishbone::test::angle_to_exact(
      mesh, [&](const Vec3& c) { return std::abs(c[1]) <= band && c[0] >= x0 && c[0] <= x1; },
      [](const Vec3& c) { return exact_normal(c[0], c[1]); });
  REQUIRE(error.area > 0);
  return error.mean;
}

}  // namespace

TEST_CASE("repair: free_ends sharpens a fading crease up to where its record ends") {
  ScratchFolder folder("repair-ends");
  const double h = 0.02;
  const Mesh part = aliased_fading_ridge(h, 0.3);
  REQUIRE(fishbone::geom::validate(part).manifold);
  fishbone::geom::write_mesh(part, folder / "part.off");
  write_file(folder / "ends.fish", R"(use "repair"
part  = load("part.off")
found = features(part, min_angle = 60)
f     = filter(found, g => g.start.corner and not g.end.corner)[0]
save sharpen(part, f) to "trimmed.off"
save sharpen(part, f, free_ends = true) to "ends.off"
report len(found), f.angle, f.start.corner, f.end.point, f.width
)");
  const auto result = run_fishbone("run ends.fish --out out", folder.path());
  INFO(result.out << result.err);
  REQUIRE(result.status == 0);
  const auto trimmed = fishbone::geom::read_mesh(folder / "out/trimmed.off");
  const auto ends = fishbone::geom::read_mesh(folder / "out/ends.off");
  // The detection cuts the ridge where its angle has changed by more than 15 degrees (x = -+0.12):
  // f runs from there (a corner, the cut) to where the angle falls below 60 degrees (x = 0.28, a
  // free end). The default grid stops a half-width (three spacings) short of that end; free_ends
  // runs on to it. Compared from a half-width before the default grid's end to just past the
  // record's, within two spacings of the crest.
  // The record's end and half-width, as the script reports them.
  const auto reported = [&](const std::string& label) {
    const std::size_t at = result.out.find(label);
    REQUIRE(at != std::string::npos);
    const std::size_t line_end = result.out.find('\n', at);
    std::string value = result.out.substr(at + label.size(), line_end - at - label.size());
    const std::size_t open = value.find('(');
    return std::stod(open == std::string::npos ? value : value.substr(open + 1));
  };
  const double end = reported("f.end.point"), w = reported("f.width"), band = 2 * h;
  CHECK(std::abs(end - 0.8 / 3) < 2 * h);  // the angle is 60 degrees at |x| = 0.8 / 3
  const double before = band_error(part, band, end - 2 * w, end + h);
  const double short_of_end = band_error(trimmed.mesh, band, end - 2 * w, end + h);
  const double to_end = band_error(ends.mesh, band, end - 2 * w, end + h);
  WARN("fading ridge, the last " << 2 * w + h << " of the record: " << before << " -> "
                                 << short_of_end << " deg (short of the free end), " << to_end
                                 << " (free_ends)");
  CHECK(short_of_end < before);
  CHECK(to_end < 0.75 * short_of_end);
  CHECK(fishbone::geom::validate(ends.mesh).manifold);
}

TEST_CASE("repair: the written script runs up to free ends, and falls back to stopping short") {
  // `fishbone features --fish` writes a feature with a free end `free_ends = true`; where that
  // failed when it tried the script, the first fallback stops a half-width short of the free
  // ends (and so does every later one), after a comment with the reason.
  fishbone::geom::Feature free_ended = fishbone::test::straight_crease_record();
  free_ended.end.corner = true;
  free_ended.end.mitre = {1, 0, 0};
  fishbone::geom::Feature cornered = free_ended;
  cornered.start.corner = true;
  fishbone::geom::Feature closed = free_ended;
  closed.closed = true;
  closed.end = {};
  CHECK(fishbone::stdlib::free_ended(free_ended));
  CHECK(!fishbone::stdlib::free_ended(cornered));
  CHECK(!fishbone::stdlib::free_ended(closed));
  const std::map<std::size_t, fishbone::stdlib::FallbackRepair> fallbacks = {
      {1, {fishbone::stdlib::Fallback::free_ends_trimmed, "snap: no bend"}},
      {2, {fishbone::stdlib::Fallback::narrower, "ribs 3 and 4 overlap"}},
      {5, {fishbone::stdlib::Fallback::short_of_corners, "snap: no bend"}}};
  const std::string script = fishbone::stdlib::repair_script(
      "part.off", "", {free_ended, free_ended, free_ended, cornered, closed, free_ended},
      fallbacks);
  INFO(script);
  CHECK(
      script.find("\nrepaired_0 = sharpen(part, found[0], mitred = true, free_ends = true)   #") !=
      std::string::npos);
  CHECK(script.find("up to them it failed when fishbone\n# wrote this script (snap: no bend).\n"
                    "repaired_1 = sharpen(repaired_0, found[1], mitred = true)   #") !=
        std::string::npos);
  CHECK(script.find("\nrepaired_2 = sharpen(repaired_1, found[2], mitred = true, width = 0.7 * "
                    "found[2].width)   #") != std::string::npos);
  CHECK(script.find("\nrepaired_3 = sharpen(repaired_2, found[3], mitred = true)   #") !=
        std::string::npos);
  CHECK(script.find("\nrepaired_4 = sharpen(repaired_3, found[4])   #") != std::string::npos);
  // The comment says what failed first: mitred and up to the free ends.
  CHECK(script.find("with mitred corner ends (and up to its free ends) it failed when\n# fishbone "
                    "wrote this script (snap: no bend).\nrepaired_5 = sharpen(repaired_4, "
                    "found[5])   #") != std::string::npos);
}
