#pragma once
// A point on the mesh surface, shared by every algorithm that walks or samples the mesh
// (ribs, trajectories, grids, stitch): at a vertex, on an edge at a parameter t, or inside a face
// with barycentric coordinates (the geometry-central "SurfacePoint", STYLE.md). The position is
// always derived from the mesh, so a surface point lies exactly on the mesh (up to the rounding of
// one convex combination).
//
// Conventions (fixed: other modules rely on them):
//  - edge point (edge, t): position = (1 - t) * from + t * to, where from/to are the end vertices
//    of `halfedge_handle(edge, 0)`; t in [0, 1]. t = 0 or 1 is exactly the end vertex's position.
//  - face point (face, barycentric): weights of `face_corners(mesh, face)`, in that order; each
//    weight in [0, 1], summing to 1.
//
// A surface point holds handles only: it is meaningful with the mesh it was made on.

#include <array>

#include "geom/mesh/mesh.h"

namespace fishbone::geom {

struct SurfacePoint {
  enum class Kind { vertex, edge, face };

  // (Handles default to invalid; the explicit initialisers keep `SurfacePoint{}` warning-free,
  // OpenMesh's handle constructors being explicit.)
  Kind kind = Kind::vertex;
  VertexHandle vertex = VertexHandle();  // kind == vertex
  EdgeHandle edge = EdgeHandle();        // kind == edge
  double t = 0;                          // kind == edge: parameter along halfedge_handle(edge, 0)
  FaceHandle face = FaceHandle();        // kind == face
  Vec3 barycentric{0, 0, 0};             // kind == face: weights of face_corners(mesh, face)

  static SurfacePoint at_vertex(VertexHandle vertex);
  static SurfacePoint on_edge(EdgeHandle edge, double t);
  static SurfacePoint in_face(FaceHandle face, const Vec3& barycentric);

  friend bool operator==(const SurfacePoint&, const SurfacePoint&) = default;
};

// The three corners of a triangle face in circulation order: the to-vertices of
// halfedge_handle(face), its next and its next's next (the order of `mesh.fv_range(face)`).
std::array<VertexHandle, 3> face_corners(const Mesh& mesh, FaceHandle face);

// 3D position of the point. Precondition: the handles belong to `mesh` (see `is_valid`).
Vec3 position(const Mesh& mesh, const SurfacePoint& point);

// Whether the point's handle is a live element of `mesh` and its parameters are in range
// (t in [0, 1]; barycentric weights >= -1e-12 summing to 1 within 1e-9).
bool is_valid(const Mesh& mesh, const SurfacePoint& point);

// The same point written as barycentric coordinates of `face`, which must contain it (a vertex
// of the face, a point on one of its edges, an edge point at t = 0 or 1 whose end vertex is a
// corner of the face, or a point of that face). Throws
// ArgumentError when `face` does not contain the point's element.
Vec3 barycentric_in(const Mesh& mesh, const SurfacePoint& point, FaceHandle face);

}  // namespace fishbone::geom
