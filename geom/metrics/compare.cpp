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
  if (!finite_non_negative(options.smooth_angle_degrees) || options.smooth_angle_degrees >= 180)
    throw ArgumentError("smooth_angle",
                        fmt::format("compare: smooth_angle must be in [0, 180) degrees, got {:.6g}",
                                    options.smooth_angle_degrees));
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

// The smooth reference normals: per reference face (in face order, as triangle_tree lists
// them), the normals of its canonical corners. A corner's normal is the angle-weighted mean of
// the unit normals of the faces around its vertex reached from this face without crossing an
// edge whose faces' normals differ by more than `smooth_angle` (radians) or a boundary.
std::vector<std::array<Vec3, 3>> corner_normals(const Mesh& reference, double smooth_angle) {
  std::vector<Vec3> normal(reference.n_faces(), Vec3(0, 0, 0));
  for (FaceHandle face : reference.faces())
    normal[static_cast<std::size_t>(face.idx())] = unit_normal(corners(reference, face));
  const auto normal_of = [&](HalfedgeHandle h) {
    return normal[static_cast<std::size_t>(reference.face_handle(h).idx())];
  };
  // The angle at h's from-vertex in h's face, between its two edges there.
  const auto corner_angle = [&](HalfedgeHandle h) {
    const Vec3 v = reference.point(reference.from_vertex_handle(h));
    const Vec3 a = reference.point(reference.to_vertex_handle(h)) - v;
    const Vec3 b =
        reference.point(reference.from_vertex_handle(reference.prev_halfedge_handle(h))) - v;
    return std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b));
  };
  // Whether the edge of h may be crossed: an interior edge whose faces turn by at most the angle.
  const auto smooth_across = [&](HalfedgeHandle h) {
    const HalfedgeHandle o = reference.opposite_halfedge_handle(h);
    if (reference.is_boundary(h) || reference.is_boundary(o)) return false;
    const Vec3 a = normal_of(h), b = normal_of(o);
    if (is_zero(a) || is_zero(b)) return false;
    return angle_between(a, b) <= smooth_angle;
  };
  std::vector<std::array<Vec3, 3>> result;
  result.reserve(reference.n_faces());
  for (FaceHandle face : reference.faces()) {
    const MeshFace f = mesh_face(reference, face);
    std::array<Vec3, 3> at{};
    for (std::size_t k = 0; k < 3; ++k) {
      const HalfedgeHandle start = f.halfedges[k];  // leaves corner k's vertex
      Vec3 sum = corner_angle(start) * normal_of(start);
      // One way round: across the edge of h into the face where next(opposite(h)) leaves v.
      bool closed = false;
      for (HalfedgeHandle h = start; smooth_across(h);) {
        h = reference.next_halfedge_handle(reference.opposite_halfedge_handle(h));
        if (h == start) {
          closed = true;
          break;
        }
        sum += corner_angle(h) * normal_of(h);
      }
      // The other way: across the edge of prev(h), into the face where opposite(prev(h)) leaves v.
      if (!closed) {
        for (HalfedgeHandle h = start;;) {
          const HalfedgeHandle in = reference.prev_halfedge_handle(h);
          if (!smooth_across(in)) break;
          h = reference.opposite_halfedge_handle(in);
          if (h == start) break;
          sum += corner_angle(h) * normal_of(h);
        }
      }
      const double length = sum.norm();
      at[k] = length > 0 ? Vec3(sum / length) : normal_of(start);
    }
    result.push_back(at);
  }
  return result;
}

// The barycentric weights of the point of triangle t nearest p (Ericson, "Real-Time Collision
// Detection" 5.1.5, the regions of squared_triangle_distance).
Vec3 closest_weights(const Vec3& p, const Triangle& t) {
  const Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vec3 bp = p - t.b;
  const double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Vec3 cp = p - t.c;
  const double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denominator = 1 / (va + vb + vc);
  const double v = vb * denominator, w = vc * denominator;
  return {1 - v - w, v, w};
}

// The reference's normal on triangle i of the tree at the point nearest c: the triangle's (no
// corner normals) or its corners' interpolated there.
Vec3 reference_normal(const TriangleTree& reference,
                      const std::vector<std::array<Vec3, 3>>* corner_normals, std::size_t i,
                      const Vec3& c) {
  const Triangle& t = reference.triangle(i);
  const Vec3 flat = unit_normal({t.a, t.b, t.c});
  if (corner_normals == nullptr || is_zero(flat)) return flat;
  const auto& n = (*corner_normals)[reference.source(i)];
  const Vec3 w = closest_weights(c, t);
  const Vec3 m = w[0] * n[0] + w[1] * n[1] + w[2] * n[2];
  const double length = m.norm();
  return length > 0 ? Vec3(m / length) : flat;
}

AngleError angle_error(const Mesh& mesh, const std::vector<FaceHandle>& faces,
                       const TriangleTree& reference,
                       const std::vector<std::array<Vec3, 3>>* corner_normals, double tie,
                       double threshold_degrees) {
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
      const Vec3 m = reference_normal(reference, corner_normals, i, c);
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
                        const TriangleTree& reference_tree,
                        const std::vector<std::array<Vec3, 3>>* corner_normals,
                        const CompareOptions& options, double diagonal) {
  RegionComparison result;
  result.faces = mesh_faces.size();
  result.reference_faces = reference_faces.size();
  result.angle = angle_error(mesh, mesh_faces, reference_tree, corner_normals, 1e-9 * diagonal,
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

  result.reference_normals = options.reference_normals;
  std::vector<std::array<Vec3, 3>> smooth;
  if (options.reference_normals == CompareOptions::ReferenceNormals::smooth) {
    result.smooth_angle_degrees = options.smooth_angle_degrees;
    smooth = corner_normals(reference, options.smooth_angle_degrees / degrees_per_radian);
  }
  const auto* normals =
      options.reference_normals == CompareOptions::ReferenceNormals::smooth ? &smooth : nullptr;

  result.whole = region(mesh, all_faces(mesh), mesh_tree, reference, all_faces(reference),
                        reference_tree, normals, options, result.diagonal);
  result.band = region(mesh, band_faces(mesh, edges, result.band_width), mesh_tree, reference,
                       band_faces(reference, edges, result.band_width), reference_tree, normals,
                       options, result.diagonal);
  return result;
}

const char* reference_normals_name(CompareOptions::ReferenceNormals normals) {
  return normals == CompareOptions::ReferenceNormals::smooth ? "smooth" : "faces";
}

std::optional<CompareOptions::ReferenceNormals> reference_normals_named(std::string_view name) {
  if (name == "faces") return CompareOptions::ReferenceNormals::faces;
  if (name == "smooth") return CompareOptions::ReferenceNormals::smooth;
  return std::nullopt;
}

}  // namespace fishbone::geom
