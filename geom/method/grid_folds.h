#pragma once
// Folded grids: a grid face that turns back on the surface it replaces (docs/method-grid-stitch.md,
// "Folds"). Where a rib plane crosses an aliased staircase at a grazing angle (the last ribs of
// a mitred end turning to the corner's plane), the samples of a rib can bunch up and run back,
// and the grid, whose faces become the patch's, folds over: a face 170 degrees off the surface,
// with nothing else wrong (the ribs do not overlap, the trajectories do not cross).
//
// A grid face (each of the four corner triangles of quad (i, j), (i + 1, j), (i + 1, j + 1),
// (i, j + 1), so that either diagonal of the patch is covered) is folded when its normal, oriented
// as the patch orients it (Grid::flip), turns more than `max_turn_degrees` both
//  - from the source mesh's face normal under each of its four samples (the faces it replaces;
//    the rib's face at the sample's u), and
//  - from the normal of each quad beside it along the trajectories, (i - 1, j) and (i + 1, j)
//    (the surface changes slowly along a feature; a grid with no such neighbour is judged by the
//    source alone).
// Honest grids on sharp creases are never flagged: across a crease (from column to column) the
// faces of a sharpened grid turn by the crease's angle, but no comparison is made across it, and
// a face there lies between the two sides, within the crease's angle of the side under its
// samples; a staircase face's normal lies between the sides too. Degenerate faces (no normal)
// are skipped.

#include <cstddef>
#include <string_view>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/method/grid.h"
#include "geom/method/ribs.h"

namespace fishbone::geom {

struct GridFold {
  std::size_t rib = 0;  // quad (rib, sample) .. (rib + 1, sample + 1); rib + 1 wraps on a loop
  std::size_t sample = 0;
  Vec3 where{0, 0, 0};        // the quad's centroid
  double source_turn = 0;     // degrees: the least turn from the source normals under its samples
  double neighbour_turn = 0;  // degrees: the least turn from the quads beside it (0: none)
};

inline constexpr double default_fold_degrees = 90;

// Every folded quad (once, by its worst corner triangle), in quad order. `ribs` and `mesh` are the
// grid's sources (the source normals are the ribs' faces at the samples' u). O(n m).
std::vector<GridFold> grid_folds(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                                 double max_turn_degrees = default_fold_degrees);

// Throws GeometryError "<stage>: the grid folds between ribs 74 and 75, samples 0 and 1 ...",
// naming the first fold, how many there are and what would work (a narrower grid, a backbone
// short of the corner), when grid_folds finds any.
void check_folds(const Mesh& mesh, const Ribs& ribs, const Grid& grid, std::string_view stage,
                 double max_turn_degrees = default_fold_degrees);

}  // namespace fishbone::geom
