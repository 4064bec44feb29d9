#include "geom/method/rib_range.h"

#include <algorithm>
#include <limits>

#include "geom/method/plane_cut.h"

namespace fishbone::geom {

namespace {

// Walks the segments of a rib forward from the one holding `from`, handing each segment's index
// and the unwrapped u of its first point to `visit` until `visit` returns false. On a closed rib
// the walk goes on past the seam (the last point repeats the first), at most twice around.
template <typename Visit>
void walk_segments(const Rib& rib, double from, Visit visit) {
  const std::size_t segments = rib.points.size() - 1;
  double base = rib.closed ? from - rib.normalize(from) : 0.0;
  std::size_t k = rib.segment_at(from);
  for (std::size_t steps = 0; steps <= 2 * segments + 2; ++steps) {
    if (!visit(k, base)) return;
    if (++k == segments) {
      if (!rib.closed) return;
      k = 0;
      base += rib.length();
    }
  }
}

}  // namespace

std::vector<RibStep> rib_points_between(const Rib& rib, double u0, double u1) {
  const bool forward = u0 <= u1;
  const double lo = forward ? u0 : u1;
  const double hi = forward ? u1 : u0;
  std::vector<RibStep> steps;
  walk_segments(rib, lo, [&](std::size_t k, double base) {
    const double u = rib.points[k + 1].u + base;
    if (!(u < hi)) return false;
    if (u > lo) steps.push_back(RibStep{k + 1, u});
    return true;
  });
  if (!forward) std::reverse(steps.begin(), steps.end());
  return steps;
}

double nearest_u_between(const Rib& rib, const Vec3& p, double lo, double hi) {
  double best = std::numeric_limits<double>::infinity();
  double best_u = lo;
  walk_segments(rib, lo, [&](std::size_t k, double base) {
    const double ua = rib.points[k].u + base;
    const double ub = rib.points[k + 1].u + base;
    if (ua > hi) return false;
    const double from = std::max(ua, lo), to = std::min(ub, hi);
    if (from <= to) {
      const Vec3& a = rib.points[k].position;
      const Vec3& b = rib.points[k + 1].position;
      const double du = ub - ua;
      // The clipped piece of the segment, as points; its nearest point to p, back to u.
      const Vec3 start = du > 0 ? a + ((from - ua) / du) * (b - a) : a;
      const Vec3 end = du > 0 ? a + ((to - ua) / du) * (b - a) : a;
      const Vec3 q = nearest_on_segment(start, end, p);
      const double d2 = (q - p).sqrnorm();
      const double length = (end - start).norm();
      const double u = length > 0 ? from + (to - from) * ((q - start).norm() / length) : from;
      if (d2 < best || (d2 == best && u < best_u)) {
        best = d2;
        best_u = u;
      }
    }
    return ub < hi;
  });
  return std::clamp(best_u, lo, hi);
}

}  // namespace fishbone::geom
