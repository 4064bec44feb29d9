#pragma once
// The stitch's one polygon triangulator: ear clipping, best-shaped ear first. The cut
// (geom/stitch/mesh_cut.h) triangulates the regions of each touched face with it, the seam
// (geom/stitch/stitch_seam.h) the polygon a crossing's star leaves; they differ only in the
// options: the cut must always succeed (a polygon too degenerate for a proper ear is still
// triangulated), the seam gives up instead and forbids diagonals that are already edges.

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/triangle_soup.h"

namespace fishbone::geom {

// A polygon corner: where it is in the polygon's plane (x, y: counterclockwise polygons turn
// left) and in space (where an ear's shape is judged).
struct PolygonPoint {
  double x = 0, y = 0;
  Vec3 position{0, 0, 0};
};

// Twice the signed area of the triangle a, b, c in the plane: > 0 when it turns left.
double orient(const PolygonPoint& a, const PolygonPoint& b, const PolygonPoint& c);

// 4 sqrt(3) area / sum of squared edge lengths: 1 for equilateral, 0 for degenerate.
double shape_quality(const Vec3& a, const Vec3& b, const Vec3& c);

// What ear_clip does when no corner is a proper ear (a strictly convex corner beyond the
// tolerance whose triangle holds no other polygon point, not even on its diagonal, and whose
// diagonal may be made).
enum class NoEar {
  clip_anyway,  // clip the best-shaped convex corner, else the most convex one: never fails
  give_up,      // return nothing (also when the last triangle does not turn left)
};

struct EarClipOptions {
  // Orientation tolerance, in the plane's squared units: corners and points this close to a
  // line count as on it (rounding must not turn a point on an ear's diagonal into one just
  // outside it, which would leave a zero-area triangle behind).
  double tolerance = 0;
  NoEar no_ear = NoEar::clip_anyway;
  // Whether the diagonal between points a and c (indices into `points`) may be made; empty:
  // every diagonal may.
  std::function<bool(int a, int c)> may_join;
};

// The triangles of the simple counterclockwise polygon `polygon` (indices into `points`, at
// least 3), as index triples of `points`, counterclockwise. Among the proper ears the one of
// best shape in space is clipped first (the first such corner of the polygon on a tie).
// Nothing only with NoEar::give_up.
std::optional<std::vector<Triangle>> ear_clip(std::vector<int> polygon,
                                              std::span<const PolygonPoint> points,
                                              const EarClipOptions& options = {});

}  // namespace fishbone::geom
