// resample(..., surface = "smooth") on random cylinders (geom/method/surface_fit.h): the
// along-feature tilt of the patch against the input's and the faces' grid, its fall per 4x
// faces, and the largest distance of a smooth sample to the exact cylinder (the same grid
// placed on the exact surface in its rib plane). Radius 1, length 4, 16 ribs over
// z in [-1.5, 1.5], ring grids of 17 samples (16 strips), seeds 1-3.
//
//   bench_smooth_surface [largest faces = 800000]
//
// Sizes 12 500 x 4^k up to the largest, and 500 000 for the exact-cylinder figure. Prints the
// figures and the processor time of placing the samples on the fit. Asserts nothing.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "geom/method/grid.h"
#include "geom/method/grid_metrics.h"
#include "geom/method/ribs.h"
#include "geom/shapes/shapes.h"

using namespace fishbone::geom;

namespace {

struct Figures {
  double input = 0, faces = 0, smooth = 0;  // mean along-feature tilt, degrees
  double faces_distance = 0, smooth_distance = 0;
  double variation_faces = 0, variation_smooth = 0;  // along_feature_variation, radians
  std::size_t fallbacks = 0;
  double fit_cpu = 0;  // seconds placing the samples on the fit
};

double off_circle(const Grid& grid) {
  double worst = 0;
  for (const GridSample& s : grid.samples)
    worst = std::max(worst, std::abs(std::hypot(s.position[0], s.position[1]) - 1));
  return worst;
}

// On every rib, the u where the rib polyline crosses the half-plane y = 0, x > 0 (the face point
// at angle 0 exactly; the ribs' origins are off it by O(h^3) along the rib).
std::vector<double> angle_zero(const Ribs& ribs) {
  std::vector<double> u;
  for (const Rib& rib : ribs.ribs)
    for (std::size_t k = 0; k + 1 < rib.points.size(); ++k) {
      const Vec3 &p = rib.points[k].position, &q = rib.points[k + 1].position;
      if (p[0] > 0 && (p[1] < 0) != (q[1] < 0)) {
        u.push_back(rib.points[k].u +
                    (0 - p[1]) / (q[1] - p[1]) * (rib.points[k + 1].u - rib.points[k].u));
        break;
      }
    }
  return u;
}

Figures measure(std::size_t faces, std::uint64_t seed) {
  const Shape shape = cylinder({1, 4, 0}, {faces, Sampling::random, seed});
  CutOptions cut_options;
  cut_options.stations = StationSpec::by_count(16);
  cut_options.reach = 4;
  const Ribs ribs =
      cut(shape.mesh, make_backbone({Vec3(1, 0, -1.5), Vec3(1, 0, 1.5)}, {}), cut_options);
  const std::vector<double> start = angle_zero(ribs);
  GridOptions options;
  options.samples = 17;
  const Grid on_faces = make_ring_grid(shape.mesh, ribs, start, options);
  Grid smooth = on_faces;
  const std::clock_t before = std::clock();
  place_on_fit(shape.mesh, ribs, smooth);
  Figures f;
  f.fit_cpu = static_cast<double>(std::clock() - before) / CLOCKS_PER_SEC;
  std::vector<FaceHandle> region;
  for (const FaceHandle face : shape.mesh.faces())
    if (std::abs(face_centroid(shape.mesh, face)[2]) < 1.5) region.push_back(face);
  f.input = along_feature_tilt(shape.mesh, region, on_faces).mean;
  f.faces = along_feature_tilt(on_faces).mean;
  f.smooth = along_feature_tilt(smooth).mean;
  f.faces_distance = off_circle(on_faces);
  f.smooth_distance = off_circle(smooth);
  f.variation_faces = along_feature_variation(on_faces).column_spread_mean;
  f.variation_smooth = along_feature_variation(smooth).column_spread_mean;
  f.fallbacks = smooth.fit.fallback_count();
  return f;
}

Figures mean_over_seeds(std::size_t faces) {
  Figures mean;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Figures f = measure(faces, seed);
    mean.input += f.input / 3;
    mean.faces += f.faces / 3;
    mean.smooth += f.smooth / 3;
    mean.variation_faces += f.variation_faces / 3;
    mean.variation_smooth += f.variation_smooth / 3;
    mean.faces_distance = std::max(mean.faces_distance, f.faces_distance);
    mean.smooth_distance = std::max(mean.smooth_distance, f.smooth_distance);
    mean.fallbacks += f.fallbacks;
    mean.fit_cpu += f.fit_cpu / 3;
  }
  return mean;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t largest = argc > 1 ? static_cast<std::size_t>(std::stoul(argv[1])) : 800000;
  std::printf("bench_smooth_surface: random cylinders, 16 ribs x 17 samples (ring), seeds 1-3\n");
  std::printf("%9s | %9s | %9s %7s | %9s %8s %7s | %9s %9s | %9s %9s | %4s | %8s\n", "faces",
              "input", "faces", "ratio", "smooth", "ratio", "fall", "var faces", "var smooth",
              "off faces", "off smooth", "fall", "fit cpu");
  double previous = 0;
  std::vector<std::size_t> sizes;
  for (std::size_t faces = 12500; faces <= largest; faces *= 4) sizes.push_back(faces);
  if (largest >= 500000) sizes.push_back(500000);
  std::sort(sizes.begin(), sizes.end());
  for (const std::size_t faces : sizes) {
    const Figures f = mean_over_seeds(faces);
    const bool ladder = faces != 500000 || largest < 500000 || (faces / 12500) % 4 == 0;
    char fall[32] = "";
    if (previous > 0 && ladder) std::snprintf(fall, sizeof fall, "%.1fx", previous / f.smooth);
    std::printf(
        "%9zu | %9.4g | %9.4g %7.4f | %9.3g %8.2e %7s | %9.3g %9.3g | %9.3g %9.3g | %4zu | "
        "%6.3f s\n",
        faces, f.input, f.faces, f.faces / f.input, f.smooth, f.smooth / f.input, fall,
        f.variation_faces, f.variation_smooth, f.faces_distance, f.smooth_distance, f.fallbacks,
        f.fit_cpu);
    if (ladder) previous = f.smooth;
  }
  std::printf(
      "tilt: mean along-feature tilt of the faces (degrees; input: the region |z| < 1.5); "
      "ratio: to the input's; fall: per 4x faces; var: along_feature_variation "
      "(radians); off: largest distance of a sample to the exact cylinder; fit cpu: "
      "place_on_fit per grid\n");
  return 0;
}
