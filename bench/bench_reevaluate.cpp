// Re-evaluation after a parameter change (issue: "a re-evaluation after a radius change on a
// 1M-face generated mesh, as a fraction of the first evaluation in the same process", goal
// <= 5%): the LANGUAGE.md script on a blend box of `faces` faces, run once, then run again
// after `-D radius=...` in the same interpreter, three times.
//
// Two passes, each with a fresh interpreter:
//  1. evaluation: the effects go to a host that writes nothing, so the figures are the
//     evaluation of the bindings and the `report` expressions (the goal's measure);
//  2. the whole run: the effects as `fishbone run` makes them (the OBJ, the JSON and the PNG
//     formatted, rendered and written into a temporary folder). A save or a render needs the
//     whole stitched mesh: the first run builds it (a copy of the million faces); after a change
//     the last variant's mesh, which died when the run let go of it, is taken with its new points
//     moved (stdlib/objects.h; the pass says which it was). The OBJ's lines are formatted again
//     only in the chunks whose vertices or faces changed (the file host's geom::FormatCache, kept
//     in the one host of the pass), the picture drawn again only in the tiles whose faces changed
//     and compressed from its first changed row (RenderCaches, as watch and the REPL keep). The
//     pass prints the processor time of each kind of effect.
//
//  3. the REPL's latency (`fishbone repl`, issue 12: goals <= 50 ms and <= 5% of a first
//     evaluation): a first evaluation of every binding (what the REPL does on loading the
//     script), then `radius = ...` as the REPL enters it (an override, the check, an evaluation
//     of every binding), three times.
//
//   bench_reevaluate [faces = 1000000] [ribs = 60] [samples = 17]
//   bench_reevaluate repl [faces...]  (the third pass alone, on 100k and on 1M faces unless
//                                      face counts are given)
//   bench_reevaluate writes [faces] [ribs] [samples]   (the second pass alone; goal <= 20%)
//
// Prints wall and CPU time of the runs, their ratio, per binding what each run evaluated
// (everything else comes from the cache), and how often the call memo was hit (the stitch's cut
// and layout of an unchanged boundary among them). Asserts nothing.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lang/diagnostics.h"
#include "lang/effects.h"
#include "lang/interpreter.h"
#include "lang/modules.h"
#include "stdlib/file_host.h"
#include "stdlib/objects.h"
#include "stdlib/stdlib.h"

namespace {

// LANGUAGE.md's example with the face budget and the rib count as params.
const char* const script = R"(use "profiles"
param radius  = 0.25
param samples = 17
param faces   = 20000
param count   = 60
part   = blend_box(size = (4, 2, 2), blend = 0.3, faces = faces, sampling = "random", seed = 7)
spine  = backbone(part, through = [(-1.5, 0.95, 0.95), (0, 0.96, 0.95), (1.5, 0.95, 0.95)])
ribs   = cut(part, spine, count = count, reach = 0.8)
crest  = trajectory(ribs, crest())
left   = trajectory(ribs, offset(-0.5, from = crest))
right  = trajectory(ribs, offset( 0.5, from = crest))
grid   = resample(ribs, left, right, samples = samples)
inner  = [trajectory(ribs, offset(-0.375, from = crest)), trajectory(ribs, offset(0.375, from = crest))]
edited = reshape(grid, inner[0], inner[1], fillet(radius))
result = stitch(part, edited)
report noise(part, grid), noise(result, edited)
)";

// The LANGUAGE.md example's effects, for the second pass.
const char* const effects = R"(save result to "box_rounded.obj"
save noise(result, edited) to "box_rounded.json"
render result to "box_rounded.png"
)";

// Wall time, user and system CPU time, minor page faults. The system time is mostly the kernel
// mapping fresh pages (first touch of new memory): on some virtual machines that costs far more
// than on bare metal (seen here: 16 us per 4 KiB page, 400 ms for 100 MB), so it is shown apart.
struct Times {
  double wall_ms = 0;
  double user_ms = 0;
  double system_ms = 0;
  long page_faults = 0;
};

double milliseconds(const timeval& t) {
  return 1000.0 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) / 1000.0;
}

template <typename F>
Times timed(F&& f) {
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  const auto wall = std::chrono::steady_clock::now();
  f();
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall).count();
  getrusage(RUSAGE_SELF, &after);
  return {wall_ms, milliseconds(after.ru_utime) - milliseconds(before.ru_utime),
          milliseconds(after.ru_stime) - milliseconds(before.ru_stime),
          after.ru_minflt - before.ru_minflt};
}

void print_times(const char* what, const Times& t) {
  std::printf("  %s: %9.1f ms wall, %9.1f ms user + %7.1f ms system CPU, %ld page faults\n", what,
              t.wall_ms, t.user_ms, t.system_ms, t.page_faults);
}

void print_records(const fishbone::lang::Interpreter& interpreter, bool computed_only) {
  for (const auto& record : interpreter.records()) {
    if (computed_only && record.outcome != fishbone::lang::EvaluationRecord::Outcome::computed)
      continue;
    std::printf("    %-44s %-9s %9.1f ms\n", record.name.c_str(),
                fishbone::lang::outcome_name(record.outcome),
                std::chrono::duration<double, std::milli>(record.duration).count());
  }
}

// The effects of the second pass, forwarded to the file host and timed (user + system CPU) per
// kind: the save of a mesh (which builds the stitched mesh when it is not built yet), the other
// saves, the render (with its PNG encoding) and the commit (formatting and writing the files).
class TimedHost : public fishbone::lang::EffectHost {
 public:
  explicit TimedHost(fishbone::lang::EffectHost& host) : host_(host) {}
  void save(const fishbone::lang::Value& value, const std::string& path,
            const fishbone::lang::EffectContext& context) override {
    const bool mesh = value.as<fishbone::stdlib::MeshObject>() != nullptr;
    (mesh ? save_mesh_ : save_other_) += cpu([&] { host_.save(value, path, context); });
  }
  void render(const fishbone::lang::Value& value, const std::string& path,
              const fishbone::lang::EffectContext& context) override {
    render_ += cpu([&] { host_.render(value, path, context); });
  }
  void report(const std::vector<fishbone::lang::ReportItem>& items,
              const fishbone::lang::EffectContext& context) override {
    host_.report(items, context);
  }
  void commit() override {
    commit_ += cpu([&] { host_.commit(); });
  }
  void rollback() override { host_.rollback(); }
  // Prints the figures since the last call and starts again.
  void print_and_reset() {
    std::printf(
        "  effects, user + system CPU: save of the mesh (building it, checking its points) %.1f "
        "ms, other saves %.1f ms, render with PNG %.1f ms, commit (formatting, writing) %.1f ms\n",
        save_mesh_, save_other_, render_, commit_);
    save_mesh_ = save_other_ = render_ = commit_ = 0;
  }

 private:
  template <typename F>
  static double cpu(F&& f) {
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    f();
    getrusage(RUSAGE_SELF, &after);
    return milliseconds(after.ru_utime) - milliseconds(before.ru_utime) +
           milliseconds(after.ru_stime) - milliseconds(before.ru_stime);
  }
  fishbone::lang::EffectHost& host_;
  double save_mesh_ = 0, save_other_ = 0, render_ = 0, commit_ = 0;
};

// One pass: a first run, then three radius changes, each timed; returns false on a failure.
bool pass(const char* title, const std::string& text, fishbone::lang::EffectHost& host,
          const std::string& faces, const std::string& ribs, const std::string& samples,
          bool goal) {
  using namespace fishbone;
  const auto builtins = stdlib::make_builtins();
  lang::MapModuleProvider embedded = stdlib::embedded_modules();
  lang::FolderModuleProvider modules(&embedded);
  lang::Interpreter interpreter(*builtins, modules);
  lang::Diagnostics diagnostics;
  const auto fail = [&](const char* what) {
    std::fprintf(stderr, "bench_reevaluate: %s failed\n%s", what, diagnostics.format().c_str());
    return false;
  };
  if (!interpreter.load("bench.fish", text, ".", diagnostics)) return fail("load");
  for (const std::string& assignment : {"faces=" + faces, "count=" + ribs, "samples=" + samples})
    if (!interpreter.set_param(assignment, diagnostics)) return fail("-D");
  if (!interpreter.check(diagnostics)) return fail("check");

  std::printf("%s\n", title);
  bool ok = true;
  const Times first = timed([&] { ok = interpreter.run(host, diagnostics); });
  if (!ok) return fail("first run");
  print_times("first run", first);
  if (auto* timed_host = dynamic_cast<TimedHost*>(&host)) timed_host->print_and_reset();
  print_records(interpreter, false);

  // Three radius changes: the first allocates the new result's memory; later ones may reuse
  // what the previous variant freed (depending on the allocator's policy).
  for (const char* radius : {"0.4", "0.3", "0.35"}) {
    const std::string assignment = std::string("radius=") + radius;
    if (!interpreter.set_param(assignment, diagnostics) || !interpreter.check(diagnostics))
      return fail("-D radius");
    const Times again = timed([&] { ok = interpreter.run(host, diagnostics); });
    if (!ok) return fail("run after -D radius");
    print_times(("after -D " + assignment).c_str(), again);
    if (auto* timed_host = dynamic_cast<TimedHost*>(&host)) timed_host->print_and_reset();
    if (!goal) {  // whether the save and the render reused the last variant's mesh
      const auto result = interpreter.evaluate("result", diagnostics);
      const auto mesh = result ? result->as<stdlib::MeshObject>() : nullptr;
      std::printf("  the stitched mesh: %s\n",
                  mesh == nullptr || !mesh->built() ? "not built"
                  : mesh->recycled() ? "the last variant's, its new points moved (no copy)"
                                     : "built (a copy of the target)");
    }
    std::printf("  evaluated again (everything else came from the cache):\n");
    print_records(interpreter, true);
    std::printf(
        "  ratio to the first run: %.1f%% wall, %.1f%% user CPU, %.1f%% user + system CPU%s\n",
        100 * again.wall_ms / first.wall_ms, 100 * again.user_ms / first.user_ms,
        100 * (again.user_ms + again.system_ms) / (first.user_ms + first.system_ms),
        goal ? "; goal <= 5%"
             : "; goal <= 20% (a replay with its effects: the whole mesh formatted and "
               "written, the picture rendered)");
  }
  // The stitch's cut and layout of an unchanged boundary are among the memo's hits.
  std::printf("  calls and steps reused from the call memo: %zu (%zu remembered)\n",
              interpreter.call_memo().hits(), interpreter.call_memo().size());
  return true;
}

// The REPL's path: evaluate_all after each change, as cli/repl.cpp does for a statement.
bool repl_pass(const std::string& faces, const std::string& ribs, const std::string& samples) {
  using namespace fishbone;
  const auto builtins = stdlib::make_builtins();
  lang::MapModuleProvider embedded = stdlib::embedded_modules();
  lang::FolderModuleProvider modules(&embedded);
  lang::InterpreterOptions options;
  options.check.warn_unused = false;  // as the REPL
  lang::Interpreter interpreter(*builtins, modules, options);
  lang::Diagnostics diagnostics;
  const auto fail = [&](const char* what) {
    std::fprintf(stderr, "bench_reevaluate: %s failed\n%s", what, diagnostics.format().c_str());
    return false;
  };
  if (!interpreter.load("bench.fish", script, ".", diagnostics)) return fail("load");
  for (const std::string& assignment : {"faces=" + faces, "count=" + ribs, "samples=" + samples})
    if (!interpreter.set_param(assignment, diagnostics)) return fail("-D");
  if (!interpreter.check(diagnostics)) return fail("check");
  std::printf("3. the REPL (every binding evaluated after each change):\n");
  bool ok = true;
  const Times first = timed([&] { ok = interpreter.evaluate_all(diagnostics); });
  if (!ok) return fail("first evaluation");
  print_times("first evaluation (the REPL loading the script)", first);
  for (const char* radius : {"0.4", "0.3", "0.35"}) {
    const std::string assignment = std::string("radius=") + radius;
    const Times again = timed([&] {
      ok = interpreter.set_param(assignment, diagnostics) && interpreter.check(diagnostics) &&
           interpreter.evaluate_all(diagnostics);
    });
    if (!ok) return fail("radius = ...");
    print_times(("radius = " + std::string(radius)).c_str(), again);
    print_records(interpreter, true);
    std::printf(
        "  latency %.1f ms wall, %.1f ms user CPU; %.2f%% of the first evaluation's wall "
        "time, %.2f%% of its user CPU; goals <= 50 ms and <= 5%%\n",
        again.wall_ms, again.user_ms, 100 * again.wall_ms / first.wall_ms,
        100 * again.user_ms / first.user_ms);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fishbone;
  if (argc > 1 && std::string(argv[1]) == "repl") {  // the REPL's latency alone, at both sizes
    std::vector<std::string> sizes(argv + 2, argv + argc);
    if (sizes.empty()) sizes = {"100000", "1000000"};
    for (const std::string& size : sizes) {
      std::printf(
          "bench_reevaluate repl: LANGUAGE.md script, blend box %s faces, 60 ribs x 17 "
          "samples\n",
          size.c_str());
      if (!repl_pass(size, "60", "17")) return 1;
    }
    return 0;
  }
  // `bench_reevaluate writes [faces ...]`: the second pass alone (a replay with its effects).
  const bool writes_only = argc > 1 && std::string(argv[1]) == "writes";
  if (writes_only) {
    --argc;
    ++argv;
  }
  const std::string faces = argc > 1 ? argv[1] : "1000000";
  const std::string ribs = argc > 2 ? argv[2] : "60";
  const std::string samples = argc > 3 ? argv[3] : "17";
  std::printf("bench_reevaluate: LANGUAGE.md script, blend box %s faces, %s ribs x %s samples\n",
              faces.c_str(), ribs.c_str(), samples.c_str());

  if (!writes_only) {
    if (!repl_pass(faces, ribs, samples)) return 1;
    lang::NullEffectHost nothing;
    if (!pass("1. evaluation (the effects write nothing):", script, nothing, faces, ribs, samples,
              true))
      return 1;
  }

  std::string folder_template =
      (std::filesystem::temp_directory_path() / "bench_reevaluate.XXXXXX").string();
  if (mkdtemp(folder_template.data()) == nullptr) {
    std::fprintf(stderr, "bench_reevaluate: cannot make a temporary folder\n");
    return 1;
  }
  const std::filesystem::path folder = folder_template;
  stdlib::FileHostOptions options;
  options.output_folder = folder;
  options.quiet = true;
  options.render_caches = std::make_shared<stdlib::RenderCaches>();  // as watch and the REPL
  std::ostringstream reports;
  stdlib::FileEffectHost files(options, reports);
  TimedHost timed_files(files);
  const bool ok = pass("2. the whole run (save OBJ and JSON, render PNG, into a temporary folder):",
                       std::string(script) + effects, timed_files, faces, ribs, samples, false);
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  return ok ? 0 : 1;
}
