#include "geom/method/sample_normals.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/metrics/metrics_detail.h"

namespace fishbone::geom {

SampleNormalSpread sample_normal_spread(const FaceNeighbourhood& region, const Grid& grid) {
  if (region.members == 0) throw GeometryError("sample normal spread: the region has no faces");
  std::vector<metrics_detail::Triangle> triangles;
  triangles.reserve(region.members);
  for (std::size_t f = 0; f < region.members; ++f) {
    std::array<Vec3, 3> p = region.faces[f].corners;
    std::array<int, 3> unused{};
    metrics_detail::canonicalize(p, unused);  // the normal's bits do not depend on the first corner
    triangles.push_back({p[0], p[1], p[2]});
  }
  const metrics_detail::TriangleTree tree(triangles);
  const std::size_t n = grid.rib_count, m = grid.sample_count;
  const std::size_t rows = grid.loop ? n : n - 1;  // quads along the feature
  const std::size_t strips = m - 1;  // (a ring grid's column m - 1 is its column 0 again)
  // The normal at every quad centre, row-major.
  std::vector<Vec3> normals(rows * strips);
  std::size_t hint = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const std::size_t next = (i + 1) % n;
    for (std::size_t j = 0; j < strips; ++j) {
      const Vec3 centre = (grid.at(i, j).position + grid.at(i, j + 1).position +
                           grid.at(next, j).position + grid.at(next, j + 1).position) /
                          4.0;
      const auto nearest = tree.nearest(centre, hint);
      hint = nearest.triangle;
      const auto& t = tree.triangle(nearest.triangle);
      normals[i * strips + j] = metrics_detail::unit_normal({t.a, t.b, t.c});
    }
  }
  SampleNormalSpread spread;
  double sum = 0;
  for (std::size_t j = 0; j < strips; ++j) {
    for (std::size_t i = 0; i < rows; ++i) {
      if (!grid.loop && (i == 0 || i + 1 == rows)) continue;
      const Vec3& before = normals[((i + rows - 1) % rows) * strips + j];
      const Vec3& after = normals[((i + 1) % rows) * strips + j];
      const Vec3 mean = before + after;
      if (metrics_detail::is_zero(mean)) continue;
      const double angle =
          metrics_detail::angle_between(normals[i * strips + j], mean) * 180.0 / std::numbers::pi;
      sum += angle * angle;
      spread.max_degrees = std::max(spread.max_degrees, angle);
      ++spread.points;
    }
  }
  if (spread.points > 0) spread.rms_degrees = std::sqrt(sum / static_cast<double>(spread.points));
  return spread;
}

}  // namespace fishbone::geom
