#pragma once
// Univariate smoothing of a grid along its trajectories (paper, section 4: "If necessary, the
// resampled mesh can be smoothed by applying univariate filters that preserve the feature
// characteristics"; DESIGN.md, pipeline "grid -> optional univariate smoothing").
//
// One iteration moves every free sample (i, j) towards the midpoint of its neighbours along the
// trajectory, (i - 1, j) and (i + 1, j), but only along its own rib: the target
// p + weight * ((p_{i-1,j} + p_{i+1,j}) / 2 - p) is projected to the nearest point of rib i
// within the sample's neighbourhood on the rib, the u range from halfway to (i, j - 1) to
// halfway to (i, j + 1). So:
//  - every sample stays exactly on its rib (it is a u of rib i; its position and surface point
//    are recomputed from the rib) and the samples of a rib keep their order;
//  - columns stay columns (sample j of every rib is still trajectory j, now smoothed), but the
//    spacing along a rib is no longer exactly equal: that is the price of the filter, and the
//    paper's point (the alignment, not the spacing, removes the normal noise);
//  - fixed: the end ribs (i = 0 and n - 1: the patch's boundary runs along them; a loop grid
//    round a closed backbone has none, its neighbours are taken modulo n), the boundary
//    columns j = 0 and m - 1 (the trajectories the patch is stitched along; the user chose
//    them), and on a ring grid column 0 (its seam; column m - 1 repeats it).
// A grid on a smooth fit (Grid::surface, geom/method/surface_fit.h) is smoothed the same way
// (the moves are computed from its positions and projected onto the rib) and then placed on the
// fit again from the new u, with the options it was made with.
// Iterations are Jacobi steps (every move computed from the previous iterate), so the result does
// not depend on the order samples are visited.

#include <cstddef>

#include "geom/mesh/mesh.h"
#include "geom/method/grid.h"
#include "geom/method/ribs.h"

namespace fishbone::geom {

struct SmoothOptions {
  std::size_t iterations = 1;  // 0 returns the grid unchanged
  double weight = 0.5;         // in (0, 1]: how far towards the neighbours' midpoint per step
};

// The grid smoothed along its trajectories. `mesh` and `ribs` must be those the grid was made
// from. Throws GeometryError when they are not (another rib count or plane, another mesh
// identity); ArgumentError for a weight outside (0, 1].
Grid smooth(const Mesh& mesh, const Ribs& ribs, const Grid& grid, const SmoothOptions& options);

}  // namespace fishbone::geom
