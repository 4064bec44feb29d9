#include "geom/method/untangle.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "geom/mesh/errors.h"
#include "geom/method/plane_cut.h"

namespace fishbone::geom {

namespace {

// The smallest signed distance to `plane` of the rib's points with u in [low, high] (the range
// ends included; unwrapped u on a closed rib).
double deepest(const Rib& rib, double low, double high, const Plane& plane) {
  double least = std::min(plane.signed_distance(rib.position_at(low)),
                          plane.signed_distance(rib.position_at(high)));
  const double perimeter = rib.closed ? rib.length() : 0.0;
  const int turns = rib.closed ? 1 : 0;
  for (int turn = -turns; turn <= turns; ++turn)
    for (const RibPoint& point : rib.points) {
      const double u = point.u + turn * perimeter;
      if (u > low && u < high) least = std::min(least, plane.signed_distance(point.position));
    }
  return least;
}

// The plane oriented along `forward` (unchanged when forward is zero).
Plane oriented(Plane plane, const Vec3& forward) {
  if (OpenMesh::dot(plane.normal, forward) < 0) plane.normal = -plane.normal;
  return plane;
}

void check_finite(std::span<const double> values, const char* what) {
  for (const double value : values)
    if (!std::isfinite(value))
      throw ArgumentError(what, fmt::format("overlaps: {} holds a non-finite u", what));
}

// ---------------------------------------------------------------------------------------------

// Mean distance between consecutive stations (the filter's unit step).
double mean_spacing(const Ribs& ribs) {
  double total = 0;
  for (std::size_t i = 0; i < ribs.pair_count(); ++i)
    total += (ribs.ribs[ribs.next(i)].station - ribs.ribs[i].station).norm();
  return total / static_cast<double>(ribs.pair_count());
}

// Passes of [1/4, 1/2, 1/4] whose kernel has standard deviation `sigma` (variance k / 2 in
// steps^2), at most 4 n^2: the flow has then converged to the chord between the kept ends.
std::size_t filter_passes(double sigma, double spacing, std::size_t points) {
  if (points < 3 || !(spacing > 0)) return 0;
  const double wanted = std::ceil(2.0 * (sigma / spacing) * (sigma / spacing));
  const double cap = 4.0 * static_cast<double>(points) * static_cast<double>(points);
  return static_cast<std::size_t>(std::min(wanted, cap));
}

// Low-pass filter of a polyline along the feature, both end points kept; round a loop (closed)
// every point is filtered, its neighbours taken cyclically.
std::vector<Vec3> low_pass(std::vector<Vec3> points, std::size_t passes, bool closed) {
  std::vector<Vec3> next = points;
  const std::size_t n = points.size();
  for (std::size_t pass = 0; pass < passes; ++pass) {
    for (std::size_t i = 1; i + 1 < n; ++i)
      next[i] = 0.25 * points[i - 1] + 0.5 * points[i] + 0.25 * points[i + 1];
    if (closed && n >= 3) {
      next[0] = 0.25 * points[n - 1] + 0.5 * points[0] + 0.25 * points[1];
      next[n - 1] = 0.25 * points[n - 2] + 0.5 * points[n - 1] + 0.25 * points[0];
    }
    points.swap(next);
  }
  return points;
}

// The plane through the station and the two filtered side points, oriented like the old plane.
// Where the three are nearly collinear (the rib barely turns between its sides), the plane
// through the side points is ill-conditioned: take the one through the line a-b nearest the
// old plane instead.
Plane tilted_plane(const Vec3& station, const Vec3& a, const Vec3& b, const Plane& old) {
  Vec3 normal = OpenMesh::cross(a - station, b - station);
  if (!(normal.norm() > 1e-2 * (a - station).norm() * (b - station).norm())) {
    const Vec3 chord = b - a;
    const double length = chord.norm();
    normal = length > 0 ? old.normal - OpenMesh::dot(old.normal, chord / length) * (chord / length)
                        : old.normal;
    if (!(normal.norm() > 1e-9)) normal = old.normal;
  }
  if (OpenMesh::dot(normal, old.normal) < 0) normal = -normal;
  return make_plane(station, normal);
}

Trajectory side_trajectory(const Ribs& ribs, const std::optional<Trajectory>& centre,
                           double distance, double width) {
  try {
    return offset_trajectory(ribs, {distance, centre});
  } catch (const GeometryError& error) {
    throw GeometryError(fmt::format("untangle(width = {:.4g}): {}", width, error.what()));
  }
}

Rib recut(const Mesh& mesh, const Ribs& ribs, std::size_t i, const Vec3& low, const Vec3& high) {
  const Rib& old = ribs.ribs[i];
  const Plane plane = tilted_plane(old.station, low, high, old.plane);
  try {
    // No explicit hint: u grows along plane.normal x N at the origin, as in cut(). The normal is
    // oriented like the old one, so the side of negative u is kept. (A chord hint such as
    // high - low would be compared with the origin segment alone, which on a noisy rib can be
    // nearly perpendicular to the chord.)
    return trace_rib(mesh, {plane, old.station, Vec3(0, 0, 0), old.origin_face(), ribs.reach});
  } catch (const GeometryError& error) {
    throw GeometryError(fmt::format("untangle: rib {}: {}", i, error.what()));
  }
}

// The u range between the projections of the filtered side points onto the new rib (unwrapped
// on a closed rib so that it runs from the low side to the high side).
std::pair<double, double> side_range(const Rib& rib, const Vec3& low, const Vec3& high) {
  const double a = rib.nearest_u(low);
  double b = rib.nearest_u(high);
  if (rib.closed && b < a) b += rib.length();
  return {a, b};
}

}  // namespace

std::vector<RibOverlap> overlaps(const Ribs& ribs, std::span<const double> u_low,
                                 std::span<const double> u_high) {
  if (u_low.size() != ribs.ribs.size() || u_high.size() != ribs.ribs.size())
    throw ArgumentError("u_low", fmt::format("overlaps: {} and {} u values for {} ribs",
                                             u_low.size(), u_high.size(), ribs.ribs.size()));
  check_finite(u_low, "u_low");
  check_finite(u_high, "u_high");
  const double tolerance = 1e-12 * ribs.reach;
  std::vector<RibOverlap> found;
  for (std::size_t i = 0; i < ribs.pair_count(); ++i) {
    const std::size_t k = ribs.next(i);  // round a loop, the last pair is (n - 1, 0)
    const Rib& first = ribs.ribs[i];
    const Rib& second = ribs.ribs[k];
    const Vec3 forward = second.station - first.station;
    const Plane behind = oriented(first.plane, forward);
    Plane ahead = oriented(second.plane, forward);
    ahead.normal = -ahead.normal;  // in front of plane i + 1 = behind the flipped plane
    const double depth = -std::min(
        deepest(second, std::min(u_low[k], u_high[k]), std::max(u_low[k], u_high[k]), behind),
        deepest(first, std::min(u_low[i], u_high[i]), std::max(u_low[i], u_high[i]), ahead));
    if (depth > tolerance) found.push_back({i, depth});
  }
  return found;
}

std::vector<RibOverlap> overlaps(const Ribs& ribs, double u_min, double u_max) {
  const std::vector<double> low(ribs.ribs.size(), u_min), high(ribs.ribs.size(), u_max);
  return overlaps(ribs, low, high);
}

UntangleResult untangle(const Mesh& mesh, const Ribs& ribs, const UntangleOptions& options) {
  if (!(options.width > 0) || !std::isfinite(options.width))
    throw ArgumentError("width",
                        fmt::format("untangle: width must be > 0, got {:.4g}", options.width));
  if (!(options.filter >= 0) || !std::isfinite(options.filter))
    throw ArgumentError(
        "filter",
        fmt::format("untangle: filter must be >= 0 (0: the default), got {:.4g}", options.filter));
  const std::size_t n = ribs.ribs.size();
  if (n < 2) throw ArgumentError("ribs", "untangle: needs at least 2 ribs");
  if (options.centre && options.centre->u.size() != n)
    throw ArgumentError("centre",
                        fmt::format("untangle: the centre trajectory has {} values for {} ribs",
                                    options.centre->u.size(), n));
  const Trajectory low = side_trajectory(ribs, options.centre, -options.width, options.width);
  const Trajectory high = side_trajectory(ribs, options.centre, options.width, options.width);

  UntangleResult result;
  result.before = overlaps(ribs, low.u, high.u);
  const double sigma =
      options.filter > 0 ? options.filter : default_untangle_filter * options.width;
  result.filter_passes = filter_passes(sigma, mean_spacing(ribs), n);
  const std::vector<Vec3> w_low =
      low_pass(trajectory_points(ribs, low), result.filter_passes, ribs.loop);
  const std::vector<Vec3> w_high =
      low_pass(trajectory_points(ribs, high), result.filter_passes, ribs.loop);

  result.ribs.stations = ribs.stations;
  result.ribs.reach = ribs.reach;
  result.ribs.loop = ribs.loop;
  result.ribs.ribs.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    result.ribs.ribs.push_back(recut(mesh, ribs, i, w_low[i], w_high[i]));

  std::vector<double> range_low(n), range_high(n);
  for (std::size_t i = 0; i < n; ++i)
    std::tie(range_low[i], range_high[i]) = side_range(result.ribs.ribs[i], w_low[i], w_high[i]);
  result.remaining = overlaps(result.ribs, range_low, range_high);
  return result;
}

}  // namespace fishbone::geom
