// Generator speed: seconds per million faces for every shape x sampling (geom/shapes/shapes.h).
// Usage: bench_shapes [face budget, default 1000000]. Prints figures; asserts nothing.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "geom/shapes/shapes.h"

using namespace fishbone::geom;

int main(int argc, char** argv) {
  const std::size_t budget = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  struct Generator {
    const char* name;
    std::function<Shape(const ShapeOptions&)> make;
  };
  const Generator generators[] = {
      {"cylinder", [](const ShapeOptions& o) { return cylinder({}, o); }},
      {"crease", [](const ShapeOptions& o) { return crease({}, o); }},
      {"crease aliased",
       [](const ShapeOptions& o) {
         return crease({90, 2, true}, o);
       }},
      {"blend_box", [](const ShapeOptions& o) { return blend_box({}, o); }},
      {"curved_blend", [](const ShapeOptions& o) { return curved_blend({}, o); }},
  };
  std::printf("face budget %zu\n", budget);
  std::printf("%-16s %-10s %10s %10s %12s %14s\n", "shape", "sampling", "faces", "vertices",
              "seconds", "s per Mfaces");
  for (const Generator& generator : generators) {
    for (Sampling sampling : {Sampling::aligned, Sampling::random, Sampling::decimated}) {
      ShapeOptions options;
      options.faces = budget;
      options.sampling = sampling;
      options.seed = 1;
      const auto start = std::chrono::steady_clock::now();
      const Shape shape = generator.make(options);
      const auto stop = std::chrono::steady_clock::now();
      const double seconds = std::chrono::duration<double>(stop - start).count();
      const double faces = static_cast<double>(shape.mesh.n_faces());
      std::printf("%-16s %-10s %10zu %10zu %12.3f %14.3f\n", generator.name,
                  std::string(sampling_name(sampling)).c_str(), shape.mesh.n_faces(),
                  shape.mesh.n_vertices(), seconds, seconds / (faces / 1e6));
    }
  }
  return 0;
}
