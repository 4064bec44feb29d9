// The open cylinder generator and its exact reference surface (geom/shapes/shapes.h).
// Parameter domain (theta, z): theta around (the across-feature direction), z along the axis.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "geom/mesh/random.h"
#include "geom/shapes/shape_detail.h"
#include "geom/shapes/shapes.h"

namespace fishbone::geom {
namespace {

constexpr double two_pi = 2 * M_PI;

class CylinderSurface final : public ReferenceSurface {
 public:
  CylinderSurface(double radius, double length) : radius_(radius), half_length_(length / 2) {}

  // Radial projection onto the circle, z clamped to the tube's extent. A point on the axis
  // projects along +x (any direction is nearest).
  ClosestPoint closest(const Vec3& query) const override {
    const double rho = std::hypot(query[0], query[1]);
    const Vec3 normal = rho > 0 ? Vec3(query[0] / rho, query[1] / rho, 0) : Vec3(1, 0, 0);
    const double z = std::clamp(query[2], -half_length_, half_length_);
    const Vec3 point(radius_ * normal[0], radius_ * normal[1], z);
    return {point, normal, (query - point).norm()};
  }

  std::string describe() const override {
    return fmt::format("cylinder radius {} length {}", radius_, 2 * half_length_);
  }

 private:
  double radius_;
  double half_length_;
};

struct CylinderGrid {
  int segments;  // n, columns around
  int rings;     // m, cells along (m + 1 rings of vertices)
};

CylinderGrid cylinder_grid(const CylinderParams& params, const ShapeOptions& options) {
  const double cells = static_cast<double>(options.faces) / 2;
  if (params.segments > 0) {
    const long rings = std::max(1L, std::lround(cells / params.segments));
    return {params.segments, static_cast<int>(rings)};
  }
  // Around spacing 2 pi r / n equal to the along spacing length / m over the stretch factor.
  const double stretch = detail::along_stretch(options.sampling);
  const double ideal_segments = std::sqrt(cells * two_pi * params.radius * stretch / params.length);
  const detail::GridCounts counts =
      detail::choose_grid(cells, ideal_segments, cells / ideal_segments, 3, 1, detail::Parity::any);
  return {static_cast<int>(counts.first), static_cast<int>(counts.second)};
}

void check(const CylinderParams& params, const ShapeOptions& options) {
  detail::require_positive("cylinder", "radius", params.radius);
  detail::require_positive("cylinder", "length", params.length);
  detail::require_budget("cylinder", options);
  if (params.segments < 0 || params.segments == 1 || params.segments == 2) {
    throw ArgumentError(
        "segments", fmt::format("cylinder: segments must be 0 (from the budget) or >= 3 (got {})",
                                params.segments));
  }
  if (params.segments > 0 && options.faces < 2 * static_cast<std::size_t>(params.segments)) {
    throw ArgumentError(
        "segments", fmt::format("cylinder: {} segments need a face budget of at least {} (got {})",
                                params.segments, 2 * params.segments, options.faces));
  }
}

// Ring j of m + 1 at height z_j; its n points at angle (i + offset_i) 2 pi / n.
Vec3 cylinder_point(double radius, double theta, double z) {
  return Vec3(radius * std::cos(theta), radius * std::sin(theta), z);
}

double ring_height(const CylinderParams& params, int ring, int rings) {
  return params.length * (static_cast<double>(ring) / rings - 0.5);
}

// Aligned and random: a (theta, z) lattice, jittered for random (boundary rings only in theta).
Mesh lattice_cylinder(const CylinderParams& params, const CylinderGrid& grid, bool random,
                      RandomEngine& engine) {
  const int n = grid.segments;
  const int m = grid.rings;
  const double step_theta = two_pi / n;
  const double step_z = params.length / m;
  Mesh mesh;
  mesh.reserve(static_cast<std::size_t>(n) * (m + 1), 3 * static_cast<std::size_t>(n) * m,
               2 * static_cast<std::size_t>(n) * m);
  std::vector<VertexHandle> vertices;
  std::vector<detail::Point2> domain;  // (theta, z) of every vertex
  vertices.reserve(static_cast<std::size_t>(n) * (m + 1));
  domain.reserve(static_cast<std::size_t>(n) * (m + 1));
  for (int ring = 0; ring <= m; ++ring) {
    const bool boundary = ring == 0 || ring == m;
    for (int column = 0; column < n; ++column) {
      double theta = column * step_theta;
      double z = ring_height(params, ring, m);
      if (random) {
        theta += detail::jitter(engine) * step_theta;
        if (!boundary) z += detail::jitter(engine) * step_z;
      }
      vertices.push_back(mesh.add_vertex(cylinder_point(params.radius, theta, z)));
      domain.push_back({theta, z});
    }
  }
  auto index = [&](int column, int ring) {
    return static_cast<std::size_t>(ring) * n + static_cast<std::size_t>(column % n);
  };
  // Column n is column 0 one turn later.
  auto position = [&](int column, int ring) {
    detail::Point2 p = domain[index(column, ring)];
    if (column == n) p.u += two_pi;
    return p;
  };
  for (int ring = 0; ring < m; ++ring) {
    for (int column = 0; column < n; ++column) {
      const bool other_diagonal = random && coin_flip(engine);
      // (theta, z) counter-clockwise is outward (d/dtheta x d/dz points away from the axis).
      detail::add_jittered_quad(
          mesh,
          {vertices[index(column, ring)], vertices[index(column + 1, ring)],
           vertices[index(column + 1, ring + 1)], vertices[index(column, ring + 1)]},
          {position(column, ring), position(column + 1, ring), position(column + 1, ring + 1),
           position(column, ring + 1)},
          other_diagonal, false);
    }
  }
  return mesh;
}

// Decimated: every ring shifted around by its own phase, consecutive rings zipped.
Mesh decimated_cylinder(const CylinderParams& params, const CylinderGrid& grid,
                        RandomEngine& engine) {
  const int n = grid.segments;
  const int m = grid.rings;
  const double step_theta = two_pi / n;
  Mesh mesh;
  mesh.reserve(static_cast<std::size_t>(n) * (m + 1), 3 * static_cast<std::size_t>(n) * m,
               2 * static_cast<std::size_t>(n) * m);
  std::vector<detail::Row> rings(static_cast<std::size_t>(m) + 1);
  for (int ring = 0; ring <= m; ++ring) {
    const double phase = uniform01(engine);
    const double z = ring_height(params, ring, m);
    for (int column = 0; column < n; ++column) {
      const double theta = (column + phase) * step_theta;
      const VertexHandle vertex = mesh.add_vertex(cylinder_point(params.radius, theta, z));
      rings[static_cast<std::size_t>(ring)].push_back({vertex, theta});
    }
  }
  // Rows run around (t = theta), levels go up the axis (w = z): the helpers' (t, w) orientation
  // is the outward (theta, z) orientation.
  for (std::size_t ring = 0; ring + 1 < rings.size(); ++ring) {
    detail::zip_closed(mesh, rings[ring], rings[ring + 1], two_pi, false);
  }
  return mesh;
}

}  // namespace

Shape cylinder(const CylinderParams& params, const ShapeOptions& options) {
  check(params, options);
  const CylinderGrid grid = cylinder_grid(params, options);
  RandomEngine engine(options.seed);
  Shape shape;
  shape.mesh = options.sampling == Sampling::decimated
                   ? decimated_cylinder(params, grid, engine)
                   : lattice_cylinder(params, grid, options.sampling == Sampling::random, engine);
  shape.reference = std::make_shared<CylinderSurface>(params.radius, params.length);
  return shape;
}

}  // namespace fishbone::geom
