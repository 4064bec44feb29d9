#include "geom/stitch/surface_path.h"

#include <algorithm>
#include <limits>
#include <optional>

namespace fishbone::geom {

namespace {

using Kind = SurfacePoint::Kind;

std::vector<FaceHandle> faces_holding(const Mesh& mesh, const SurfacePoint& point) {
  std::vector<FaceHandle> faces;
  if (point.kind == Kind::face) faces.push_back(point.face);
  if (point.kind == Kind::vertex)
    for (const FaceHandle f : mesh.vf_range(point.vertex)) faces.push_back(f);
  if (point.kind == Kind::edge)
    for (int side = 0; side < 2; ++side) {
      const FaceHandle f = mesh.face_handle(mesh.halfedge_handle(point.edge, side));
      if (f.is_valid()) faces.push_back(f);
    }
  std::sort(faces.begin(), faces.end());
  return faces;
}

Vec3 normal_sum(const Mesh& mesh, const std::vector<FaceHandle>& faces) {
  Vec3 sum(0, 0, 0);
  for (const FaceHandle f : faces) sum += face_normal(mesh, f);
  return sum;
}

// Whether the crossing of halfedge h's edge is the start point itself (its own edge, or an edge
// through its vertex: the plane passes through the start point).
bool at_start(const Mesh& mesh, const SurfacePoint& from, HalfedgeHandle h) {
  if (from.kind == Kind::edge) return mesh.edge_handle(h) == from.edge;
  if (from.kind == Kind::vertex)
    return mesh.from_vertex_handle(h) == from.vertex || mesh.to_vertex_handle(h) == from.vertex;
  return false;
}

// The crossed halfedge of a face holding the start point that leads most directly towards the
// end (largest cosine between (crossing - start) and the direction; ties: the lower face index).
std::optional<HalfedgeHandle> first_exit(const Mesh& mesh, const Plane& plane,
                                         const SurfacePoint& from, const Vec3& from_position,
                                         const std::vector<FaceHandle>& start,
                                         const Vec3& direction) {
  std::optional<HalfedgeHandle> best;
  double best_score = -std::numeric_limits<double>::infinity();
  for (const FaceHandle f : start) {
    const auto crossing = face_crossing(mesh, plane, f);
    if (!crossing) continue;
    for (int k = 0; k < 2; ++k) {
      const HalfedgeHandle h = crossing->halfedges[static_cast<std::size_t>(k)];
      if (at_start(mesh, from, h)) continue;
      const Vec3 v = crossing->positions[static_cast<std::size_t>(k)] - from_position;
      const double along = OpenMesh::dot(v, direction);
      const double length = v.norm();
      if (!(along > 0) || length == 0) continue;
      if (along / length > best_score) {
        best_score = along / length;
        best = h;
      }
    }
  }
  return best;
}

double longest_edge(const Mesh& mesh, const std::vector<FaceHandle>& faces) {
  double longest = 0;
  for (const FaceHandle f : faces)
    for (const HalfedgeHandle h : mesh.fh_range(f))
      longest = std::max(longest, mesh.calc_edge_length(h));
  return longest;
}

}  // namespace

PlanePath trace_plane_path(const Mesh& mesh, const SurfacePoint& from, const Vec3& from_position,
                           const SurfacePoint& to, const Vec3& to_position) {
  PlanePath path;
  path.stopped_at = from_position;
  const std::vector<FaceHandle> start = faces_holding(mesh, from);
  const std::vector<FaceHandle> end = faces_holding(mesh, to);
  for (const FaceHandle f : start)
    if (std::binary_search(end.begin(), end.end(), f)) {
      path.reached = true;
      return path;
    }
  const Vec3 direction = to_position - from_position;
  const Vec3 normal = OpenMesh::cross(direction, normal_sum(mesh, start) + normal_sum(mesh, end));
  if (!(normal.sqrnorm() > 0)) return path;
  path.plane = Plane{from_position, normal / normal.norm()};
  const auto exit = first_exit(mesh, path.plane, from, from_position, start, direction);
  if (!exit) return path;

  const double limit = 8 * direction.norm() + 8 * longest_edge(mesh, start);
  double walked = 0;
  Vec3 last = from_position;
  HalfedgeHandle h = *exit;
  for (;;) {
    const SurfacePoint crossing = edge_crossing(mesh, path.plane, mesh.edge_handle(h));
    const Vec3 p = position(mesh, crossing);
    path.crossings.push_back(crossing);
    walked += (p - last).norm();
    last = p;
    path.stopped_at = p;
    const HalfedgeHandle across = mesh.opposite_halfedge_handle(h);
    const FaceHandle next = mesh.face_handle(across);
    if (!next.is_valid() || walked > limit) return path;
    if (std::binary_search(end.begin(), end.end(), next)) {
      path.reached = true;
      return path;
    }
    // Entering through across = (a -> b) with third corner c: leave by b -> c when b and c lie
    // on different sides, else by c -> a (the sign rule makes exactly one of them crossed).
    const HalfedgeHandle bc = mesh.next_halfedge_handle(across);
    const HalfedgeHandle ca = mesh.next_halfedge_handle(bc);
    const bool b_positive = path.plane.positive(mesh.point(mesh.to_vertex_handle(across)));
    const bool c_positive = path.plane.positive(mesh.point(mesh.to_vertex_handle(bc)));
    h = b_positive != c_positive ? bc : ca;
  }
}

}  // namespace fishbone::geom
