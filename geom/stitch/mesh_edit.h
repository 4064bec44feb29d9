#pragma once
// Replacing a few faces of a big mesh in time proportional to the change, plus one copy of the
// mesh's arrays (DESIGN.md, "Stitch": step 4 puts the patch where the region's faces were).
// geom/stitch/mesh_assembly.h builds a whole mesh from a triangle list in linear time, but it
// re-pairs and rewrites every face; OpenMesh's delete_face + garbage_collection scans and remaps
// every element. Here the target's arrays are copied once and then edited locally: only the
// halfedges, vertices and faces around the removed faces and the new triangles are touched.
//
// Element order. Untouched elements keep their index wherever possible: new elements first
// fill the holes left by removed ones (lowest holes first, in the order the new elements are
// listed); holes still left are filled by moving the last elements of the arrays into them
// (lowest hole first), and only the handles that refer to a moved element are updated. New
// elements beyond the holes are appended. The order is deterministic (no hashing order, no
// addresses); it is not assemble_mesh's order.
//
// Cost: the copy (O(n), about 0.1 s for a million faces) plus O(k log k) in the size k of the
// change (the removed faces, the new triangles and the valence of their vertices).

#include <array>
#include <utility>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/triangle_soup.h"
#include "geom/metrics/metrics.h"

namespace fishbone::geom {

struct FaceReplacement {
  std::vector<FaceHandle> removed;  // faces of the target to remove (any order, no duplicates)
  std::vector<Vec3> new_points;     // new point k has index target.n_vertices() + k
  // Over the target's vertex indices and the new points' indices, counterclockwise (seen from
  // the side the normals point to) like the target's faces.
  std::vector<Triangle> new_triangles;
};

// Where the target's elements of one kind are in the result: at the same index, except the
// few listed in `changes` (target index -> result index, -1 for a removed element), ascending
// by target index. Looking one up is a binary search over the changes.
struct IndexChanges {
  std::vector<std::pair<int, int>> changes;
  int operator()(int target_index) const;
};

struct ReplacedMesh {
  std::vector<FaceHandle> new_faces;       // the result's face of each new triangle, in order
  std::vector<VertexHandle> new_vertices;  // of each new point; invalid for a point that no
                                           // new triangle uses (it is left out)
  IndexChanges vertices, edges, faces;     // where the target's elements went
  std::size_t vertex_count = 0, edge_count = 0, face_count = 0;  // the result's

  // A target element's handle in the result (invalid if it was removed).
  VertexHandle vertex(VertexHandle target_vertex) const;
  EdgeHandle edge(EdgeHandle target_edge) const;
  HalfedgeHandle halfedge(HalfedgeHandle target_halfedge) const;  // keeps its direction
  FaceHandle face(FaceHandle target_face) const;
};

// Fills `result` (which must be empty) with the target where the `removed` faces are deleted,
// the target vertices that no remaining or new face uses are deleted, the used new points are
// added and the new triangles are added. `result` is an output parameter on purpose: OpenMesh
// meshes have no move constructor (see geom/stitch/mesh_assembly.h), and the result's arrays are
// reserved before the copy so that appending never reallocates them.
// The result carries the target's connectivity, points, status flags and, at untouched
// elements, any other properties; new elements have cleared status flags.
// Preconditions: the target is an OpenMesh 2-manifold without deleted elements (every Mesh
// fishbone builds is).
// Throws, leaving `result` empty and the target unchanged:
//  - ArgumentError for a non-empty `result`, a removed face out of range, deleted or
//    listed twice, or a triangle index out of range;
//  - GeometryError naming a point when the result would not be an oriented 2-manifold there
//    ("a triangle repeats a vertex", "a directed edge is used twice": a non-manifold edge or
//    a flipped triangle, "the faces around the vertex form more than one fan").
// (InternalError would be a bug: an inconsistency the checks exclude,
// found while linking, after the copy.) Isolated target vertices are kept and may move.
ReplacedMesh replace_faces(const Mesh& target, const FaceReplacement& edit, Mesh& result);

// The same edit made on `mesh` itself, without the copy: O(k log k) when the new elements fit
// into the holes of the removed ones (otherwise appending may reallocate the arrays once).
// For a caller that owns the mesh and no longer needs it as it was. Same preconditions, same
// result (element for element) and same exceptions as replace_faces; on a throw `mesh` is
// unchanged (every check runs before the first write).
ReplacedMesh replace_faces_in_place(Mesh& mesh, const FaceReplacement& edit);

// Where replace_faces(target, edit, result) would put every element, element for element, and
// the same exceptions, without building the result: O(k log k), no copy. An edit it accepts
// replace_faces builds without a complaint, so a caller can check an edit now and build it
// later (or never: stdlib's stitched meshes are built when something needs the whole mesh).
ReplacedMesh plan_replace_faces(const Mesh& target, const FaceReplacement& edit);

// The new triangles edit.new_triangles[first..] as the faces of the result that
// replace_faces(target, edit, ...) would build, with the faces next to them
// (geom/metrics/metrics.h): their noise and quality there, without building the result. `layout` is
// the edit's (plan_replace_faces or replace_faces). The members come in the result's face order, so
// the figures are the same bits as normal_noise(result, those faces). O(k) in the edit's size.
// Throws ArgumentError for a layout that is not the edit's size or `first` beyond it.
FaceNeighbourhood new_faces_neighbourhood(const Mesh& target, const FaceReplacement& edit,
                                          const ReplacedMesh& layout, std::size_t first = 0);

}  // namespace fishbone::geom
