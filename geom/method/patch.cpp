#include "geom/method/patch.h"

#include <algorithm>
#include <cmath>

#include "geom/mesh/errors.h"

namespace fishbone::geom {

namespace {

bool forward_diagonal(const Grid& grid, Diagonal diagonal, std::size_t i, std::size_t j) {
  switch (diagonal) {
    case Diagonal::forward:
      return true;
    case Diagonal::backward:
      return false;
    case Diagonal::alternate:
      return (i + j) % 2 == 0;
    case Diagonal::shorter: {
      const std::size_t k = (i + 1) % grid.rib_count;
      const double d_forward = (grid.at(k, j + 1).position - grid.at(i, j).position).norm();
      const double d_backward = (grid.at(i, j + 1).position - grid.at(k, j).position).norm();
      return d_forward <= d_backward * (1 + 1e-12);
    }
  }
  return true;
}

}  // namespace

std::size_t canonical_sample(const Grid& grid, std::size_t i, std::size_t j) {
  if (grid.ring && j == grid.sample_count - 1) j = 0;
  return grid.index(i, j);
}

std::vector<PatchTriangle> patch_triangles(const Grid& grid, const PatchOptions& options) {
  std::vector<PatchTriangle> triangles;
  if (grid.rib_count < 2 || grid.sample_count < 2) return triangles;
  const std::size_t strips = grid.loop ? grid.rib_count : grid.rib_count - 1;
  triangles.reserve(2 * strips * (grid.sample_count - 1));
  for (std::size_t i = 0; i < strips; ++i)
    for (std::size_t j = 0; j + 1 < grid.sample_count; ++j) {
      const std::size_t k = (i + 1) % grid.rib_count;  // rib 0 after rib n - 1 of a loop grid
      // Counterclockwise corners of the quad (when not flipped).
      const std::size_t p00 = canonical_sample(grid, i, j);
      const std::size_t p10 = canonical_sample(grid, k, j);
      const std::size_t p11 = canonical_sample(grid, k, j + 1);
      const std::size_t p01 = canonical_sample(grid, i, j + 1);
      PatchTriangle first{p00, p10, p11}, second{p00, p11, p01};
      if (!forward_diagonal(grid, options.diagonal, i, j)) {
        first = {p00, p10, p01};
        second = {p10, p11, p01};
      }
      if (grid.flip) {
        std::swap(first[1], first[2]);
        std::swap(second[1], second[2]);
      }
      triangles.push_back(first);
      triangles.push_back(second);
    }
  return triangles;
}

std::vector<std::vector<std::size_t>> patch_boundary(const Grid& grid) {
  const std::size_t n = grid.rib_count, m = grid.sample_count;
  std::vector<std::vector<std::size_t>> loops;
  if (grid.ring) {
    // Rib 0's ring runs with decreasing j, rib n - 1's with increasing j (patch on the left).
    std::vector<std::size_t> first{grid.index(0, 0)}, last;
    for (std::size_t j = m - 2; j >= 1; --j) first.push_back(grid.index(0, j));
    for (std::size_t j = 0; j + 1 < m; ++j) last.push_back(grid.index(n - 1, j));
    loops.push_back(std::move(first));
    loops.push_back(std::move(last));
  } else if (grid.loop) {
    // Trajectory a with increasing i, b with decreasing i (patch on the left), both closed.
    std::vector<std::size_t> a, b{grid.index(0, m - 1)};
    for (std::size_t i = 0; i < n; ++i) a.push_back(grid.index(i, 0));
    for (std::size_t i = n - 1; i >= 1; --i) b.push_back(grid.index(i, m - 1));
    loops.push_back(std::move(a));
    loops.push_back(std::move(b));
  } else {
    std::vector<std::size_t> loop;
    for (std::size_t i = 0; i < n; ++i) loop.push_back(grid.index(i, 0));
    for (std::size_t j = 1; j < m; ++j) loop.push_back(grid.index(n - 1, j));
    for (std::size_t i = n - 1; i-- > 0;) loop.push_back(grid.index(i, m - 1));
    for (std::size_t j = m - 1; --j >= 1;) loop.push_back(grid.index(0, j));
    loops.push_back(std::move(loop));
  }
  if (grid.flip)
    for (auto& loop : loops) std::reverse(loop.begin() + 1, loop.end());
  return loops;
}

Mesh patch_mesh(const Grid& grid, const PatchOptions& options) {
  Mesh mesh;
  const std::size_t columns = grid.ring ? grid.sample_count - 1 : grid.sample_count;
  mesh.reserve(grid.rib_count * columns, 3 * grid.rib_count * columns,
               2 * grid.rib_count * columns);
  std::vector<VertexHandle> vertex(grid.samples.size());
  for (std::size_t i = 0; i < grid.rib_count; ++i)
    for (std::size_t j = 0; j < columns; ++j)
      vertex[grid.index(i, j)] = mesh.add_vertex(grid.at(i, j).position);
  for (const PatchTriangle& t : patch_triangles(grid, options)) {
    const FaceHandle face = mesh.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]);
    if (!face.is_valid())
      throw GeometryError("patch: the grid's triangles do not form a manifold (internal error)");
  }
  return mesh;
}

}  // namespace fishbone::geom
