// Time per repaired edge on the development meshes (issue 10, docs/real-meshes.md): the example
// scripts examples/fandisk_edges.fish, examples/anchor_edges.fish and examples/anchor_rims.fish
// (closed rims) loaded into one interpreter each; per edge, the stitched result (backbone -> snap
// -> ribs -> crest -> grid -> sharp() -> stitch, the whole mesh built) evaluated and timed alone,
// then fandisk's all-edges part. The ground-truth comparisons (`compare`) are timed apart, per
// edge.
//
//   bench_real_edges [repository = .]
//
// Prints processor (user) and wall time; asserts nothing.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lang/diagnostics.h"
#include "lang/interpreter.h"
#include "lang/modules.h"
#include "stdlib/objects.h"
#include "stdlib/stdlib.h"

namespace {

double user_ms() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return 1000.0 * static_cast<double>(usage.ru_utime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec) / 1000.0;
}

struct Timed {
  double user = 0, wall = 0;
};

template <typename F>
Timed timed(F&& f) {
  const double before = user_ms();
  const auto start = std::chrono::steady_clock::now();
  f();
  return {
      user_ms() - before,
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count()};
}

// The stitched result of an edge and its band's comparison, as expressions of the script.
struct Repair {
  std::string (*result)(const std::string& edge);
  std::string (*band)(const std::string& result, const std::string& edge);
};
const Repair edge_repair{[](const std::string& e) {
                           return "stitch(part, edge_patch(part, " + e + ", width(" + e +
                                  "), reach_factor))";
                         },
                         [](const std::string& r, const std::string& e) {
                           return "band_of(" + r + ", truth, " + e + ", width(" + e + "))";
                         }};
const Repair rim_repair{
    [](const std::string& e) { return "stitch(part, rim_patch(part, " + e + ", reach_factor))"; },
    [](const std::string& r, const std::string& e) {
      return "band_of(" + r + ", truth, {line = rim_line(" + e + ")}, w)";
    }};

bool bench(const std::string& repository, const std::string& script,
           const std::vector<std::string>& edges, bool all, const Repair& how = edge_repair) {
  using namespace fishbone;
  const std::string folder = repository + "/examples";
  std::ifstream in(folder + "/" + script);
  std::stringstream text;
  text << in.rdbuf();
  const auto builtins = stdlib::make_builtins();
  lang::MapModuleProvider embedded = stdlib::embedded_modules();
  lang::FolderModuleProvider modules(&embedded);
  lang::InterpreterOptions options;  // the scripts load ../data (fishbone run --allow-path data)
  options.evaluation.resources.files.allowed.push_back(repository + "/data");
  lang::Interpreter interpreter(*builtins, modules, options);
  lang::Diagnostics diagnostics;
  if (!interpreter.load(script, text.str(), folder, diagnostics) ||
      !interpreter.check(diagnostics)) {
    std::fprintf(stderr, "bench_real_edges: %s\n%s", script.c_str(), diagnostics.format().c_str());
    return false;
  }
  const auto build = [&](const std::string& expression) {
    const auto value = interpreter.evaluate(expression, diagnostics);
    const auto mesh = value ? value->as<stdlib::MeshObject>() : nullptr;
    return mesh ? mesh->mesh().n_faces() : std::size_t{0};
  };
  std::printf("%s\n", script.c_str());
  std::size_t faces = 0;
  const Timed load = timed([&] { faces = build("part") + build("truth"); });
  std::printf("  %-12s %8.1f ms user %8.1f ms wall (%zu faces)\n", "load", load.user, load.wall,
              faces);
  for (const std::string& edge : edges) {
    const std::string repair = how.result(edge);
    const Timed t = timed([&] { faces = build(repair); });
    const Timed c = timed([&] { interpreter.evaluate(how.band(repair, edge), diagnostics); });
    std::printf("  %-12s %8.1f ms user %8.1f ms wall (%zu faces); compare %8.1f ms user\n",
                edge.c_str(), t.user, t.wall, faces, c.user);
  }
  if (all) {
    const Timed t = timed([&] { faces = build("all_edges"); });
    std::printf("  %-12s %8.1f ms user %8.1f ms wall (%zu faces; the patches cached above)\n",
                "all_edges", t.user, t.wall, faces);
  }
  if (diagnostics.has_errors()) {
    std::fprintf(stderr, "%s", diagnostics.format().c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string repository = argc > 1 ? argv[1] : ".";
  const bool ok =
      bench(repository, "fandisk_edges.fish",
            {"end_side", "front_low", "top_side", "step_top", "back_top", "back_front",
             "back_curved"},
            true) &&
      bench(repository, "anchor_edges.fish",
            {"plate_step", "beam_inner", "beam_left", "beam_right", "beam_top"}, false) &&
      bench(repository, "anchor_rims.fish", {"lug_rim", "lug_bottom", "plate_lower", "plate_upper"},
            false, rim_repair);
  return ok ? 0 : 1;
}
