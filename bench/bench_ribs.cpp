// Ribs by local tracing: is the cost of a cut independent of the mesh size? (DESIGN.md, "the cost
// of one rib is proportional to the faces it crosses, never to the mesh size")
//
// The same 200 ribs are cut on
//   A: a crease strip (the feature) of F faces,
//   B: the same strip, same vertex and face order, plus a far-away flat grid of 99 F faces,
//   C: a crease 10x longer and 10x wider at the same spacing (100 F faces, the feature's faces
//      interleaved in memory with the rest),
// with a prebuilt face index (built once per mesh, timed separately), and the time ratios B/A and
// C/A are printed (goal <= 1.2). Then the per-rib time on a mesh of about 1M faces, and the same
// cut without a prebuilt index (the cut then scans the faces once for its first seed).
//
// usage: bench_ribs [F]   (F = faces of the feature strip, default 20000; e.g. 2000 to smoke-run)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/random.h"
#include "geom/method/backbone.h"
#include "geom/method/face_locator.h"
#include "geom/method/ribs.h"

using namespace fishbone::geom;

namespace {

// Crease z = -|y| (90 degrees) over x in [x0, x1], y in [-width, width], spacing h, random
// diagonals; the crease a line of mesh edges.
void add_crease(Mesh& mesh, double x0, double x1, double width, double h, std::uint64_t seed) {
  RandomEngine engine(seed);
  const int nx = static_cast<int>(std::lround((x1 - x0) / h));
  const int ny = static_cast<int>(std::lround(width / h));
  std::vector<std::vector<VertexHandle>> grid(static_cast<std::size_t>(nx) + 1);
  for (int i = 0; i <= nx; ++i)
    for (int j = -ny; j <= ny; ++j) {
      const double y = h * j;
      grid[static_cast<std::size_t>(i)].push_back(
          mesh.add_vertex(Vec3(x0 + h * i, y, -std::abs(y))));
    }
  for (std::size_t i = 0; i < static_cast<std::size_t>(nx); ++i)
    for (std::size_t j = 0; j < static_cast<std::size_t>(2 * ny); ++j) {
      const VertexHandle a = grid[i][j], b = grid[i + 1][j], c = grid[i + 1][j + 1],
                         d = grid[i][j + 1];
      if (coin_flip(engine)) {
        mesh.add_face(a, b, d);
        mesh.add_face(b, c, d);
      } else {
        mesh.add_face(a, b, c);
        mesh.add_face(a, c, d);
      }
    }
}

// A flat grid of about `faces` faces at spacing h, centred at `center`, in the plane z = center.z.
void add_far_grid(Mesh& mesh, const Vec3& center, double h, std::size_t faces) {
  const int n = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(faces) / 2)));
  std::vector<VertexHandle> previous, current;
  for (int i = 0; i <= n; ++i) {
    current.clear();
    for (int j = 0; j <= n; ++j)
      current.push_back(mesh.add_vertex(center + Vec3(h * (i - n / 2), h * (j - n / 2), 0)));
    if (i > 0)
      for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j) {
        mesh.add_face(previous[j], current[j], current[j + 1]);
        mesh.add_face(previous[j], current[j + 1], previous[j + 1]);
      }
    previous.swap(current);
  }
}

// Process CPU time: the machine running this may be shared, and CPU time is what the algorithm
// costs (wall time is printed too for the index).
double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Timing {
  double build = 0;  // face index
  double cut = 0;    // best of the repetitions
  std::size_t traced = 0;
};

Timing time_cut(const Mesh& mesh, const Backbone& backbone, const CutOptions& options,
                int repetitions) {
  Timing timing;
  auto start = std::chrono::steady_clock::now();
  const FaceLocator index(mesh);
  timing.build = seconds_since(start);
  timing.cut = 1e300;
  for (int r = 0; r < repetitions; ++r) {
    const double begin = cpu_seconds();
    const Ribs ribs = cut(mesh, index, backbone, options);
    timing.cut = std::min(timing.cut, cpu_seconds() - begin);
    timing.traced = 0;
    for (const Rib& rib : ribs.ribs) timing.traced += rib.stats.traced_faces;
  }
  return timing;
}

void print(const char* name, const Mesh& mesh, const Timing& timing, double reference) {
  std::printf(
      "%-34s %10zu faces  index %8.3f s  cut %8.3f ms  (%6.2f us/rib, %zu faces traced)"
      "  ratio %.3f\n",
      name, mesh.n_faces(), timing.build, 1e3 * timing.cut, 1e6 * timing.cut / 200, timing.traced,
      timing.cut / reference);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t feature_faces = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 20000;
  if (feature_faces < 200) {
    std::fprintf(stderr, "usage: bench_ribs [faces of the feature strip, >= 200]\n");
    return 2;
  }
  // A crease of length L and half-width W at spacing h has 2 (L/h) (2W/h) = 4 L W / h^2 faces;
  // the strip: L = 2, W = 0.5.
  const double h = std::sqrt(4.0 / static_cast<double>(feature_faces));
  const Backbone backbone =
      make_backbone({Vec3(-0.9, 0.02, 0.05), Vec3(0, -0.02, 0.04), Vec3(0.9, 0.01, 0.05)}, {});
  const CutOptions options{StationSpec::by_count(200), 0.4};
  const int repetitions = 7;

  Mesh strip;
  add_crease(strip, -1, 1, 0.5, h, 1);
  Mesh strip_and_far = strip;
  add_far_grid(strip_and_far, Vec3(0, 0, -50), h, 99 * strip.n_faces());
  Mesh large;
  add_crease(large, -10, 10, 5, h, 1);

  std::printf("200 ribs, reach %.2f, spacing %.4g; cut: CPU time, best of %d; index: wall time\n",
              options.reach, h, repetitions);
  const Timing a = time_cut(strip, backbone, options, repetitions);
  print("A  feature strip", strip, a, a.cut);
  const Timing b = time_cut(strip_and_far, backbone, options, repetitions);
  print("B  strip + far grid (100x faces)", strip_and_far, b, a.cut);
  const Timing c = time_cut(large, backbone, options, repetitions);
  print("C  10x10 larger crease (100x)", large, c, a.cut);

  // Per-rib time on about 1M faces (at the default size; proportionally smaller with argv).
  const std::size_t million = feature_faces * 50;
  const double h_million = std::sqrt(16.0 / static_cast<double>(million));  // L = 4, W = 1
  Mesh big;
  add_crease(big, -2, 2, 1, h_million, 2);
  const Backbone long_backbone =
      make_backbone({Vec3(-1.9, 0.02, 0.05), Vec3(1.9, -0.02, 0.05)}, {});
  const Timing m = time_cut(big, long_backbone, options, 3);
  std::printf("%-34s %10zu faces  index %8.3f s  cut %8.3f ms  (%6.2f us/rib, %zu faces traced)\n",
              "D  crease of ~1M faces", big.n_faces(), m.build, 1e3 * m.cut, 1e6 * m.cut / 200,
              m.traced);
  // Without a prebuilt index the cut scans the faces once for the first seed: the O(F) part.
  double best = 1e300;
  for (int r = 0; r < 3; ++r) {
    const double begin = cpu_seconds();
    const Ribs ribs = cut(big, long_backbone, options);
    best = std::min(best, cpu_seconds() - begin);
  }
  std::printf(
      "D' the same cut without an index (one scan of the faces for the first seed): "
      "%.3f ms\n",
      1e3 * best);
  return 0;
}
