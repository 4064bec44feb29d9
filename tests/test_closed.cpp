// Closed features (issue 10, part 5): the periodic backbone and its stations, ribs all round a
// loop and the trajectories on them, the grid that is an annulus and its patch, reshape and the
// stitch of an annulus.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/random.h"
#include "geom/mesh/validate.h"
#include "geom/method/backbone.h"
#include "geom/method/grid.h"
#include "geom/method/grid_metrics.h"
#include "geom/method/patch.h"
#include "geom/method/ribs.h"
#include "geom/method/smooth.h"
#include "geom/method/snap.h"
#include "geom/method/spline.h"
#include "geom/method/trajectory.h"
#include "geom/method/untangle.h"
#include "geom/metrics/metrics.h"
#include "geom/profile/reshape.h"
#include "geom/shapes/shapes.h"
#include "geom/stitch/stitch.h"
#include "geometry_fixtures.h"

using namespace fishbone::geom;

namespace {

constexpr double pi = std::numbers::pi;

// n points on the circle of radius r about the z axis at height z, the first at angle phase.
std::vector<Vec3> circle_points(std::size_t n, double r, double z = 0, double phase = 0) {
  std::vector<Vec3> points;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = phase + 2 * pi * static_cast<double>(k) / static_cast<double>(n);
    points.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return points;
}

BackboneOptions closed_options(BackboneFit fit = BackboneFit::interpolate, double smoothing = 0) {
  BackboneOptions options;
  options.fit = fit;
  options.smoothing = smoothing;
  options.closed = true;
  return options;
}

// curved_blend(radius 2, height 1, blend 0.3): the upper rim's rolling-ball circle has its
// centre at rho = 1.7, z = 0.2; the middle of the bend is 45 degrees round it.
constexpr double kTubeRho = 1.7, kTubeZ = 0.2, kBlend = 0.3;
const double kCrestRho = kTubeRho + kBlend * std::cos(pi / 4);
const double kCrestZ = kTubeZ + kBlend * std::sin(pi / 4);

Shape rim_part(Sampling sampling, std::uint64_t seed, std::size_t faces = 20000) {
  return curved_blend({2, 1, kBlend}, {faces, sampling, seed});
}

Backbone rim_backbone(std::size_t picks = 8, double phase = 0.1) {
  return make_backbone(circle_points(picks, kCrestRho, kCrestZ, phase), closed_options());
}

Ribs cut_loop(const Mesh& mesh, const Backbone& backbone, std::size_t count, double reach) {
  CutOptions options;
  options.stations = StationSpec::by_count(count);
  options.reach = reach;
  return cut(mesh, backbone, options);
}

// Angle (degrees) of p round the rim's rolling-ball circle, from the side wall (0) to the top (90).
double tube_angle(const Vec3& p) {
  return std::atan2(p[2] - kTubeZ, std::hypot(p[0], p[1]) - kTubeRho) * 180 / pi;
}

// The largest |u_next - u_i| over the pairs of a loop, the join (n - 1, 0) apart.
std::pair<double, double> steps_and_join(const Trajectory& t) {
  double largest = 0;
  for (std::size_t i = 0; i + 1 < t.u.size(); ++i)
    largest = std::max(largest, std::abs(t.u[i + 1] - t.u[i]));
  return {largest, std::abs(t.u.front() - t.u.back())};
}

}  // namespace

TEST_CASE("periodic spline: C2 where it closes, through its points", "[closed][spline]") {
  RandomEngine engine(7);
  std::vector<Vec3> points;
  for (int k = 0; k < 9; ++k) {
    const double a = 2 * pi * k / 9 + uniform(engine, -0.2, 0.2);
    points.emplace_back(std::cos(a) * uniform(engine, 0.8, 1.2), std::sin(a),
                        uniform(engine, -0.3, 0.3));
  }
  std::vector<double> knots{0};
  for (std::size_t k = 1; k <= points.size(); ++k)
    knots.push_back(knots.back() + (points[k % points.size()] - points[k - 1]).norm());
  for (const double lambda : {0.0, 0.05, 5.0}) {
    const CubicSpline3 spline = periodic_smoothing_spline(knots, points, lambda);
    REQUIRE(spline.knot_count() == points.size() + 1);
    CHECK(spline.value_at_knot(points.size()) == spline.value_at_knot(0));
    const double a = spline.start(), b = spline.end();
    CHECK((spline.position(b) - spline.position(a)).norm() == 0);
    CHECK((spline.derivative(b) - spline.derivative(a)).norm() < 1e-12);
    CHECK((spline.second_derivative(b) - spline.second_derivative(a)).norm() < 1e-10);
    // C2 at every interior knot too.
    for (std::size_t k = 1; k < points.size(); ++k) {
      const double x = spline.knot(k);
      const double left = std::nextafter(x, a);
      CHECK((spline.derivative(left) - spline.derivative(x)).norm() < 1e-9);
      CHECK((spline.second_derivative(left) - spline.second_derivative(x)).norm() < 1e-7);
    }
    if (lambda == 0)
      for (std::size_t k = 0; k < points.size(); ++k)
        CHECK((spline.value_at_knot(k) - points[k]).norm() < 1e-12);
  }
  CHECK_THROWS_AS(periodic_smoothing_spline({0, 1, 2}, {Vec3(0, 0, 0), Vec3(1, 0, 0)}, 0),
                  ArgumentError);
  CHECK_THROWS_AS(
      periodic_smoothing_spline({0, 1, 2}, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, 0),
      ArgumentError);
}

TEST_CASE("closed backbone: a circle's length 2 pi r and curvature 1 / r, errors falling as h^4",
          "[closed][backbone]") {
  const double r = 1.7;
  double previous_length_error = 0, previous_curvature_error = 0;
  for (const std::size_t n : {16u, 32u, 64u}) {
    const Backbone backbone = make_backbone(circle_points(n, r, 0.4, 0.3), closed_options());
    REQUIRE(backbone.closed());
    const double length_error = std::abs(backbone.length() - 2 * pi * r);
    double curvature_error = 0, radial_error = 0;
    for (int k = 0; k < 997; ++k) {
      const double s = backbone.length() * k / 997.0;
      curvature_error = std::max(curvature_error, std::abs(backbone.curvature(s) - 1 / r));
      const Vec3 p = backbone.position(s);
      radial_error = std::max(radial_error, std::abs(std::hypot(p[0], p[1]) - r));
      CHECK(p[2] == Approx(0.4).margin(1e-12));
    }
    CHECK(length_error < 2.0 * r * std::pow(2 * pi / static_cast<double>(n), 4));
    CHECK(radial_error < r * std::pow(2 * pi / static_cast<double>(n), 4));
    if (previous_length_error > 0) {
      CHECK(length_error < previous_length_error / 12);       // h^4: 16x per halving
      CHECK(curvature_error < previous_curvature_error / 3);  // h^2 for the second derivative
    }
    previous_length_error = length_error;
    previous_curvature_error = curvature_error;
    INFO("n = " << n << ": length error " << length_error << ", curvature error "
                << curvature_error);
  }
  CHECK(previous_length_error < 1e-5);
  CHECK(previous_curvature_error < 1e-3 / r);
}

TEST_CASE("closed backbone: arc length wraps, the seam is smooth, points interpolated",
          "[closed][backbone]") {
  const std::vector<Vec3> points{
      {2, 0, 0}, {0.3, 1.5, 0.2}, {-1.8, 0.4, -0.1}, {-0.5, -1.6, 0.3}, {1.1, -1.2, 0}};
  const Backbone backbone = make_backbone(points, closed_options());
  const double length = backbone.length();
  CHECK(backbone.wrap(length) == 0);
  CHECK(backbone.wrap(-0.25 * length) == Approx(0.75 * length));
  CHECK(backbone.wrap(2.5 * length) == Approx(0.5 * length));
  CHECK((backbone.position(0) - points.front()).norm() == 0);
  CHECK((backbone.position(length) - points.front()).norm() == 0);
  for (std::size_t k = 0; k < points.size(); ++k)
    CHECK((backbone.position(backbone.point_arc_length(k)) - points[k]).norm() < 1e-10);
  const double eps = 1e-7 * length;
  CHECK((backbone.tangent(length - eps) - backbone.tangent(eps)).norm() < 1e-5);
  CHECK(std::abs(backbone.curvature(length - eps) - backbone.curvature(eps)) < 1e-4);
  CHECK((backbone.position(-eps) - backbone.position(length - eps)).norm() < 1e-12);

  // A last point repeating the first closes the list by hand: the same backbone.
  std::vector<Vec3> repeated = points;
  repeated.push_back(points.front());
  const Backbone same = make_backbone(repeated, closed_options());
  CHECK(same.points().size() == points.size());
  CHECK(same.length() == length);
}

TEST_CASE("closed backbone: smoothing reduces scatter, too much collapses it with a message",
          "[closed][backbone]") {
  RandomEngine engine(3);
  std::vector<Vec3> noisy = circle_points(40, 2.0);
  for (Vec3& p : noisy) p += Vec3(uniform(engine, -0.05, 0.05), uniform(engine, -0.05, 0.05), 0);
  const auto scatter = [](const Backbone& backbone) {
    double sum = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec3 p = backbone.position(backbone.length() * k / 400.0);
      sum += std::pow(std::hypot(p[0], p[1]) - 2.0, 2);
    }
    return std::sqrt(sum / 400);
  };
  const double raw = scatter(make_backbone(noisy, closed_options()));
  const double smoothed =
      scatter(make_backbone(noisy, closed_options(BackboneFit::approximate, 1)));
  CHECK(smoothed < 0.6 * raw);
  // A periodic curve without bending energy is a constant: a large weight shrinks the loop
  // towards the points' centroid (an open backbone tends to a line instead).
  double previous = 2 * pi * 2;
  for (const double weight : {10.0, 1e3, 1e6}) {
    const double length =
        make_backbone(noisy, closed_options(BackboneFit::approximate, weight)).length();
    CHECK(length < previous);
    previous = length;
  }
  CHECK(previous < 0.01 * 2 * pi * 2);
}

TEST_CASE("closed backbone: too few points is a clear error", "[closed][backbone]") {
  const std::vector<Vec3> two{{0, 0, 0}, {1, 0, 0}};
  try {
    make_backbone(two, closed_options());
    FAIL("no error");
  } catch (const GeometryError& error) {
    CHECK_THAT(error.what(),
               Catch::Contains("a closed backbone needs at least 3 distinct points, got 2"));
  }
  const std::vector<Vec3> closed_by_hand{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  CHECK_THROWS_WITH(make_backbone(closed_by_hand, closed_options()),
                    Catch::Contains("at least 3 distinct points, got 2"));
}

TEST_CASE("closed backbone: stations all round, none repeated, the seam spaced as the others",
          "[closed][stations]") {
  const Backbone backbone = make_backbone(
      {{2, 0, 0}, {0.3, 1.5, 0.2}, {-1.8, 0.4, -0.1}, {-0.5, -1.6, 0.3}, {1.1, -1.2, 0}},
      closed_options());
  const double length = backbone.length();
  const auto check_loop = [&](const std::vector<Station>& stations, bool uniform) {
    REQUIRE(stations.size() >= 3);
    CHECK(stations.front().s == 0);
    CHECK(stations.back().s < length);
    const double seam = length - stations.back().s;
    for (std::size_t k = 0; k + 1 < stations.size(); ++k) {
      const double step = stations[k + 1].s - stations[k].s;
      CHECK(step > 0);
      if (uniform) CHECK(step == Approx(seam).epsilon(1e-9));
    }
    CHECK(stations.back().t < 1);
    // No station repeats the first one's position.
    for (std::size_t k = 1; k < stations.size(); ++k)
      CHECK((stations[k].position - stations.front().position).norm() > 1e-6 * length);
  };
  const auto by_count = place_stations(backbone, StationSpec::by_count(40));
  CHECK(by_count.size() == 40);
  check_loop(by_count, true);
  const auto by_step = place_stations(backbone, StationSpec::by_step(length / 25.5));
  CHECK(by_step.size() == 26);
  check_loop(by_step, true);
  CHECK(place_stations(backbone, StationSpec::by_step(length / 25)).size() == 25);
  const auto adaptive = place_stations(backbone, StationSpec::adaptive(5));
  check_loop(adaptive, false);
  for (std::size_t k = 0; k < adaptive.size(); ++k) {
    const Vec3& a = adaptive[k].tangent;
    const Vec3& b = adaptive[(k + 1) % adaptive.size()].tangent;
    CHECK(std::acos(std::clamp(OpenMesh::dot(a, b), -1.0, 1.0)) * 180 / pi < 5.2);
  }
  CHECK(place_stations(backbone, StationSpec::by_step(10 * length)).size() == 3);
  CHECK_THROWS_WITH(place_stations(backbone, StationSpec::by_count(2)),
                    Catch::Contains("at least 3 on a closed backbone"));
}

TEST_CASE("closed ribs round a rim: all round, evenly spaced across the join, one orientation",
          "[closed][ribs]") {
  for (const Sampling sampling : fishbone::test::samplings) {
    const Shape part = rim_part(sampling, 2);
    const Backbone backbone = rim_backbone();
    const Ribs ribs = cut_loop(part.mesh, backbone, 60, 0.7);
    INFO(sampling_name(sampling));
    REQUIRE(ribs.loop);
    REQUIRE(ribs.ribs.size() == 60);
    CHECK(ribs.pair_count() == 60);
    CHECK(ribs.next(59) == 0);
    // Stations: the same arc length apart all round, the join included.
    const double spacing = backbone.length() / 60;
    for (std::size_t i = 0; i < 60; ++i) {
      const std::size_t k = ribs.next(i);
      const double ds =
          k == 0 ? backbone.length() - ribs.stations[i].s : ribs.stations[k].s - ribs.stations[i].s;
      CHECK(ds == Approx(spacing).epsilon(1e-9));
      // Chords too: no seam artefact (the loop's curvature varies a little between picks).
      const double chord = (ribs.stations[k].position - ribs.stations[i].position).norm();
      CHECK(chord == Approx(2 * kCrestRho * std::sin(pi / 60)).epsilon(2e-3));
    }
    // Orientation: u grows the same way on every rib (from the top towards the side wall or
    // back), across the join too.
    const auto side = [](const Rib& rib) {
      return tube_angle(rib.position_at(-0.3)) - tube_angle(rib.position_at(0.3));
    };
    const double first = side(ribs.ribs.front());
    CHECK(std::abs(first) > 30);
    for (std::size_t i = 0; i < 60; ++i) {
      const Rib& rib = ribs.ribs[i];
      const Rib& next = ribs.ribs[ribs.next(i)];
      CHECK(side(rib) * first > 0);
      CHECK(OpenMesh::dot(rib.tangent_at(0), next.tangent_at(0)) > 0.9);
      CHECK(!rib.closed);
    }
  }
}

TEST_CASE("closed ribs: trajectories wrap (crest, offset) on curved_blend",
          "[closed][trajectory]") {
  for (const Sampling sampling : fishbone::test::samplings)
    for (const std::uint64_t seed : fishbone::test::seeds) {
      const Shape part = rim_part(sampling, seed);
      const Ribs ribs = cut_loop(part.mesh, rim_backbone(), 60, 0.7);
      INFO(sampling_name(sampling) << " seed " << seed);
      const Trajectory crest = crest_trajectory(ribs, {});
      REQUIRE(crest.u.size() == 60);
      for (std::size_t i = 0; i < 60; ++i) {
        const Vec3 p = trajectory_point(ribs, crest, i);
        CHECK(tube_angle(p) == Approx(45).margin(sampling == Sampling::aligned ? 1.5 : 8));
        CHECK(std::hypot(std::hypot(p[0], p[1]) - kTubeRho, p[2] - kTubeZ) ==
              Approx(kBlend).margin(0.01));
      }
      // Periodic: the step across the join is no larger than the others'.
      const auto [largest, join] = steps_and_join(crest);
      CHECK(join <= largest + 1e-12);
      const Trajectory side = offset_trajectory(ribs, {0.35, crest});
      for (std::size_t i = 0; i < 60; ++i) CHECK(side.u[i] == crest.u[i] + 0.35);
    }
}

TEST_CASE("closed ribs round a cylinder: orthogonal and through trajectories are circles",
          "[closed][trajectory]") {
  for (const Sampling sampling : fishbone::test::samplings) {
    const Shape tube = cylinder({1, 4, 0}, {20000, sampling, 3});
    INFO(sampling_name(sampling));
    // The backbone round the cylinder at z = 0 (a circle of picks on the surface, 12 of them).
    const Backbone backbone = make_backbone(circle_points(12, 1.0, 0.0, 0.2), closed_options());
    const Ribs ribs = cut_loop(tube.mesh, backbone, 48, 1.2);
    REQUIRE(ribs.loop);
    // Each rib is (nearly) a line of the cylinder along z; u = z up to sign, the same sign on
    // every rib.
    const double sign = ribs.ribs.front().position_at(0.5)[2] > 0 ? 1.0 : -1.0;
    for (const Rib& rib : ribs.ribs) CHECK(rib.position_at(0.5)[2] * sign > 0.45);

    // orthogonal from a seed at z = 0.5: the circle at that height, all round and across the
    // join (where the two marches meet).
    Orthogonal orthogonal;
    orthogonal.seed = Vec3(std::cos(0.2), std::sin(0.2), 0.5);
    const Trajectory circle = orthogonal_trajectory(tube.mesh, ribs, orthogonal);
    const double tolerance = sampling == Sampling::aligned ? 1e-6 : 0.02;
    for (std::size_t i = 0; i < 48; ++i)
      CHECK(trajectory_point(ribs, circle, i)[2] == Approx(0.5).margin(tolerance));
    const auto [largest, join] = steps_and_join(circle);
    CHECK(join <= largest + tolerance);

    // through a loop of points at z = -0.3: the closed curve through them meets every rib.
    const Trajectory through = through_trajectory(ribs, {circle_points(6, 1.0, -0.3, 1.0)});
    for (std::size_t i = 0; i < 48; ++i)
      CHECK(trajectory_point(ribs, through, i)[2] == Approx(-0.3).margin(tolerance));
    try {
      through_trajectory(ribs, {{Vec3(1, 0, 0), Vec3(0, 1, 0)}});
      FAIL("no error");
    } catch (const GeometryError& error) {
      CHECK_THAT(error.what(), Catch::Contains("needs at least 3 points all round the loop"));
    }
    // Points over half the loop only: the closed curve would cut across the gap.
    std::vector<Vec3> half;
    for (int k = 0; k <= 4; ++k) half.emplace_back(std::cos(pi * k / 4), std::sin(pi * k / 4), 0.1);
    CHECK_THROWS_WITH(through_trajectory(ribs, {half}),
                      Catch::Contains("through (round the loop of ribs): backbone: the picks do "
                                      "not go round the loop"));
  }
}

TEST_CASE("closed backbone: snap gives a closed backbone on the crest circle", "[closed][snap]") {
  const Shape part = rim_part(Sampling::random, 5);
  // Picks 6 round the rim, off the crest by up to 0.05 in and out.
  std::vector<Vec3> picks = circle_points(6, kCrestRho, kCrestZ, 0.3);
  for (std::size_t k = 0; k < picks.size(); ++k) {
    const double d = (k % 2 == 0 ? 0.05 : -0.04);
    picks[k] += Vec3(d * picks[k][0] / kCrestRho, d * picks[k][1] / kCrestRho, 0.03);
  }
  const Backbone start = make_backbone(picks, closed_options());
  const Ribs ribs = cut_loop(part.mesh, start, 60, 0.7);
  SnapOptions options;
  const SnapResult snapped = snap(part.mesh, start, ribs, options);
  REQUIRE(snapped.backbone.closed());
  CHECK(snapped.converged);
  double worst = 0;
  for (int k = 0; k < 360; ++k) {
    const Vec3 p = snapped.backbone.position(snapped.backbone.length() * k / 360);
    worst = std::max(worst, std::hypot(std::hypot(p[0], p[1]) - kCrestRho, p[2] - kCrestZ));
  }
  CHECK(worst < 0.02);
  CHECK(snapped.backbone.length() == Approx(2 * pi * kCrestRho).epsilon(0.01));
}

TEST_CASE("closed backbone: picks that do not go round, and a backbone that leaves the surface",
          "[closed][backbone]") {
  // Five picks over half the rim: the closing chord is the diameter.
  std::vector<Vec3> half;
  for (int k = 0; k <= 4; ++k)
    half.emplace_back(kCrestRho * std::cos(pi * k / 4), kCrestRho * std::sin(pi * k / 4), kCrestZ);
  try {
    make_backbone(half, closed_options());
    FAIL("no error");
  } catch (const GeometryError& error) {
    CHECK_THAT(error.what(), Catch::Contains("the picks do not go round the loop") &&
                                 Catch::Contains("between through[4] and through[0]"));
  }
  // Evenly spread picks over the whole loop are fine, and so are 5 over 240 degrees.
  CHECK_NOTHROW(rim_backbone(3));
  std::vector<Vec3> most;
  for (int k = 0; k <= 4; ++k)
    most.emplace_back(kCrestRho * std::cos(pi * k / 3), kCrestRho * std::sin(pi * k / 3), kCrestZ);
  CHECK_NOTHROW(make_backbone(most, closed_options()));
}

TEST_CASE("closed ribs: untangle filters all round and checks the join", "[closed][untangle]") {
  const Shape part = rim_part(Sampling::random, 1);
  const Ribs ribs = cut_loop(part.mesh, rim_backbone(), 60, 0.7);
  const Trajectory crest = crest_trajectory(ribs, {});
  UntangleOptions options;
  options.width = 0.4;
  options.centre = crest;
  const UntangleResult result = untangle(part.mesh, ribs, options);
  CHECK(result.ribs.loop);
  CHECK(result.remaining.empty());
  // A loop whose last rib lies beyond the first (rib 1's polyline at rib 59's station)
  // overlaps at the join, and the check names that pair; the open cut does not see it.
  Ribs crossed = ribs;
  crossed.ribs.back() = ribs.ribs[1];
  crossed.ribs.back().station = ribs.ribs.back().station;
  const auto found = overlaps(crossed, -0.3, 0.3);
  REQUIRE(!found.empty());
  CHECK(found.back().first == 59);
  crossed.loop = false;
  const auto open = overlaps(crossed, -0.3, 0.3);
  CHECK((open.empty() || open.back().first < 59));
}

namespace {

// The rim's grid: 60 ribs round the upper rim, crest -+ 0.45, 21 samples.
struct RimGrid {
  Shape part;
  Ribs ribs;
  Trajectory crest, a, b;
  Grid grid;
};

RimGrid rim_grid(Sampling sampling, std::uint64_t seed, std::size_t faces = 20000,
                 std::size_t picks = 8, double half_width = 0.45) {
  RimGrid r{rim_part(sampling, seed, faces), {}, {}, {}, {}, {}};
  r.ribs = cut_loop(r.part.mesh, rim_backbone(picks), 60, 0.7);
  r.crest = crest_trajectory(r.ribs, {});
  r.a = offset_trajectory(r.ribs, {-half_width, r.crest});
  r.b = offset_trajectory(r.ribs, {half_width, r.crest});
  r.grid = make_grid(r.part.mesh, r.ribs, r.a.u, r.b.u, {21});
  return r;
}

}  // namespace

TEST_CASE("loop grid: an annulus whose (i, j) lie on trajectory j, the join included",
          "[closed][grid]") {
  for (const Sampling sampling : fishbone::test::samplings)
    for (const std::uint64_t seed : fishbone::test::seeds) {
      const RimGrid r = rim_grid(sampling, seed);
      const Grid& grid = r.grid;
      INFO(sampling_name(sampling) << " seed " << seed);
      REQUIRE(grid.loop);
      CHECK(!grid.ring);
      REQUIRE(grid.rib_count == 60);
      for (std::size_t i = 0; i < 60; ++i)
        for (std::size_t j = 0; j < 21; ++j) {
          const GridSample& s = grid.at(i, j);
          CHECK(s.u == column_u(r.a.u[i], r.b.u[i], j, 21));
          CHECK(s.position == r.ribs.ribs[i].position_at(s.u));
          CHECK((position(r.part.mesh, s.where) - s.position).norm() < 1e-12);
        }
      // The patch: every quad, the join's strip too; an annulus (two boundary loops of 60
      // edges, Euler characteristic 0), oriented like the part (normals outward).
      const auto triangles = patch_triangles(grid);
      CHECK(triangles.size() == 2 * 60 * 20);
      const Mesh patch = patch_mesh(grid);
      const ValidationReport report = validate(patch);
      CHECK(report.manifold);
      CHECK(report.boundary_loops == 2);
      CHECK(report.euler_characteristic == 0);
      CHECK(report.boundary_loop_edges == std::vector<int>{60, 60});
      double outward = 0;
      for (const FaceHandle f : patch.faces()) {
        const auto c = face_corners(patch, f);
        const Vec3 centre = (patch.point(c[0]) + patch.point(c[1]) + patch.point(c[2])) / 3;
        const Vec3 radial(centre[0], centre[1], 0);
        outward += OpenMesh::dot(face_normal(patch, f), radial + Vec3(0, 0, centre[2]));
      }
      CHECK(outward > 0);
      // The boundary: trajectory a all round, then trajectory b all round.
      const auto loops = patch_boundary(grid);
      REQUIRE(loops.size() == 2);
      CHECK(loops[0].size() == 60);
      CHECK(loops[1].size() == 60);
      for (const std::size_t k : loops[0]) CHECK(k % 21 == 0);
      for (const std::size_t k : loops[1]) CHECK(k % 21 == 20);
      // Along-feature variation counts the join's trajectory edges: every interior column has
      // 60 edges, every strip 60 rib edges.
      const AlongFeatureVariation variation = along_feature_variation(grid);
      CHECK(variation.columns[10].count == 60);
      CHECK(variation.columns[0].count == 0);
      CHECK(variation.rib_edges[3].count == 60);
    }
}

TEST_CASE("loop grid: smoothing goes all round, no rib is an end", "[closed][grid]") {
  const RimGrid r = rim_grid(Sampling::random, 2);
  const Grid smoothed = smooth(r.part.mesh, r.ribs, r.grid, {3, 0.5});
  CHECK(smoothed.loop);
  std::size_t moved_first = 0;
  for (std::size_t i = 0; i < 60; ++i)
    for (std::size_t j = 1; j + 1 < 21; ++j) {
      const GridSample& s = smoothed.at(i, j);
      CHECK(s.position == r.ribs.ribs[i].position_at(s.u));
      if (i == 0 && s.u != r.grid.at(0, j).u) ++moved_first;
    }
  CHECK(moved_first > 0);
  for (std::size_t i = 0; i < 60; ++i) {
    CHECK(smoothed.at(i, 0).u == r.grid.at(i, 0).u);
    CHECK(smoothed.at(i, 20).u == r.grid.at(i, 20).u);
  }
}

TEST_CASE("loop grid: closed ribs round a closed backbone would be a torus: a clear error",
          "[closed][grid]") {
  const Shape part = rim_part(Sampling::aligned, 1, 4000);
  const Ribs ribs = cut_loop(part.mesh, rim_backbone(), 12, 5.0);  // perimeter about 9.5
  REQUIRE(ribs.ribs.front().closed);
  const std::vector<double> start(12, 0.0);
  try {
    make_ring_grid(part.mesh, ribs, start, {8});
    FAIL("no error");
  } catch (const GeometryError& error) {
    CHECK_THAT(error.what(), Catch::Contains("would be a torus"));
  }
}

namespace {

void check_closed_genus_0(const Mesh& mesh) {
  const ValidationReport report = validate(mesh);
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.components == 1);
  CHECK(report.genus == 0);
  CHECK(report.degenerate_faces == 0);
}

}  // namespace

TEST_CASE("stitch: a loop grid round a rim keeps a closed 2-manifold of genus 0, quieter",
          "[closed][stitch]") {
  for (const Sampling sampling : {Sampling::random, Sampling::decimated})
    for (const std::uint64_t seed : fishbone::test::seeds) {
      const RimGrid r = rim_grid(sampling, seed, 30000);
      INFO(sampling_name(sampling) << " seed " << seed);
      const StitchResult result = stitch(r.part.mesh, r.grid);
      CHECK(result.same_mesh);
      check_closed_genus_0(result.mesh);
      CHECK(result.patch_faces.size() == 2 * 60 * 20 + result.fanned_crossings);
      // Every sample of trajectories a and b is a vertex of the result (bit for bit unless
      // snapped onto the target's element).
      std::vector<std::tuple<double, double, double>> positions;
      for (const VertexHandle v : result.mesh.vertices()) {
        const Vec3& p = result.mesh.point(v);
        positions.emplace_back(p[0], p[1], p[2]);
      }
      std::sort(positions.begin(), positions.end());
      std::size_t missing = 0;
      for (std::size_t i = 0; i < 60; ++i)
        for (const std::size_t j : {0u, 20u}) {
          const Vec3& p = r.grid.at(i, j).position;
          missing += std::binary_search(positions.begin(), positions.end(),
                                        std::make_tuple(p[0], p[1], p[2]))
                         ? 0
                         : 1;
        }
      CHECK(missing <= result.snapped_points);
      const double before = normal_noise(r.part.mesh, result.removed_faces).normal_noise;
      const double after = normal_noise(result.mesh, result.patch_faces).normal_noise;
      std::printf(
          "closed rim, %s seed %llu: patch noise %.4f / region before %.4f = %.1f%%, "
          "crossings %zu (fanned %zu)\n",
          std::string(sampling_name(sampling)).c_str(), static_cast<unsigned long long>(seed),
          after, before, 100 * after / before, result.boundary_crossings, result.fanned_crossings);
      std::fflush(stdout);
      // As quiet as the exact sampling of the same pattern; quieter than an aliased region (a
      // decimated one is quiet already: its rows run across the rim, 4 times the spacing apart).
      Grid ideal = r.grid;
      for (GridSample& s : ideal.samples) s.position = r.part.reference->closest(s.position).point;
      const double pattern = normal_noise(patch_mesh(ideal)).normal_noise;
      // (The result's patch is measured among the target's faces round it, and is fanned at
      // the crossings left on its seam; the pattern's patch alone. Measured: 1.08-1.10 x
      // random, 1.10-1.13 x decimated.)
      std::printf("  the exact sampling of the pattern: %.4f (patch / pattern %.3f)\n", pattern,
                  after / pattern);
      CHECK(after <= 1.15 * pattern);
      if (sampling == Sampling::random) CHECK(after < 0.9 * before);
      // The region is the annulus round the rim: every removed face lies near it.
      const std::vector<FaceHandle> region = stitch_region(r.part.mesh, r.grid);
      CHECK(region == result.removed_faces);
    }
}

TEST_CASE("stitch: a loop grid into another mesh of the same part (no end ribs to re-trace)",
          "[closed][stitch]") {
  const RimGrid r = rim_grid(Sampling::random, 1, 30000);
  const Shape other = rim_part(Sampling::random, 9, 24000);
  const StitchResult result = stitch(other.mesh, r.grid);
  CHECK(!result.same_mesh);
  check_closed_genus_0(result.mesh);
  CHECK(result.max_projection_distance < 0.01);
}

TEST_CASE("stitch: a band round an open cylinder keeps its two boundary loops",
          "[closed][stitch]") {
  for (const std::uint64_t seed : fishbone::test::seeds) {
    const Shape tube = cylinder({1, 4, 0}, {20000, Sampling::random, seed});
    const Backbone backbone = make_backbone(circle_points(12, 1.0, 0.0, 0.2), closed_options());
    const Ribs ribs = cut_loop(tube.mesh, backbone, 80, 1.2);
    const Trajectory a = offset_trajectory(ribs, {-0.6, std::nullopt});
    const Trajectory b = offset_trajectory(ribs, {0.6, std::nullopt});
    const Grid grid = make_grid(tube.mesh, ribs, a.u, b.u, {13});
    const StitchResult result = stitch(tube.mesh, grid);
    const ValidationReport report = validate(result.mesh);
    CHECK(report.manifold);
    CHECK(report.components == 1);
    CHECK(report.boundary_loops == 2);
    CHECK(report.genus == 0);
    CHECK(report.euler_characteristic == 0);
    const double before = normal_noise(tube.mesh, result.removed_faces).normal_noise;
    const double after = normal_noise(result.mesh, result.patch_faces).normal_noise;
    CHECK(after < 0.7 * before);
  }
}

TEST_CASE("reshape round a rim: fillet(r) all round lies on the exact torus of radius r",
          "[closed][reshape]") {
  // Trajectories on the flat parts beside the blend (its half arc is 0.3 pi / 4 = 0.236 long):
  // both outer parts are straight in every rib plane, so the fillet of radius r is the rolling
  // ball's circle of radius r in the corner between the top disk and the wall: centre at
  // rho = 2 - r, z = 0.5 - r.
  const double r = 0.2;
  for (const Sampling sampling : fishbone::test::samplings) {
    const Shape part = rim_part(sampling, 3, 30000);
    const Ribs ribs = cut_loop(part.mesh, rim_backbone(48), 90, 0.7);
    const Trajectory crest = crest_trajectory(ribs, {});
    const Trajectory outer_a = offset_trajectory(ribs, {-0.45, crest});
    const Trajectory outer_b = offset_trajectory(ribs, {0.45, crest});
    const Grid grid = make_grid(part.mesh, ribs, outer_a.u, outer_b.u, {25});
    const Trajectory a = offset_trajectory(ribs, {-0.35, crest});
    const Trajectory b = offset_trajectory(ribs, {0.35, crest});
    ReshapeOptions options;
    options.taper = 3;                       // ignored: a loop grid has no ends
    options.tangent_fit = TangentFit::line;  // the outer parts are straight
    const ReshapeResult result = reshape(part.mesh, ribs, grid, a.u, b.u, fillet(r), options);
    INFO(sampling_name(sampling));
    REQUIRE(result.grid.loop);
    for (const double w : result.weights) CHECK(w == 1);
    REQUIRE(result.element_columns.size() == 4);
    // How far the input's flat parts are from their planes in the rib planes: the wall is a
    // chord of the cylinder (the faceting), the disk is exact.
    double sag = 0;
    for (const Rib& rib : ribs.ribs)
      for (const RibPoint& p : rib.points)
        if (p.position[2] < 0.2 && p.position[2] > -0.2)
          sag = std::max(sag, 2 - std::hypot(p.position[0], p.position[1]));
    double worst = 0;
    for (std::size_t i = 0; i < result.grid.rib_count; ++i)
      for (std::size_t j = result.element_columns[1]; j <= result.element_columns[2]; ++j) {
        const Vec3& p = result.grid.at(i, j).position;
        worst = std::max(
            worst, std::abs(std::hypot(std::hypot(p[0], p[1]) - (2 - r), p[2] - (0.5 - r)) - r));
      }
    std::printf(
        "closed rim fillet(%.2g), %s: worst arc vertex off the torus %.3g (wall sag "
        "%.3g)\n",
        r, std::string(sampling_name(sampling)).c_str(), worst, sag);
    // Aligned: exact but for the wall's faceting (the rib's wall is a chord of the cylinder);
    // every sampling within 1% of r (random: the tangents fitted on jittered facets).
    if (sampling == Sampling::aligned) CHECK(worst <= 1.01 * sag + 1e-12);
    CHECK(worst <= 0.01 * r);
    const StitchResult stitched = stitch(part.mesh, result.grid);
    check_closed_genus_0(stitched.mesh);
  }
}

TEST_CASE("open backbone round a whole rim: the grid says to close it", "[closed][grid]") {
  const Shape part = rim_part(Sampling::random, 2);
  const auto picks_over = [](int last_degrees) {
    std::vector<Vec3> picks;
    for (int a = 0; a <= last_degrees; a += 45)
      picks.emplace_back(kCrestRho * std::cos(a * pi / 180), kCrestRho * std::sin(a * pi / 180),
                         kCrestZ);
    return picks;
  };
  const auto grid_over = [&](int last_degrees) {
    const Backbone open = make_backbone(picks_over(last_degrees), {});
    const Ribs ribs = cut_loop(part.mesh, open, 60, 0.7);
    REQUIRE(!ribs.loop);
    const Trajectory crest = crest_trajectory(ribs, {});
    const Trajectory a = offset_trajectory(ribs, {-0.4, crest});
    const Trajectory b = offset_trajectory(ribs, {0.4, crest});
    return make_grid(part.mesh, ribs, a.u, b.u, {9});
  };
  // The first pick repeated at the end, and a backbone that passes its start.
  for (const int last : {360, 405}) {
    INFO("picks from 0 to " << last << " degrees");
    try {
      grid_over(last);
      FAIL("no error");
    } catch (const GeometryError& error) {
      CHECK_THAT(error.what(), Catch::Contains("the backbone comes back to where it started") &&
                                   Catch::Contains("closed = true"));
    }
  }
  // A rim picked over 315 degrees is an open feature: its ends are 45 degrees apart.
  const Grid partial = grid_over(315);
  CHECK(!partial.loop);
  check_closed_genus_0(stitch(part.mesh, partial).mesh);
}

TEST_CASE("loop grid: the join is no outlier among the strips (no seam artefact)",
          "[closed][grid]") {
  for (const Sampling sampling : fishbone::test::samplings) {
    const RimGrid r = rim_grid(sampling, 3, 30000, 24);
    const Grid& grid = r.grid;
    INFO(sampling_name(sampling));
    const std::size_t n = grid.rib_count, m = grid.sample_count;
    // Per strip i (rib i to rib i + 1, the last one across the join): its length along the
    // feature at the middle column, and the turn of the quads' normals from strip i - 1 to i.
    const auto quad_normal = [&](std::size_t i, std::size_t j) {
      const std::size_t k = (i + 1) % n;
      const Vec3 d = OpenMesh::cross(grid.at(k, j + 1).position - grid.at(i, j).position,
                                     grid.at(i, j + 1).position - grid.at(k, j).position);
      return Vec3(d / d.norm());
    };
    for (const std::size_t j : {m / 4, m / 2, 3 * m / 4}) {
      std::vector<double> lengths, turns;
      for (std::size_t i = 0; i < n; ++i) {
        lengths.push_back((grid.at((i + 1) % n, j).position - grid.at(i, j).position).norm());
        const double c = OpenMesh::dot(quad_normal((i + n - 1) % n, j), quad_normal(i, j));
        turns.push_back(std::acos(std::clamp(c, -1.0, 1.0)));
      }
      // The join's strip (n - 1) and the turn onto strip 0 against the range of the others.
      const auto within_others = [](const std::vector<double>& values, std::size_t at) {
        double low = 1e300, high = -1e300;
        for (std::size_t i = 0; i < values.size(); ++i)
          if (i != at) {
            low = std::min(low, values[i]);
            high = std::max(high, values[i]);
          }
        const double slack = 1e-9 + 0.05 * (high - low);
        return values[at] >= low - slack && values[at] <= high + slack;
      };
      CHECK(within_others(lengths, n - 1));
      CHECK(within_others(turns, 0));
    }
  }
}
