// The crease generator and its exact reference surface (geom/shapes/shapes.h).
// Parameter domain (x, s): x along the crease, s the signed arc length across it; the map
// (x, s) -> (x, s sin a, -|s| cos a) folds the strip into the two squares, so any (x, s) lands
// exactly on one of the planes, and a triangle with corners on both sides of s = 0 straddles
// the crease.

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "geom/mesh/random.h"
#include "geom/shapes/shape_detail.h"
#include "geom/shapes/shapes.h"

namespace fishbone::geom {
namespace {

class CreaseSurface final : public ReferenceSurface {
 public:
  CreaseSurface(double angle_degrees, double size)
      : angle_degrees_(angle_degrees),
        size_(size),
        sine_(std::sin(angle_degrees * M_PI / 360)),
        cosine_(std::cos(angle_degrees * M_PI / 360)) {}

  // Nearest point of each square (project onto its plane, clamp to the square in (x, s)); the
  // nearer wins, ties (the crease's normal cone) go to the square on the query's side of y = 0.
  ClosestPoint closest(const Vec3& query) const override {
    const ClosestPoint positive = on_square(query, 1);
    const ClosestPoint negative = on_square(query, -1);
    if (positive.distance < negative.distance) return positive;
    if (negative.distance < positive.distance) return negative;
    return query[1] >= 0 ? positive : negative;
  }

  std::string describe() const override {
    return fmt::format("crease angle {} degrees size {}", angle_degrees_, size_);
  }

 private:
  // Square `side` (+1: y > 0): points x e_x + s d with d = (0, side sin a, -cos a), s in
  // [0, size]; its upward normal is (0, side cos a, sin a).
  ClosestPoint on_square(const Vec3& query, int side) const {
    const Vec3 direction(0, side * sine_, -cosine_);
    const Vec3 normal(0, side * cosine_, sine_);
    const double x = std::clamp(query[0], -size_ / 2, size_ / 2);
    const double s = std::clamp(OpenMesh::dot(query, direction), 0.0, size_);
    const Vec3 point = Vec3(x, 0, 0) + s * direction;
    return {point, normal, (query - point).norm()};
  }

  double angle_degrees_;
  double size_;
  double sine_;
  double cosine_;
};

void check(const CreaseParams& params, const ShapeOptions& options) {
  if (!(std::isfinite(params.angle_degrees) && params.angle_degrees > 0 &&
        params.angle_degrees < 180)) {
    throw ArgumentError("angle", fmt::format("crease: angle must be in (0, 180) degrees (got {})",
                                             params.angle_degrees));
  }
  detail::require_positive("crease", "size", params.size);
  detail::require_budget("crease", options);
}

struct CreaseGrid {
  int along;   // nx cells along x
  int across;  // ns cells across s in [-size, size]
};

// Across spacing 2 size / ns; along spacing size / nx = stretch x across spacing.
CreaseGrid crease_grid(const CreaseParams& params, const ShapeOptions& options) {
  const double cells = static_cast<double>(options.faces) / 2;
  const double stretch = detail::along_stretch(options.sampling);
  const double ideal_across = std::sqrt(2 * cells * stretch);
  const bool odd = params.aliased && options.sampling == Sampling::aligned;
  const detail::GridCounts counts =
      detail::choose_grid(cells, cells / ideal_across, ideal_across, 1, odd ? 3 : 2,
                          odd ? detail::Parity::odd : detail::Parity::even);
  return {static_cast<int>(counts.first), static_cast<int>(counts.second)};
}

class CreaseMap {
 public:
  explicit CreaseMap(const CreaseParams& params)
      : size_(params.size),
        sine_(std::sin(params.angle_degrees * M_PI / 360)),
        cosine_(std::cos(params.angle_degrees * M_PI / 360)) {}
  Vec3 operator()(double x, double s) const { return Vec3(x, s * sine_, -std::abs(s) * cosine_); }
  // Lattice coordinates, exact at the ends and at s = 0 (an even ns puts j = ns / 2 there).
  double x_at(int i, int nx) const { return size_ * (static_cast<double>(2 * i - nx) / (2 * nx)); }
  double s_at(double j, int ns) const { return size_ * ((2 * j - ns) / ns); }

 private:
  double size_;
  double sine_;
  double cosine_;
};

// Aligned and random lattice. Random: interior vertices jitter in x and s, boundary vertices
// along their boundary side, corners stay; crease vertices (s = 0, non-aliased) only along x.
Mesh lattice_crease(const CreaseParams& params, const CreaseGrid& grid, bool random,
                    RandomEngine& engine) {
  const CreaseMap map(params);
  const int nx = grid.along;
  const int ns = grid.across;
  const double step_x = params.size / nx;
  const double step_s = 2 * params.size / ns;
  Mesh mesh;
  const auto vertex_count = static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ns + 1);
  mesh.reserve(vertex_count, 3 * vertex_count, 2 * vertex_count);
  std::vector<VertexHandle> vertices;
  std::vector<detail::Point2> domain;  // (x, s) of every vertex
  vertices.reserve(static_cast<std::size_t>(nx + 1) * (ns + 1));
  domain.reserve(static_cast<std::size_t>(nx + 1) * (ns + 1));
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ns; ++j) {
      double x = map.x_at(i, nx);
      double s = map.s_at(j, ns);
      if (random) {
        const bool on_crease = !params.aliased && 2 * j == ns;
        const bool x_fixed = i == 0 || i == nx;
        const bool s_fixed = j == 0 || j == ns || on_crease;
        if (!x_fixed) x += detail::jitter(engine) * step_x;
        if (!s_fixed) s += detail::jitter(engine) * step_s;
      }
      vertices.push_back(mesh.add_vertex(map(x, s)));
      domain.push_back({x, s});
    }
  }
  auto index = [&](int i, int j) {
    return static_cast<std::size_t>(i) * (ns + 1) + static_cast<std::size_t>(j);
  };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ns; ++j) {
      const bool other_diagonal = random && coin_flip(engine);
      // Counter-clockwise in (x, s) is the upward orientation (d/dx x d/ds has z > 0).
      const std::array<std::size_t, 4> cell{index(i, j), index(i + 1, j), index(i + 1, j + 1),
                                            index(i, j + 1)};
      detail::add_jittered_quad(
          mesh, {vertices[cell[0]], vertices[cell[1]], vertices[cell[2]], vertices[cell[3]]},
          {domain[cell[0]], domain[cell[1]], domain[cell[2]], domain[cell[3]]}, other_diagonal,
          false);
    }
  }
  return mesh;
}

// A decimated row at x: fixed end points; the interior of each half (non-aliased: s = 0 stays a
// vertex) or of the whole row (aliased) shifted by phase - 1/2 of the across spacing.
std::vector<double> decimated_row(const CreaseMap& map, int ns, bool aliased, double phase) {
  std::vector<double> s(static_cast<std::size_t>(ns) + 1);
  for (int j = 0; j <= ns; ++j) {
    const bool fixed = j == 0 || j == ns || (!aliased && 2 * j == ns);
    s[static_cast<std::size_t>(j)] =
        map.s_at(fixed ? static_cast<double>(j) : detail::shifted_index(j, phase), ns);
  }
  return s;
}

Mesh decimated_crease(const CreaseParams& params, const CreaseGrid& grid, RandomEngine& engine) {
  const CreaseMap map(params);
  const int nx = grid.along;
  const int ns = grid.across;
  Mesh mesh;
  const auto vertex_count = static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ns + 1);
  mesh.reserve(vertex_count, 3 * vertex_count, 2 * vertex_count);
  std::vector<detail::Row> rows(static_cast<std::size_t>(nx) + 1);
  for (int i = 0; i <= nx; ++i) {
    const double x = map.x_at(i, nx);
    for (double s : decimated_row(map, ns, params.aliased, uniform01(engine))) {
      rows[static_cast<std::size_t>(i)].push_back({mesh.add_vertex(map(x, s)), s});
    }
  }
  // Rows run across (t = s) at levels x (w = x): counter-clockwise in (s, x) is downward, so
  // flip. Non-aliased: zip each half separately so the crease edge joins the two s = 0 vertices.
  const auto half = static_cast<std::ptrdiff_t>(ns / 2);
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    const detail::Row& lower = rows[i];
    const detail::Row& upper = rows[i + 1];
    if (params.aliased) {
      detail::zip_open(mesh, lower, upper, true);
      continue;
    }
    detail::zip_open(mesh, detail::Row(lower.begin(), lower.begin() + half + 1),
                     detail::Row(upper.begin(), upper.begin() + half + 1), true);
    detail::zip_open(mesh, detail::Row(lower.begin() + half, lower.end()),
                     detail::Row(upper.begin() + half, upper.end()), true);
  }
  return mesh;
}

}  // namespace

Shape crease(const CreaseParams& params, const ShapeOptions& options) {
  check(params, options);
  const CreaseGrid grid = crease_grid(params, options);
  RandomEngine engine(options.seed);
  Shape shape;
  shape.mesh = options.sampling == Sampling::decimated
                   ? decimated_crease(params, grid, engine)
                   : lattice_crease(params, grid, options.sampling == Sampling::random, engine);
  shape.reference = std::make_shared<CreaseSurface>(params.angle_degrees, params.size);
  return shape;
}

}  // namespace fishbone::geom
