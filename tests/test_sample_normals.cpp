// The spread of the normals at a grid's own points (geom/method/sample_normals.h): zero where the
// normals repeat along the feature, the same measure on the source and on the patch, and a fall
// from a randomly sampled cylinder to its resampled patch.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/method/grid.h"
#include "geom/method/patch.h"
#include "geom/method/ribs.h"
#include "geom/method/sample_normals.h"
#include "geom/metrics/metrics.h"
#include "geom/shapes/shapes.h"

using namespace fishbone::geom;

namespace {

// A ring grid of 17 samples round a cylinder (radius 1, axis z), ribs z = const.
Grid cylinder_grid(const Mesh& mesh) {
  CutOptions options;
  options.stations = StationSpec::by_count(12);
  options.reach = 4;
  const Ribs ribs = cut(mesh, make_backbone({Vec3(1, 0, -1.5), Vec3(1, 0, 1.5)}, {}), options);
  return make_ring_grid(mesh, ribs, std::vector<double>(ribs.ribs.size(), 0), {17});
}

FaceNeighbourhood whole(const Mesh& mesh) {
  std::vector<FaceHandle> faces(mesh.faces().begin(), mesh.faces().end());
  return face_neighbourhood(mesh, faces);
}

}  // namespace

TEST_CASE("sample normal spread: zero on an aligned cylinder, where the normals repeat") {
  const Shape shape = cylinder({1, 4, 0}, {5040, Sampling::aligned, 1});
  const Grid grid = cylinder_grid(shape.mesh);
  const SampleNormalSpread source = sample_normal_spread(whole(shape.mesh), grid);
  CHECK(source.points == (grid.rib_count - 3) * (grid.sample_count - 1));
  CHECK(source.max_degrees <= 1e-9);
  // The grid's own patch: its quads along a column are congruent, so zero as well.
  const Mesh patch = patch_mesh(grid);
  CHECK(sample_normal_spread(whole(patch), grid).max_degrees <= 1e-6);
}

TEST_CASE("sample normal spread: a random cylinder's source against its resampled patch") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    INFO("seed " << seed);
    const Shape shape = cylinder({1, 4, 0}, {5040, Sampling::random, seed});
    const Grid grid = cylinder_grid(shape.mesh);
    const SampleNormalSpread source = sample_normal_spread(whole(shape.mesh), grid);
    const SampleNormalSpread patch = sample_normal_spread(whole(patch_mesh(grid)), grid);
    CHECK(source.points == patch.points);
    CHECK(source.rms_degrees > 1);  // the random faces under the grid tilt by degrees
    CHECK(patch.rms_degrees < 0.5 * source.rms_degrees);
    CHECK(patch.max_degrees >= patch.rms_degrees);
  }
  CHECK_THROWS_AS(sample_normal_spread(FaceNeighbourhood{}, Grid{}), GeometryError);
}
