#pragma once
// Stitching a patch into a target mesh (paper, section 4: "the resampled triangle mesh patch is
// an anti-aliased approximation of the feature region that we can insert into a target mesh by
// using a mesh-stitching method ... This target mesh does not need to be the same mesh as the
// one we sampled from"; DESIGN.md, "Stitch" and "Construction notes: Stitch").
//
// Steps:
//  1. The patch boundary (geom/patch.h, patch_boundary): trajectory a, the last rib's samples,
//     trajectory b reversed, the first rib's samples reversed (a ring grid: the two end ribs'
//     rings), counterclockwise around the patch.
//  2. Boundary samples on the target. The target is the source mesh when its identity
//     (geom/grid.h, identify) equals the grid's: the samples' own surface points are used.
//     Otherwise each boundary sample is projected onto the target within its rib's plane (the
//     nearest point of the target's crossing with that plane, so the end-rib samples lie on the
//     target's end ribs), and must lie within `max_distance` of it.
//  3. Embedding: between two samples of an end rib the path is the rib polyline itself (the
//     source's rib, or on another target the rib re-traced there with the same plane); between
//     two samples of a trajectory it is the plane cut through both that contains their mean
//     normal (geom/surface_path.h). Every path point is a point of the target.
//  4. The target is cut along the path and the faces inside are removed (geom/mesh_cut.h): the
//     removed region must be a disk (an annulus for a ring grid).
//  5. The hole's boundary carries the boundary samples and the path's intermediate crossings.
//     The patch is welded exactly: a boundary sample's vertex is at the grid sample's position,
//     bit for bit, unless the sample snapped (step 6) onto a vertex or an edge of the target,
//     where it takes the target's position (at most `snap` of an edge away; target vertices never
//     move). The crossings are then taken off the seam where that is safe (geom/stitch_seam.h:
//     the target's cut pieces around them are re-triangulated without them, so the seam between
//     two samples is one edge and the patch's triangles stay whole); where it is not, and always
//     with `fan_crossings`, the patch triangle on that boundary edge is split into a fan at them
//     (DESIGN.md's step 5), so both sides carry the same vertices.
//  6. Slivers: a path point within `snap` (relative to the edge, or barycentric) of a vertex or
//     an edge of the target is moved onto it, unless that would carry it half the way to a
//     neighbouring path point (see geom/mesh_cut.h), so no needle triangles appear near
//     existing vertices and none fold.
// The result is a new, compact Mesh (no deleted elements): the target's vertices and faces
// outside the patch in their order, then the new vertices, the cut faces and the patch's faces.
// A closed 2-manifold target stays a closed 2-manifold of the same genus; boundary loops of the
// target outside the patch are kept.

#include <cstddef>
#include <vector>

#include "geom/face_locator.h"
#include "geom/grid.h"
#include "geom/mesh.h"
#include "geom/patch.h"

namespace fishbone::geom {

struct StitchOptions {
  PatchOptions patch;  // how the grid is triangulated
  double snap = 1e-3;  // relative snap tolerance in [0, 0.1] (see step 6)
  // Another target only: the largest allowed distance from a boundary sample to the target (in
  // the sample's rib plane). 0: half the mean distance between consecutive boundary samples.
  double max_distance = 0;
  // Another target only: a prebuilt index of the target (else one is built, O(F log F)).
  const FaceLocator* locator = nullptr;
  // Keep every crossing on the seam and fan the patch at them (DESIGN.md's step 5 as written;
  // raises the patch's normal noise, see docs/method-grid-stitch.md).
  bool fan_crossings = false;
};

struct StitchResult {
  Mesh mesh;
  std::vector<FaceHandle> patch_faces;    // faces of `mesh` made from the patch (fans included)
  std::vector<FaceHandle> removed_faces;  // faces of the target inside the patch boundary,
                                          // wholly or in part ("the same region before")
  bool same_mesh = false;                 // the target is the mesh the grid was sampled from
  std::size_t boundary_crossings = 0;     // path vertices between boundary samples after the cut
  std::size_t fanned_crossings = 0;       // those left on the seam (the patch is fanned at them)
  std::size_t snapped_points = 0;         // path points moved onto an edge or vertex by the snap
  double max_projection_distance = 0;     // another target: the farthest boundary sample
};

// The target with the grid's patch stitched in. Throws GeometryError in geometric terms:
//  - another target that does not contain the region ("the target mesh does not contain the
//    region: boundary sample (rib 14, trajectory a) at (x, y, z) is 0.37 from the target in its
//    rib's plane; at most 0.02 is allowed (max_distance)");
//  - a boundary path that cannot be embedded ("trajectory b between ribs 3 and 4: the plane cut
//    from (..) does not reach (..) on the target (it stops at (..))");
//  - a boundary that is not simple, does not separate the surface, or encloses a region that is
//    not a disk (see geom/mesh_cut.h), and a grid too fine for the target (two boundary samples
//    on one point of the target);
// std::invalid_argument for bad options.
StitchResult stitch(const Mesh& target, const Grid& grid, const StitchOptions& options = {});

// The faces of the target a stitch would remove (StitchResult::removed_faces, "the same region
// before"), without building the result: steps 1-4 only. Throws as stitch does.
std::vector<FaceHandle> stitch_region(const Mesh& target, const Grid& grid,
                                      const StitchOptions& options = {});

}  // namespace fishbone::geom
