// Feature detection time (geom/features/features.h; issue #11, goal < 1 s on 1M faces): the
// aliased real parts of data/ and a generated blend box of `faces` faces (random sampling),
// with what was found.
//   bench_features [faces]   default 1000000; e.g. `bench_features 20000` for a smoke run
// Prints figures only; asserts nothing.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "bench/bench_timer.h"
#include "geom/features/features.h"
#include "geom/mesh/io.h"
#include "geom/shapes/shapes.h"

namespace {

using fishbone::bench::elapsed;
using fishbone::bench::Timer;

void detect(const char* name, const fishbone::geom::Mesh& mesh) {
  const Timer start;
  const auto features = fishbone::geom::find_features(mesh);
  int creases = 0;
  int blends = 0;
  for (const auto& f : features)
    (f.kind == fishbone::geom::FeatureKind::crease ? creases : blends)++;
  std::printf("%-28s %8zu faces: %3d creases, %3d blends in %s\n", name, mesh.n_faces(), creases,
              blends, elapsed(start).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fishbone::geom;
  for (const char* file : {"fandisk_remeshed.off", "anchor_remeshed.off"})
    detect(file, read_mesh(std::string(FISHBONE_SOURCE_DIR "/data/") + file).mesh);
  const std::size_t faces = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  ShapeOptions options;
  options.faces = faces < 100 ? 100 : faces;
  options.sampling = Sampling::random;
  const Shape box = blend_box({{4, 2, 2}, 0.3}, options);
  detect("blend_box (random)", box.mesh);
  const Shape sharp = crease({90, 2, true}, options);
  detect("aliased crease (random)", sharp.mesh);
  return 0;
}
