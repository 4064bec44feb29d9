// fishbone run SCRIPT.fish [-D name=value]... [--out DIR] [--timings] [--quiet]
// fishbone check SCRIPT.fish
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <ostream>

#include "cli/app.h"
#include "cli/script_session.h"
#include "lang/cache.h"
#include "stdlib/file_host.h"

namespace fishbone::cli {
namespace {

struct RunArguments {
  std::string script;
  std::vector<std::string> defines;
  std::string out;
  bool timings = false;
  bool quiet = false;
  std::vector<double> view;
};

// "fishbone 0.1.0, script box.fish (fnv1a-64 0123abcd...), radius=0.4 samples=17"
std::string provenance(const RunArguments& args, const std::string& script_text) {
  std::string text = fmt::format("made by fishbone {} from {} (fnv1a-64 {})", FISHBONE_VERSION,
                                 std::filesystem::path(args.script).filename().string(),
                                 text_hash(script_text));
  if (!args.defines.empty()) {
    text += " with";
    for (const auto& define : args.defines) text += " -D " + define;
  }
  return text;
}

void print_timings(const lang::Interpreter& interpreter, std::ostream& out) {
  out << "timings:\n";
  for (const auto& record : interpreter.records())
    out << fmt::format("  {:<28} {:>8} {:>10.3f} ms\n", record.name,
                       lang::outcome_name(record.outcome),
                       std::chrono::duration<double, std::milli>(record.duration).count());
}

// Loads the script and applies the -D overrides; the exit status when that failed.
std::optional<int> prepare(ScriptSession& session, const RunArguments& args,
                           lang::Diagnostics& diagnostics, Console& console) {
  if (!session.load_file(args.script, diagnostics)) {
    console.err << format_diagnostics(diagnostics);
    return exit_error;
  }
  for (const auto& define : args.defines) {
    if (!session.interpreter().set_param(define, diagnostics)) {
      console.err << format_diagnostics(diagnostics);
      return exit_usage;
    }
  }
  return std::nullopt;
}

}  // namespace

Subcommand add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand("run", "Evaluate a .fish script and run its effects");
  command->add_option("script", args->script, "The .fish script")->required();
  command->add_option("-D,--define", args->defines,
                      "Override a param: -D name=value (the value is a fish expression)");
  command->add_option("--out", args->out, "Folder for the outputs (default: the script's folder)");
  command->add_flag("--timings", args->timings, "Print how long each binding took");
  command->add_flag("-q,--quiet", args->quiet, "Print only reports and errors");
  command->add_option("--view", args->view,
                      "render: direction from the mesh towards the camera, X Y Z (default 1 1.5 1)")
      ->expected(3);

  Action action = [args](Console& console) -> int {
    ScriptSession session;
    lang::Diagnostics diagnostics;
    if (auto status = prepare(session, *args, diagnostics, console)) return *status;
    stdlib::FileHostOptions options;
    options.provenance = provenance(*args, session.text());
    options.quiet = args->quiet;
    if (!args->view.empty())
      options.render.view_direction = geom::Vec3(args->view[0], args->view[1], args->view[2]);
    if (!args->out.empty()) {
      options.output_folder = args->out;
      std::error_code error;
      std::filesystem::create_directories(options.output_folder, error);
      if (error) throw InputError{"cannot create the output folder " + args->out + ": " + error.message()};
    }
    stdlib::FileEffectHost host(options, console.out);
    const bool ok = session.interpreter().run(host, diagnostics);
    if (!diagnostics.empty()) console.err << format_diagnostics(diagnostics);
    if (args->timings) print_timings(session.interpreter(), console.err);
    return ok ? exit_done : exit_error;
  };
  return {command, action};
}

Subcommand add_check_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand(
      "check", "Parse a .fish script and check names, arity and types (no geometry)");
  command->add_option("script", args->script, "The .fish script")->required();
  command->add_option("-D,--define", args->defines, "Override a param: -D name=value");

  Action action = [args](Console& console) -> int {
    ScriptSession session;
    lang::Diagnostics diagnostics;
    if (auto status = prepare(session, *args, diagnostics, console)) return *status;
    const bool ok = session.interpreter().check(diagnostics);
    if (!diagnostics.empty()) console.err << format_diagnostics(diagnostics);
    if (ok) console.out << args->script << ": ok\n";
    return ok ? exit_done : exit_error;
  };
  return {command, action};
}

}  // namespace fishbone::cli
