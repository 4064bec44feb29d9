// The along-feature variation of a patch (geom/method/grid_metrics.h): zero for the ideal pattern,
// also where the normal noise is not (a crease makes H two-valued), and falling with the
// square of the input's edge length on a random cylinder.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/method/grid.h"
#include "geom/method/grid_metrics.h"
#include "geom/method/patch.h"
#include "geom/method/ribs.h"
#include "geom/metrics/metrics.h"
#include "geom/shapes/shapes.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using fishbone::test::cylinder_ribs;

namespace {

// The same grid with every sample moved onto the exact surface.
Grid on_reference(Grid grid, const ReferenceSurface& reference) {
  for (GridSample& s : grid.samples) s.position = reference.closest(s.position).point;
  return grid;
}

}  // namespace

TEST_CASE("along-feature variation: zero for the ideal pattern of a cylinder, jumps 2 pi / n") {
  const Shape shape = cylinder({1, 4, 0}, {20000, Sampling::random, 3});
  const Ribs ribs = cylinder_ribs(shape.mesh, 12);
  const std::size_t n = 16;
  const Grid grid =
      make_ring_grid(shape.mesh, ribs, std::vector<double>(ribs.ribs.size(), 0), {n + 1});
  // The ideal pattern: on every rib the same regular 16-gon of the exact circle (equal arc
  // length on the input's chords is close to it, not equal).
  Grid ideal = on_reference(grid, *shape.reference);
  const double start = std::atan2(ideal.at(0, 0).position[1], ideal.at(0, 0).position[0]);
  for (std::size_t i = 0; i < ideal.rib_count; ++i) {
    const Vec3 first = ideal.at(i, 0).position;
    for (std::size_t j = 0; j < ideal.sample_count; ++j) {
      const double angle =
          start + 2 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n);
      ideal.samples[ideal.index(i, j)].position = Vec3(std::cos(angle), std::sin(angle), first[2]);
    }
  }
  const AlongFeatureVariation exact = along_feature_variation(ideal);
  REQUIRE(exact.columns.size() == n);
  for (const Statistics& column : exact.columns) {
    CHECK(column.count == ideal.rib_count - 1);
    CHECK(std::abs(column.mean) == Approx(2 * std::numbers::pi / n).epsilon(1e-9));
  }
  CHECK(exact.column_spread_max <= 1e-9);
  CHECK(exact.rib_edge_spread_max <= 1e-9);
  CHECK(exact.diagonal_spread_max <= 1e-9);
  // Resampled from the random input (samples on its chords) it is not zero, but small against
  // the strip angle.
  const AlongFeatureVariation resampled = along_feature_variation(grid);
  CHECK(resampled.column_spread_max > 1e-6);
  CHECK(resampled.column_spread_max < 0.05 * 2 * std::numbers::pi / n);
}

TEST_CASE("along-feature variation: zero on a crease kept as mesh edges, where H is two-valued") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Shape shape = crease({100, 2, false}, {8000, Sampling::random, seed});
    CutOptions options;
    options.stations = StationSpec::by_count(20);
    options.reach = 0.8;
    const Ribs ribs =
        cut(shape.mesh, make_backbone({Vec3(-0.8, 0, 0), Vec3(0.8, 0, 0)}, {}), options);
    const std::vector<double> a(ribs.ribs.size(), -0.5), b(ribs.ribs.size(), 0.5);
    // An even number of strips puts column 8 on the crease line (the ribs' origins lie on it).
    const Grid grid = make_grid(shape.mesh, ribs, a, b, {17});
    const AlongFeatureVariation variation = along_feature_variation(grid);
    CHECK(variation.column_spread_max <= 1e-9);
    CHECK(variation.rib_edge_spread_max <= 1e-9);
    CHECK(variation.diagonal_spread_max <= 1e-9);
    CHECK(variation.columns[8].mean ==
          Approx(std::numbers::pi - 100 * std::numbers::pi / 180).epsilon(1e-9));
    // The boundary columns have no interior trajectory edge.
    CHECK(variation.columns.front().count == 0);
    CHECK(variation.columns.back().count == 0);
    // The normal noise of the same patch is not zero: H is the crease angle on one column's
    // faces and 0 elsewhere.
    CHECK(normal_noise(patch_mesh(grid)).normal_noise > 0.1);
  }
}

TEST_CASE(
    "along-feature variation: falls with the square of the edge length on a random cylinder") {
  double previous = 0;
  for (const std::size_t faces : {5000, 50000}) {
    double spread = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Shape shape = cylinder({1, 4, 0}, {faces, Sampling::random, seed});
      const Ribs ribs = cylinder_ribs(shape.mesh, 16);
      const Grid grid =
          make_ring_grid(shape.mesh, ribs, std::vector<double>(ribs.ribs.size(), 0), {17});
      spread += along_feature_variation(grid).column_spread_mean / 3;
    }
    std::printf("random cylinder %zu faces: along-feature spread of the jumps across strips %.3e\n",
                faces, spread);
    if (previous > 0) CHECK(spread < previous / 5);
    previous = spread;
  }
}

TEST_CASE("along-feature variation: a grid smaller than 2 x 2 is an error") {
  Grid grid;
  CHECK_THROWS_AS(along_feature_variation(grid), GeometryError);
}
