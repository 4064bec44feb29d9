#pragma once
// The triangle soup: points and triangles indexing them, the form every mesh reader produces
// before a Mesh is built (geom/mesh/validate.h) and the form the stitch's cut, seam and face
// replacement exchange (geom/stitch/). One Triangle type and one edge key for all of them.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "geom/mesh/mesh.h"

namespace fishbone::geom {

// Three point indices, counterclockwise seen from the side the normal points to.
using Triangle = std::array<int, 3>;

// A triangle soup: points and triangles indexing them (0-based).
struct IndexedTriangles {
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
};

// A 64-bit key of the directed edge a -> b (two 32-bit indices), for hash sets and maps.
inline std::uint64_t directed_edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// The same key for a -> b and b -> a.
inline std::uint64_t undirected_edge_key(int a, int b) {
  return directed_edge_key(std::min(a, b), std::max(a, b));
}

}  // namespace fishbone::geom
