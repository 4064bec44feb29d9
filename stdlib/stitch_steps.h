#pragma once
// The stitch as pure steps in the interpreter's call memo (lang/call_memo.h): what a stitch
// reuses between design variants is a value of its own there, keyed by what it depends on, not
// a memo inside a mesh value. A variant that moves only interior samples (reshape with a taper)
// embeds the same boundary in the same target, so its cut (O(region)) and, when the seam comes
// out the same, the layout of its edit come from the memo; `noise(part, grid)` and
// `stitch(part, grid)` share the cut too. Steps (geom/stitch/stitch.h):
//  1. the boundary on the target (stitch_boundary, O(boundary)), hashed bit for bit;
//  2. the cut: keyed by the target's fingerprint, the boundary's loops and the snap;
//  3. the seam mended round the cut (geom::mend_seam, O(boundary crossings)): keyed by the cut's
//     key, the grid's shape, the boundary's steps and the patch's triangles, not by the interior
//     samples' positions, so a radius change mends it once;
//  4. the plan from the cut and the seam (O(patch + boundary));
//  5. the layout: keyed by the target's fingerprint and the edit's removed faces, number of new
//     points and triangles.
// A target the memo has no fingerprint for (lang/call_memo.h) is stitched without reuse.

#include <vector>

#include "geom/stitch/stitch.h"
#include "lang/builtins.h"
#include "lang/fingerprint.h"
#include "stdlib/objects.h"

namespace fishbone::stdlib {

// The plan of stitching `grid` into `target` (the target value `target_value` holds), as
// geom::plan_stitch makes it, bit for bit.
geom::StitchPlan plan_stitch(lang::CallContext& context, const lang::Value& target_value,
                             const MeshObject& target, const GridObject& grid);

// The faces of `target` a stitch of `grid` would remove (geom::stitch_region), from the same
// cut a stitch of that grid uses.
std::vector<geom::FaceHandle> stitch_region(lang::CallContext& context,
                                            const lang::Value& target_value,
                                            const MeshObject& target, const GridObject& grid);

// The memo keys of steps 2, 3 and 5 (exposed for the tests: equal exactly when the inputs are the
// same bits).
lang::Fingerprint cut_key(const lang::Fingerprint& target, const geom::StitchBoundary& boundary,
                          double snap);
lang::Fingerprint seam_key(const lang::Fingerprint& cut, const geom::Grid& grid,
                           const geom::StitchBoundary& boundary,
                           const geom::StitchOptions& options);
lang::Fingerprint layout_key(const lang::Fingerprint& target, const geom::FaceReplacement& edit);

}  // namespace fishbone::stdlib
