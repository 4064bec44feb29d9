#pragma once
// A path on the mesh between two surface points, cut by a plane through both (DESIGN.md,
// "Construction notes: Stitch" (2): "a trajectory segment between consecutive ribs is traced in
// the plane through its two end points containing the mean surface normal there").
//
// The plane passes through both points and contains the mean of the face normals at them, so
// it cuts the surface along a short curve from one to the other (on a smooth surface, close to
// the geodesic). The walk uses the sign rule and the edge crossings of geom/method/plane_cut.h,
// like rib tracing: it leaves the start point through the crossed edge of a face holding it that
// points most nearly towards the end, crosses face after face, and stops on entering a face that
// holds the end point. Every crossing is an edge point of the mesh, so consecutive points of
// (start, crossings..., end) always lie in a common face.

#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/surface_point.h"
#include "geom/method/plane_cut.h"

namespace fishbone::geom {

struct PlanePath {
  bool reached = false;                 // the walk entered a face holding the end point
  std::vector<SurfacePoint> crossings;  // edge points between start and end, in order
  Plane plane;                          // the cutting plane used
  Vec3 stopped_at{0, 0, 0};             // where the walk gave up, when not reached
};

// The plane path from `from` to `to` (surface points of `mesh` at the given positions). Gives up
// (reached = false) at a boundary of the mesh, when no crossed edge leads towards the end, or
// after walking more than 8 times the distance between the points plus 8 face lengths. The
// two positions must differ and their mean normal must not be parallel to their difference
// (else reached = false at once).
PlanePath trace_plane_path(const Mesh& mesh, const SurfacePoint& from, const Vec3& from_position,
                           const SurfacePoint& to, const Vec3& to_position);

}  // namespace fishbone::geom
