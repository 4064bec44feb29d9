#include "geom/method/backbone.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geom/mesh/errors.h"
#include "geom/mesh/number_format.h"

namespace fishbone::geom {

namespace {

// 16-point Gauss-Legendre rule on [-1, 1]: positive abscissae and their weights (the rule is
// symmetric). Exact for polynomials of degree 31; the speed |S'| of a cubic is the square root
// of a quartic, smooth wherever it does not vanish.
constexpr std::array<std::array<double, 2>, 8> kGauss16 = {{
    {0.98940093499164993260, 0.02715245941175409485},
    {0.94457502307323257608, 0.06225352393864789286},
    {0.86563120238783174388, 0.09515851168249278481},
    {0.75540440835500303390, 0.12462897125553387205},
    {0.61787624440264374845, 0.14959598881657673208},
    {0.45801677765722738634, 0.16915651939500253819},
    {0.28160355077925891323, 0.18260341504492358887},
    {0.09501250983763744019, 0.18945061045506849629},
}};

template <typename F>
double gauss16(const F& f, double a, double b) {
  const double half = 0.5 * (b - a);
  const double mid = 0.5 * (a + b);
  double sum = 0;
  for (const auto& [x, w] : kGauss16) sum += w * (f(mid - half * x) + f(mid + half * x));
  return half * sum;
}

void check_points(const std::vector<Vec3>& points) {
  if (points.size() < 2)
    throw ArgumentError("through",
                        "backbone: needs at least 2 points, got " + std::to_string(points.size()));
  double extent = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw ArgumentError("through", fmt::format("backbone: through[{}] is not finite", i));
    extent = std::max(extent, (p - points.front()).norm());
  }
  // Coincident means closer than rounding relative to the spread of the points (all points equal
  // gives extent 0, so the first pair is reported).
  const double tolerance = 1e-12 * extent;
  for (std::size_t i = 1; i < points.size(); ++i)
    if ((points[i] - points[i - 1]).norm() <= tolerance)
      throw GeometryError(fmt::format(
          "backbone: through[{}] coincides with through[{}] at {}; consecutive points must be "
          "distinct (remove the repeated point)",
          i, i - 1, format_point(points[i])));
}

void check_options(const BackboneOptions& options) {
  if (!std::isfinite(options.smoothing) || options.smoothing < 0)
    throw ArgumentError("smoothing", "backbone: smoothing must be finite and >= 0");
  if (options.fit == BackboneFit::interpolate && options.smoothing != 0)
    throw ArgumentError("smoothing", "backbone: smoothing applies to fit = approximate only");
}

// A closed backbone's points: a last point repeating the first is the user closing the list by
// hand, dropped; then at least 3 points, the last distinct from the first.
std::vector<Vec3> closed_points(std::vector<Vec3> points) {
  if (points.size() >= 2) {
    double extent = 0;
    for (const Vec3& p : points) extent = std::max(extent, (p - points.front()).norm());
    if ((points.back() - points.front()).norm() <= 1e-12 * extent) points.pop_back();
  }
  if (points.size() < 3)
    throw GeometryError(fmt::format(
        "backbone: a closed backbone needs at least 3 distinct points, got {}; pick points all "
        "round the loop (4 or more, spread evenly, follow a round rim well)",
        points.size()));
  // The closing chord much longer than every other: the picks cover part of the loop only, and
  // the curve would cut across the gap.
  double longest = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    longest = std::max(longest, (points[i] - points[i - 1]).norm());
  const double closing = (points.front() - points.back()).norm();
  if (closing > 2 * longest)
    throw GeometryError(fmt::format(
        "backbone: the picks do not go round the loop: the closing segment from through[{}] "
        "back to through[0] is {:.3g} long, {:.3g} times the longest other ({:.3g}); pick points "
        "all round the loop, spread evenly (add picks between through[{}] and through[0]), or "
        "leave closed = false for an open feature",
        points.size() - 1, closing, closing / longest, longest, points.size() - 1));
  return points;
}

}  // namespace

Backbone make_backbone(const std::vector<Vec3>& given, const BackboneOptions& options) {
  check_points(given);
  check_options(options);
  const std::vector<Vec3> points = options.closed ? closed_points(given) : given;
  const std::size_t chords = options.closed ? points.size() : points.size() - 1;
  std::vector<double> knots(chords + 1, 0.0);
  for (std::size_t i = 1; i <= chords; ++i)
    knots[i] = knots[i - 1] + (points[i % points.size()] - points[i - 1]).norm();
  const double mean_chord = knots.back() / static_cast<double>(chords);
  const double lambda = options.smoothing * mean_chord * mean_chord * mean_chord;
  Backbone backbone(points, options,
                    options.closed ? periodic_smoothing_spline(knots, points, lambda)
                                   : natural_smoothing_spline(knots, points, lambda));
  if (!(backbone.length() > 1e-12 * knots.back()))
    throw GeometryError(fmt::format(
        "backbone: smoothing {:.4g} collapses the curve to a point; use a smaller smoothing",
        options.smoothing));
  return backbone;
}

Backbone::Backbone(std::vector<Vec3> points, BackboneOptions options, CubicSpline3 spline)
    : points_(std::move(points)), options_(options), spline_(std::move(spline)) {
  const auto speed = [this](double x) { return spline_.derivative(x).norm(); };
  const double scale = spline_.end() - spline_.start();
  // Split each spline interval until halving changes the integral by less than 4e-15 of the
  // chord scale; between breaks the rule is then converged for any sub-interval too. Only
  // intervals where the speed is not smooth (a cusp) refine deeply, so the depth cap of 30
  // bounds the work linearly.
  const auto refine = [&](auto&& self, double a, double b, double whole, int depth) -> void {
    const double mid = 0.5 * (a + b);
    const double left = gauss16(speed, a, mid);
    const double right = gauss16(speed, mid, b);
    if (std::abs(left + right - whole) <= 4e-15 * scale || depth >= 30) {
      breaks_.push_back(mid);
      cumulative_.push_back(cumulative_.back() + left);
      breaks_.push_back(b);
      cumulative_.push_back(cumulative_.back() + right);
      return;
    }
    self(self, a, mid, left, depth + 1);
    self(self, mid, b, right, depth + 1);
  };
  breaks_.push_back(spline_.start());
  cumulative_.push_back(0.0);
  for (std::size_t i = 0; i + 1 < spline_.knot_count(); ++i) {
    const double a = spline_.knot(i);
    const double b = spline_.knot(i + 1);
    refine(refine, a, b, gauss16(speed, a, b), 0);
  }
  length_ = cumulative_.back();
}

double Backbone::arc_length(double x) const {
  x = std::clamp(x, spline_.start(), spline_.end());
  const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), x);
  const std::size_t k =
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - breaks_.begin() - 1, 0));
  if (k + 1 >= breaks_.size()) return length_;
  if (x == breaks_[k]) return cumulative_[k];
  const auto speed = [this](double y) { return spline_.derivative(y).norm(); };
  return cumulative_[k] + gauss16(speed, breaks_[k], x);
}

double Backbone::wrap(double s) const {
  if (!closed()) return std::clamp(s, 0.0, length_);
  if (s >= 0 && s < length_) return s;
  const double wrapped = s - length_ * std::floor(s / length_);
  return wrapped < length_ ? wrapped : 0.0;  // rounding can land on length_ itself
}

double Backbone::parameter(double s) const {
  s = wrap(s);
  if (s <= 0) return spline_.start();
  if (s >= length_) return spline_.end();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t k = static_cast<std::size_t>(it - cumulative_.begin() - 1);
  const double a = breaks_[k];
  const double b = breaks_[k + 1];
  const double target = s - cumulative_[k];
  const double piece = cumulative_[k + 1] - cumulative_[k];
  if (target == 0) return a;
  const auto speed = [this](double y) { return spline_.derivative(y).norm(); };
  // Safeguarded Newton on g(x) = integral_a^x speed - target: g is increasing, so [lo, hi]
  // brackets the root; a Newton step leaving the bracket falls back to bisection.
  double lo = a, hi = b;
  double x = piece > 0 ? a + (b - a) * (target / piece) : 0.5 * (a + b);
  const double tolerance = 1e-15 * length_;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double g = gauss16(speed, a, x) - target;
    if (std::abs(g) <= tolerance) break;
    if (g > 0)
      hi = x;
    else
      lo = x;
    const double slope = speed(x);
    double next = slope > 0 ? x - g / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-16 * (b - a)) {
      x = next;
      break;
    }
    x = next;
  }
  return x;
}

Vec3 Backbone::position(double s) const {
  return spline_.position(parameter(s));
}

Vec3 Backbone::tangent(double s) const {
  const double x = parameter(s);
  const Vec3 d = spline_.derivative(x);
  const double speed = d.norm();
  // The chord parameter makes the speed dimensionless (about 1), so an absolute threshold works.
  if (speed > 1e-12) return d / speed;
  // A cusp (the speed vanishes, possible only for strongly smoothed, folded input): the limit
  // direction of the tangent is the second derivative's (the third's if that vanishes too).
  Vec3 fallback = spline_.second_derivative(x);
  if (fallback.norm() == 0) fallback = spline_.third_derivative(x);
  const double norm = fallback.norm();
  return norm > 0 ? Vec3(fallback / norm) : Vec3(1, 0, 0);
}

double Backbone::curvature(double s) const {
  const double x = parameter(s);
  const Vec3 d1 = spline_.derivative(x);
  const Vec3 d2 = spline_.second_derivative(x);
  const double speed = d1.norm();
  if (speed == 0) return 0;
  return OpenMesh::cross(d1, d2).norm() / (speed * speed * speed);
}

std::vector<Vec3> resolve_picks(const Mesh& mesh, const std::vector<Pick>& picks) {
  std::vector<Vec3> positions;
  positions.reserve(picks.size());
  for (std::size_t i = 0; i < picks.size(); ++i) {
    if (const Vec3* free_point = std::get_if<Vec3>(&picks[i])) {
      positions.push_back(*free_point);
      continue;
    }
    const SurfacePoint& point = std::get<SurfacePoint>(picks[i]);
    if (!is_valid(mesh, point)) {
      std::string what;
      switch (point.kind) {
        case SurfacePoint::Kind::vertex:
          what = fmt::format("vertex {} is not a vertex of the mesh (it has {} vertices)",
                             point.vertex.idx(), mesh.n_vertices());
          break;
        case SurfacePoint::Kind::edge:
          what = fmt::format(
              "edge {} at t = {:.4g} is not a point of the mesh (it has {} edges; "
              "t must be in [0, 1])",
              point.edge.idx(), point.t, mesh.n_edges());
          break;
        case SurfacePoint::Kind::face:
          what = fmt::format(
              "face {} with barycentric coordinates {} is not a point of the mesh "
              "(it has {} faces; the coordinates must be >= 0 and sum to 1)",
              point.face.idx(), format_point(point.barycentric), mesh.n_faces());
          break;
      }
      throw GeometryError(fmt::format("through[{}]: {}", i, what));
    }
    positions.push_back(position(mesh, point));
  }
  return positions;
}

// ---------------------------------------------------------------------------------------------
// Stations

StationSpec StationSpec::by_count(std::size_t n) {
  StationSpec spec;
  spec.mode = Mode::count;
  spec.count = n;
  return spec;
}

StationSpec StationSpec::by_step(double h) {
  StationSpec spec;
  spec.mode = Mode::step;
  spec.step = h;
  return spec;
}

StationSpec StationSpec::adaptive(double angle_degrees, double min_step, double max_step) {
  StationSpec spec;
  spec.mode = Mode::adaptive;
  spec.angle_degrees = angle_degrees;
  spec.min_step = min_step;
  spec.max_step = max_step;
  return spec;
}

namespace {

Station station_at_parameter(const Backbone& backbone, double x) {
  Station station;
  station.s = backbone.arc_length(x);
  station.t = station.s / backbone.length();
  station.position = backbone.spline().position(x);
  const Vec3 d = backbone.spline().derivative(x);
  station.tangent = d.norm() > 1e-12 ? Vec3(d / d.norm()) : backbone.tangent(station.s);
  return station;
}

Station station_at_arc_length(const Backbone& backbone, double s) {
  Station station;
  station.s = s;
  station.t = s / backbone.length();
  station.position = backbone.position(s);
  station.tangent = backbone.tangent(s);
  return station;
}

// intervals + 1 stations, both ends included; a closed backbone's end is its start, so it has
// one station per interval.
std::vector<Station> uniform_stations(const Backbone& backbone, std::size_t intervals) {
  std::vector<Station> stations;
  stations.reserve(intervals + 1);
  const double length = backbone.length();
  const std::size_t last = backbone.closed() ? intervals - 1 : intervals;
  for (std::size_t k = 0; k <= last; ++k) {
    // The last station is placed at the end exactly, not at length * n / n.
    const double s =
        k == intervals ? length : length * static_cast<double>(k) / static_cast<double>(intervals);
    stations.push_back(station_at_arc_length(backbone, s));
  }
  return stations;
}

std::vector<Station> adaptive_stations(const Backbone& backbone, const StationSpec& spec) {
  const double length = backbone.length();
  const double max_step = spec.max_step > 0 ? spec.max_step : length / 10;
  const double min_step = spec.min_step > 0 ? spec.min_step : std::min(length / 1000, max_step);
  if (min_step > max_step)
    throw ArgumentError("min_step",
                        fmt::format("stations: adaptive min_step {:.4g} exceeds max_step {:.4g}",
                                    min_step, max_step));
  const double angle = spec.angle_degrees * std::numbers::pi / 180.0;
  const CubicSpline3& spline = backbone.spline();
  // Density in stations per unit parameter: rho(s) * ds/dx.
  const auto density = [&](double x) {
    const Vec3 d1 = spline.derivative(x);
    const double speed = d1.norm();
    if (speed == 0) return 0.0;
    const double kappa =
        OpenMesh::cross(d1, spline.second_derivative(x)).norm() / (speed * speed * speed);
    return std::clamp(kappa / angle, 1.0 / max_step, 1.0 / min_step) * speed;
  };
  // Tabulate the cumulative density N(x) on 16 pieces per spline interval.
  constexpr int kPieces = 16;
  std::vector<double> xs{spline.start()};
  std::vector<double> cumulative{0.0};
  for (std::size_t i = 0; i + 1 < spline.knot_count(); ++i) {
    const double a = spline.knot(i), b = spline.knot(i + 1);
    for (int p = 1; p <= kPieces; ++p) {
      const double x0 = xs.back();
      const double x1 = p == kPieces ? b : a + (b - a) * p / kPieces;
      cumulative.push_back(cumulative.back() + gauss16(density, x0, x1));
      xs.push_back(x1);
    }
  }
  const double total = cumulative.back();
  const std::size_t intervals = std::max<std::size_t>(
      backbone.closed() ? 3 : 1, static_cast<std::size_t>(std::ceil(total * (1 - 1e-9))));
  std::vector<Station> stations;
  stations.reserve(intervals + 1);
  stations.push_back(station_at_arc_length(backbone, 0.0));
  for (std::size_t k = 1; k < intervals; ++k) {
    const double target = total * static_cast<double>(k) / static_cast<double>(intervals);
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), target);
    const std::size_t j = static_cast<std::size_t>(it - cumulative.begin() - 1);
    const double fraction = (target - cumulative[j]) / (cumulative[j + 1] - cumulative[j]);
    stations.push_back(station_at_parameter(backbone, xs[j] + fraction * (xs[j + 1] - xs[j])));
  }
  if (!backbone.closed()) stations.push_back(station_at_arc_length(backbone, length));
  return stations;
}

}  // namespace

std::vector<Station> place_stations(const Backbone& backbone, const StationSpec& spec) {
  switch (spec.mode) {
    case StationSpec::Mode::count:
      if (backbone.closed()) {
        if (spec.count < 3)
          throw ArgumentError(
              "count",
              fmt::format("stations: count must be at least 3 on a closed backbone, got {}",
                          spec.count));
        return uniform_stations(backbone, spec.count);
      }
      if (spec.count < 2)
        throw ArgumentError("count",
                            fmt::format("stations: count must be at least 2, got {}", spec.count));
      return uniform_stations(backbone, spec.count - 1);
    case StationSpec::Mode::step: {
      if (!(spec.step > 0) || !std::isfinite(spec.step))
        throw ArgumentError("step",
                            fmt::format("stations: step must be > 0, got {:.4g}", spec.step));
      const double ratio = backbone.length() / spec.step;
      const auto intervals = std::max<std::size_t>(
          backbone.closed() ? 3 : 1, static_cast<std::size_t>(std::ceil(ratio * (1 - 1e-9))));
      return uniform_stations(backbone, intervals);
    }
    case StationSpec::Mode::adaptive:
      if (!(spec.angle_degrees > 0) || !std::isfinite(spec.angle_degrees))
        throw ArgumentError("adaptive",
                            fmt::format("stations: adaptive angle must be > 0 degrees, got {:.4g}",
                                        spec.angle_degrees));
      if (!std::isfinite(spec.min_step) || !std::isfinite(spec.max_step) || spec.min_step < 0 ||
          spec.max_step < 0)
        throw ArgumentError("min_step",
                            "stations: adaptive min_step and max_step must be finite, >= 0");
      return adaptive_stations(backbone, spec);
  }
  throw ArgumentError("spec", "stations: unknown mode");
}

}  // namespace fishbone::geom
