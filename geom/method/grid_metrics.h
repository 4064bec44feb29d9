#pragma once
// The along-feature variation of a grid's patch (DESIGN.md, "Metrics"): for every trajectory
// column and every strip, the spread of the normal jumps of its edges along the feature. The
// paper's point is that on a feature-aligned grid the jumps repeat from rib to rib: the ideal
// pattern (every sample on the exact surface of a sweep) has zero variation even where H is not
// constant across the feature (a sharp crease, a blend with flat margins: there the normal
// noise, the spread of H over the faces, is not zero, but every jump along a column is the
// same). So this is the figure that isolates aliasing across the feature from the shape of the
// profile.
//
// Measured on the patch alone (patch_mesh(grid, options)): its interior edges only, so the
// seam into a target mesh is not part of it. Edge kinds, for samples (i, j):
//  - trajectory edges (i, j) - (i + 1, j): column j; an open grid's boundary columns 0 and m - 1
//    have no interior trajectory edge (count 0);
//  - rib edges (i, j) - (i, j + 1): strip j, interior ribs 1 .. n - 2;
//  - a loop grid (round a closed backbone): every rib's edges are interior, and the trajectory
//    edges (n - 1, j) - (0, j) count in column j;
//  - diagonals of the quads of strip j.
// Spread = the population standard deviation of the jumps (radians) over the ribs.

#include <span>
#include <vector>

#include "geom/method/grid.h"
#include "geom/method/patch.h"
#include "geom/metrics/metrics.h"

namespace fishbone::geom {

struct AlongFeatureVariation {
  std::vector<Statistics> columns;    // per column j: jumps of its trajectory edges over i
  std::vector<Statistics> rib_edges;  // per strip j: jumps of its interior rib edges over i
  std::vector<Statistics> diagonals;  // per strip j: jumps of its diagonals over i
  double column_spread_mean = 0;      // mean std_dev over the columns that have edges
  double column_spread_max = 0;
  double rib_edge_spread_max = 0;
  double diagonal_spread_max = 0;
};

// Throws GeometryError for a grid with fewer than 2 ribs or 2 samples.
AlongFeatureVariation along_feature_variation(const Grid& grid, const PatchOptions& options = {});

// The along-feature tilt of faces: per face, the angle in degrees between its normal and the
// plane orthogonal to the feature there, asin(|n . t|), t the normal of the rib plane whose
// station is nearest the face's centroid (ties: the first). It is the sag of the samples over
// the rib spacing: zero for the ideal pattern of a straight sweep (its faces contain the sweep
// direction), and the same figure for an input region and a patch. Degenerate faces are
// skipped. O(faces x ribs).
Statistics along_feature_tilt(const Mesh& mesh, std::span<const FaceHandle> faces,
                              const Grid& grid);
// The same over the faces of the grid's patch (patch_mesh(grid, options)).
Statistics along_feature_tilt(const Grid& grid, const PatchOptions& options = {});

}  // namespace fishbone::geom
