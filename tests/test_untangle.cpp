// Tests of rib overlaps and untangling (geom/method/untangle.h): overlaps() on fanning ribs of a
// flat square; untangle on a tight curved_blend and around a blend_box corner (overlaps before,
// none after, every rib point on the mesh, planes through their stations, end ribs kept); the limit
// past the centre of a circular feature; the messages.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/mesh.h"
#include "geom/mesh/surface_point.h"
#include "geom/method/backbone.h"
#include "geom/method/ribs.h"
#include "geom/method/trajectory.h"
#include "geom/method/untangle.h"
#include "geom/shapes/shapes.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using namespace fishbone::test;

namespace {

// Points on a horizontal circle around the z axis, angles first .. last in `count` steps.
std::vector<Vec3> circle_points(double radius, double z, double first, double last, int count) {
  std::vector<Vec3> points;
  for (int k = 0; k <= count; ++k) {
    const double angle = first + (last - first) * k / count;
    points.emplace_back(radius * std::cos(angle), radius * std::sin(angle), z);
  }
  return points;
}

// The middle of the upper rim blend of curved_blend(radius 1, height 1, blend 0.3): the tube's
// centre circle has radius 0.7 at z = 0.2; the blend's middle is 45 degrees around it.
const double rim_radius = 0.7 + 0.3 / std::sqrt(2.0);
const double rim_height = 0.2 + 0.3 / std::sqrt(2.0);

// Every rib point is the mesh point its surface point names, on the rib's plane; the plane
// passes through the station.
void check_on_mesh(const Mesh& mesh, const Ribs& ribs) {
  const double size = bounds(mesh).diagonal();
  double worst = 0, worst_plane = 0, worst_station = 0;
  for (const Rib& rib : ribs.ribs) {
    for (const RibPoint& point : rib.points) {
      REQUIRE(is_valid(mesh, point.where));
      worst = std::max(worst, (position(mesh, point.where) - point.position).norm());
      worst_plane = std::max(worst_plane, std::abs(rib.plane.signed_distance(point.position)));
    }
    worst_station = std::max(worst_station, std::abs(rib.plane.signed_distance(rib.station)));
  }
  CHECK(worst <= 1e-12 * size);
  CHECK(worst_plane <= 1e-12 * size);
  CHECK(worst_station <= 1e-12 * size);
}

void check_untangled(const Mesh& mesh, const Ribs& ribs, const UntangleResult& result,
                     double width) {
  CHECK(result.before.size() == overlaps(ribs, -width, width).size());
  CHECK_FALSE(result.before.empty());
  CHECK(result.remaining.empty());
  CHECK(overlaps(result.ribs, -width, width).empty());
  REQUIRE(result.ribs.ribs.size() == ribs.ribs.size());
  CHECK(result.ribs.reach == ribs.reach);
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    CHECK(result.ribs.stations[i].position == ribs.stations[i].position);
    CHECK(result.ribs.ribs[i].station == ribs.ribs[i].station);
    // Oriented like the old rib: u grows to the same side (compared along a chord: a single
    // segment of a noisy rib may point anywhere in its plane).
    const auto chord = [&](const Rib& rib) {
      return rib.position_at(0.5 * width) - rib.position_at(-0.5 * width);
    };
    CHECK(OpenMesh::dot(chord(result.ribs.ribs[i]), chord(ribs.ribs[i])) > 0);
  }
  // The end ribs keep their side points, which lie in the old plane: the plane is the old one.
  for (const std::size_t i : {std::size_t{0}, ribs.ribs.size() - 1})
    CHECK((result.ribs.ribs[i].plane.normal - ribs.ribs[i].plane.normal).norm() <= 1e-9);
  check_on_mesh(mesh, result.ribs);
}

}  // namespace

TEST_CASE("untangle: overlaps finds ribs fanning past the centre of a bend") {
  // Ribs of a flat square cut along an arc of radius 0.4 around the origin are radial lines;
  // u < 0 points towards the centre. Past the centre (u < -0.4) consecutive ribs cross.
  const Mesh mesh = flat_square(40, 1.0);
  // (The spline's natural ends straighten the backbone there: its middle is the circle.)
  const Ribs ribs = cut_along(mesh, circle_points(0.4, 0.05, -1.5, 1.5, 12), 40, 0.8);
  CHECK(overlaps(ribs, -0.3, 0.3).empty());
  CHECK(overlaps(ribs, 0.0, 0.55).empty());
  const std::vector<RibOverlap> inner = overlaps(ribs, -0.6, 0.0);
  std::vector<bool> reported(ribs.ribs.size(), false);
  for (const RibOverlap& overlap : inner) {
    reported[overlap.first] = true;
    CHECK(overlap.depth > 0);
  }
  for (std::size_t k = 10; k < 30; ++k) CHECK(reported[k]);
  // A straight backbone: parallel ribs never overlap.
  const Ribs parallel = cut_along(mesh, {{-0.5, 0, 0.05}, {0.5, 0, 0.05}}, 10, 0.8);
  CHECK(overlaps(parallel, -0.8, 0.8).empty());
  CHECK_THROWS_AS(overlaps(ribs, std::vector<double>(3, 0.0), std::vector<double>(30, 0.0)),
                  ArgumentError);
}

TEST_CASE("untangle: on a tight curved_blend the untangled ribs do not overlap") {
  // Radius 1, blend 0.3: the rim's middle is 0.94 from the axis along the surface. A backbone
  // through 7 points of the rim's middle over half a turn bends a little more tightly than the
  // rim between its points, so ribs reaching 0.9 inwards cross there.
  const double width = 0.9;
  const std::vector<Vec3> rim = circle_points(rim_radius, rim_height, -M_PI / 2, M_PI / 2, 6);
  for (const Sampling sampling : samplings)
    for (const std::uint64_t seed : seeds) {
      const Shape shape = curved_blend({1.0, 1.0, 0.3}, {20000, sampling, seed});
      const Ribs ribs = cut_along(shape.mesh, rim, 60, 1.2);
      UntangleOptions options;
      options.width = width;
      const UntangleResult result = untangle(shape.mesh, ribs, options);
      INFO(sampling_name(sampling)
           << " seed " << seed << ": " << result.before.size() << " overlapping pairs before, "
           << result.remaining.size() << " after, " << result.filter_passes << " filter passes");
      check_untangled(shape.mesh, ribs, result, width);
    }
}

TEST_CASE("untangle: around a blend_box corner the untangled ribs do not overlap") {
  // Along the top front edge's blend, around the corner's sphere, along the top right edge: the
  // feature turns with radius 0.21 there, so ribs reaching 0.5 onto the top face cross.
  const double m = 0.7 + 0.3 / std::sqrt(2.0);
  const double h = 0.3 / std::sqrt(2.0);
  const std::vector<Vec3> around{{0.3, m, m},
                                 {1.2, m, m},
                                 {1.7 + h * std::cos(M_PI / 4), 0.7 + h * std::sin(M_PI / 4), m},
                                 {m + 1.0, 0.2, m},
                                 {m + 1.0, -0.7, m}};
  const double width = 0.5;
  for (const Sampling sampling : samplings)
    for (const std::uint64_t seed : seeds) {
      const Shape shape = blend_box({}, {20000, sampling, seed});
      const Ribs ribs = cut_along(shape.mesh, around, 60, 0.8);
      UntangleOptions options;
      options.width = width;
      const UntangleResult result = untangle(shape.mesh, ribs, options);
      INFO(sampling_name(sampling)
           << " seed " << seed << ": " << result.before.size() << " overlapping pairs before, "
           << result.remaining.size() << " after");
      check_untangled(shape.mesh, ribs, result, width);
    }
}

TEST_CASE("untangle: ribs crossing past the axis of a circular feature stay tangled") {
  // Every rib of a circle around the axis lies in a plane through the axis: ribs reaching past
  // the axis cross all their neighbours, and the end ribs cross each other, which no filter with
  // kept end points can change. untangle reports what is left.
  const Shape shape = curved_blend({1.0, 1.0, 0.3}, {20000, Sampling::random, 1});
  const Ribs ribs =
      cut_along(shape.mesh, circle_points(rim_radius, rim_height, -M_PI / 2, M_PI / 2, 6), 60, 1.2);
  UntangleOptions options;
  options.width = 1.0;
  const UntangleResult result = untangle(shape.mesh, ribs, options);
  CHECK(result.before.size() > 20);
  CHECK_FALSE(result.remaining.empty());
}

TEST_CASE("untangle: a centre trajectory and a filter strength may be given") {
  const Shape shape = blend_box({}, {20000, Sampling::random, 3});
  const double m = 0.7 + 0.3 / std::sqrt(2.0);
  const double h = 0.3 / std::sqrt(2.0);
  const Ribs ribs = cut_along(shape.mesh,
                              {{0.3, m, m},
                               {1.2, m, m},
                               {1.7 + h * std::cos(M_PI / 4), 0.7 + h * std::sin(M_PI / 4), m},
                               {m + 1.0, 0.2, m},
                               {m + 1.0, -0.7, m}},
                              60, 0.8);
  UntangleOptions options;
  options.width = 0.45;
  options.centre = crest_trajectory(ribs, {});
  options.filter = 0.3;
  const UntangleResult result = untangle(shape.mesh, ribs, options);
  double spacing = 0;
  for (std::size_t i = 0; i + 1 < ribs.stations.size(); ++i)
    spacing += (ribs.stations[i + 1].position - ribs.stations[i].position).norm();
  spacing /= static_cast<double>(ribs.stations.size() - 1);
  CHECK(result.filter_passes ==
        static_cast<std::size_t>(std::ceil(2 * std::pow(0.3 / spacing, 2))));
  CHECK(result.remaining.empty());
  check_on_mesh(shape.mesh, result.ribs);
}

TEST_CASE("untangle: a side beyond a rib names the rib, bad arguments are rejected") {
  const Mesh mesh = flat_square(20, 1.0);
  const Ribs ribs = cut_along(mesh, {{-0.5, 0, 0.1}, {0.5, 0, 0.1}}, 5, 0.8);
  UntangleOptions options;
  options.width = 0.9;
  try {
    untangle(mesh, ribs, options);
    FAIL("no error");
  } catch (const GeometryError& error) {
    CHECK(std::string(error.what()) ==
          "untangle(width = 0.9): offset(-0.9): rib 0 does not reach u = -0.9 (its u range is "
          "[-0.8, 0.8], ending at the reach); offsets in [-0.8, 0.8] fit on every rib: use a "
          "smaller |d| or a larger reach");
  }
  options.width = 0;
  CHECK_THROWS_AS(untangle(mesh, ribs, options), ArgumentError);
  options.width = 0.5;
  options.filter = -1;
  CHECK_THROWS_AS(untangle(mesh, ribs, options), ArgumentError);
  options.filter = 0;
  options.centre = Trajectory{{0.0}, "short", {}, {}, {}};
  CHECK_THROWS_AS(untangle(mesh, ribs, options), ArgumentError);
  // Parallel ribs on a flat square: nothing overlaps, and the re-cut planes are the old ones.
  options.centre.reset();
  const UntangleResult result = untangle(mesh, ribs, options);
  CHECK(result.before.empty());
  CHECK(result.remaining.empty());
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i)
    CHECK((result.ribs.ribs[i].plane.normal - ribs.ribs[i].plane.normal).norm() <= 1e-12);
}
