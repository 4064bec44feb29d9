#include "geom/stitch/triangulate.h"

#include <cmath>
#include <cstddef>
#include <limits>

namespace fishbone::geom {

double orient(const PolygonPoint& a, const PolygonPoint& b, const PolygonPoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

double shape_quality(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double twice_area = OpenMesh::cross(b - a, c - a).norm();
  const double squares = (b - a).sqrnorm() + (c - b).sqrnorm() + (a - c).sqrnorm();
  return squares > 0 ? 2 * std::sqrt(3.0) * twice_area / squares : 0;
}

namespace {

bool inside_or_on(const PolygonPoint& p, const PolygonPoint& a, const PolygonPoint& b,
                  const PolygonPoint& c, double tolerance) {
  return orient(a, b, p) >= -tolerance && orient(b, c, p) >= -tolerance &&
         orient(c, a, p) >= -tolerance;
}

}  // namespace

std::optional<std::vector<Triangle>> ear_clip(std::vector<int> polygon,
                                              std::span<const PolygonPoint> points,
                                              const EarClipOptions& options) {
  const double tolerance = options.tolerance;
  const auto at = [&](int k) -> const PolygonPoint& { return points[static_cast<std::size_t>(k)]; };
  std::vector<Triangle> triangles;
  while (polygon.size() > 3) {
    const std::size_t n = polygon.size();
    std::size_t best = n, fallback = n, most_convex_corner = 0;
    double best_quality = -1, fallback_quality = -1;
    double most_convex = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const int ia = polygon[(i + n - 1) % n], ib = polygon[i], ic = polygon[(i + 1) % n];
      const PolygonPoint &a = at(ia), &b = at(ib), &c = at(ic);
      const double turn = orient(a, b, c);
      if (turn > most_convex) {
        most_convex = turn;
        most_convex_corner = i;
      }
      if (turn <= tolerance) continue;
      const double quality = shape_quality(a.position, b.position, c.position);
      if (quality > fallback_quality) {
        fallback_quality = quality;
        fallback = i;
      }
      bool empty = true;
      for (std::size_t k = 0; k < n && empty; ++k) {
        if (k == i || k == (i + 1) % n || k == (i + n - 1) % n) continue;
        empty = !inside_or_on(at(polygon[k]), a, b, c, tolerance);
      }
      if (!empty || (options.may_join && !options.may_join(ia, ic))) continue;
      if (quality > best_quality) {
        best_quality = quality;
        best = i;
      }
    }
    if (best == n && options.no_ear == NoEar::give_up) return std::nullopt;
    const std::size_t ear = best < n ? best : fallback < n ? fallback : most_convex_corner;
    triangles.push_back({polygon[(ear + n - 1) % n], polygon[ear], polygon[(ear + 1) % n]});
    polygon.erase(polygon.begin() + static_cast<std::ptrdiff_t>(ear));
  }
  if (options.no_ear == NoEar::give_up &&
      orient(at(polygon[0]), at(polygon[1]), at(polygon[2])) <= tolerance)
    return std::nullopt;
  triangles.push_back({polygon[0], polygon[1], polygon[2]});
  return triangles;
}

}  // namespace fishbone::geom
