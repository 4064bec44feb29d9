// Backbone (interpolating / smoothing spline, arc length) and stations (DESIGN.md, "Backbone").
#include <catch2/catch.hpp>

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

double extent(const std::vector<Vec3>& points) {
  Vec3 low = points.front(), high = points.front();
  for (const Vec3& p : points) {
    low.minimize(p);
    high.maximize(p);
  }
  return (high - low).norm();
}

std::vector<Vec3> random_points(std::uint64_t seed, int count) {
  RandomEngine engine(seed);
  std::vector<Vec3> points;
  Vec3 p(0, 0, 0);
  for (int i = 0; i < count; ++i) {
    points.push_back(p);
    p += Vec3(uniform(engine, 0.2, 1.0), uniform(engine, -0.5, 0.5), uniform(engine, -0.5, 0.5));
  }
  return points;
}

// Arc length of the spline between parameters a and b, computed independently of the backbone's
// quadrature: chord sums over N and 2N pieces, Richardson-extrapolated (error O(h^4)), summed in
// long double.
double brute_arc_length(const CubicSpline3& spline, double a, double b, int pieces = 4096) {
  const auto chords = [&](int n) {
    long double sum = 0;
    Vec3 previous = spline.position(a);
    for (int i = 1; i <= n; ++i) {
      const double x = i == n ? b : a + (b - a) * i / n;
      const Vec3 p = spline.position(x);
      sum += static_cast<long double>((p - previous).norm());
      previous = p;
    }
    return sum;
  };
  const long double coarse = chords(pieces), fine = chords(2 * pieces);
  return static_cast<double>((4 * fine - coarse) / 3);
}

double brute_length(const Backbone& backbone) {
  const CubicSpline3& spline = backbone.spline();
  double total = 0;
  for (std::size_t i = 0; i + 1 < spline.knot_count(); ++i)
    total += brute_arc_length(spline, spline.knot(i), spline.knot(i + 1));
  return total;
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b));
}

}  // namespace

TEST_CASE("backbone: the interpolating spline passes through its points") {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<Vec3> points = random_points(seed, 7);
    const Backbone backbone = make_backbone(points, {});
    const double size = extent(points);
    for (std::size_t i = 0; i < points.size(); ++i) {
      CHECK(backbone.spline().position(backbone.spline().knot(i)) == points[i]);
      CHECK((backbone.position(backbone.point_arc_length(i)) - points[i]).norm() <= 1e-12 * size);
    }
    CHECK(backbone.position(0) == points.front());
    CHECK(backbone.position(backbone.length()) == points.back());
  }
}

TEST_CASE("backbone: the spline is C2 at the knots, its third derivative jumps") {
  const std::vector<Vec3> points = random_points(11, 6);
  const Backbone backbone = make_backbone(points, {});
  const CubicSpline3& spline = backbone.spline();
  double largest_third_jump = 0;
  for (std::size_t i = 1; i + 1 < spline.knot_count(); ++i) {
    const double x = spline.knot(i);
    const double h = std::min(x - spline.knot(i - 1), spline.knot(i + 1) - x);
    const double delta = 1e-7 * h;
    const double third = std::max(spline.third_derivative(x - delta).norm(),
                                  spline.third_derivative(x + delta).norm());
    // Across the knot the value, slope and curvature move only by what the bounded third
    // derivative allows over 2 delta (plus rounding).
    const double second_jump =
        (spline.second_derivative(x + delta) - spline.second_derivative(x - delta)).norm();
    CHECK(second_jump <= 2 * delta * third * 1.01 + 1e-12);
    const double first_jump = (spline.derivative(x + delta) - spline.derivative(x - delta)).norm();
    CHECK(first_jump <=
          2 * delta * (spline.second_derivative(x).norm() + delta * third) * 1.01 + 1e-12);
    largest_third_jump =
        std::max(largest_third_jump,
                 (spline.third_derivative(x + delta) - spline.third_derivative(x - delta)).norm());
  }
  CHECK(largest_third_jump > 1e-3);  // a cubic spline, not one cubic: the test can tell
  // Natural end conditions.
  CHECK(spline.second_derivative(spline.start()).norm() <= 1e-12);
  CHECK(spline.second_derivative(spline.end()).norm() <= 1e-9);
}

TEST_CASE("backbone: points on a straight line give a straight backbone of their distance") {
  const Vec3 a(1, -2, 0.5), direction = Vec3(3, 1, -2).normalized();
  const std::vector<double> at{0, 0.1, 0.7, 0.75, 2.0, 3.5};  // uneven spacing
  std::vector<Vec3> points;
  for (const double s : at) points.push_back(a + s * direction);
  const Backbone backbone = make_backbone(points, {});
  CHECK(backbone.length() == Approx(3.5).epsilon(1e-13));
  for (int k = 0; k <= 50; ++k) {
    const double s = backbone.length() * k / 50;
    CHECK((backbone.position(s) - (a + s * direction)).norm() <= 1e-12 * 3.5);
    CHECK((backbone.tangent(s) - direction).norm() <= 1e-12);
    CHECK(backbone.curvature(s) <= 1e-9);
  }
  SECTION("two points give the segment") {
    const Backbone two = make_backbone({a, a + 2.0 * direction}, {});
    CHECK(two.length() == Approx(2.0).epsilon(1e-14));
    CHECK((two.position(0.5) - (a + 0.5 * direction)).norm() <= 1e-14);
  }
}

TEST_CASE("backbone: arc length is accurate to 1e-12 and inverts exactly") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Backbone backbone = make_backbone(random_points(seed, 6), {});
    const double expected = brute_length(backbone);
    CHECK(std::abs(backbone.length() - expected) <= 1e-12 * expected);
    const CubicSpline3& spline = backbone.spline();
    for (int k = 1; k < 20; ++k) {
      const double s = backbone.length() * k / 20;
      const double x = backbone.parameter(s);
      CHECK(std::abs(backbone.arc_length(x) - s) <= 1e-13 * backbone.length());
      const double independent = brute_arc_length(spline, spline.start(), x, 8192);
      CHECK(std::abs(independent - s) <= 1e-12 * backbone.length());
    }
  }
}

TEST_CASE("backbone: through points on a circle, the length is close to the arc") {
  // Half circle of radius 2 sampled by n points; natural ends bias the curvature to zero there,
  // so the error is largest near the ends and falls as the sampling gets denser.
  const auto relative_error = [](int n) {
    std::vector<Vec3> points;
    for (int i = 0; i < n; ++i) {
      const double angle = std::numbers::pi * i / (n - 1);
      points.emplace_back(2 * std::cos(angle), 2 * std::sin(angle), 0);
    }
    return make_backbone(points, {}).length() / (2 * std::numbers::pi) - 1;
  };
  const double e9 = relative_error(9), e17 = relative_error(17), e33 = relative_error(33);
  INFO("relative length error: 9 points " << e9 << ", 17 points " << e17 << ", 33 points " << e33);
  CHECK(std::abs(e9) < 2e-3);
  CHECK(std::abs(e17) < std::abs(e9) / 3);
  CHECK(std::abs(e33) < std::abs(e17) / 3);
}

TEST_CASE("backbone: the smoothing spline with weight 0 is the interpolating spline") {
  const std::vector<Vec3> points = random_points(3, 8);
  const Backbone interpolating = make_backbone(points, {});
  const Backbone zero = make_backbone(points, {BackboneFit::approximate, 0});
  REQUIRE(zero.length() == interpolating.length());
  for (int k = 0; k <= 40; ++k) {
    const double s = interpolating.length() * k / 40;
    CHECK(zero.position(s) == interpolating.position(s));
  }
  // The weight moves the curve continuously away from the points.
  const Backbone tiny = make_backbone(points, {BackboneFit::approximate, 1e-9});
  double largest = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    largest = std::max(largest, (tiny.spline().value_at_knot(i) - points[i]).norm());
  CHECK(largest > 0);
  CHECK(largest <= 1e-6 * extent(points));
}

TEST_CASE(
    "backbone: heavy smoothing tends to the least-squares line, moderate smoothing "
    "removes noise") {
  RandomEngine engine(5);
  std::vector<Vec3> points;
  for (int i = 0; i < 25; ++i)
    points.emplace_back(0.25 * i, 0.5 + uniform(engine, -0.05, 0.05), uniform(engine, -0.05, 0.05));
  const Backbone heavy = make_backbone(points, {BackboneFit::approximate, 1e9});
  // Least-squares line of each coordinate against the knots.
  const CubicSpline3& spline = heavy.spline();
  const double n = static_cast<double>(points.size());
  double sx = 0, sxx = 0;
  Vec3 sy(0, 0, 0), sxy(0, 0, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = spline.knot(i);
    sx += x;
    sxx += x * x;
    sy += points[i];
    sxy += x * points[i];
  }
  const Vec3 slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const Vec3 intercept = (sy - slope * sx) / n;
  for (std::size_t i = 0; i < points.size(); ++i)
    CHECK((spline.value_at_knot(i) - (intercept + spline.knot(i) * slope)).norm() <= 1e-6);

  // Moderate smoothing: the curve stays near the points and bends far less.
  const auto bending = [](const Backbone& backbone) {
    double sum = 0;
    for (int k = 0; k < 400; ++k) {
      const double kappa = backbone.curvature(backbone.length() * (k + 0.5) / 400);
      sum += kappa * kappa * backbone.length() / 400;
    }
    return sum;
  };
  const Backbone interpolating = make_backbone(points, {});
  const Backbone smooth = make_backbone(points, {BackboneFit::approximate, 1});
  INFO("bending: interpolating " << bending(interpolating) << ", smoothing 1 " << bending(smooth));
  CHECK(bending(smooth) < 0.05 * bending(interpolating));
  // Closer to the noise-free line y = 0.5, z = 0 than the noisy points are.
  double noisy = 0, smoothed = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto off_line = [](const Vec3& p) { return std::hypot(p[1] - 0.5, p[2]); };
    noisy += off_line(points[i]);
    smoothed += off_line(smooth.spline().value_at_knot(i));
  }
  INFO("mean distance to the true line: points " << noisy / n << ", smoothed " << smoothed / n);
  CHECK(smoothed < 0.6 * noisy);
}

TEST_CASE("backbone: bad input gives clear errors") {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(2, 1, 0);
  CHECK_THROWS_WITH(make_backbone({a, b, b, c}, {}),
                    "backbone: through[2] coincides with through[1] at (1, 0, 0); consecutive "
                    "points must be distinct (remove the repeated point)");
  CHECK_THROWS_AS(make_backbone({a, b, b, c}, {}), GeometryError);
  CHECK_THROWS_AS(make_backbone({a, a}, {}), GeometryError);
  CHECK_THROWS_AS(make_backbone({a}, {}), ArgumentError);
  CHECK_THROWS_AS(make_backbone({a, b}, {BackboneFit::interpolate, 0.5}), ArgumentError);
  CHECK_THROWS_AS(make_backbone({a, b}, {BackboneFit::approximate, -1}), ArgumentError);
  CHECK_THROWS_AS(make_backbone({a, Vec3(NAN, 0, 0)}, {}), ArgumentError);
}

TEST_CASE("backbone: picks resolve against the mesh") {
  Mesh mesh;
  const VertexHandle v0 = mesh.add_vertex(Vec3(0, 0, 0));
  const VertexHandle v1 = mesh.add_vertex(Vec3(2, 0, 0));
  const VertexHandle v2 = mesh.add_vertex(Vec3(0, 2, 0));
  const VertexHandle v3 = mesh.add_vertex(Vec3(2, 2, 1));
  const FaceHandle f0 = mesh.add_face(v0, v1, v2);
  mesh.add_face(v1, v3, v2);
  const auto corners = face_corners(mesh, f0);
  const Vec3 expected_face_point =
      0.5 * mesh.point(corners[0]) + 0.25 * mesh.point(corners[1]) + 0.25 * mesh.point(corners[2]);
  const EdgeHandle edge = mesh.edge_handle(mesh.find_halfedge(v1, v3));
  const std::vector<Pick> picks{Vec3(5, 5, 5), SurfacePoint::at_vertex(v3),
                                SurfacePoint::in_face(f0, Vec3(0.5, 0.25, 0.25)),
                                SurfacePoint::on_edge(edge, 0.5)};
  const std::vector<Vec3> positions = resolve_picks(mesh, picks);
  CHECK(positions[0] == Vec3(5, 5, 5));
  CHECK(positions[1] == Vec3(2, 2, 1));
  CHECK(positions[2] == expected_face_point);
  CHECK((positions[3] - Vec3(2, 1, 0.5)).norm() <= 1e-15);
  CHECK_THROWS_WITH(resolve_picks(mesh, {Vec3(0, 0, 0), SurfacePoint::at_vertex(VertexHandle(7))}),
                    "through[1]: vertex 7 is not a vertex of the mesh (it has 4 vertices)");
  CHECK_THROWS_AS(resolve_picks(mesh, {SurfacePoint::in_face(f0, Vec3(0.5, 0.6, 0.1))}),
                  GeometryError);
}

TEST_CASE("stations: by count, equally spaced in arc length, both ends included") {
  const Backbone backbone = make_backbone(random_points(7, 5), {});
  const std::vector<Station> stations = place_stations(backbone, StationSpec::by_count(13));
  REQUIRE(stations.size() == 13);
  const CubicSpline3& spline = backbone.spline();
  const double length = backbone.length();
  CHECK(stations.front().s == 0);
  CHECK(stations.front().position == backbone.points().front());
  CHECK(stations.back().s == length);
  CHECK(stations.back().t == 1);
  CHECK(stations.back().position == backbone.points().back());
  for (std::size_t k = 0; k < stations.size(); ++k) {
    const Station& station = stations[k];
    CHECK(station.t == Approx(k / 12.0).margin(1e-15));
    // Independent arc length from the start to the station's point.
    const double x = backbone.parameter(station.s);
    CHECK((spline.position(x) - station.position).norm() <= 1e-15 * length);
    CHECK(std::abs(brute_arc_length(spline, spline.start(), x, 8192) - length * k / 12) <=
          1e-9 * length);
    CHECK(std::abs(station.tangent.norm() - 1) <= 1e-15);
  }
  CHECK_THROWS_AS(place_stations(backbone, StationSpec::by_count(1)), ArgumentError);
}

TEST_CASE("stations: by step, equal intervals no longer than the step") {
  const Backbone backbone = make_backbone({Vec3(0, 0, 0), Vec3(10, 0, 0)}, {});
  const std::vector<Station> three = place_stations(backbone, StationSpec::by_step(4));
  REQUIRE(three.size() == 4);  // ceil(10 / 4) = 3 intervals of 10/3
  CHECK(three[1].s == Approx(10.0 / 3).epsilon(1e-15));
  CHECK(three.back().s == 10);
  // An exact multiple adds no sliver interval.
  CHECK(place_stations(backbone, StationSpec::by_step(2.5)).size() == 5);
  CHECK(place_stations(backbone, StationSpec::by_step(20)).size() == 2);
  CHECK_THROWS_AS(place_stations(backbone, StationSpec::by_step(0)), ArgumentError);
  CHECK_THROWS_AS(place_stations(backbone, StationSpec::by_step(-1)), ArgumentError);
}

TEST_CASE("stations: adaptive stations are denser in the bend and turn by at most the angle") {
  // A straight run, a quarter circle of radius 0.5, a straight run.
  std::vector<Vec3> points;
  for (int i = 0; i <= 8; ++i) points.emplace_back(-2 + 0.25 * i, 0, 0);
  for (int i = 1; i <= 8; ++i) {
    const double angle = std::numbers::pi / 2 * i / 8;
    points.emplace_back(0.5 * std::sin(angle), 0.5 - 0.5 * std::cos(angle), 0);
  }
  for (int i = 1; i <= 8; ++i) points.emplace_back(0.5, 0.5 + 0.25 * i, 0);
  const Backbone backbone = make_backbone(points, {});
  const double tolerance_degrees = 5;
  const std::vector<Station> stations =
      place_stations(backbone, StationSpec::adaptive(tolerance_degrees, 0.005, 0.4));
  REQUIRE(stations.size() > 10);
  CHECK(stations.front().s == 0);
  CHECK(stations.back().s == backbone.length());
  double bend_step = 1e9, straight_step = 0;
  for (std::size_t k = 0; k + 1 < stations.size(); ++k) {
    const double step = stations[k + 1].s - stations[k].s;
    CHECK(step <= 0.4 * (1 + 1e-9));
    CHECK(step > 0);
    const double turn = angle_between(stations[k].tangent, stations[k + 1].tangent);
    CHECK(turn <= tolerance_degrees * std::numbers::pi / 180 * 1.05);
    const Vec3 middle = 0.5 * (stations[k].position + stations[k + 1].position);
    if (middle[0] < -1.0) straight_step = std::max(straight_step, step);
    if (middle[0] > 0.2 && middle[1] > 0.1 && middle[1] < 0.4)
      bend_step = std::min(bend_step, step);
  }
  INFO("bend step " << bend_step << ", straight step " << straight_step);
  CHECK(bend_step < 0.25 * straight_step);
  CHECK_THROWS_AS(place_stations(backbone, StationSpec::adaptive(0)), ArgumentError);
  CHECK_THROWS_AS(place_stations(backbone, StationSpec::adaptive(5, 0.5, 0.1)), ArgumentError);
}
