#include "geom/method/grid_folds.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include "geom/mesh/errors.h"

namespace fishbone::geom {

namespace {

double turn_degrees(const Vec3& a, const Vec3& b) {
  const double c = OpenMesh::dot(a, b) / (a.norm() * b.norm());
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / std::numbers::pi;
}

// A normal, or none where the vectors are (nearly) parallel or vanish.
std::optional<Vec3> normal_of(const Vec3& e1, const Vec3& e2) {
  const Vec3 n = OpenMesh::cross(e1, e2);
  const double scale = e1.sqrnorm() + e2.sqrnorm();
  if (!(n.norm() > 1e-9 * scale)) return std::nullopt;
  return n;
}

struct Quad {
  std::array<std::size_t, 4> corners;  // (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)
};

Quad quad_at(const Grid& grid, std::size_t i, std::size_t j) {
  const std::size_t k = (i + 1) % grid.rib_count;
  return {{grid.index(i, j), grid.index(k, j), grid.index(k, j + 1), grid.index(i, j + 1)}};
}

}  // namespace

std::vector<GridFold> grid_folds(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                                 double max_turn_degrees) {
  std::vector<GridFold> folds;
  const std::size_t n = grid.rib_count, m = grid.sample_count;
  if (n < 2 || m < 2 || ribs.ribs.size() != n) return folds;
  const std::size_t strips = grid.loop ? n : n - 1;  // quads along the trajectories
  const double sign = grid.flip ? -1.0 : 1.0;
  const auto position = [&](std::size_t s) { return grid.samples[s].position; };
  // The source's normal under each sample: the rib's face at its u.
  std::vector<Vec3> source(grid.samples.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Rib& rib = ribs.ribs[i];
    for (std::size_t j = 0; j < m; ++j)
      source[grid.index(i, j)] = face_normal(mesh, rib.faces[rib.segment_at(grid.at(i, j).u)]);
  }
  // Each quad's normal (the cross of its diagonals: the mean of either split's triangles).
  std::vector<std::optional<Vec3>> quad_normal(strips * (m - 1));
  for (std::size_t i = 0; i < strips; ++i)
    for (std::size_t j = 0; j + 1 < m; ++j) {
      const Quad q = quad_at(grid, i, j);
      const auto n_q = normal_of(position(q.corners[2]) - position(q.corners[0]),
                                 position(q.corners[3]) - position(q.corners[1]));
      if (n_q) quad_normal[i * (m - 1) + j] = sign * *n_q;
    }
  for (std::size_t i = 0; i < strips; ++i)
    for (std::size_t j = 0; j + 1 < m; ++j) {
      const Quad q = quad_at(grid, i, j);
      std::vector<Vec3> beside;
      const bool has_before = grid.loop || i > 0, has_after = grid.loop || i + 1 < strips;
      if (has_before)
        if (const auto& b = quad_normal[((i + strips - 1) % strips) * (m - 1) + j])
          beside.push_back(*b);
      if (has_after)
        if (const auto& b = quad_normal[((i + 1) % strips) * (m - 1) + j]) beside.push_back(*b);
      std::optional<GridFold> worst;
      for (std::size_t c = 0; c < 4; ++c) {
        const Vec3 p = position(q.corners[c]);
        const auto n_t =
            normal_of(position(q.corners[(c + 1) % 4]) - p, position(q.corners[(c + 3) % 4]) - p);
        if (!n_t) continue;
        const Vec3 normal = sign * *n_t;
        double from_source = 180;
        for (const std::size_t s : q.corners)
          from_source = std::min(from_source, turn_degrees(normal, source[s]));
        if (from_source <= max_turn_degrees) continue;
        double from_beside = beside.empty() ? 0 : 180;
        for (const Vec3& b : beside) from_beside = std::min(from_beside, turn_degrees(normal, b));
        if (!beside.empty() && from_beside <= max_turn_degrees) continue;
        if (worst && worst->source_turn >= from_source) continue;
        Vec3 centroid(0, 0, 0);
        for (const std::size_t s : q.corners) centroid += 0.25 * position(s);
        worst = GridFold{i, j, centroid, from_source, from_beside};
      }
      if (worst) folds.push_back(*worst);
    }
  return folds;
}

void check_folds(const Mesh& mesh, const Ribs& ribs, const Grid& grid, std::string_view stage,
                 double max_turn_degrees) {
  const std::vector<GridFold> folds = grid_folds(mesh, ribs, grid, max_turn_degrees);
  if (folds.empty()) return;
  const GridFold& f = folds.front();
  const std::size_t n = grid.rib_count;
  const bool at_end = !grid.loop && (f.rib < 2 || f.rib + 3 > n);
  throw GeometryError(fmt::format(
      "{}: the grid folds between ribs {} and {}, samples {} and {} (at ({:.4g}, {:.4g}, "
      "{:.4g})): a face there turns {:.1f} degrees from the mesh's faces under its samples{} "
      "(more than {:g}; {} folded quad{} in all): the ribs cross the surface at a grazing angle "
      "there and their samples bunch up and run back; {}",
      stage, f.rib, (f.rib + 1) % n, f.sample, f.sample + 1, f.where[0], f.where[1], f.where[2],
      f.source_turn,
      f.neighbour_turn > 0
          ? fmt::format(" and {:.1f} from the grid's faces beside it along the trajectories",
                        f.neighbour_turn)
          : std::string(),
      max_turn_degrees, folds.size(), folds.size() == 1 ? "" : "s",
      at_end ? "narrow the grid (trajectories nearer the crest), or stop the backbone short of "
               "the corner there (its end ribs are the ones that fold)"
             : "narrow the grid (trajectories nearer the crest) or move the backbone onto the "
               "feature there, so the ribs cross the surface more steeply"));
}

}  // namespace fishbone::geom
