#include "geom/metrics/compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geom/mesh/errors.h"
#include "geom/metrics/metrics.h"
#include "geom/metrics/metrics_detail.h"

namespace fishbone::geom {

using namespace metrics_detail;

namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

void check_options(const CompareOptions& options) {
  const auto finite_non_negative = [](double value) { return std::isfinite(value) && value >= 0; };
  if (!finite_non_negative(options.sharp_angle_degrees) || options.sharp_angle_degrees > 180)
    throw ArgumentError("sharp_angle",
                        fmt::format("compare: sharp_angle must be in [0, 180] degrees, got {:.6g}",
                                    options.sharp_angle_degrees));
  if (!finite_non_negative(options.band_width))
    throw ArgumentError("band",
                        fmt::format("compare: band_width must be > 0 (0: the default), got {:.6g}",
                                    options.band_width));
  if (!finite_non_negative(options.angle_threshold_degrees))
    throw ArgumentError("angle_threshold",
                        fmt::format("compare: angle_threshold must be >= 0 degrees, got {:.6g}",
                                    options.angle_threshold_degrees));
  if (!finite_non_negative(options.near_distance))
    throw ArgumentError(
        "near_distance",
        fmt::format("compare: near_distance must be > 0 (0: half the band width), got {:.6g}",
                    options.near_distance));
  if (options.near.size() == 1)
    throw ArgumentError("near", "compare: near needs at least 2 points (a polyline), got 1");
  for (const Vec3& p : options.near)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw ArgumentError("near", "compare: the points of near must be finite");
  if (options.face_subdivision < 1 || options.face_subdivision > 16)
    throw ArgumentError("face_subdivision",
                        fmt::format("compare: face_subdivision must be in [1, 16], got {}",
                                    options.face_subdivision));
}

std::vector<FaceHandle> all_faces(const Mesh& mesh) {
  std::vector<FaceHandle> faces;
  faces.reserve(mesh.n_faces());
  for (FaceHandle face : mesh.faces()) faces.push_back(face);
  return faces;
}

Vec3 centroid(const std::array<Vec3, 3>& p) {
  return (p[0] + p[1] + p[2]) / 3.0;
}

// Whether p lies within `distance` of the polyline and not beyond either end. A closed polyline
// (its last point the first: a rim) has no ends.
bool near_polyline(const std::vector<Vec3>& line, const Vec3& p, double distance) {
  const Vec3& last = line.back();
  if (line.front() != last) {
    if (OpenMesh::dot(p - line.front(), line[1] - line.front()) < 0) return false;
    if (OpenMesh::dot(p - last, last - line[line.size() - 2]) > 0) return false;
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < line.size(); ++k)
    best = std::min(best, squared_segment_distance(p, line[k], line[k + 1]));
  return best <= distance * distance;
}

// The reference's sharp edges, as zero-area triangles (a, b, b) for the tree.
std::vector<Triangle> sharp_edges(const Mesh& reference, const CompareOptions& options,
                                  double near_distance) {
  const double threshold = options.sharp_angle_degrees / degrees_per_radian;
  std::vector<Triangle> edges;
  for (EdgeHandle edge : reference.edges()) {
    if (reference.is_boundary(edge)) continue;
    if (!(std::abs(normal_jump(reference, edge)) >= threshold)) continue;
    const HalfedgeHandle h = reference.halfedge_handle(edge, 0);
    const Vec3 a = reference.point(reference.from_vertex_handle(h));
    const Vec3 b = reference.point(reference.to_vertex_handle(h));
    if (!options.near.empty() && !(near_polyline(options.near, a, near_distance) &&
                                   near_polyline(options.near, b, near_distance)))
      continue;
    edges.push_back({a, b, b});
  }
  return edges;
}

// The faces of `mesh` whose centroid lies within `width` of an edge of the tree.
std::vector<FaceHandle> band_faces(const Mesh& mesh, const TriangleTree& edges, double width) {
  std::vector<FaceHandle> faces;
  if (edges.empty()) return faces;
  std::size_t hint = 0;
  for (FaceHandle face : mesh.faces()) {
    const auto nearest = edges.nearest(centroid(corners(mesh, face)), hint);
    hint = nearest.triangle;
    if (nearest.squared_distance <= width * width) faces.push_back(face);
  }
  return faces;
}

AngleError angle_error(const Mesh& mesh, const std::vector<FaceHandle>& faces,
                       const TriangleTree& reference, double tie, double threshold_degrees) {
  AngleError result;
  double weighted = 0, weighted_squares = 0;
  std::size_t within = 0;
  std::size_t hint = 0;
  for (FaceHandle face : faces) {
    const auto p = corners(mesh, face);
    const Vec3 normal = unit_normal(p);
    if (is_zero(normal)) continue;
    const Vec3 c = centroid(p);
    const auto nearest = reference.nearest(c, hint);
    hint = nearest.triangle;
    // Where several reference triangles are (to rounding) equally near, a point on a sharp
    // reference edge: the one whose normal the face agrees with best (ties: the lower index).
    const double radius = std::sqrt(nearest.squared_distance) + tie;
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_source = 0;
    reference.for_each_within(c, radius * radius, [&](std::size_t i, double) {
      const Triangle& t = reference.triangle(i);
      const Vec3 m = unit_normal({t.a, t.b, t.c});
      if (is_zero(m)) return;
      const double angle = angle_between(normal, m);
      const std::size_t source = reference.source(i);
      if (angle < best || (angle == best && source < best_source)) {
        best = angle;
        best_source = source;
      }
    });
    if (!std::isfinite(best)) continue;  // only degenerate reference triangles nearby
    const double degrees = best * degrees_per_radian;
    const double area = 0.5 * OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
    ++result.faces;
    result.area += area;
    weighted += area * degrees;
    weighted_squares += area * degrees * degrees;
    result.max = std::max(result.max, degrees);
    if (degrees <= threshold_degrees) ++within;
  }
  if (result.faces > 0) {
    if (result.area > 0) {
      result.mean = weighted / result.area;
      result.rms = std::sqrt(weighted_squares / result.area);
    }
    result.within_fraction = static_cast<double>(within) / static_cast<double>(result.faces);
  }
  return result;
}

// Samples of `faces` of `from` (their vertices once each, and k^2 points per face) measured
// against the tree of the other mesh.
SideDistance side_distance(const Mesh& from, const std::vector<FaceHandle>& faces,
                           const TriangleTree& to, int subdivision) {
  SideDistance result;
  if (faces.empty() || to.empty()) return result;
  std::size_t hint = 0;
  const auto distance = [&](const Vec3& p) {
    const auto nearest = to.nearest(p, hint);
    hint = nearest.triangle;
    return std::sqrt(nearest.squared_distance);
  };
  std::vector<char> seen(from.n_vertices(), 0);
  std::vector<int> vertices;
  for (FaceHandle face : faces)
    for (VertexHandle v : from.fv_range(face))
      if (!seen[static_cast<std::size_t>(v.idx())]) {
        seen[static_cast<std::size_t>(v.idx())] = 1;
        vertices.push_back(v.idx());
      }
  std::sort(vertices.begin(), vertices.end());
  double vertex_sum = 0, vertex_squares = 0;
  for (const int v : vertices) {
    const double d = distance(from.point(VertexHandle(v)));
    vertex_sum += d;
    vertex_squares += d * d;
    result.max = std::max(result.max, d);
  }
  // The centroids of the regular k-subdivision (the pattern of hausdorff_one_sided).
  std::vector<std::array<double, 2>> pattern;
  const double scale = 1.0 / (3.0 * subdivision);
  for (int i = 0; i < subdivision; ++i)
    for (int j = 0; i + j < subdivision; ++j) {
      pattern.push_back({(3 * i + 1) * scale, (3 * j + 1) * scale});
      if (i + j < subdivision - 1) pattern.push_back({(3 * i + 2) * scale, (3 * j + 2) * scale});
    }
  double weighted = 0, weighted_squares = 0, total_area = 0;
  for (FaceHandle face : faces) {
    const auto p = corners(from, face);
    const Vec3 ab = p[1] - p[0], ac = p[2] - p[0];
    double sum = 0, squares = 0;
    for (const auto& [u, v] : pattern) {
      const double d = distance(p[0] + u * ab + v * ac);
      sum += d;
      squares += d * d;
      result.max = std::max(result.max, d);
    }
    const double area = 0.5 * OpenMesh::cross(ab, ac).norm();
    const auto n = static_cast<double>(pattern.size());
    weighted += area * sum / n;
    weighted_squares += area * squares / n;
    total_area += area;
  }
  result.samples = vertices.size() + pattern.size() * faces.size();
  if (total_area > 0) {
    result.mean = weighted / total_area;
    result.rms = std::sqrt(weighted_squares / total_area);
  } else {
    const auto n = static_cast<double>(vertices.size());
    result.mean = vertex_sum / n;
    result.rms = std::sqrt(vertex_squares / n);
  }
  return result;
}

DistanceError distance_error(SideDistance to, SideDistance from, double diagonal) {
  DistanceError result;
  result.to_reference = to;
  result.from_reference = from;
  result.mean = 0.5 * (to.mean + from.mean);
  result.rms = std::sqrt(0.5 * (to.rms * to.rms + from.rms * from.rms));
  result.max = std::max(to.max, from.max);
  if (diagonal > 0) {
    result.relative_mean = result.mean / diagonal;
    result.relative_rms = result.rms / diagonal;
    result.relative_max = result.max / diagonal;
  }
  return result;
}

RegionComparison region(const Mesh& mesh, const std::vector<FaceHandle>& mesh_faces,
                        const TriangleTree& mesh_tree, const Mesh& reference,
                        const std::vector<FaceHandle>& reference_faces,
                        const TriangleTree& reference_tree, const CompareOptions& options,
                        double diagonal) {
  RegionComparison result;
  result.faces = mesh_faces.size();
  result.reference_faces = reference_faces.size();
  result.angle = angle_error(mesh, mesh_faces, reference_tree, 1e-9 * diagonal,
                             options.angle_threshold_degrees);
  result.distance = distance_error(
      side_distance(mesh, mesh_faces, reference_tree, options.face_subdivision),
      side_distance(reference, reference_faces, mesh_tree, options.face_subdivision), diagonal);
  return result;
}

}  // namespace

Comparison compare(const Mesh& mesh, const Mesh& reference, const CompareOptions& options) {
  check_options(options);
  const TriangleTree reference_tree = triangle_tree(reference);
  if (reference_tree.empty())
    throw GeometryError("compare: the reference mesh has no faces; nothing to compare against");
  const TriangleTree mesh_tree = triangle_tree(mesh);
  if (mesh_tree.empty()) throw GeometryError("compare: the mesh has no faces; nothing to measure");

  Comparison result;
  result.diagonal = bounds(reference).diagonal();
  result.band_width =
      options.band_width > 0 ? options.band_width : default_band_width * result.diagonal;
  result.angle_threshold_degrees = options.angle_threshold_degrees;
  const double near_distance =
      options.near_distance > 0 ? options.near_distance : 0.5 * result.band_width;
  const TriangleTree edges(sharp_edges(reference, options, near_distance));
  result.sharp_edges = edges.size();

  result.whole = region(mesh, all_faces(mesh), mesh_tree, reference, all_faces(reference),
                        reference_tree, options, result.diagonal);
  result.band = region(mesh, band_faces(mesh, edges, result.band_width), mesh_tree, reference,
                       band_faces(reference, edges, result.band_width), reference_tree, options,
                       result.diagonal);
  return result;
}

}  // namespace fishbone::geom
