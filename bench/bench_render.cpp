// Timings of the picture and metric code on a large generated cylinder (random sampling):
// render (default 1024x768, 2x2 supersampling), PNG encoding, the same through the caches after a
// patch moved, normal noise, triangle quality,
// reference metrics, and the sampled Hausdorff distance to the aligned cylinder both ways.
//   bench_render [faces]      default 1000000; e.g. `bench_render 20000` for a smoke run
// Prints figures only; asserts nothing.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "bench/bench_timer.h"
#include "geom/metrics/metrics.h"
#include "geom/render/render.h"
#include "geom/shapes/shapes.h"

using fishbone::bench::elapsed;
using fishbone::bench::Timer;

int main(int argc, char** argv) {
  using namespace fishbone::geom;
  const std::size_t faces = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  ShapeOptions options;
  options.faces = faces < 100 ? 100 : faces;
  options.sampling = Sampling::random;
  Timer start;
  const Shape random = cylinder(CylinderParams{}, options);
  options.sampling = Sampling::aligned;
  const Shape aligned = cylinder(CylinderParams{}, options);
  std::printf("generate 2 cylinders (%zu / %zu faces): %s\n", random.mesh.n_faces(),
              aligned.mesh.n_faces(), elapsed(start).c_str());

  start = Timer{};
  const Image image = render(random.mesh);
  std::printf("render %dx%d: %s\n", image.width, image.height, elapsed(start).c_str());
  start = Timer{};
  const auto png = encode_png(image);
  std::printf("encode_png: %s (%zu bytes)\n", elapsed(start).c_str(), png.size());
  // A replay through the caches (geom::RenderCache, geom::PngCache): the first picture, then a
  // patch of the mesh moved (the vertices within 0.05, 0.10, 0.15 of the side's point facing the
  // camera, outwards by 0.1, 0.2, 0.3%: the camera stays) three times, each picture and its PNG
  // against the full ones, the bytes compared.
  {
    Mesh mesh = random.mesh;
    RenderCache pictures;
    PngCache bytes;
    start = Timer{};
    const Image first = render(mesh, RenderOptions{}, pictures);
    std::printf("render with a cache, first picture: %s\n", elapsed(start).c_str());
    start = Timer{};
    const auto first_png = encode_png(first, bytes);
    std::printf("encode_png with a cache, first image: %s (%s)\n", elapsed(start).c_str(),
                first_png == png ? "the same bytes" : "OTHER BYTES");
    const Vec3 centre(0.5547, 0.8321, 0);  // (1, 1.5, 0) on the unit circle
    for (int change = 1; change <= 3; ++change) {
      std::size_t moved = 0;
      for (VertexHandle v : mesh.vertices())
        if ((mesh.point(v) - centre).norm() < 0.05 * change) {
          const Vec3 p = mesh.point(v);
          mesh.set_point(v, Vec3(p[0] * (1 + 0.001 * change), p[1] * (1 + 0.001 * change), p[2]));
          ++moved;
        }
      start = Timer{};
      const Image again = render(mesh, RenderOptions{}, pictures);
      const std::string render_time = elapsed(start);
      start = Timer{};
      const auto again_png = encode_png(again, bytes);
      const std::string encode_time = elapsed(start);
      const bool same = again_png == encode_png(render(mesh));
      std::printf(
          "patch %d (%zu vertices moved): render %s (%zu of %zu tiles, %zu faces changed), "
          "encode_png %s (%zu of %zu rows filtered, %zu of %zu bytes compressed), %s\n",
          change, moved, render_time.c_str(), pictures.last().tiles_drawn, pictures.last().tiles,
          pictures.last().faces_changed, encode_time.c_str(), bytes.last().rows_filtered,
          static_cast<std::size_t>(again.height), bytes.last().bytes_compressed, bytes.last().bytes,
          same ? "the bytes of a full picture" : "OTHER BYTES");
    }
  }

  RenderOptions curvature;
  curvature.color_by = ColorBy::curvature;
  curvature.wireframe = true;
  start = Timer{};
  render(random.mesh, curvature);
  std::printf("render curvature + wireframe: %s\n", elapsed(start).c_str());

  start = Timer{};
  const NoiseMetrics noise = normal_noise(random.mesh);
  std::printf("normal_noise: %s (normal_noise %.4g, roughness %.4g)\n", elapsed(start).c_str(),
              noise.normal_noise, noise.roughness);
  start = Timer{};
  const QualityMetrics quality = triangle_quality(random.mesh);
  std::printf("triangle_quality: %s (min angle %.3g deg, median aspect %.3g)\n",
              elapsed(start).c_str(), quality.min_angle_degrees.min, quality.aspect_ratio.median);
  start = Timer{};
  const ReferenceMetrics reference = reference_metrics(random.mesh, *random.reference);
  std::printf("reference_metrics: %s (normal deviation rms %.3g deg)\n", elapsed(start).c_str(),
              reference.normal_deviation_degrees.rms);
  start = Timer{};
  const HausdorffDistance distance = hausdorff(random.mesh, aligned.mesh);
  std::printf("hausdorff both ways: %s (%zu + %zu samples, max %.3g, means %.3g / %.3g)\n",
              elapsed(start).c_str(), distance.a_to_b.samples, distance.b_to_a.samples,
              distance.max, distance.a_to_b.mean, distance.b_to_a.mean);
  return 0;
}
