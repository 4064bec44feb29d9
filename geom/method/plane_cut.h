#pragma once
// The primitive of every plane cut (ribs, re-cut ribs, stitch's local cuts): a plane, the sign
// rule, and where it crosses an edge or a face (DESIGN.md, "Ribs by local tracing").
//
// Sign rule (a symbolic perturbation): a vertex is on the positive side when its signed distance
// to the plane is >= 0, so no vertex is ever "on" the plane. An edge is crossed when its two ends
// are on different sides; a face is crossed when its corners are not all on one side, and then
// exactly two of its edges are crossed. Every decision depends only on the signed distances of
// vertices, computed one way, so the face on each side of an edge agrees on the edge.
//
// The crossing of edge e is the edge point (e, t) with t = d_from / (d_from - d_to) for the ends
// of halfedge_handle(e, 0): a function of the edge alone, identical from both faces. A vertex with
// distance exactly 0 gives t exactly 0 or 1, the vertex's own position; a t within 1e-12 of 0 or 1
// is snapped there (the crossing is then off the plane by at most 1e-12 of the edge length).

#include <array>
#include <optional>

#include "geom/mesh/mesh.h"
#include "geom/mesh/surface_point.h"

namespace fishbone::geom {

struct Plane {
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 0, 1};  // unit length (make_plane normalises)

  double signed_distance(const Vec3& p) const { return OpenMesh::dot(p - point, normal); }
  // The sign rule: distance 0 counts as positive.
  bool positive(const Vec3& p) const { return signed_distance(p) >= 0; }
};

// The plane through `point` with normal direction `normal` (normalised here). Throws
// ArgumentError for a zero or non-finite normal or a non-finite point.
Plane make_plane(const Vec3& point, const Vec3& normal);

// Whether the plane crosses the edge / the face under the sign rule.
bool is_crossed(const Mesh& mesh, const Plane& plane, EdgeHandle edge);
bool is_crossed(const Mesh& mesh, const Plane& plane, FaceHandle face);

// The crossing of a crossed edge as an edge point. Precondition: is_crossed(mesh, plane, edge).
SurfacePoint edge_crossing(const Mesh& mesh, const Plane& plane, EdgeHandle edge);

// The segment in which the plane crosses a face: its two crossed edges (as the face's halfedges,
// in the face's circulation order) and their crossing points.
struct FaceCrossing {
  std::array<HalfedgeHandle, 2> halfedges;
  std::array<SurfacePoint, 2> points;
  std::array<Vec3, 2> positions;
};

// The crossing of `face`, or nothing when the face is not crossed.
std::optional<FaceCrossing> face_crossing(const Mesh& mesh, const Plane& plane, FaceHandle face);

// The point of segment [a, b] nearest to p; symmetric in a and b to the last bit.
Vec3 nearest_on_segment(const Vec3& a, const Vec3& b, const Vec3& p);

}  // namespace fishbone::geom
