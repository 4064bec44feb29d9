#include "geom/method/plane_cut.h"

#include <cmath>
#include <stdexcept>

#include "geom/mesh/errors.h"

namespace fishbone::geom {

namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

Plane make_plane(const Vec3& point, const Vec3& normal) {
  const double length = normal.norm();
  if (!finite(point) || !finite(normal) || !(length > 0))
    throw ArgumentError("normal", "plane: needs a finite point and a non-zero finite normal");
  return Plane{point, normal / length};
}

bool is_crossed(const Mesh& mesh, const Plane& plane, EdgeHandle edge) {
  const HalfedgeHandle h = mesh.halfedge_handle(edge, 0);
  return plane.positive(mesh.point(mesh.from_vertex_handle(h))) !=
         plane.positive(mesh.point(mesh.to_vertex_handle(h)));
}

bool is_crossed(const Mesh& mesh, const Plane& plane, FaceHandle face) {
  const auto corners = face_corners(mesh, face);
  const bool first = plane.positive(mesh.point(corners[0]));
  return plane.positive(mesh.point(corners[1])) != first ||
         plane.positive(mesh.point(corners[2])) != first;
}

SurfacePoint edge_crossing(const Mesh& mesh, const Plane& plane, EdgeHandle edge) {
  const HalfedgeHandle h = mesh.halfedge_handle(edge, 0);
  const double from = plane.signed_distance(mesh.point(mesh.from_vertex_handle(h)));
  const double to = plane.signed_distance(mesh.point(mesh.to_vertex_handle(h)));
  // The signs differ, so from - to is non-zero and t lies in [0, 1]; t = 0 or 1 exactly when
  // the positive end has distance 0. A t within 1e-12 of an end is that end: a vertex off the
  // plane by rounding only (a plane meant to pass through it) then gives the vertex itself, and
  // the crossings around it coincide exactly instead of forming segments of length 1e-17.
  const double t = from / (from - to);
  constexpr double kSnap = 1e-12;
  return SurfacePoint::on_edge(edge, t < kSnap ? 0.0 : t > 1 - kSnap ? 1.0 : t);
}

std::optional<FaceCrossing> face_crossing(const Mesh& mesh, const Plane& plane, FaceHandle face) {
  FaceCrossing crossing;
  int found = 0;
  HalfedgeHandle h = mesh.halfedge_handle(face);
  for (int side = 0; side < 3; ++side, h = mesh.next_halfedge_handle(h)) {
    const EdgeHandle edge = mesh.edge_handle(h);
    if (!is_crossed(mesh, plane, edge)) continue;
    // Under the sign rule a crossed triangle has exactly two crossed edges; a third cannot occur
    // (three sign changes around a cycle of three is impossible).
    const auto slot = static_cast<std::size_t>(found++);
    crossing.halfedges[slot] = h;
    crossing.points[slot] = edge_crossing(mesh, plane, edge);
    crossing.positions[slot] = position(mesh, crossing.points[slot]);
  }
  if (found != 2) return std::nullopt;
  return crossing;
}

Vec3 nearest_on_segment(const Vec3& first, const Vec3& second, const Vec3& p) {
  // Computed from the lexicographically smaller end, so that [a, b] and [b, a] give the same
  // point to the last bit: the tracer compares distances found walking in either direction.
  const bool swap = second[0] < first[0] ||
                    (second[0] == first[0] &&
                     (second[1] < first[1] || (second[1] == first[1] && second[2] < first[2])));
  const Vec3& a = swap ? second : first;
  const Vec3& b = swap ? first : second;
  const Vec3 d = b - a;
  const double length2 = d.sqrnorm();
  if (length2 == 0) return a;
  const double lambda = OpenMesh::dot(p - a, d) / length2;
  if (lambda <= 0) return a;
  if (lambda >= 1) return b;
  return a + lambda * d;
}

}  // namespace fishbone::geom
