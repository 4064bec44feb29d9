// Tests of the trajectory criteria (geom/method/trajectory.h): crest on creases (a line of mesh
// edges: exact; aliased: within the staircase), on a blend's middle, on closed ribs; offset (exact
// u differences, the off-rib message); orthogonal on an aligned cylinder (a straight line) and its
// off-rib message; through (the crease line) and its messages; the dispatch.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/io.h"
#include "geom/mesh/mesh.h"
#include "geom/method/backbone.h"
#include "geom/method/ribs.h"
#include "geom/method/trajectory.h"
#include "geom/shapes/shapes.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using namespace fishbone::test;

namespace {

// Nodes from a to b (excluded) at spacing about h, appended to the profile.
void append_run(std::vector<std::array<double, 2>>& profile, std::array<double, 2> a,
                std::array<double, 2> b, double h) {
  const int steps =
      std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / h)));
  for (int k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    profile.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
  }
}

// The end of a thin slab: the top face z = 0 (y from 1 to 0), a sharp edge along the x axis, the
// end face y = 0 only `thickness` high (one node line inside it), a second sharp edge, the
// bottom face z = -thickness back out to y = 1 (fandisk's end faces between two sharp edges).
Mesh slab_end(double thickness, double h) {
  std::vector<std::array<double, 2>> profile;
  append_run(profile, {1, 0}, {0, 0}, h);
  append_run(profile, {0, 0}, {0, -thickness}, 0.5 * thickness);
  append_run(profile, {0, -thickness}, {1, -thickness}, h);
  profile.push_back({1, -thickness});
  return extruded_profile(profile, 80);
}

// The end of a slab 0.06 thick whose two 90 degree edges are each cut by a 0.004 chamfer (as an
// aliasing remesher leaves them), the end face between them one strip 0.052 high.
constexpr double slab_chamfer = 0.004, slab_thickness = 0.06;
Mesh chamfered_slab() {
  std::vector<std::array<double, 2>> profile;
  const double c = slab_chamfer, thickness = slab_thickness;
  append_run(profile, {1, 0}, {c, 0}, 0.02);
  profile.push_back({c, 0});
  profile.push_back({0, -c});
  profile.push_back({0, -thickness + c});
  append_run(profile, {c, -thickness}, {1, -thickness}, 0.02);
  profile.push_back({1, -thickness});
  return extruded_profile(profile, 80);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// crest

TEST_CASE("trajectory: crest lies on a crease that is a line of mesh edges") {
  for (const Sampling sampling : samplings)
    for (const std::uint64_t seed : seeds) {
      const Shape shape = crease({}, {20000, sampling, seed});
      const double size = bounds(shape.mesh).diagonal();
      const Ribs ribs = cut_along(shape.mesh, off_crease, 40, 0.5);
      const Trajectory crest = crest_trajectory(ribs, {});
      REQUIRE(crest.u.size() == ribs.ribs.size());
      CHECK(crest.criterion == "crest()");
      double worst = 0;
      for (const Vec3& p : trajectory_points(ribs, crest))
        worst = std::max(worst, distance_to_x_axis(p));
      INFO(sampling_name(sampling) << " seed " << seed << ": worst distance " << worst);
      CHECK(worst <= 1e-9 * size);
      // Without a spread the crest is the crease corner itself.
      Crest step;
      step.spread = 0.0;
      double worst_step = 0;
      for (const Vec3& p : trajectory_points(ribs, crest_trajectory(ribs, step)))
        worst_step = std::max(worst_step, distance_to_x_axis(p));
      CHECK(worst_step <= 1e-9 * size);
    }
}

TEST_CASE("trajectory: crest on an aliased crease stays within the staircase") {
  for (const Sampling sampling : samplings)
    for (const std::uint64_t seed : seeds) {
      CreaseParams params;
      params.aliased = true;
      const Shape shape = crease(params, {20000, sampling, seed});
      const double staircase = staircase_width(shape.mesh);
      REQUIRE(staircase > 0);  // the crease really is aliased
      const Ribs ribs = cut_along(shape.mesh, off_crease, 40, 0.5);
      double worst = 0;
      for (const Vec3& p : trajectory_points(ribs, crest_trajectory(ribs, {})))
        worst = std::max(worst, distance_to_x_axis(p));
      INFO(sampling_name(sampling)
           << " seed " << seed << ": crest " << worst << ", staircase " << staircase);
      CHECK(worst < staircase);
    }
}

TEST_CASE("trajectory: crest lies near the middle of a blend_box edge blend") {
  // The top front edge of the box: blend centre line (x, 0.7, 0.7), radius 0.3; its middle is
  // the angle 45 degrees around that line.
  const double radius = 0.3;
  const auto arc_error = [&](const Vec3& p) {
    return radius * std::abs(std::atan2(p[2] - 0.7, p[1] - 0.7) - M_PI / 4);
  };
  const std::vector<Vec3> picked{{-1.5, 0.95, 0.95}, {0, 0.96, 0.95}, {1.5, 0.95, 0.95}};
  for (const Sampling sampling : samplings)
    for (const std::uint64_t seed : seeds) {
      const Shape shape = blend_box({}, {20000, sampling, seed});
      const Ribs ribs = cut_along(shape.mesh, picked, 60, 0.8);
      double worst = 0;
      for (const Vec3& p : trajectory_points(ribs, crest_trajectory(ribs, {})))
        worst = std::max(worst, arc_error(p));
      INFO(sampling_name(sampling) << " seed " << seed << ": worst arc distance " << worst);
      // Measured: aligned 3e-5 R (the planes tilt slightly), random <= 0.02 R, decimated
      // <= 0.002 R.
      CHECK(worst <= (sampling == Sampling::aligned ? 1e-4 : 0.05) * radius);
    }
  SECTION("a straight backbone on the aligned box: the crest is the middle exactly") {
    const Shape shape = blend_box({}, {20000, Sampling::aligned, 1});
    const Ribs ribs = cut_along(shape.mesh, {{-1.5, 0.95, 0.96}, {1.5, 0.95, 0.96}}, 30, 0.8);
    double worst = 0;
    for (const Vec3& p : trajectory_points(ribs, crest_trajectory(ribs, {})))
      worst = std::max(worst, arc_error(p));
    CHECK(worst <= 1e-9);
  }
}

TEST_CASE("trajectory: crest on closed ribs wraps its window around the loop") {
  // Reach 5 closes every rib around the box's cross-section (perimeter about 7.5).
  const Shape shape = blend_box({}, {20000, Sampling::random, 3});
  const Ribs ribs = cut_along(shape.mesh, {{-1.5, 0.95, 0.95}, {1.5, 0.95, 0.95}}, 20, 5.0);
  for (const Rib& rib : ribs.ribs) REQUIRE(rib.closed);
  Crest crest;
  crest.window = 0.4;
  for (const Vec3& p : trajectory_points(ribs, crest_trajectory(ribs, crest))) {
    const double angle = std::atan2(p[2] - 0.7, p[1] - 0.7);
    CHECK(std::abs(angle - M_PI / 4) * 0.3 <= 0.02);
  }
  // A window wider than the loop is the whole loop: four blends of a quarter turn each,
  // the total is a full turn.
  crest.window = 100;
  CHECK_NOTHROW(crest_trajectory(ribs, crest));
}

TEST_CASE("trajectory: crest on a sharp edge ignores another sharp edge a narrow face away") {
  // The window (0.15) holds both edges of the slab's end face (0.04 high): the half-turning
  // point of the window lay on the end face, 0.02 off the edge the backbone follows (fandisk's
  // straight edge at x = 0.4603, y = 0.25555: snap lost the crest there). Each sharp edge is its
  // own bend; the crest is on the one nearest the previous crest.
  const Mesh mesh = slab_end(0.04, 0.025);
  const Ribs ribs =
      cut_along(mesh, {{-0.8, 0.03, 0.02}, {0, 0.01, 0.03}, {0.8, 0.02, 0.01}}, 30, 0.3);
  double worst = 0;
  for (const Vec3& p : trajectory_points(ribs, crest_trajectory(ribs, {})))
    worst = std::max(worst, distance_to_x_axis(p));
  CHECK(worst <= 1e-12);
  // Following the lower edge instead: a backbone beside it finds it, not the upper one.
  const Ribs lower = cut_along(mesh, {{-0.8, -0.01, -0.06}, {0.8, -0.02, -0.05}}, 20, 0.3);
  for (const Vec3& p : trajectory_points(lower, crest_trajectory(lower, {})))
    CHECK(std::hypot(p[1], p[2] + 0.04) <= 1e-12);
}

TEST_CASE("trajectory: crest on an aliased edge ignores an aliased edge a narrow face away") {
  // The slab's two edges as an aliasing remesher leaves them: each 90 degree edge cut by a
  // 0.004 chamfer (two 45 degree corners, neither sharp), the end face between them a single
  // strip 0.052 high (no corner on it: one long rib segment). Nothing was planar and nothing
  // sharp, so the whole window was one bend and its half-turning point lay on the end face,
  // between the edges (fandisk_remeshed, ribs 19-25 of the edge x = 0.4603, y = 0.2555 with
  // reach 0.1). The flat gap (longer than three corner spacings, both sides turning by 90
  // degrees) splits the window; the crest is the middle of the nearer chamfer.
  const Mesh mesh = chamfered_slab();
  const double c = slab_chamfer, thickness = slab_thickness;
  const Ribs ribs =
      cut_along(mesh, {{-0.8, 0.01, 0.005}, {0, -0.004, 0.006}, {0.8, 0.008, -0.002}}, 30, 0.1);
  const Vec3 middle(0, c / 2, -c / 2);
  for (const Vec3& p : trajectory_points(ribs, crest_trajectory(ribs, {})))
    CHECK(std::hypot(p[1] - middle[1], p[2] - middle[2]) <= 1e-5);
  // The lower edge from a backbone beside it.
  const Ribs lower = cut_along(mesh, {{-0.8, 0.01, -0.065}, {0.8, 0.005, -0.062}}, 20, 0.1);
  for (const Vec3& p : trajectory_points(lower, crest_trajectory(lower, {})))
    CHECK(std::hypot(p[1] - c / 2, p[2] + thickness - c / 2) <= 1e-5);
}

TEST_CASE("trajectory: offsets of a crest stop before another feature beside it") {
  // The aliased slab end of the test above: the crest of the upper edge records the lower
  // edge's chamfer beside it (0.052 down the end face); offsets that would cross it stop
  // before it, symmetric about the crest, in order, and are listed; one that cannot is an
  // error naming the rib and the feature.
  const Mesh mesh = chamfered_slab();
  const Ribs ribs = cut_along(mesh, {{-0.8, 0.01, 0.005}, {0.8, 0.008, -0.002}}, 20, 0.15);
  const Trajectory crest = crest_trajectory(ribs, {});
  REQUIRE(crest.neighbour_below.size() == 20);
  REQUIRE(crest.neighbour_above.size() == 20);
  for (std::size_t i = 0; i < 20; ++i) {
    // One side holds the lower edge, 0.052 to 0.056 away along the rib; the other nothing.
    const double below = crest.u[i] - crest.neighbour_below[i];
    const double above = crest.neighbour_above[i] - crest.u[i];
    CHECK(std::min(below, above) >= 0.05);
    CHECK(std::min(below, above) <= 0.06);
    CHECK(std::isinf(std::max(below, above)));
  }
  // Up to half of 0.75 of the clearance the offset is exact; beyond, it bends off.
  const Trajectory near = offset_trajectory(ribs, {0.015, crest});
  CHECK(near.clamped.empty());
  for (std::size_t i = 0; i < 20; ++i)
    CHECK(near.u[i] - crest.u[i] == Approx(0.015).epsilon(1e-12));
  const Trajectory inner = offset_trajectory(ribs, {0.0375, crest});
  const Trajectory outer = offset_trajectory(ribs, {0.05, crest});
  const Trajectory other = offset_trajectory(ribs, {-0.05, crest});
  CHECK(outer.clamped.size() == 20);
  for (std::size_t i = 0; i < 20; ++i) {
    const double clearance =
        std::min(crest.u[i] - crest.neighbour_below[i], crest.neighbour_above[i] - crest.u[i]);
    CHECK(outer.u[i] - crest.u[i] < 0.75 * clearance);
    CHECK(inner.u[i] - crest.u[i] < outer.u[i] - crest.u[i]);
    CHECK(inner.u[i] - crest.u[i] > 0.375 * clearance);
    CHECK(crest.u[i] - other.u[i] == Approx(outer.u[i] - crest.u[i]).epsilon(1e-12));
  }
  CHECK(clamped_message(outer) ==
        "offset(0.05, from = crest()): stopped before another feature beside it on 20 ribs "
        "(0-19), which makes the grid narrower there");
  const std::string message = geometry_error_of([&] { offset_trajectory(ribs, {0.2, crest}); });
  CHECK(message.find("offset(0.2, from = crest()): rib 0: another feature (a bend at u = ") == 0);
  CHECK(message.find("use |d| <= ") != std::string::npos);
  // Offsets from the backbone know no features: unchanged.
  CHECK(offset_trajectory(ribs, {0.05, std::nullopt}).clamped.empty());
}

TEST_CASE("trajectory: crest on fandisk_remeshed's aliased edge beside the narrow end face") {
  // data/fandisk_remeshed.off, the straight edge x = 0.4603, y = 0.25555 between the end face
  // and the side, a second edge 0.03-0.1 down the end face below z = -0.08: every crest within
  // one staircase (the remeshing's edge length, 0.0116) of the edge; before, ribs 19-25 took
  // points 0.015-0.04 away, on the end face between the edges.
  const Mesh mesh = read_mesh(FISHBONE_DATA_DIR "/fandisk_remeshed.off").mesh;
  for (const double reach : {0.05, 0.1, 0.2}) {
    INFO("reach " << reach);
    const Ribs ribs = cut_along(
        mesh, {{0.455, 0.25, 0.28}, {0.455, 0.25, -0.1}, {0.455, 0.25, -0.47}}, 40, reach);
    double worst = 0;
    for (const Vec3& p : trajectory_points(ribs, crest_trajectory(ribs, {})))
      worst = std::max(worst, std::hypot(p[0] - 0.46025, p[1] - 0.25555));
    CHECK(worst <= 0.0116);
  }
}

TEST_CASE("trajectory: crest on a sharp edge beside a faceted curved face is the edge") {
  // Top face z = 0, a sharp 70 degree edge along the x axis, then a faceted arc turning by 3
  // degrees per facet (a cone meeting a plate, anchor_dense's lug): the arc's turning inside the
  // spread pulled the half-turning point 0.01-0.03 off the edge. An isolated sharp corner is
  // the crest itself.
  std::vector<std::array<double, 2>> profile;
  append_run(profile, {1, 0}, {0, 0}, 0.025);
  double angle = -70.0 * M_PI / 180.0;  // direction of the first facet after the edge, from -y
  std::array<double, 2> p{0, 0};
  for (int k = 0; k < 20; ++k) {
    profile.push_back(p);
    p = {p[0] - 0.025 * std::cos(angle), p[1] + 0.025 * std::sin(angle)};
    angle -= 3.0 * M_PI / 180.0;
  }
  profile.push_back(p);
  const Mesh mesh = extruded_profile(profile, 80);
  const Ribs ribs = cut_along(mesh, {{-0.8, 0.01, 0.02}, {0.8, 0.02, 0.01}}, 20, 0.3);
  for (const Vec3& q : trajectory_points(ribs, crest_trajectory(ribs, {})))
    CHECK(distance_to_x_axis(q) <= 1e-12);
}

TEST_CASE("trajectory: crest on a blend still takes the middle of the whole bend") {
  // Two gentle creases (20 degrees each) 0.06 apart with a planar strip between: one bend (the
  // strip is shorter than twice the spread, about 0.1 here, and neither crease is sharp), the
  // crest halfway between them.
  std::vector<std::array<double, 2>> profile;
  const double a = 20.0 * M_PI / 180.0;
  append_run(profile, {1, 0}, {0, 0}, 0.025);
  append_run(profile, {0, 0}, {-0.06 * std::cos(a), -0.06 * std::sin(a)}, 0.025);
  const std::array<double, 2> second{-0.06 * std::cos(a), -0.06 * std::sin(a)};
  const std::array<double, 2> end{second[0] - std::cos(2 * a), second[1] - std::sin(2 * a)};
  append_run(profile, second, end, 0.025);
  profile.push_back(end);
  const Mesh mesh = extruded_profile(profile, 80);
  const Ribs ribs = cut_along(mesh, {{-0.8, -0.05, 0.01}, {0.8, -0.05, 0.01}}, 10, 0.4);
  const Vec3 middle(0, second[0] / 2, second[1] / 2);
  for (const Vec3& q : trajectory_points(ribs, crest_trajectory(ribs, {})))
    CHECK(std::hypot(q[1] - middle[1], q[2] - middle[2]) <= 1e-9);
}

TEST_CASE("trajectory: crest names the rib where no bend is in the window") {
  // A backbone leaving the crease: the crest follows it while the window still sees the crease.
  const Shape shape = crease({}, {20000, Sampling::aligned, 1});
  const Ribs ribs = cut_along(shape.mesh, {{-0.9, 0.02, 0.0}, {0.9, 0.9, -0.9}}, 20, 0.5);
  const std::string message = geometry_error_of([&] { crest_trajectory(ribs, {}); });
  CHECK(message ==
        "crest: rib 6: no bend within the search window u in [0.1714, 0.5022]; the backbone is "
        "not near a feature there (the rib turns by 0 degrees in the window, less than "
        "min_turning 1)");
}

TEST_CASE("trajectory: crest on a flat square is an error at the first rib") {
  const Mesh mesh = flat_square(20, 1.0);
  const Ribs ribs = cut_along(mesh, {{-0.5, 0, 0.1}, {0.5, 0, 0.1}}, 5, 0.8);
  CHECK(geometry_error_of([&] { crest_trajectory(ribs, {}); }) ==
        "crest: rib 0: no bend within the search window u in [-0.4, 0.4]; the backbone is not "
        "near a feature there (the rib turns by 0 degrees in the window, less than min_turning "
        "1)");
  Crest bad;
  bad.window = -1;
  CHECK_THROWS_AS(crest_trajectory(ribs, bad), ArgumentError);
}

// ---------------------------------------------------------------------------------------------
// offset

TEST_CASE("trajectory: offset keeps exact rib arc-length differences") {
  const Shape shape = crease({}, {20000, Sampling::random, 2});
  const Ribs ribs = cut_along(shape.mesh, off_crease, 40, 0.5);
  const Trajectory crest = crest_trajectory(ribs, {});
  for (const double d : {-0.3, -0.05, 0.0, 0.2}) {
    const Trajectory from_crest = offset_trajectory(ribs, {d, crest});
    const Trajectory from_backbone = offset_trajectory(ribs, {d, std::nullopt});
    REQUIRE(from_crest.u.size() == ribs.ribs.size());
    for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
      CHECK(std::abs(from_crest.u[i] - crest.u[i] - d) <= 1e-12);
      CHECK(from_backbone.u[i] == d);
      // The offset point lies |d| along the rib from the crest point (the rib is straight on
      // each side of the crease, so arc length is distance here).
      const Vec3 a = ribs.ribs[i].position_at(crest.u[i]);
      const Vec3 b = trajectory_point(ribs, from_crest, i);
      CHECK(std::abs((b - a).norm() - std::abs(d)) <= 1e-12);
    }
  }
  CHECK(offset_trajectory(ribs, {0.2, crest}).criterion == "offset(0.2, from = crest())");
  CHECK(offset_trajectory(ribs, {-0.1, std::nullopt}).criterion == "offset(-0.1)");
}

TEST_CASE("trajectory: offset off a rib names the rib, its range and what fits") {
  // Flat square, ribs along y from the backbone y = 0: every rib covers [-0.8, 0.8] (reach 0.8
  // on a 0.1 grid), rib ends at the boundary y = +-1 with reach 2.
  const Mesh mesh = flat_square(20, 1.0);
  const Ribs ribs = cut_along(mesh, {{-0.5, 0, 0.1}, {0.5, 0, 0.1}}, 5, 0.8);
  CHECK(geometry_error_of([&] {
          offset_trajectory(ribs, {1.0, std::nullopt});
        }) ==
        "offset(1): rib 0 does not reach u = 1 (its u range is [-0.8, 0.8], ending at the "
        "reach); offsets in [-0.8, 0.8] fit on every rib: use a smaller |d| or a larger reach");
  const Ribs wide = cut_along(mesh, {{-0.5, 0, 0.1}, {0.5, 0, 0.1}}, 5, 2.0);
  const Trajectory shifted = offset_trajectory(wide, {0.5, std::nullopt});
  CHECK(geometry_error_of([&] {
          offset_trajectory(wide, {-1.6, shifted});
        }) ==
        "offset(-1.6, from = offset(0.5)): rib 0 does not reach u = -1.1 (its u range is [-1, "
        "1], ending at the mesh boundary); offsets in [-1.5, 0.5] fit on every rib: use a "
        "smaller |d|");
  CHECK_THROWS_AS(offset_trajectory(ribs, {std::nan(""), std::nullopt}), ArgumentError);
  CHECK_THROWS_AS(offset_trajectory(ribs, {0.1, Trajectory{{0.0, 0.0}, "short", {}, {}, {}}}),
                  ArgumentError);
}

TEST_CASE("trajectory: offset on closed ribs never runs off") {
  const Shape shape = blend_box({}, {5000, Sampling::aligned, 1});
  const Ribs ribs = cut_along(shape.mesh, {{-1.5, 0.95, 0.95}, {1.5, 0.95, 0.95}}, 5, 5.0);
  const Trajectory around = offset_trajectory(ribs, {6.0, std::nullopt});
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    const Rib& rib = ribs.ribs[i];
    REQUIRE(rib.closed);
    CHECK(around.u[i] == 6.0);
    CHECK((trajectory_point(ribs, around, i) - rib.position_at(6.0 - rib.length())).norm() <=
          1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// orthogonal

TEST_CASE("trajectory: orthogonal on an aligned cylinder is a line parallel to the axis") {
  CylinderParams params;
  params.segments = 48;
  const Shape shape = cylinder(params, {20000, Sampling::aligned, 1});
  // Stations inside the cylinder, planes z = const: the ribs are the cylinder's circles.
  for (const double reach : {1.0, 4.0}) {
    const Ribs ribs = cut_along(shape.mesh, {{0.5, 0, -1.5}, {0.5, 0, 1.5}}, 25, reach);
    for (const auto& seed : std::vector<std::variant<Vec3, RibSeed>>{
             Vec3(std::cos(0.3), std::sin(0.3), 0.05), RibSeed{0, -0.4}, RibSeed{24, 0.61}}) {
      const Trajectory trajectory = orthogonal_trajectory(shape.mesh, ribs, {seed});
      const std::vector<Vec3> points = trajectory_points(ribs, trajectory);
      const Vec3 first = points.front();
      double worst = 0;
      for (const Vec3& p : points)
        worst = std::max(worst, std::hypot(p[0] - first[0], p[1] - first[1]));
      INFO("reach " << reach << ": worst " << worst);
      CHECK(worst <= 1e-9);
    }
    // The seed point is projected onto the nearest rib point of the nearest rib.
    const Trajectory seeded =
        orthogonal_trajectory(shape.mesh, ribs, {Vec3(std::cos(0.3), std::sin(0.3), 0.05)});
    const Vec3 p = trajectory_point(ribs, seeded, 12);  // rib 12 is at z = 0
    CHECK(std::abs(std::atan2(p[1], p[0]) - 0.3) <= 1e-3);
  }
}

TEST_CASE("trajectory: orthogonal names the rib it leaves") {
  // A backbone at 30 degrees across a flat square: the trajectory parallel to it, 0.9 to the
  // side, runs out of the square where the ribs end at the boundary.
  const Mesh mesh = flat_square(20, 1.0);
  const Vec3 direction(std::cos(M_PI / 6), std::sin(M_PI / 6), 0);
  const Ribs ribs = cut_along(
      mesh, {-0.8 * direction + Vec3(0, 0, 0.1), 0.8 * direction + Vec3(0, 0, 0.1)}, 9, 1.5);
  const std::string message = geometry_error_of([&] {
    orthogonal_trajectory(mesh, ribs, {RibSeed{4, 0.9}});
  });
  INFO(message);
  CHECK(message ==
        "orthogonal: rib 8: the trajectory leaves the rib: the step orthogonal to rib 7 (from "
        "u = 0.9) meets rib 8's plane at (1.143, -0.3794, 0), past its end at u = 0.6144 (its u "
        "range is [-0.6928, 0.6144], ending at the mesh boundary); seed the trajectory nearer "
        "the backbone");
  // Seeded nearer the backbone it runs through: parallel to the backbone, 0.5 to its side.
  const Trajectory inside = orthogonal_trajectory(mesh, ribs, {RibSeed{4, 0.5}});
  const Vec3 side(std::sin(M_PI / 6), -std::cos(M_PI / 6), 0);
  for (const Vec3& p : trajectory_points(ribs, inside))
    CHECK(std::abs(OpenMesh::dot(p, side) - 0.5) <= 1e-12);
  CHECK_THROWS_AS(orthogonal_trajectory(mesh, ribs, {RibSeed{9, 0}}), ArgumentError);
  CHECK_THROWS_AS(orthogonal_trajectory(mesh, ribs, {RibSeed{0, 5.0}}), ArgumentError);
}

// ---------------------------------------------------------------------------------------------
// through

TEST_CASE("trajectory: through points on the crease line gives the crease line") {
  for (const Sampling sampling : samplings) {
    const Shape shape = crease({}, {20000, sampling, 7});
    const double size = bounds(shape.mesh).diagonal();
    const Ribs ribs = cut_along(shape.mesh, off_crease, 40, 0.5);
    const Trajectory through =
        through_trajectory(ribs, {{{-1, 0, 0}, {-0.2, 0, 0}, {0.3, 0, 0}, {1, 0, 0}}});
    CHECK(through.criterion == "through(4 points)");
    const Trajectory crest = crest_trajectory(ribs, {});
    for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
      CHECK(distance_to_x_axis(trajectory_point(ribs, through, i)) <= 1e-9 * size);
      CHECK(std::abs(through.u[i] - crest.u[i]) <= 1e-9 * size);
    }
  }
}

TEST_CASE("trajectory: through names the rib whose plane the curve misses") {
  const Shape shape = crease({}, {5000, Sampling::aligned, 1});
  const Ribs ribs = cut_along(shape.mesh, off_crease, 10, 0.5);
  CHECK(geometry_error_of([&] {
          through_trajectory(ribs, {{{-0.5, 0, 0}, {0.5, 0, 0}}});
        }) ==
        "through: rib 0: the curve through the 2 points (from (-0.5, 0, 0) to (0.5, 0, 0)) "
        "does not meet the rib's plane; add points beyond rib 0");
  CHECK(geometry_error_of([&] {
          through_trajectory(ribs, {{{-1, 0, 3}, {1, 0, 3}}});
        }).rfind("through: rib 0: the curve meets the rib's plane at (", 0) == 0);
  CHECK_THROWS_AS(through_trajectory(ribs, {{{0, 0, 0}}}), ArgumentError);
}

// ---------------------------------------------------------------------------------------------

TEST_CASE("trajectory: the dispatch runs the criterion's function") {
  const Shape shape = crease({}, {5000, Sampling::random, 4});
  const Ribs ribs = cut_along(shape.mesh, off_crease, 12, 0.5);
  const Trajectory crest = trajectory(shape.mesh, ribs, Crest{});
  CHECK(crest.u == crest_trajectory(ribs, {}).u);
  CHECK(trajectory(shape.mesh, ribs, Offset{0.1, crest}).u ==
        offset_trajectory(ribs, {0.1, crest}).u);
  CHECK(trajectory(shape.mesh, ribs, Through{{{-1, 0, 0}, {1, 0, 0}}}).u ==
        through_trajectory(ribs, {{{-1, 0, 0}, {1, 0, 0}}}).u);
  CHECK(trajectory(shape.mesh, ribs, Orthogonal{RibSeed{3, 0.1}}).u ==
        orthogonal_trajectory(shape.mesh, ribs, {RibSeed{3, 0.1}}).u);
  const SurfacePoint on_mesh = trajectory_surface_point(shape.mesh, ribs, crest, 5);
  CHECK((position(shape.mesh, on_mesh) - trajectory_point(ribs, crest, 5)).norm() <= 1e-12);
  CHECK_THROWS_AS(trajectory_point(ribs, crest, 12), ArgumentError);
}

TEST_CASE("trajectory: crest where a concave step and a convex edge cancel in the window") {
  // data/fandisk_remeshed.off, the concave step x = 0.0026 (-80 degrees) near the part's corner,
  // reach 0.12: rib 0's window also holds a convex edge (+41 degrees there) and the rounding at
  // the step's top; their turnings cancelled to 0.28 degrees and the crest said "no bend within
  // the search window". Groups of opposite sign across a flat gap are two features; the crest
  // is the step, and the staircase's own corners are not a neighbouring feature.
  const Mesh mesh = read_mesh(FISHBONE_DATA_DIR "/fandisk_remeshed.off").mesh;
  const Ribs ribs =
      cut_along(mesh, {{0.0, -0.16, 0.38}, {0.0, 0.035, 0.365}, {0.0, 0.23, 0.35}}, 38, 0.12);
  const Trajectory crest = crest_trajectory(ribs, {});
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    const Vec3 p = ribs.ribs[i].position_at(crest.u[i]);
    CHECK(std::abs(p[0] - 0.0026) <= 0.0116);
    CHECK(std::min(crest.u[i] - crest.neighbour_below[i], crest.neighbour_above[i] - crest.u[i]) >
          0.0116);
  }
}

TEST_CASE("trajectory: a grid between offsets never straddles the feature beside the crest") {
  // Issue 10, part 3: a grid's sides built from the crest, or from offsets of it (trajectories
  // that are not the crest), stay short of the neighbouring feature on every rib, for any
  // half-width up to where the stop is an error, and for every reach that holds the neighbour.
  const Mesh mesh = chamfered_slab();
  for (const double reach : {0.1, 0.15, 0.3}) {
    const Ribs ribs = cut_along(mesh, {{-0.8, 0.01, 0.005}, {0.8, 0.008, -0.002}}, 20, reach);
    const Trajectory crest = crest_trajectory(ribs, {});
    REQUIRE(crest.neighbour_below.size() == 20);
    for (const double w : {0.02, 0.04, 0.08, 0.12}) {
      // Sides from the crest, and from offsets of it (0.01 and -0.01 first: not the crest).
      const Trajectory shifted_up = offset_trajectory(ribs, {0.01, crest});
      const Trajectory shifted_down = offset_trajectory(ribs, {-0.01, crest});
      const std::array<std::array<Trajectory, 2>, 2> sides{
          {{offset_trajectory(ribs, {-w, crest}), offset_trajectory(ribs, {w, crest})},
           {offset_trajectory(ribs, {-w, shifted_down}),
            offset_trajectory(ribs, {w, shifted_up})}}};
      for (const auto& [a, b] : sides) {
        INFO("reach " << reach << ", w " << w << ", sides " << a.criterion << " / " << b.criterion);
        for (std::size_t i = 0; i < 20; ++i) {
          CHECK(a.u[i] < b.u[i]);
          CHECK(a.u[i] > crest.neighbour_below[i]);
          CHECK(b.u[i] < crest.neighbour_above[i]);
        }
      }
    }
    // The same sides from the backbone (which knows no features) do straddle it: what the stop
    // prevents.
    const Trajectory low = offset_trajectory(ribs, {-0.08, std::nullopt});
    const Trajectory high = offset_trajectory(ribs, {0.08, std::nullopt});
    for (std::size_t i = 0; i < 20; ++i)
      CHECK((low.u[i] < crest.neighbour_below[i] || high.u[i] > crest.neighbour_above[i]));
  }
}
