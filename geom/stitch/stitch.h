#pragma once
// Stitching a patch into a target mesh (paper, section 4: "the resampled triangle mesh patch is
// an anti-aliased approximation of the feature region that we can insert into a target mesh by
// using a mesh-stitching method ... This target mesh does not need to be the same mesh as the
// one we sampled from"; DESIGN.md, "Stitch" and "Construction notes: Stitch").
//
// Steps:
//  1. The patch boundary (geom/method/patch.h, patch_boundary): trajectory a, the last rib's
//  samples,
//     trajectory b reversed, the first rib's samples reversed (a ring grid: the two end ribs'
//     rings; a loop grid round a closed backbone: trajectory a and trajectory b reversed, each a
//     closed loop, the last rib joined to the first), counterclockwise around the patch.
//  2. Boundary samples on the target. The target is the source mesh when its identity
//     (geom/method/grid.h, identify) equals the grid's: the samples' own surface points are used.
//     Otherwise each boundary sample is projected onto the target within its rib's plane (the
//     nearest point of the target's crossing with that plane, so the end-rib samples lie on the
//     target's end ribs), and must lie within `max_distance` of it.
//  3. Embedding: between two samples of an end rib the path is the rib polyline itself (the
//     source's rib, or on another target the rib re-traced there with the same plane); between
//     two samples of a trajectory it is the plane cut through both that contains their mean
//     normal (geom/stitch/surface_path.h). Every path point is a point of the target.
//  4. The target is cut along the path and the faces inside are removed (geom/stitch/mesh_cut.h):
//  the
//     removed region must be a disk (an annulus for a ring grid or a loop grid).
//  5. The hole's boundary carries the boundary samples and the path's intermediate crossings.
//     The patch is welded exactly: a boundary sample's vertex is at the grid sample's position,
//     bit for bit, unless the sample snapped (step 6) onto a vertex or an edge of the target,
//     where it takes the target's position (at most `snap` of an edge away; target vertices never
//     move). The crossings are then taken off the seam where that is safe
//     (geom/stitch/stitch_seam.h: the target's cut pieces around them are re-triangulated without
//     them, so the seam between two samples is one edge and the patch's triangles stay whole);
//     where it is not, and always with `fan_crossings`, the patch triangle on that boundary edge is
//     split into a fan at them (DESIGN.md's step 5), so both sides carry the same vertices.
//  6. Slivers: a path point within `snap` (relative to the edge, or barycentric) of a vertex or
//     an edge of the target is moved onto it, unless that would carry it half the way to a
//     neighbouring path point (see geom/stitch/mesh_cut.h), so no needle triangles appear near
//     existing vertices and none fold.
// The result is a new, compact Mesh (no deleted elements): the target's vertices and faces
// outside the patch in their order, then the new vertices, the cut faces and the patch's faces.
// A closed 2-manifold target stays a closed 2-manifold of the same genus; boundary loops of the
// target outside the patch are kept.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/method/face_locator.h"
#include "geom/method/grid.h"
#include "geom/method/patch.h"
#include "geom/stitch/mesh_cut.h"
#include "geom/stitch/mesh_edit.h"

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
  // The target's identity (geom/method/grid.h, identify), when the caller knows it: identify hashes
  // the whole target (O(n)), the rest of a stitch into the same mesh costs O(region).
  std::optional<MeshIdentity> target_identity;
};

// What a stitch found: one record, in its plan and in its result alike.
struct StitchReport {
  std::vector<FaceHandle> removed_faces;  // faces of the target inside the patch boundary,
                                          // wholly or in part ("the same region before")
  bool same_mesh = false;                 // the target is the mesh the grid was sampled from
  std::size_t boundary_crossings = 0;     // path vertices between boundary samples after the cut
  std::size_t fanned_crossings = 0;       // those left on the seam (the patch is fanned at them)
  std::size_t snapped_points = 0;         // path points moved onto an edge or vertex by the snap
  double max_projection_distance = 0;     // another target: the farthest boundary sample
};

struct StitchResult : StitchReport {
  Mesh mesh;
  std::vector<FaceHandle> patch_faces;  // faces of `mesh` made from the patch (fans included)
};

// A stitch worked out but not built: the edit that turns the target into the result
// (geom/stitch/mesh_edit.h), checked (plan_replace_faces), and where the result's elements will be.
// build_stitch makes the result from it; the patch's faces and noise are known without it
// (new_faces_neighbourhood(target, edit, layout, patch_from)). Planning costs O(region) (plus
// identify(target) unless options.target_identity is given), building adds the copy (O(n)).
struct StitchPlan : StitchReport {
  FaceReplacement edit;  // removed: the faces inside the boundary and the cut ones; new: the cut
                         // pieces, then from patch_from on the patch's triangles (fans included)
  std::size_t patch_from = 0;
  ReplacedMesh layout;                          // of the edit
  std::vector<FaceHandle> patch_faces() const;  // the result's faces made from the patch
};

// Steps 1-6 without building the result. Throws as stitch does (every complaint comes here).
StitchPlan plan_stitch(const Mesh& target, const Grid& grid, const StitchOptions& options = {});

// The same in its pure steps, for a caller that reuses one between design variants (stdlib's
// stitch keeps each in the interpreter's call memo): a variant that moves only interior samples
// (reshape with a taper) has the same boundary, so the same cut (O(region)) and, when the seam
// comes out the same, the same layout. Each step is a function of its arguments alone; the
// steps composed give plan_stitch's plan, bit for bit.
//
// Steps 1-3: the patch boundary embedded in the target, as the loops the cut takes.
struct StitchBoundary {
  std::vector<std::vector<CutPoint>> loops;  // one per boundary loop (geom/stitch/mesh_cut.h)
  std::vector<std::vector<std::size_t>> step_start;  // per loop: where each step's first sample is
  std::vector<std::string> pieces;                   // per step (piece): its name for messages
  bool same_mesh = false;                            // as StitchReport
  double max_projection_distance = 0;
};
StitchBoundary stitch_boundary(const Mesh& target, const Grid& grid,
                               const StitchOptions& options = {});
// Step 4: the target cut along the boundary (its faces inside removed). Depends on the target,
// boundary.loops and options.snap only.
RegionCut cut_boundary(const Mesh& target, const Grid& grid, const StitchBoundary& boundary,
                       const StitchOptions& options = {});
// Steps 5-6: the plan from the cut along `boundary` (cut_boundary's, or an equal one's), but its
// layout, which stitch_layout gives (it depends on the edit's removed faces, its number of new
// points and its triangles only, not on the points' positions). Throws std::invalid_argument
// when the boundary is not this grid's (its loops and steps of other sizes, or a step that does
// not start at its sample's position) or the cut has not the boundary's loops.
StitchPlan plan_stitch(const Mesh& target, const Grid& grid, const StitchBoundary& boundary,
                       RegionCut cut, const StitchOptions& options = {});
// Step 5's mending of the seam (geom/stitch/stitch_seam.h) on its own: the cut's pieces with the
// path's crossings taken off the seam where that is safe, and per boundary step (in loop order)
// the crossings that stay (all of them with options.fan_crossings). It reads the target, the cut,
// boundary.step_start, the grid's shape (ribs, samples, ring, loop) and the patch's triangles
// (patch_triangles(grid, options.patch)), never the positions of the grid's interior samples:
// variants that move only those mend their seam alike. Throws as plan_stitch.
struct MendedSeam {
  std::vector<Triangle> outside;            // the cut's outside.triangles after mending
  std::vector<std::vector<int>> remaining;  // per boundary step: the crossings left on the seam
};
MendedSeam mend_seam(const Mesh& target, const Grid& grid, const StitchBoundary& boundary,
                     RegionCut cut, const StitchOptions& options = {});
// plan_stitch with the seam mended (mend_seam's, or an equal one's): the same plan, bit for bit.
// Throws ArgumentError as plan_stitch, and when the seam has not one entry per boundary step.
StitchPlan plan_stitch(const Mesh& target, const Grid& grid, const StitchBoundary& boundary,
                       RegionCut cut, const MendedSeam& seam, const StitchOptions& options = {});
ReplacedMesh stitch_layout(const Mesh& target, const StitchPlan& plan);
// The target edited by the plan (plan made on this target). On the heap: OpenMesh meshes have
// no move constructor, so a Mesh returned by value may be copied (0.5 s for a million faces).
std::unique_ptr<Mesh> build_stitch(const Mesh& target, const StitchPlan& plan);

// The target with the grid's patch stitched in: plan_stitch and build_stitch in one (the edit
// is laid out while it is built). Throws GeometryError in
// geometric terms:
//  - another target that does not contain the region ("the target mesh does not contain the
//    region: boundary sample (rib 14, trajectory a) at (x, y, z) is 0.37 from the target in its
//    rib's plane; at most 0.02 is allowed (max_distance)");
//  - a boundary path that cannot be embedded ("trajectory b between ribs 3 and 4: the plane cut
//    from (..) does not reach (..) on the target (it stops at (..))");
//  - a boundary that is not simple, does not separate the surface, or encloses a region that is
//    not a disk (see geom/stitch/mesh_cut.h), and a grid too fine for the target (two boundary
//    samples on one point of the target);
// ArgumentError for bad options.
StitchResult stitch(const Mesh& target, const Grid& grid, const StitchOptions& options = {});

// The faces of the target a stitch would remove (StitchResult::removed_faces, "the same region
// before"), without building the result: steps 1-4 only. Throws as stitch does.
std::vector<FaceHandle> stitch_region(const Mesh& target, const Grid& grid,
                                      const StitchOptions& options = {});

}  // namespace fishbone::geom
