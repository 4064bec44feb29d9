#pragma once
// Cutting a region out of a mesh along closed paths on its surface: the topological half of the
// stitch (DESIGN.md, "Construction notes: Stitch", steps 3 and 4). The paths' points are inserted
// by splitting the edges and faces they lie on, consecutive points are joined by edges, and the
// faces left of the paths are removed; what remains is returned as a triangle list whose hole
// boundary runs exactly through the path points.
//
// Input: loops of surface points (geom/mesh/surface_point.h) on the mesh, each closed (the last
// point connects to the first), oriented with the region to remove on their LEFT (counterclockwise
// seen from the side the face normals point to). Consecutive points must lie in a common face
// (a plane cut between them produces exactly that: every crossing is an edge point).
//
// Method (no OpenMesh editing, so no status flags and no failure modes of add_face on holes):
//  1. Snap: an edge point within `snap` (fraction of the edge) of an end becomes that vertex; a
//     face point whose barycentric weight of a corner is below `snap` moves onto the opposite
//     edge (or onto a vertex if two weights are), unless that would carry it half the way or more
//     to a neighbouring loop point (it could pass it and fold the triangles between them). A
//     snapped point takes the position of the element it snapped to (existing vertices never move,
//     so the cut pieces are exactly in their face's plane); a point that did not snap keeps its
//     `position`. Consecutive points on one element are merged, and so is a short detour that
//     leaves a vertex and comes back to it through the vertex's own faces (a plane passing close by
//     a vertex).
//  2. Every face the loops touch (holding a loop point inside, on an edge, or a segment) is
//     re-triangulated on its own: its corners, the points on its edges and inside it, and the
//     loop segments through it form a planar straight-line graph; each bounded region of that
//     graph is a simple polygon, triangulated by ear clipping (the best-shaped ear first). Points
//     on a shared edge are the same new vertex on both sides, so there are no T-junctions.
//  3. Flood fill from the faces left of the loop segments, never across a loop segment. The
//     removed region must be connected, must not reach a boundary of the mesh, and must have the
//     topology of a sphere with one hole per loop (a disk for one loop, an annulus for two): its
//     Euler characteristic is checked.
// Cost: O(F) to copy the untouched faces into the result, plus work proportional to the loops
// and the removed region.

#include <array>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/surface_point.h"
#include "geom/mesh/triangle_soup.h"

namespace fishbone::geom {

struct CutPoint {
  SurfacePoint where;      // on the mesh being cut
  Vec3 position{0, 0, 0};  // where the point's new vertex goes, unless the point is (or snaps
                           // onto) an existing vertex or snaps onto an edge (step 1)
  std::size_t piece = 0;   // the caller's name for the part of the loop the point belongs to
  friend bool operator==(const CutPoint&, const CutPoint&) = default;
};

struct RegionCutOptions {
  double snap = 1e-3;  // relative snap tolerance, in [0, 0.1]
  // Names a piece for error messages ("trajectory a between ribs 14 and 15"); unset: "piece 7".
  std::function<std::string(std::size_t piece)> describe_piece;
  // Room to reserve in the result's lists beyond what the cut needs (a caller that appends,
  // like the stitch, avoids reallocating a million-element list).
  std::size_t extra_points = 0;
  std::size_t extra_triangles = 0;
  // false: `outside.triangles` holds the cut pieces only and `outside.points` the new vertices
  // only (vertex index mesh.n_vertices() + k is outside.points[k]): a caller that edits a copy
  // of the mesh with `replaced_faces` -> pieces (geom/stitch/mesh_edit.h) needs no copy of the
  // million untouched faces and points.
  bool list_untouched = true;
};

struct RegionCut {
  // The mesh outside the loops, cut along them. points: the mesh's vertices (same indices, same
  // positions) followed by the new vertices; triangles: the untouched faces outside in face
  // order (unless options.list_untouched is off), each touched face replaced by its pieces
  // outside. Vertices inside the region stay in `points` but no triangle uses them.
  IndexedTriangles outside;
  // Indices into outside.triangles of the pieces of cut faces (the only triangles that use new
  // vertices), increasing.
  std::vector<std::size_t> cut_triangles;
  // loop_vertices[l][k]: the vertex of loop l's point k (merged points share a vertex).
  std::vector<std::vector<int>> loop_vertices;
  // Faces of the mesh inside the region, wholly or in part (index order).
  std::vector<FaceHandle> removed_faces;
  // Faces of the mesh that are not in `outside` as they were: those inside and every face the
  // loops touch (replaced by its pieces outside), in index order.
  std::vector<FaceHandle> replaced_faces;
  std::size_t snapped_points = 0;  // loop points moved onto an edge or a vertex by the snap
  // Where the new vertices start in outside.points: new vertex mesh.n_vertices() + k is
  // outside.points[first_new_point + k] (first_new_point is n_vertices() when the untouched
  // points are listed, else 0).
  std::size_t first_new_point = 0;
};

// Throws GeometryError, in geometric terms, when: two loop points are not in a common face ("the
// boundary path is broken between ... at (x, y, z)"); a loop passes twice through one point or
// two loop segments cross ("the patch boundary is not simple: <piece> crosses <piece> at
// (x, y, z)"); the left side of the loops reaches their right side ("does not separate the
// surface"); the region reaches a boundary of the mesh; the region is not connected or has the
// wrong Euler characteristic ("is not a disk (Euler characteristic -1, 2 handles or holes
// more than a disk) near (x, y, z)"). ArgumentError for an empty loop, a point not on the
// mesh, or a snap outside [0, 0.1].
RegionCut cut_region(const Mesh& mesh, std::span<const std::vector<CutPoint>> loops,
                     const RegionCutOptions& options = {});

// The snap rule of step 1 on its own (the stitch snaps its samples before tracing between them,
// so that tracing and cutting see the same elements). Points already on a vertex are returned
// unchanged; an edge point at t = 0 or 1 always becomes the vertex.
SurfacePoint snap_point(const Mesh& mesh, const SurfacePoint& point, double snap);

}  // namespace fishbone::geom
