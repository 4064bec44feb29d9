// Timings of the picture and metric code on a large generated cylinder (random sampling):
// render (default 1024x768, 2x2 supersampling), PNG encoding, normal noise, triangle quality,
// reference metrics, and the sampled Hausdorff distance to the aligned cylinder both ways.
//   bench_render [faces]      default 1000000; e.g. `bench_render 20000` for a smoke run
// Prints figures only; asserts nothing.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "geom/metrics.h"
#include "geom/render.h"
#include "geom/shapes.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fishbone::geom;
  const std::size_t faces = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  ShapeOptions options;
  options.faces = faces < 100 ? 100 : faces;
  options.sampling = Sampling::random;
  auto start = Clock::now();
  const Shape random = cylinder(CylinderParams{}, options);
  options.sampling = Sampling::aligned;
  const Shape aligned = cylinder(CylinderParams{}, options);
  std::printf("generate 2 cylinders (%zu / %zu faces): %.3f s\n", random.mesh.n_faces(),
              aligned.mesh.n_faces(), seconds_since(start));

  start = Clock::now();
  const Image image = render(random.mesh);
  std::printf("render %dx%d: %.3f s\n", image.width, image.height, seconds_since(start));
  start = Clock::now();
  const auto png = encode_png(image);
  std::printf("encode_png: %.3f s (%zu bytes)\n", seconds_since(start), png.size());
  RenderOptions curvature;
  curvature.color_by = ColorBy::curvature;
  curvature.wireframe = true;
  start = Clock::now();
  render(random.mesh, curvature);
  std::printf("render curvature + wireframe: %.3f s\n", seconds_since(start));

  start = Clock::now();
  const NoiseMetrics noise = normal_noise(random.mesh);
  std::printf("normal_noise: %.3f s (normal_noise %.4g, roughness %.4g)\n", seconds_since(start),
              noise.normal_noise, noise.roughness);
  start = Clock::now();
  const QualityMetrics quality = triangle_quality(random.mesh);
  std::printf("triangle_quality: %.3f s (min angle %.3g deg, median aspect %.3g)\n",
              seconds_since(start), quality.min_angle_degrees.min, quality.aspect_ratio.median);
  start = Clock::now();
  const ReferenceMetrics reference = reference_metrics(random.mesh, *random.reference);
  std::printf("reference_metrics: %.3f s (normal deviation rms %.3g deg)\n", seconds_since(start),
              reference.normal_deviation_degrees.rms);
  start = Clock::now();
  const HausdorffDistance distance = hausdorff(random.mesh, aligned.mesh);
  std::printf("hausdorff both ways: %.3f s (%zu + %zu samples, max %.3g, means %.3g / %.3g)\n",
              seconds_since(start), distance.a_to_b.samples, distance.b_to_a.samples, distance.max,
              distance.a_to_b.mean, distance.b_to_a.mean);
  return 0;
}
