#include "geom/method/grid_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <numbers>

#include "geom/mesh/errors.h"

namespace fishbone::geom {

namespace {

enum class EdgeKind { trajectory, rib, diagonal };

struct EdgePlace {
  EdgeKind kind = EdgeKind::diagonal;
  std::size_t index = 0;  // column (trajectory edges) or strip (rib edges, diagonals)
};

// Where an edge between patch vertices a and b lies in the grid. Vertex k of patch_mesh is
// canonical sample k in row-major order: (k / columns, k % columns), where a ring grid has one
// column fewer (its column m - 1 is column 0).
// A loop grid's trajectory edges also join its last rib (rows - 1) to rib 0.
EdgePlace place(std::size_t a, std::size_t b, std::size_t columns, bool ring, std::size_t rows,
                bool loop) {
  const std::size_t ia = a / columns, ja = a % columns, ib = b / columns, jb = b % columns;
  const bool joins = loop && std::min(ia, ib) == 0 && std::max(ia, ib) == rows - 1;
  const std::size_t jlow = std::min(ja, jb), jhigh = std::max(ja, jb);
  const bool wraps = ring && jlow == 0 && jhigh == columns - 1;  // the strip closing the ring
  const std::size_t strip = wraps ? columns - 1 : jlow;
  if (ja == jb && (ia + 1 == ib || ib + 1 == ia || joins)) return {EdgeKind::trajectory, ja};
  if (ia == ib && (jhigh == jlow + 1 || wraps)) return {EdgeKind::rib, strip};
  return {EdgeKind::diagonal, strip};
}

double spread_mean(const std::vector<Statistics>& list) {
  double sum = 0;
  std::size_t used = 0;
  for (const Statistics& s : list)
    if (s.count > 0) {
      sum += s.std_dev;
      ++used;
    }
  return used == 0 ? 0 : sum / static_cast<double>(used);
}

double spread_max(const std::vector<Statistics>& list) {
  double worst = 0;
  for (const Statistics& s : list) worst = std::max(worst, s.std_dev);
  return worst;
}

}  // namespace

AlongFeatureVariation along_feature_variation(const Grid& grid, const PatchOptions& options) {
  if (grid.rib_count < 2 || grid.sample_count < 2)
    throw GeometryError("along_feature_variation: needs a grid of at least 2 x 2 samples");
  const Mesh patch = patch_mesh(grid, options);
  const std::size_t columns = grid.ring ? grid.sample_count - 1 : grid.sample_count;
  const std::size_t strips = grid.ring ? columns : columns - 1;
  std::vector<std::vector<double>> by_column(columns), by_rib_edge(strips), by_diagonal(strips);
  for (const EdgeHandle e : patch.edges()) {
    if (patch.is_boundary(e)) continue;
    const HalfedgeHandle h = patch.halfedge_handle(e, 0);
    const auto a = static_cast<std::size_t>(patch.from_vertex_handle(h).idx());
    const auto b = static_cast<std::size_t>(patch.to_vertex_handle(h).idx());
    const EdgePlace where = place(a, b, columns, grid.ring, grid.rib_count, grid.loop);
    const double jump = normal_jump(patch, e);
    switch (where.kind) {
      case EdgeKind::trajectory:
        by_column[where.index].push_back(jump);
        break;
      case EdgeKind::rib:
        by_rib_edge[where.index].push_back(jump);
        break;
      case EdgeKind::diagonal:
        by_diagonal[where.index].push_back(jump);
        break;
    }
  }
  AlongFeatureVariation result;
  for (const auto& jumps : by_column) result.columns.push_back(statistics(jumps));
  for (const auto& jumps : by_rib_edge) result.rib_edges.push_back(statistics(jumps));
  for (const auto& jumps : by_diagonal) result.diagonals.push_back(statistics(jumps));
  result.column_spread_mean = spread_mean(result.columns);
  result.column_spread_max = spread_max(result.columns);
  result.rib_edge_spread_max = spread_max(result.rib_edges);
  result.diagonal_spread_max = spread_max(result.diagonals);
  return result;
}

Statistics along_feature_tilt(const Mesh& mesh, std::span<const FaceHandle> faces,
                              const Grid& grid) {
  if (grid.stations.empty() || grid.planes.size() != grid.stations.size())
    throw GeometryError("along_feature_tilt: needs a grid with its stations and planes");
  std::vector<double> tilts;
  tilts.reserve(faces.size());
  for (const FaceHandle f : faces) {
    const Vec3 normal = face_normal(mesh, f);
    if (normal.sqrnorm() == 0) continue;
    const Vec3 c = face_centroid(mesh, f);
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < grid.stations.size(); ++i)
      if ((grid.stations[i] - c).sqrnorm() < (grid.stations[nearest] - c).sqrnorm()) nearest = i;
    const double along =
        std::min(1.0, std::abs(OpenMesh::dot(normal, grid.planes[nearest].normal)));
    tilts.push_back(std::asin(along) * 180 / std::numbers::pi);
  }
  return statistics(tilts);
}

Statistics along_feature_tilt(const Grid& grid, const PatchOptions& options) {
  const Mesh patch = patch_mesh(grid, options);
  std::vector<FaceHandle> faces(patch.faces_begin(), patch.faces_end());
  return along_feature_tilt(patch, faces, grid);
}

}  // namespace fishbone::geom
