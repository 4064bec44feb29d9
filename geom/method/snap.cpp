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
  if (options.max_iterations == 0) throw ArgumentError("max_iterations", "snap: max_iterations must be >= 1");
  if (ribs.ribs.size() != ribs.stations.size())
    throw ArgumentError("ribs",
        fmt::format("snap: {} ribs for {} stations", ribs.ribs.size(), ribs.stations.size()));
  if (ribs.ribs.size() < 2)
    throw ArgumentError("ribs", "snap: needs at least 2 ribs to fit a backbone through");
}

// The largest distance between the two backbones at the stations of `next`, both evaluated at
// the same normalised arc length (the backbones may differ in length).
double movement(const Backbone& previous, const Backbone& next, const StationSpec& spec) {
  double largest = 0;
  for (const Station& station : place_stations(next, spec))
    largest = std::max(
        largest, (station.position - previous.position(station.t * previous.length())).norm());
  return largest;
}

// A crest point per rib and the backbone fitted through them. Coincident consecutive crest
// points (make_backbone would name them "through[i]") are reported as the ribs they are on.
Backbone snapped_backbone(const Ribs& ribs, const SnapOptions& options) {
  const std::vector<Vec3> points = trajectory_points(ribs, crest_trajectory(ribs, options.crest));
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
  SnapResult result{backbone, std::nullopt, 0, 0, false};
  std::optional<Ribs> recut_ribs;  // the ribs of result.backbone once it has moved
  for (std::size_t round = 1; round <= options.max_iterations; ++round) {
    const Ribs& current = recut_ribs ? *recut_ribs : ribs;
    try {
      Backbone next = snapped_backbone(current, options);
      result.movement = movement(result.backbone, next, spec);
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

}  // namespace fishbone::geom
