// Folded grids (geom/method/grid_folds.h): a grid face turned back on the surface it replaces is
// refused by resample and reshape; honest grids, sharp creases included, never are.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/method/backbone.h"
#include "geom/method/grid.h"
#include "geom/method/grid_folds.h"
#include "geom/method/ribs.h"
#include "geom/method/trajectory.h"
#include "geom/profile/profile.h"
#include "geom/profile/reshape.h"
#include "geom/shapes/shapes.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using namespace fishbone::test;

namespace {

std::vector<double> shifted(const Trajectory& from, double d) {
  std::vector<double> u = from.u;
  for (double& value : u) value += d;
  return u;
}

struct CreaseGrid {
  Shape shape;
  Ribs ribs;
  Trajectory crest;
};

// Ribs of reach 0.8 across an aliased crease of `angle` (the normal turns by 180 - angle), the
// crest found on them.
CreaseGrid crease_ribs(double angle, Sampling sampling, std::uint64_t seed) {
  CreaseGrid s{crease(CreaseParams{angle, 2, true}, {6000, sampling, seed}), {}, {}};
  s.ribs = cut_along(s.shape.mesh, {Vec3(-0.9, 0, 0), Vec3(0, 0, 0), Vec3(0.9, 0, 0)}, 30, 0.8);
  s.crest = crest_trajectory(s.ribs, {});
  return s;
}

}  // namespace

TEST_CASE("folds: honest grids on aliased creases, resampled and sharpened, have none") {
  // A sharpened grid's faces turn by the crease's angle across the crest (up to 120 degrees
  // here): no comparison is made across it, so none is flagged.
  for (const double angle : {60.0, 90.0, 120.0})
    for (const Sampling sampling : samplings)
      for (const std::uint64_t seed : seeds) {
        INFO("angle " << angle << ", sampling " << static_cast<int>(sampling) << ", seed " << seed);
        const CreaseGrid s = crease_ribs(angle, sampling, seed);
        const Grid grid = make_grid(s.shape.mesh, s.ribs, shifted(s.crest, -0.5),
                                    shifted(s.crest, 0.5), GridOptions{9});
        CHECK(grid_folds(s.shape.mesh, s.ribs, grid).empty());
        const ReshapeResult sharp_grid =
            reshape(s.shape.mesh, s.ribs, grid, shifted(s.crest, -0.375), shifted(s.crest, 0.375),
                    sharp(), {});
        CHECK(grid_folds(s.shape.mesh, s.ribs, sharp_grid.grid).empty());
      }
}

TEST_CASE("folds: an honest grid on a blend box's edge has none") {
  for (const Sampling sampling : samplings) {
    const Shape shape = blend_box({}, {8000, sampling, 7});
    const double c = 0.7 + 0.3 / std::sqrt(2.0);
    const Ribs ribs = cut_along(shape.mesh, {Vec3(-1.4, c, c), Vec3(1.4, c, c)}, 40, 0.8);
    const Trajectory crest = crest_trajectory(ribs, {});
    const Grid grid =
        make_grid(shape.mesh, ribs, shifted(crest, -0.6), shifted(crest, 0.6), GridOptions{13});
    CHECK(grid_folds(shape.mesh, ribs, grid).empty());
  }
}

TEST_CASE("folds: a grid whose samples run back on one rib is found and refused with the place") {
  const CreaseGrid s = crease_ribs(90, Sampling::random, 3);
  const Grid honest = make_grid(s.shape.mesh, s.ribs, shifted(s.crest, -0.5), shifted(s.crest, 0.5),
                                GridOptions{9});
  // Rib 12's samples 1 and 2 swapped: the samples run back there (as where a rib crosses a
  // staircase at a grazing angle), so the faces between them and ribs 11 and 13 turn over.
  Grid folded = honest;
  std::swap(folded.samples[folded.index(12, 1)], folded.samples[folded.index(12, 2)]);
  const std::vector<GridFold> folds = grid_folds(s.shape.mesh, s.ribs, folded);
  REQUIRE(folds.size() == 2);
  CHECK(folds[0].rib == 11);
  CHECK(folds[0].sample == 1);
  CHECK(folds[1].rib == 12);
  CHECK(folds[1].sample == 1);
  CHECK(folds[0].source_turn > 90);
  CHECK(folds[0].neighbour_turn > 90);
  const std::string message =
      geometry_error_of([&] { check_folds(s.shape.mesh, s.ribs, folded, "resample"); });
  CHECK_THAT(message, Catch::StartsWith("resample: the grid folds between ribs 11 and 12, "
                                        "samples 1 and 2") &&
                          Catch::Contains("2 folded quads in all") &&
                          Catch::Contains("narrow the grid"));
  // On the flat side the folded faces turn right over (180 degrees: nothing turns more); the
  // honest grid passes at a threshold of 60 degrees too.
  CHECK(folds[0].source_turn == Approx(180).margin(1e-6));
  CHECK(grid_folds(s.shape.mesh, s.ribs, folded, 180).empty());
  CHECK(grid_folds(s.shape.mesh, s.ribs, honest, 60).empty());
  // The same fold at the grid's end rib: judged by the source and its one neighbour; the
  // advice is to stop the backbone short of the corner.
  Grid at_end = honest;
  const std::size_t last = at_end.rib_count - 1;
  std::swap(at_end.samples[at_end.index(last, 1)], at_end.samples[at_end.index(last, 2)]);
  const std::string end_message =
      geometry_error_of([&] { check_folds(s.shape.mesh, s.ribs, at_end, "reshape"); });
  CHECK_THAT(end_message, Catch::StartsWith("reshape: the grid folds between ribs 28 and 29") &&
                              Catch::Contains("stop the backbone short of the corner"));
}
