#pragma once
// The patch: the grid triangulated (paper, section 3: "the regular triangulation for each strip
// which uses the sample pairs R_i(t_j, 0) and R_i(t_j, 1) ... does not introduce significant
// normal noise"; DESIGN.md, "Grid and patch").
//
// Every quad (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1) of the grid is split along a
// deterministic diagonal. Triangles are ordered so that their normals agree with the source
// mesh's (Grid::flip). Vertices are grid samples, named by their index i * m + j; on a ring
// grid column m - 1 is column 0 (canonical_sample maps it), so the ring is welded.
//
// Diagonal choice (docs/method-grid-stitch.md has the measurements): on a cylinder cut by ribs
// orthogonal to the axis every quad is planar and every choice is free of normal noise. On a
// random-sampled cylinder the samples lie on the input's chords and the quads are slightly
// non-planar: `shorter` then gives about 10% less normal noise than `forward` and `backward`
// (which tie; `alternate` is highest), but only by folding every quad the convex way, so the
// jumps across strips fall below 2 pi / n on average (by 1.2% at 5k input faces, against
// 4e-6 for `forward`), and on the blend box it is worse than `forward` in noise (+3%) and in
// normal deviation (+9%). `forward` keeps the paper's pattern (jumps 2 pi / n across strips,
// +-folds within that cancel) and is the default.

#include <array>
#include <cstddef>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/method/grid.h"

namespace fishbone::geom {

enum class Diagonal {
  forward,    // (i, j) - (i + 1, j + 1) in every quad
  backward,   // (i + 1, j) - (i, j + 1) in every quad
  alternate,  // forward where i + j is even, backward where it is odd
  shorter,    // the shorter diagonal; ties (equal to 1e-12 relative) take forward
};

struct PatchOptions {
  Diagonal diagonal = Diagonal::forward;
};

// A triangle of sample indices (canonical: a ring grid's column m - 1 is named as column 0).
using PatchTriangle = std::array<std::size_t, 3>;

// Sample index i * m + j, with column m - 1 of a ring grid mapped to column 0.
std::size_t canonical_sample(const Grid& grid, std::size_t i, std::size_t j);

// The triangles, quad by quad (i outer, j inner), two per quad; a loop grid has the quads
// between rib n - 1 and rib 0 too (last).
std::vector<PatchTriangle> patch_triangles(const Grid& grid, const PatchOptions& options = {});

// The patch's boundary loops as canonical sample indices, each with the patch on its left
// (counterclockwise seen from the normals' side), each starting at sample (0, 0) or (n - 1, 0):
//  - a grid: one loop: trajectory a (j = 0) from rib 0 to rib n - 1, the last rib's samples,
//    trajectory b (j = m - 1) back to rib 0, the first rib's samples back to (0, 0) (or the
//    same loop reversed, as the orientation asks);
//  - a ring grid: two loops, the first rib's ring and the last rib's ring;
//  - a loop grid (round a closed backbone): two loops, trajectory a (j = 0) from rib 0 round to
//    rib n - 1, and trajectory b (j = m - 1) from rib 0 round the other way (the second starts
//    at (0, m - 1)).
std::vector<std::vector<std::size_t>> patch_boundary(const Grid& grid);

// The patch as a standalone mesh (e.g. to save it alone): vertex k is the k-th canonical sample
// in row-major order (ring grids skip column m - 1), faces as patch_triangles.
Mesh patch_mesh(const Grid& grid, const PatchOptions& options = {});

}  // namespace fishbone::geom
