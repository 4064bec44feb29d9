#pragma once
// Walking a rib between two rib coordinates, forward or backward, across a closed rib's seam:
// the helpers the grid, its smoothing and the stitch share (geom/method/ribs.h has the single-u
// helpers). u values here are "unwrapped": on a closed rib, u and u + perimeter are the same
// point, and a range [lo, hi] may run past the seam (hi - lo <= perimeter).

#include <cstddef>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/method/ribs.h"

namespace fishbone::geom {

// A rib point met on the way: its index in rib.points and its unwrapped u.
struct RibStep {
  std::size_t point = 0;
  double u = 0;
};

// The rib points strictly between u0 and u1, in the order met travelling from u0 to u1 (either
// may be the larger). Zero-length segments give repeated positions; nothing is removed.
// Preconditions: rib.contains(u0) and rib.contains(u1); on a closed rib |u1 - u0| <= perimeter.
std::vector<RibStep> rib_points_between(const Rib& rib, double u0, double u1);

// The u in [lo, hi] (lo <= hi) of the rib point nearest to p: the nearest point of the rib's
// segments clipped to the range (ties: the smaller u). Same preconditions.
double nearest_u_between(const Rib& rib, const Vec3& p, double lo, double hi);

}  // namespace fishbone::geom
