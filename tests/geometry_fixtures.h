#pragma once
// What the method's tests share: the samplings and seeds of the property tests, ribs cut along
// a backbone, and a flat square mesh with exact answers.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geom/backbone.h"
#include "geom/mesh.h"
#include "geom/ribs.h"
#include "geom/shapes.h"

namespace fishbone::test {

inline constexpr std::array<geom::Sampling, 3> samplings{
    geom::Sampling::aligned, geom::Sampling::random, geom::Sampling::decimated};
inline constexpr std::array<std::uint64_t, 3> seeds{1, 2, 12345};

// `count` ribs of the given reach along the backbone (or the interpolating backbone through
// the points).
inline geom::Ribs cut_along(const geom::Mesh& mesh, const geom::Backbone& backbone,
                            std::size_t count, double reach) {
  geom::CutOptions options;
  options.stations = geom::StationSpec::by_count(count);
  options.reach = reach;
  return geom::cut(mesh, backbone, options);
}
inline geom::Ribs cut_along(const geom::Mesh& mesh, const std::vector<geom::Vec3>& through,
                            std::size_t count, double reach) {
  return cut_along(mesh, geom::make_backbone(through, {}), count, reach);
}

// The square [-half, half]^2 in z = 0, n x n quads each split along (i, j) - (i + 1, j + 1),
// normals +z.
inline geom::Mesh flat_square(int n, double half) {
  geom::Mesh mesh;
  std::vector<geom::VertexHandle> vertices;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      vertices.push_back(
          mesh.add_vertex(geom::Vec3(-half + 2 * half * i / n, -half + 2 * half * j / n, 0)));
  const auto at = [&](int i, int j) { return vertices[static_cast<std::size_t>(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return mesh;
}

}  // namespace fishbone::test
