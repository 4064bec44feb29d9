// Feature detection at the scale of a band (see features.h and docs/features.md for the method
// and the measurements behind its constants).

#include "geom/features/features.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <tuple>
#include <unordered_map>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "geom/features/feature_internal.h"
#include "geom/mesh/errors.h"

namespace fishbone::geom {

namespace {

using namespace feature_detail;

constexpr double degree = M_PI / 180;

void check(const FeatureOptions& options) {
  for (const auto& [name, value] :
       {std::pair{"min_angle", options.min_angle}, std::pair{"max_angle", options.max_angle}})
    if (!(std::isfinite(value) && value >= 0 && value <= 180))
      throw ArgumentError(
          name, fmt::format("{} must be an angle in degrees in [0, 180], not {}", name, value));
  if (options.min_angle > options.max_angle)
    throw ArgumentError("max_angle", fmt::format("min_angle {} is larger than max_angle {}",
                                                 options.min_angle, options.max_angle));
  for (const auto& [name, value] :
       {std::pair{"min_length", options.min_length}, std::pair{"scale", options.scale},
        std::pair{"max_radius", options.max_radius}})
    if (!std::isfinite(value) || value < 0)
      throw ArgumentError(
          name, fmt::format("{} must be a length >= 0 (0: the default), not {}", name, value));
  if (options.region) {
    const FeatureRegion& r = *options.region;
    for (int axis = 0; axis < 3; ++axis)
      if (!(r.min[axis] < r.max[axis]))
        throw ArgumentError("region",
                            "the region is empty (its two corners must differ on every axis)");
  }
}

// ---- creases: two planes fitted around a vertex ------------------------------------------------

struct PlaneSide {
  Vec3 normal{0, 0, 0};
  double offset = 0;
  double area = 0;         // of the faces whose normal agrees with the side (the "pure" faces)
  Vec3 centroid{0, 0, 0};  // area-weighted centroid of those faces
  double residual = 0;     // area-weighted RMS distance of their centroids to the plane
  double cone = 4;         // degrees: the faces within it of the normal are the side's own
};

// The side normal from the faces of one 2-means cluster, refined on the faces within a cone of
// it (the staircase faces straddling an aliased crease have normals in between; they drop out).
// The cone narrows to 4 degrees on a flat side and stays as wide as the side's own spread of
// normals on a curved one (a hole's wall), but never reaches halfway to the other side.
// `near`, when given, keeps only the faces whose centroid is that close to a line (point,
// direction): a curved side is fitted by its tangent plane at the crease, not its mean plane.
struct Line {
  Vec3 point;
  Vec3 direction;
  double radius;
};

PlaneSide fit_side(const FaceTable& table, const std::vector<int>& cluster, Vec3 normal,
                   double other_angle, const std::optional<Line>& near = std::nullopt) {
  std::vector<int> faces;
  for (int f : cluster) {
    if (near) {
      const Vec3 d = table.centroid[f] - near->point;
      if ((d - dot(d, near->direction) * near->direction).norm() > near->radius) continue;
    }
    faces.push_back(f);
  }
  const double widest = std::min(25.0, other_angle / 4);
  // Start from the side's mode: the face normal with the most area within 4 degrees of it (the
  // cluster's mean may sit between the side and a strip of staircase faces, such as the one-row
  // chamfer an aligned sampling cuts across a crease).
  {
    // (Only on a flat side: where no normal holds 40% of the cluster, the side is curved and its
    // mean is the better start.)
    const double mode_cone = std::cos(4.0 * degree);
    double best = -1;
    double total = 0;
    Vec3 mode = normal;
    for (int f : faces) {
      total += table.area[f];
      double area = 0;
      for (int g : faces)
        if (dot(table.normal[f], table.normal[g]) >= mode_cone) area += table.area[g];
      if (area > best) {
        best = area;
        mode = table.normal[f];
      }
    }
    if (best >= 0.4 * total) normal = mode;
  }
  double cone = std::min(12.0, widest);
  for (int round = 0; round < 4; ++round) {
    const double limit = std::cos(cone * degree);
    Vec3 sum{0, 0, 0};
    std::vector<double> angles;
    for (int f : faces)
      if (dot(table.normal[f], normal) >= limit) {
        sum += table.area[f] * table.normal[f];
        angles.push_back(std::acos(std::clamp(dot(table.normal[f], normal), -1.0, 1.0)) / degree);
      }
    if (sum.norm() == 0) break;
    normal = sum.normalized();
    std::nth_element(angles.begin(),
                     angles.begin() + static_cast<std::ptrdiff_t>(angles.size() / 2), angles.end());
    cone = std::clamp(3 * angles[angles.size() / 2], 4.0, widest);
  }
  PlaneSide side;
  side.normal = normal;
  side.cone = cone;
  const double limit = std::cos(cone * degree);
  double weighted_offset = 0;
  for (int f : faces)
    if (dot(table.normal[f], normal) >= limit) {
      side.area += table.area[f];
      weighted_offset += table.area[f] * dot(normal, table.centroid[f]);
      side.centroid += table.area[f] * table.centroid[f];
    }
  if (side.area == 0) return side;
  side.offset = weighted_offset / side.area;
  side.centroid /= side.area;
  double squares = 0;
  for (int f : faces)
    if (dot(table.normal[f], normal) >= limit) {
      const double d = dot(normal, table.centroid[f]) - side.offset;
      squares += table.area[f] * d * d;
    }
  side.residual = std::sqrt(squares / side.area);
  return side;
}

struct Sides {
  std::vector<PlaneSide> side;
  std::vector<std::vector<int>> cluster;
};

// `count` sides of the faces around a vertex: the k-means split of their normals (seeded by
// farthest normals), each side refined by fit_side.
std::optional<Sides> fit_sides(const FaceTable& table, const std::vector<int>& faces, int count) {
  if (faces.size() < static_cast<std::size_t>(2 * count)) return std::nullopt;
  Vec3 mean{0, 0, 0};
  for (int f : faces) mean += table.area[f] * table.normal[f];
  if (mean.norm() == 0) return std::nullopt;
  mean.normalize();
  // Farthest-point seeds: the normal farthest from the mean, then each next the one farthest
  // from its nearest seed.
  std::vector<Vec3> centre;
  const auto nearest_seed = [&](const Vec3& n) {
    double best = -2;
    for (const Vec3& c : centre) best = std::max(best, dot(n, c));
    return best;
  };
  centre.push_back(mean);
  for (int k = 0; k < count; ++k) {
    int far = faces.front();
    for (int f : faces)
      if (nearest_seed(table.normal[f]) < nearest_seed(table.normal[far])) far = f;
    if (k == 0) centre.clear();
    centre.push_back(table.normal[far]);
  }
  std::vector<std::vector<int>> cluster(static_cast<std::size_t>(count));
  for (int iteration = 0; iteration < 10; ++iteration) {
    for (auto& c : cluster) c.clear();
    std::vector<Vec3> sum(static_cast<std::size_t>(count), Vec3(0, 0, 0));
    for (int f : faces) {
      std::size_t best = 0;
      for (std::size_t k = 1; k < centre.size(); ++k)
        if (dot(table.normal[f], centre[k]) > dot(table.normal[f], centre[best])) best = k;
      cluster[best].push_back(f);
      sum[best] += table.area[f] * table.normal[f];
    }
    bool settled = true;
    for (std::size_t k = 0; k < centre.size(); ++k) {
      if (cluster[k].empty() || sum[k].norm() == 0) return std::nullopt;
      const Vec3 next = sum[k].normalized();
      settled = settled && next == centre[k];
      centre[k] = next;
    }
    if (settled) break;
  }
  Sides sides;
  for (std::size_t k = 0; k < centre.size(); ++k) {
    double nearest_other = 180;
    for (std::size_t j = 0; j < centre.size(); ++j)
      if (j != k)
        nearest_other = std::min(
            nearest_other, std::acos(std::clamp(dot(centre[k], centre[j]), -1.0, 1.0)) / degree);
    sides.side.push_back(fit_side(table, cluster[k], centre[k], nearest_other));
    if (sides.side.back().area == 0) return std::nullopt;
  }
  sides.cluster = std::move(cluster);
  return sides;
}

double distance_to_line(const Vec3& p, const Vec3& point, const Vec3& direction) {
  const Vec3 d = p - point;
  return (d - dot(d, direction) * direction).norm();
}

// The faces of a side that are its own (within its cone), nearest to a line: how far.
double side_gap(const FaceTable& table, const PlaneSide& side, const std::vector<int>& cluster,
                const Vec3& point, const Vec3& direction) {
  const double limit = std::cos(side.cone * degree);
  double best = std::numeric_limits<double>::infinity();
  for (int f : cluster)
    if (dot(table.normal[f], side.normal) >= limit)
      best = std::min(best, distance_to_line(table.centroid[f], point, direction));
  return best;
}

// The crease between sides i and j of the band around x, if their planes meet near x (and, when
// `adjacent` is asked, both sides reach the line: two sides of three may face each other across
// a narrow face).
std::optional<Sample> pair_sample(const FaceTable& table, const Sides& sides, std::size_t i,
                                  std::size_t j, const Vec3& x, double radius,
                                  const FeatureOptions& options, bool adjacent) {
  PlaneSide a = sides.side[i];
  PlaneSide b = sides.side[j];
  const auto intersect = [&](const PlaneSide& p, const PlaneSide& q) -> std::optional<Line> {
    const Vec3 along = cross(p.normal, q.normal);
    if (along.norm() < 1e-6) return std::nullopt;
    const Vec3 direction = along.normalized();
    Eigen::Matrix3d m;
    m << p.normal[0], p.normal[1], p.normal[2], q.normal[0], q.normal[1], q.normal[2], direction[0],
        direction[1], direction[2];
    const Eigen::Vector3d rhs(p.offset, q.offset, dot(direction, x));
    const Eigen::Vector3d solved = m.colPivHouseholderQr().solve(rhs);
    const Vec3 point(solved[0], solved[1], solved[2]);
    if (!std::isfinite(point[0]) || (point - x).norm() > 0.75 * radius) return std::nullopt;
    return Line{point, direction, 0.6 * radius};
  };
  std::optional<Line> line = intersect(a, b);
  if (!line) return std::nullopt;
  // Curved sides: refit each by its faces near the line (the tangent planes at the crease).
  const double between = std::acos(std::clamp(dot(a.normal, b.normal), -1.0, 1.0)) / degree;
  if (a.residual > 1e-3 * radius || b.residual > 1e-3 * radius) {
    const PlaneSide near_a = fit_side(table, sides.cluster[i], a.normal, between, line);
    const PlaneSide near_b = fit_side(table, sides.cluster[j], b.normal, between, line);
    if (near_a.area > 0 && near_b.area > 0) {
      if (const std::optional<Line> refined = intersect(near_a, near_b)) {
        line = refined;
        a.normal = near_a.normal;
        a.offset = near_a.offset;
        a.residual = near_a.residual;
        b.normal = near_b.normal;
        b.offset = near_b.offset;
        b.residual = near_b.residual;
      }
    }
  }
  const double angle = std::acos(std::clamp(dot(a.normal, b.normal), -1.0, 1.0)) / degree;
  if (angle < options.min_angle || angle > options.max_angle) return std::nullopt;
  const Vec3 direction = line->direction;
  const Vec3 point = line->point;
  if (adjacent && (side_gap(table, a, sides.cluster[i], point, direction) > 0.35 * radius ||
                   side_gap(table, b, sides.cluster[j], point, direction) > 0.35 * radius))
    return std::nullopt;
  Sample sample;
  sample.point = point;
  sample.direction = direction;
  sample.angle = angle;
  sample.convex = dot(b.normal, a.centroid) - b.offset < 0;
  sample.residual = std::sqrt(0.5 * (a.residual * a.residual + b.residual * b.residual));
  sample.side[0] = a.centroid - point - dot(a.centroid - point, direction) * direction;
  sample.side[1] = b.centroid - point - dot(b.centroid - point, direction) * direction;
  sample.side[0].normalize();
  sample.side[1].normalize();
  sample.normal[0] = a.normal;
  sample.normal[1] = b.normal;
  sample.distance = (point - x).norm();
  return sample;
}

// The creases of the band around x: two sides meeting at a line, or, where the band holds three
// (a corner, a narrow face between two creases), each pair of them that meets.
std::vector<Sample> band_creases(const FaceTable& table, const std::vector<int>& faces,
                                 const Vec3& x, double radius, const FeatureOptions& options) {
  double total = 0;
  for (int f : faces) total += table.area[f];
  if (const auto two = fit_sides(table, faces, 2)) {
    const double a = two->side[0].area;
    const double b = two->side[1].area;
    // Both planes must be supported, and together explain most of the band (a corner, a blend
    // or a curved surface leaves much of it to neither).
    if (a >= 0.15 * total && b >= 0.15 * total && a + b >= 0.55 * total) {
      if (auto sample = pair_sample(table, *two, 0, 1, x, radius, options, false)) return {*sample};
      return {};
    }
  }
  std::vector<Sample> found;
  if (const auto three = fit_sides(table, faces, 3)) {
    double sum = 0;
    for (const PlaneSide& side : three->side) {
      if (side.area < 0.08 * total) return {};
      sum += side.area;
    }
    if (sum < 0.6 * total) return {};
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = i + 1; j < 3; ++j)
        if (auto sample = pair_sample(table, *three, i, j, x, radius, options, true))
          found.push_back(*sample);
  }
  return found;
}

std::vector<Sample> crease_samples(const Mesh& mesh, const FaceTable& table, double radius,
                                   const FeatureOptions& options) {
  // Vertices next to an edge that turns by a third of the smallest angle looked for: an aliased
  // crease of angle a turns by about a / 2 across each staircase edge.
  const double threshold = std::max(options.min_angle / 3, 8.0) * degree;
  std::vector<char> candidate(mesh.n_vertices(), 0);
  for (const auto edge : mesh.edges()) {
    if (edge.is_boundary()) continue;
    const int f = edge.h0().face().idx();
    const int g = edge.h1().face().idx();
    if (std::acos(std::clamp(dot(table.normal[f], table.normal[g]), -1.0, 1.0)) < threshold)
      continue;
    candidate[static_cast<std::size_t>(edge.v0().idx())] = 1;
    candidate[static_cast<std::size_t>(edge.v1().idx())] = 1;
  }
  FaceGatherer gather(mesh, table);
  std::vector<Sample> samples;
  for (const auto vertex : mesh.vertices()) {
    if (!candidate[static_cast<std::size_t>(vertex.idx())]) continue;
    const Vec3 x = mesh.point(vertex);
    if (!inside(options.region, x)) continue;
    // Where the band holds more than two sides (near a corner, or a narrow face between two
    // creases), a band of half the size may still see only two.
    for (const double scale : {radius, 0.5 * radius}) {
      std::vector<Sample> found =
          band_creases(table, gather.around(vertex, scale), x, scale, options);
      for (Sample& sample : found) {
        sample.vertex = vertex.idx();
        sample.kind = FeatureKind::crease;
        samples.push_back(sample);
      }
      if (!found.empty()) break;
    }
  }
  return samples;
}

}  // namespace

namespace feature_detail {

// ---- ranking and records -----------------------------------------------------------------------

double polyline_length(const std::vector<Vec3>& points, bool closed) {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  if (closed && points.size() > 2) length += (points.front() - points.back()).norm();
  return length;
}

namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

}  // namespace

Feature make_feature(const Trace& trace, const std::vector<Sample>& samples, double edge) {
  Feature feature;
  feature.kind = samples[static_cast<std::size_t>(trace.members.front())].kind;
  feature.closed = trace.closed;
  // Every third trace point (about three edge lengths apart), keeping both ends.
  for (std::size_t i = 0; i < trace.points.size(); i += 3)
    feature.points.push_back(trace.points[i]);
  if (!trace.closed && (trace.points.size() - 1) % 3 != 0)
    feature.points.push_back(trace.points.back());
  feature.length = polyline_length(feature.points, feature.closed);
  std::vector<double> angles;
  std::vector<double> radii;
  double squares = 0;
  int convex = 0;
  for (int member : trace.members) {
    const Sample& s = samples[static_cast<std::size_t>(member)];
    angles.push_back(s.angle);
    radii.push_back(s.radius);
    squares += s.residual * s.residual;
    convex += s.convex ? 1 : -1;
  }
  feature.angle = median(angles);
  feature.radius = feature.kind == FeatureKind::blend ? median(radii) : 0;
  feature.residual = std::sqrt(squares / static_cast<double>(trace.members.size()));
  feature.convex = convex >= 0;
  feature.start.point = feature.points.front();
  feature.end.point = feature.points.back();
  feature.score =
      feature.length * std::sin(0.5 * feature.angle * degree) / (1 + feature.residual / edge);
  return feature;
}

}  // namespace feature_detail

std::string feature_kind_name(FeatureKind kind) {
  return kind == FeatureKind::crease ? "crease" : "blend";
}

double mean_edge_length(const Mesh& mesh) {
  double sum = 0;
  std::size_t count = 0;
  for (const auto edge : mesh.edges()) {
    sum += (mesh.point(edge.v1()) - mesh.point(edge.v0())).norm();
    ++count;
  }
  return count ? sum / static_cast<double>(count) : 0;
}

std::vector<Feature> find_features(const Mesh& mesh, const FeatureOptions& options) {
  check(options);
  if (mesh.n_faces() == 0) throw GeometryError("features: the mesh has no faces");
  const double edge = mean_edge_length(mesh);
  const double radius = options.scale > 0 ? options.scale : 2.5 * edge;
  const double min_length = options.min_length > 0 ? options.min_length : 8 * edge;
  const FaceTable table = face_table(mesh);

  std::vector<Sample> samples = crease_samples(mesh, table, radius, options);
  if (options.blends) {
    const double max_radius = options.max_radius > 0
                                  ? options.max_radius
                                  : std::max(12 * edge, 0.1 * bounds(mesh).diagonal());
    std::vector<Sample> blends = blend_samples(mesh, table, samples, radius, max_radius, options);
    samples.insert(samples.end(), blends.begin(), blends.end());
  }
  std::vector<Trace> traces, short_traces;
  for (Trace& trace : trace_samples(samples, edge))
    (make_feature(trace, samples, edge).length >= min_length ? traces : short_traces)
        .push_back(std::move(trace));
  // Pieces of a feature cut where its angle changes or where others end on its middle (a T):
  // at least half the smallest length.
  const double min_piece = 0.5 * min_length;
  std::vector<Link> links = split_at_angle_changes(traces, samples, radius, min_piece, 15);
  // A shorter crease between two ends of those features (a short edge between two corners).
  for (Trace& trace :
       bridging_traces(traces, links, short_traces, samples, edge, radius, min_piece))
    traces.push_back(std::move(trace));
  std::vector<Feature> features =
      join_corners(traces, std::move(links), samples, edge, radius, min_piece);
  measure_room(features, traces, samples, radius);
  for (Feature& feature : features) {
    feature.spacing = edge;
    const double arc =
        feature.kind == FeatureKind::blend ? 0.5 * feature.radius * feature.angle * degree : 0;
    const double wanted = arc + (feature.kind == FeatureKind::blend ? 2 : 3) * edge;
    const double room = std::min(feature.room_left, feature.room_right);
    // At least 1.5 spacings (a grid narrower than that has no samples to speak of), but never
    // more than half the room: a rib reaching 2 w would cross the next feature.
    feature.width = std::min(std::max(1.5 * edge, std::min(wanted, 0.4 * room)), 0.5 * room);
  }
  // A feature with no room measured (all of it next to its corners: a short edge between two
  // corners) lies between the faces of the features it meets there: no wider than the
  // narrowest of those that have room measured, and, between two corners, than a quarter of
  // its length (a mitred repair fans its ribs over twice the width from each end).
  std::vector<double> measured(features.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < features.size(); ++i)
    if (std::isfinite(std::min(features[i].room_left, features[i].room_right)))
      measured[i] = features[i].width;
  for (Feature& feature : features) {
    if (std::isfinite(std::min(feature.room_left, feature.room_right))) continue;
    double width = feature.width;
    for (const FeatureEnd* end : {&feature.start, &feature.end})
      for (const int other : end->meets)
        width = std::min(width, measured[static_cast<std::size_t>(other)]);
    if (feature.start.corner && feature.end.corner) width = std::min(width, 0.25 * feature.length);
    feature.width = std::max(1.5 * edge, width);
  }
  // Rank: best first; ties keep the tracing order (deterministic).
  std::vector<std::size_t> order(features.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return features[i].score > features[j].score;
  });
  std::vector<int> rank(features.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = static_cast<int>(r);
  std::vector<Feature> ranked;
  for (std::size_t i : order) {
    Feature feature = features[i];
    for (FeatureEnd* end : {&feature.start, &feature.end}) {
      for (int& other : end->meets) other = rank[static_cast<std::size_t>(other)];
      std::sort(end->meets.begin(), end->meets.end());
    }
    ranked.push_back(std::move(feature));
  }
  mitre_corners(ranked);
  return ranked;
}

}  // namespace fishbone::geom
