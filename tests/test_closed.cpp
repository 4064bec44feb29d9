// Closed features (issue 10, part 5): the periodic backbone and its stations.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/random.h"
#include "geom/method/backbone.h"
#include "geom/method/spline.h"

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
                  std::invalid_argument);
  CHECK_THROWS_AS(
      periodic_smoothing_spline({0, 1, 2}, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, 0),
      std::invalid_argument);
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
