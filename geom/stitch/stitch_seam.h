#pragma once
// Internal to the stitch (geom/stitch/stitch.cpp): taking the path's intermediate crossings off the
// seam. After the cut (geom/stitch/mesh_cut.h) the hole's boundary carries, between two consecutive
// boundary samples A and B, the crossings c1..cr where the path met the target's edges. DESIGN.md
// splits the patch triangle on A -> B into a fan at them; the fan's middle faces have no strip
// edge, so their discrete mean curvature is the seam jump alone and the patch's normal noise
// jumps (on the cylinder from 0.002 to 0.18). Instead, the target's triangles around c1..cr
// (all outside the hole, all cut pieces) are replaced by a triangulation of the polygon they
// bound with the crossings left out: the seam between A and B becomes the single edge B -> A and
// the patch triangle stays whole. Where that is not safe (the star is not a simple strip, holds
// a target vertex inside, does not project to a simple polygon, or a new edge would duplicate an
// existing one), the crossings stay and the patch is fanned at them, as DESIGN.md says.

#include <utility>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/stitch/mesh_cut.h"

namespace fishbone::geom::seam {

struct SeamStep {
  int from = -1, to = -1;      // consecutive boundary samples, in the patch's direction
  std::vector<int> crossings;  // vertices between them on the hole's boundary, in order
};

// Rewrites `cut` (target cut by cut_region, geom/stitch/mesh_cut.h; its triangles in the
// orientation of the target) so that, where it is safe, the crossings of each step are no
// longer used; returns per step the crossings that remain on the seam (the patch must be fanned
// at those). Only cut.outside's triangles change (replaced pieces are dropped, new ones
// appended; cut.cut_triangles no longer indexes them); points a caller appended to
// cut.outside.points after the cut's own (vertex ids continuing the new vertices') may be used
// by the triangles around the seam. Vertices below target.n_vertices() are the target's own
// (never removed; `target` answers whether two of them share an edge); `patch_edges` are the
// patch's edges (as vertex pairs, either order): a new diagonal may not duplicate one.
// Where the crossings' star lies between the seam and an edge joining the step's two ends (a
// crossing just beside a seam vertex leaves a sliver there), the star is dropped and the seam is
// that edge, when a face beyond it holds it.
std::vector<std::vector<int>> remove_crossings(const Mesh& target, RegionCut& cut,
                                               const std::vector<SeamStep>& steps,
                                               const std::vector<std::pair<int, int>>& patch_edges);

}  // namespace fishbone::geom::seam
