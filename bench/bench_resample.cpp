// Resample + stitch timing: a grid of `ribs` x `samples` on the blend of a random-sampled blend
// box's long edge (the acceptance figure: 200 x 33 on 1M faces, goal < 0.5 s without IO), then
// the same patch stitched into a coarse decimated box (another target), and the cylinder's ideal
// pattern at 500k faces.
//
//   bench_resample [faces = 1000000] [ribs = 200] [samples = 33] [repeats = 3]
//
// Prints wall and process CPU time per phase (the machine may be shared: CPU time is the
// steadier figure) and the resulting figures. Asserts nothing.

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "bench/bench_timer.h"
#include "geom/mesh/validate.h"
#include "geom/method/face_locator.h"
#include "geom/method/grid.h"
#include "geom/method/patch.h"
#include "geom/method/ribs.h"
#include "geom/metrics/metrics.h"
#include "geom/shapes/shapes.h"
#include "geom/stitch/stitch.h"

using namespace fishbone::geom;

namespace {

// Prints the time of a phase since the last report (or the start) and starts the next one.
struct Clock {
  fishbone::bench::Timer start;
  void report(const char* what) {
    const fishbone::bench::Elapsed time = fishbone::bench::elapsed_ms(start);
    std::printf("  %-34s %8.1f ms wall %8.1f ms cpu\n", what, time.wall_ms, time.cpu_ms);
    start = {};
  }
};

std::size_t argument(int argc, char** argv, int k, std::size_t fallback) {
  return argc > k ? static_cast<std::size_t>(std::stoul(argv[k])) : fallback;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t faces = argument(argc, argv, 1, 1000000);
  const std::size_t rib_count = argument(argc, argv, 2, 200);
  const std::size_t samples = argument(argc, argv, 3, 33);
  const std::size_t repeats = argument(argc, argv, 4, 3);
  std::printf("bench_resample: blend box %zu faces (random), grid %zu x %zu\n", faces, rib_count,
              samples);

  Clock clock;
  const Shape box = blend_box({}, {faces, Sampling::random, 1});
  clock.report("generate (not timed below)");
  const double c = 0.7 + 0.3 / std::sqrt(2.0);
  const Backbone backbone = make_backbone({Vec3(-1.5, c, c), Vec3(1.5, c, c)}, {});
  CutOptions options;
  options.stations = StationSpec::by_count(rib_count);
  options.reach = 0.8;
  const std::vector<double> a(rib_count, -0.5), b(rib_count, 0.5);

  for (std::size_t r = 0; r < repeats; ++r) {
    std::printf(" run %zu:\n", r + 1);
    Clock phase, total;
    const Ribs ribs = cut(box.mesh, backbone, options);
    phase.report("cut ribs (first seed by index)");
    const Grid grid = make_grid(box.mesh, ribs, a, b, {samples});
    phase.report("grid");
    const StitchResult result = stitch(box.mesh, grid);
    phase.report("stitch into the same mesh");
    total.report("resample + stitch (total)");
    if (r + 1 == repeats) {
      const ValidationReport report = validate(result.mesh);
      const NoiseMetrics before = normal_noise(box.mesh, result.removed_faces);
      const NoiseMetrics after = normal_noise(result.mesh, result.patch_faces);
      std::printf(
          "  result: %d faces, closed %d, genus %d; patch %zu faces, removed %zu; crossings "
          "%zu (fanned %zu); noise %.4f -> %.4f\n",
          report.faces, report.closed ? 1 : 0, report.genus, result.patch_faces.size(),
          result.removed_faces.size(), result.boundary_crossings, result.fanned_crossings,
          before.normal_noise, after.normal_noise);
    }
  }

  std::printf(" another target: the patch into a decimated box of %zu faces\n", faces / 50);
  {
    const Ribs ribs = cut(box.mesh, backbone, options);
    const Grid grid = make_grid(box.mesh, ribs, a, b, {samples});
    const Shape coarse =
        blend_box({}, {std::max<std::size_t>(faces / 50, 1000), Sampling::decimated, 2});
    Clock phase;
    const FaceLocator locator(coarse.mesh);
    phase.report("face locator of the target");
    StitchOptions stitch_options;
    stitch_options.locator = &locator;
    const StitchResult result = stitch(coarse.mesh, grid, stitch_options);
    phase.report("stitch into the other target");
    const ValidationReport report = validate(result.mesh);
    std::printf("  result: %d faces, closed %d, genus %d, farthest sample %.2e\n", report.faces,
                report.closed ? 1 : 0, report.genus, result.max_projection_distance);
  }

  std::printf(" ideal pattern: cylinder, 16 strips, 16 ribs, random input\n");
  for (const std::size_t cylinder_faces :
       {std::size_t{5000}, std::size_t{50000}, std::size_t{500000}}) {
    if (cylinder_faces > 2 * faces) break;
    const Shape shape = cylinder({1, 4, 0}, {cylinder_faces, Sampling::random, 1});
    CutOptions ring_options;
    ring_options.stations = StationSpec::by_count(16);
    ring_options.reach = 4;
    const Ribs ribs =
        cut(shape.mesh, make_backbone({Vec3(1, 0, -1.5), Vec3(1, 0, 1.5)}, {}), ring_options);
    const Grid grid = make_ring_grid(shape.mesh, ribs, std::vector<double>(16, 0.0), {17});
    std::vector<FaceHandle> region;
    for (const FaceHandle f : shape.mesh.faces())
      if (std::abs(face_centroid(shape.mesh, f)[2]) < 1.5) region.push_back(f);
    const double input = normal_noise(shape.mesh, region).normal_noise;
    const double patch = normal_noise(patch_mesh(grid)).normal_noise;
    std::printf("  %7zu faces: input noise %.3e, patch noise %.3e (%.2f%%)\n", cylinder_faces,
                input, patch, 100 * patch / input);
  }
  return 0;
}
