#include "geom/method/smooth.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/method/rib_range.h"

namespace fishbone::geom {

namespace {

// One Jacobi step: new u for every free sample from the current positions.
std::vector<double> step(const Ribs& ribs, const Grid& grid, double weight) {
  const std::size_t n = grid.rib_count, m = grid.sample_count;
  std::vector<double> u(grid.samples.size());
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = grid.samples[k].u;
  const std::size_t first = grid.loop ? 0 : 1, end = grid.loop ? n : n - 1;
  for (std::size_t i = first; i < end; ++i) {
    const Rib& rib = ribs.ribs[i];
    const std::size_t before = (i + n - 1) % n, after = (i + 1) % n;  // wrap on a loop grid
    for (std::size_t j = 1; j + 1 < m; ++j) {
      const GridSample& here = grid.at(i, j);
      const Vec3 middle = 0.5 * (grid.at(before, j).position + grid.at(after, j).position);
      const Vec3 target = here.position + weight * (middle - here.position);
      // The neighbourhood keeps the samples of the rib in order (Jacobi: each sample's range
      // ends halfway to its neighbours' current u, so no two can cross in one step).
      const double previous = grid.at(i, j - 1).u, next = grid.at(i, j + 1).u;
      const double a = 0.5 * (previous + here.u), b = 0.5 * (here.u + next);
      u[grid.index(i, j)] = nearest_u_between(rib, target, std::min(a, b), std::max(a, b));
    }
  }
  return u;
}

}  // namespace

Grid smooth(const Mesh& mesh, const Ribs& ribs, const Grid& grid, const SmoothOptions& options) {
  if (!(options.weight > 0 && options.weight <= 1))
    throw ArgumentError(
        "weight", fmt::format("smooth: weight must be in (0, 1], got {:.4g}", options.weight));
  check_grid_sources(mesh, ribs, grid, "smooth");
  Grid result = grid;
  for (std::size_t iteration = 0; iteration < options.iterations; ++iteration) {
    const std::vector<double> u = step(ribs, result, options.weight);
    const std::size_t first = result.loop ? 0 : 1;
    const std::size_t end = result.loop ? result.rib_count : result.rib_count - 1;
    for (std::size_t i = first; i < end; ++i) {
      const Rib& rib = ribs.ribs[i];
      for (std::size_t j = 1; j + 1 < result.sample_count; ++j) {
        GridSample& sample = result.samples[result.index(i, j)];
        sample.u = u[result.index(i, j)];
        sample.position = rib.position_at(sample.u);
        sample.where = surface_point_at(mesh, rib, sample.u);
      }
    }
  }
  // A grid on the smooth fit stays on it: the moved samples are placed again from their u.
  if (result.surface == GridSurface::smooth && options.iterations > 0)
    place_on_fit(mesh, ribs, result, result.fit.options);
  return result;
}

}  // namespace fishbone::geom
