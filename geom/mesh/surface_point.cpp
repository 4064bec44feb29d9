#include "geom/mesh/surface_point.h"

#include <cmath>
#include <stdexcept>

#include "geom/mesh/errors.h"

namespace fishbone::geom {

SurfacePoint SurfacePoint::at_vertex(VertexHandle vertex) {
  SurfacePoint point;
  point.kind = Kind::vertex;
  point.vertex = vertex;
  return point;
}

SurfacePoint SurfacePoint::on_edge(EdgeHandle edge, double t) {
  SurfacePoint point;
  point.kind = Kind::edge;
  point.edge = edge;
  point.t = t;
  return point;
}

SurfacePoint SurfacePoint::in_face(FaceHandle face, const Vec3& barycentric) {
  SurfacePoint point;
  point.kind = Kind::face;
  point.face = face;
  point.barycentric = barycentric;
  return point;
}

std::array<VertexHandle, 3> face_corners(const Mesh& mesh, FaceHandle face) {
  const HalfedgeHandle h0 = mesh.halfedge_handle(face);
  const HalfedgeHandle h1 = mesh.next_halfedge_handle(h0);
  const HalfedgeHandle h2 = mesh.next_halfedge_handle(h1);
  return {mesh.to_vertex_handle(h0), mesh.to_vertex_handle(h1), mesh.to_vertex_handle(h2)};
}

Vec3 position(const Mesh& mesh, const SurfacePoint& point) {
  switch (point.kind) {
    case SurfacePoint::Kind::vertex:
      return mesh.point(point.vertex);
    case SurfacePoint::Kind::edge: {
      const HalfedgeHandle h = mesh.halfedge_handle(point.edge, 0);
      // (1 - t) a + t b rather than a + t (b - a): t = 0 and t = 1 give the end vertices exactly.
      return (1.0 - point.t) * mesh.point(mesh.from_vertex_handle(h)) +
             point.t * mesh.point(mesh.to_vertex_handle(h));
    }
    case SurfacePoint::Kind::face: {
      const auto corners = face_corners(mesh, point.face);
      return point.barycentric[0] * mesh.point(corners[0]) +
             point.barycentric[1] * mesh.point(corners[1]) +
             point.barycentric[2] * mesh.point(corners[2]);
    }
  }
  return Vec3(0, 0, 0);
}

bool is_valid(const Mesh& mesh, const SurfacePoint& point) {
  switch (point.kind) {
    case SurfacePoint::Kind::vertex:
      return point.vertex.is_valid() && point.vertex.idx() < static_cast<int>(mesh.n_vertices()) &&
             !mesh.status(point.vertex).deleted();
    case SurfacePoint::Kind::edge:
      return point.edge.is_valid() && point.edge.idx() < static_cast<int>(mesh.n_edges()) &&
             !mesh.status(point.edge).deleted() && point.t >= 0 && point.t <= 1;
    case SurfacePoint::Kind::face: {
      if (!point.face.is_valid() || point.face.idx() >= static_cast<int>(mesh.n_faces()) ||
          mesh.status(point.face).deleted())
        return false;
      const Vec3& b = point.barycentric;
      const double tolerance = 1e-12;
      return b[0] >= -tolerance && b[1] >= -tolerance && b[2] >= -tolerance &&
             std::abs(b[0] + b[1] + b[2] - 1.0) <= 1e-9;
    }
  }
  return false;
}

namespace {

int corner_index(const std::array<VertexHandle, 3>& corners, VertexHandle vertex) {
  for (int i = 0; i < 3; ++i)
    if (corners[static_cast<std::size_t>(i)] == vertex) return i;
  return -1;
}

}  // namespace

Vec3 barycentric_in(const Mesh& mesh, const SurfacePoint& point, FaceHandle face) {
  const auto corners = face_corners(mesh, face);
  Vec3 weights(0, 0, 0);
  switch (point.kind) {
    case SurfacePoint::Kind::vertex: {
      const int i = corner_index(corners, point.vertex);
      if (i < 0) break;
      weights[i] = 1;
      return weights;
    }
    case SurfacePoint::Kind::edge: {
      const HalfedgeHandle h = mesh.halfedge_handle(point.edge, 0);
      const int from = corner_index(corners, mesh.from_vertex_handle(h));
      const int to = corner_index(corners, mesh.to_vertex_handle(h));
      // An edge point at t = 0 or 1 is its end vertex, which any face around that vertex holds.
      if (point.t == 0 && from >= 0) {
        weights[from] = 1;
        return weights;
      }
      if (point.t == 1 && to >= 0) {
        weights[to] = 1;
        return weights;
      }
      if (from < 0 || to < 0) break;
      weights[from] = 1.0 - point.t;
      weights[to] = point.t;
      return weights;
    }
    case SurfacePoint::Kind::face:
      if (point.face != face) break;
      return point.barycentric;
  }
  throw ArgumentError("face", "barycentric_in: face " + std::to_string(face.idx()) +
                                  " does not contain the surface point");
}

}  // namespace fishbone::geom
