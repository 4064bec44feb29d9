#include "geom/method/snap.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/number_format.h"

namespace fishbone::geom {

namespace {

void check_options(const Ribs& ribs, const SnapOptions& options) {
  if (!(options.tolerance > 0) || !std::isfinite(options.tolerance))
    throw ArgumentError("tolerance",
                        fmt::format("snap: tolerance must be > 0, got {:.4g}", options.tolerance));
  if (options.max_iterations == 0)
    throw ArgumentError("max_iterations", "snap: max_iterations must be >= 1");
  if (ribs.ribs.size() != ribs.stations.size())
    throw ArgumentError("ribs", fmt::format("snap: {} ribs for {} stations", ribs.ribs.size(),
                                            ribs.stations.size()));
  if (ribs.ribs.size() < 2)
    throw ArgumentError("ribs", "snap: needs at least 2 ribs to fit a backbone through");
}

// The distance from p to the backbone `curve`: from the point at normalised arc length t, a few
// Newton steps along the tangent to the foot of the perpendicular (clamped to the curve's ends).
// Sliding along the feature is no movement: the ribs cut at a station moved along the backbone
// are the same ribs.
double distance_to_curve(const Backbone& curve, const Vec3& p, double t) {
  double s = t * curve.length();
  for (int step = 0; step < 8; ++step) {
    const double next =
        std::clamp(s + OpenMesh::dot(p - curve.position(s), curve.tangent(s)), 0.0, curve.length());
    if (next == s) break;
    s = next;
  }
  return (p - curve.position(s)).norm();
}

// The largest distance from the stations of `next` to the previous backbone.
double movement(const Backbone& previous, const Backbone& next, const StationSpec& spec) {
  double largest = 0;
  for (const Station& station : place_stations(next, spec))
    largest = std::max(largest, distance_to_curve(previous, station.position, station.t));
  return largest;
}

// The stations where the backbone still moves more than the tolerance, and by how much.
std::vector<std::pair<std::size_t, double>> disagreeing(const Backbone& previous,
                                                        const Backbone& next,
                                                        const StationSpec& spec, double tolerance) {
  std::vector<std::pair<std::size_t, double>> moved;
  const std::vector<Station> stations = place_stations(next, spec);
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const double d = distance_to_curve(previous, stations[i].position, stations[i].t);
    if (d > tolerance) moved.emplace_back(i, d);
  }
  return moved;
}

// The crest points with their outliers replaced (a staircase tooth of an aliased edge, a rib
// near a corner whose crest took the other feature): each point is compared with the value at
// its rib of a least-squares quadratic (per coordinate, in the rib index) through its
// neighbours within kOutlierReach ribs on each side (itself left out); a point whose residual
// exceeds kOutlierScale robust standard deviations (1.4826 x the median residual), and at
// least kOutlierFloor x the reach, is pulled towards that value down to that residual (Huber).
// Returns the ribs pulled.
constexpr int kOutlierReach = 4;
constexpr double kOutlierScale = 3.5;
constexpr double kOutlierFloor = 1e-3;

Vec3 neighbours_fit(const std::vector<Vec3>& points, std::size_t i) {
  // Normal equations of p(j) = a + b (j - i) + c (j - i)^2 over the neighbours; a is the value.
  const auto n = static_cast<long>(points.size());
  const long first = std::max(0L, static_cast<long>(i) - kOutlierReach);
  const long last = std::min(n - 1, static_cast<long>(i) + kOutlierReach);
  double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  Vec3 rhs[3] = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0)};
  std::size_t used = 0;
  for (long j = first; j <= last; ++j) {
    if (j == static_cast<long>(i)) continue;
    const double x = static_cast<double>(j - static_cast<long>(i));
    const double basis[3] = {1, x, x * x};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] += basis[r] * basis[c];
      rhs[r] += basis[r] * points[static_cast<std::size_t>(j)];
    }
    ++used;
  }
  const int size = used >= 4 ? 3 : used >= 2 ? 2 : 1;  // quadratic, line or mean
  // Gaussian elimination on the leading size x size system (small and well conditioned).
  for (int k = 0; k < size; ++k)
    for (int r = k + 1; r < size; ++r) {
      const double f = m[r][k] / m[k][k];
      for (int c = k; c < size; ++c) m[r][c] -= f * m[k][c];
      rhs[r] -= f * rhs[k];
    }
  Vec3 coefficient[3] = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0)};
  for (int k = size - 1; k >= 0; --k) {
    Vec3 value = rhs[k];
    for (int c = k + 1; c < size; ++c) value -= m[k][c] * coefficient[c];
    coefficient[k] = value / m[k][k];
  }
  return coefficient[0];
}

std::vector<std::size_t> replace_outliers(std::vector<Vec3>& points, double reach) {
  std::vector<std::size_t> replaced;
  if (points.size() < 5) return replaced;
  std::vector<Vec3> fitted(points.size());
  std::vector<double> residual(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    fitted[i] = neighbours_fit(points, i);
    residual[i] = (points[i] - fitted[i]).norm();
  }
  std::vector<double> sorted = residual;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double threshold = std::max(kOutlierScale * 1.4826 * median, kOutlierFloor * reach);
  // Huber's clip: an outlier is moved towards the fit until its residual is the threshold, not
  // onto the fit. The clip is continuous in the points, so the rounds of snap settle (replacing
  // outliers outright flips them in and out from round to round near the threshold).
  for (std::size_t i = 0; i < points.size(); ++i)
    if (residual[i] > threshold) {
      replaced.push_back(i);
      points[i] = fitted[i] + (threshold / residual[i]) * (points[i] - fitted[i]);
    }
  return replaced;
}

// A crest point per rib and the backbone fitted through them. Coincident consecutive crest
// points (make_backbone would name them "through[i]") are reported as the ribs they are on.
// The crest trajectory; where a rib finds no bend after others did, the backbone has strayed
// from the feature there (between the picks, typically): the error says so, how far the
// station is from the last crest found, and where a pick on the feature would help.
Trajectory crest_of(const Ribs& ribs, const SnapOptions& options) {
  Trajectory partial;
  try {
    return crest_trajectory(ribs, options.crest, &partial);
  } catch (const GeometryError& error) {
    const std::size_t failed = partial.u.size();
    if (failed == 0 || failed >= ribs.ribs.size()) throw;
    const Vec3 last = ribs.ribs[failed - 1].position_at(partial.u[failed - 1]);
    const Station& station = ribs.stations[failed];
    throw GeometryError(fmt::format(
        "{}; the backbone strays from the feature between the picks there: station {} (t = "
        "{:.4g}, at {}) is {:.4g} from the last crest found, on rib {} at {} (the feature's "
        "line runs there); add a pick on the feature near t = {:.4g}, or use a larger reach",
        error.what(), failed, station.t, format_point(station.position),
        (station.position - last).norm(), failed - 1, format_point(last), station.t));
  }
}

// From round kDampedFrom on, each crest point is averaged with its rib's station (both lie in
// the rib's plane): the crest of an aliased edge jumps between staircase corners as the ribs
// move a little, and undamped rounds can alternate between two backbones for ever (fandisk's
// edge x = -0.4603 with reach 0.16: 4e-4 every round); halving the step settles them
// geometrically while a converging snap is at most slowed by a round or two.
constexpr std::size_t kDampedFrom = 3;

Backbone snapped_backbone(const Ribs& ribs, const SnapOptions& options, std::size_t round,
                          std::vector<std::size_t>* outliers = nullptr) {
  std::vector<Vec3> points = trajectory_points(ribs, crest_of(ribs, options));
  if (options.robust) {
    std::vector<std::size_t> replaced = replace_outliers(points, ribs.reach);
    if (outliers) *outliers = std::move(replaced);
  }
  if (round >= kDampedFrom)
    for (std::size_t i = 0; i < points.size(); ++i)
      points[i] = 0.5 * (points[i] + ribs.stations[i].position);
  double extent = 0;
  for (const Vec3& p : points) extent = std::max(extent, (p - points.front()).norm());
  for (std::size_t i = 1; i <= points.size(); ++i) {
    if (i == points.size() && !ribs.loop) break;
    const std::size_t k = i % points.size();  // round a loop: the last rib and the first too
    if ((points[k] - points[i - 1]).norm() <= 1e-12 * extent)
      throw GeometryError(fmt::format(
          "the crest points of ribs {} and {} coincide at {}: the ribs meet there; untangle "
          "them or use fewer stations",
          i - 1, k, format_point(points[k])));
  }
  BackboneOptions fit = options.fit;
  fit.closed = ribs.loop;  // a closed backbone snaps to a closed one
  return make_backbone(points, fit);
}

Ribs recut(const Mesh& mesh, const Backbone& backbone, const Ribs& previous,
           const StationSpec& spec) {
  CutOptions cut_options;
  cut_options.stations = spec;
  cut_options.reach = previous.reach;
  cut_options.seed = previous.ribs.front().origin_face();
  return cut(mesh, backbone, cut_options);
}

}  // namespace

SnapResult snap(const Mesh& mesh, const Backbone& backbone, const Ribs& ribs,
                const SnapOptions& options) {
  check_options(ribs, options);
  const StationSpec spec =
      options.stations ? *options.stations : StationSpec::by_count(ribs.stations.size());
  const double tolerance = options.tolerance * ribs.reach;
  SnapResult result{backbone, std::nullopt, 0, 0, false, {}, {}, {}};
  std::optional<Ribs> recut_ribs;  // the ribs of result.backbone once it has moved
  for (std::size_t round = 1; round <= options.max_iterations; ++round) {
    const Ribs& current = recut_ribs ? *recut_ribs : ribs;
    try {
      Backbone next = snapped_backbone(current, options, round, &result.outliers);
      result.movement = movement(result.backbone, next, spec);
      result.movements.push_back(result.movement);
      result.disagreeing = disagreeing(result.backbone, next, spec, tolerance);
      result.backbone = std::move(next);
      result.iterations = round;
      result.converged = result.movement <= tolerance;
      if (result.converged || round == options.max_iterations) break;
      recut_ribs = recut(mesh, result.backbone, current, spec);
    } catch (const GeometryError& error) {
      throw GeometryError(fmt::format("snap (round {}): {}", round, error.what()));
    }
  }
  if (options.cut_snapped) {
    const Ribs& last = recut_ribs ? *recut_ribs : ribs;
    result.ribs = recut(mesh, result.backbone, last, spec);
  }
  return result;
}

namespace {

std::string index_ranges(const std::vector<std::size_t>& indices) {
  std::string list;
  for (std::size_t k = 0; k < indices.size();) {
    std::size_t end = k;
    while (end + 1 < indices.size() && indices[end + 1] == indices[end] + 1) ++end;
    if (!list.empty()) list += ", ";
    list +=
        end == k ? fmt::format("{}", indices[k]) : fmt::format("{}-{}", indices[k], indices[end]);
    k = end + 1;
  }
  return list;
}

}  // namespace

std::string snap_warning(const SnapResult& result) {
  std::string text =
      fmt::format("snap did not converge in {} rounds (the backbone still moved {:.3g})",
                  result.iterations, result.movement);
  if (!result.disagreeing.empty()) {
    std::vector<std::size_t> stations;
    std::size_t worst = 0;
    for (std::size_t k = 0; k < result.disagreeing.size(); ++k) {
      stations.push_back(result.disagreeing[k].first);
      if (result.disagreeing[k].second > result.disagreeing[worst].second) worst = k;
    }
    text += fmt::format(
        ": the crest points of ribs {} disagree with the last backbone by up to "
        "{:.3g} (rib {})",
        index_ranges(stations), result.disagreeing[worst].second, result.disagreeing[worst].first);
  }
  if (!result.outliers.empty())
    text += fmt::format(
        "; the crest points of ribs {} were outliers (replaced by their "
        "neighbours' fit)",
        index_ranges(result.outliers));
  return text + "; the last backbone is used";
}

std::string snap_remark(const SnapResult& result) {
  std::string moved;
  for (const double movement : result.movements)
    moved += fmt::format("{}{:.3g}", moved.empty() ? "" : ", ", movement);
  std::string text = fmt::format("snap converged in {} round{} (the backbone moved {})",
                                 result.iterations, result.iterations == 1 ? "" : "s", moved);
  if (!result.outliers.empty())
    text += fmt::format(
        "; the crest points of ribs {} were outliers (replaced by their "
        "neighbours' fit)",
        index_ranges(result.outliers));
  return text;
}

}  // namespace fishbone::geom
