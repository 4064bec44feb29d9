#pragma once
// The spread of the surface normals along a grid's trajectories, measured at the grid's own
// points (issue 11, "Before/after that compare"). Normal noise (the spread of H over faces) of a
// randomly sampled source and of a resampled patch is not comparable: H sums a face's edge
// jumps, so it grows as faces shrink, and the source's small faces and the patch's large ones
// give figures of different meanings. This figure reads both surfaces at the same places: the
// centre of every quad of the grid (the mean of its four samples), where it takes the normal of
// the region's face nearest that point; along each strip of quads (between two trajectory
// columns) it compares each normal with the mean of its two neighbours along the feature. So it
// is zero on any sweep sampled along straight rulings (a straight blend, a crease side),
// second order in the station spacing on a curved feature, and the same measure for the source
// (its faces under the grid) and the result (the grid's patch): a repaired feature shows as a
// fall.

#include <cstddef>

#include "geom/method/grid.h"
#include "geom/metrics/metrics.h"

namespace fishbone::geom {

struct SampleNormalSpread {
  std::size_t points = 0;  // quad centres with two neighbours along their strip
  double rms_degrees = 0;  // RMS over them of the angle between the normal and the normalised
                           // mean of its neighbours' normals (degrees)
  double max_degrees = 0;
};

// The spread over `region`'s member faces (the faces of a mesh that hold the grid's region: the
// source's faces a stitch would replace, or the patch faces in a stitched mesh). Quad (i, j)'s
// neighbours are quads (i - 1, j) and (i + 1, j) (round a loop grid every quad has both); an
// open grid's first and last rows of quads have one and are not counted. Between equally near
// faces the choice is deterministic (the search order of geom/metrics's triangle tree). Throws
// GeometryError for a region without faces.
SampleNormalSpread sample_normal_spread(const FaceNeighbourhood& region, const Grid& grid);

}  // namespace fishbone::geom
