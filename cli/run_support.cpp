#include "cli/run_support.h"

#include "cli/app.h"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <ostream>

#include "cli/script_session.h"
#include "lang/cache.h"

namespace fishbone::cli {

std::string provenance(const std::string& script, const std::string& script_text,
                       std::vector<std::string> assignments) {
  std::string text =
      fmt::format("made by fishbone {} from {} (fnv1a-64 {})", FISHBONE_VERSION,
                  std::filesystem::path(script).filename().string(), text_hash(script_text));
  std::stable_sort(assignments.begin(), assignments.end(), [](const auto& a, const auto& b) {
    return a.substr(0, a.find('=')) < b.substr(0, b.find('='));
  });
  if (!assignments.empty()) {
    text += " with";
    for (const auto& assignment : assignments) text += " -D " + assignment;
  }
  return text;
}

void print_timings(const lang::Interpreter& interpreter, std::ostream& out) {
  print_timings(interpreter.records(), out);
}

void print_timings(const std::vector<lang::EvaluationRecord>& records, std::ostream& out) {
  out << "timings:\n";
  for (const auto& record : records)
    out << fmt::format("  {:<28} {:>8} {:>10.3f} ms\n", record.name,
                       lang::outcome_name(record.outcome),
                       std::chrono::duration<double, std::milli>(record.duration).count());
}

std::string computed_summary(const lang::Interpreter& interpreter) {
  std::string text;
  for (const auto& record : interpreter.records()) {
    if (record.outcome != lang::EvaluationRecord::Outcome::computed) continue;
    text += fmt::format("{}{} {:.1f} ms", text.empty() ? "" : ", ", record.name,
                        std::chrono::duration<double, std::milli>(record.duration).count());
  }
  return text;
}

stdlib::FileHostOptions host_options(std::string provenance, bool quiet,
                                     const std::vector<double>& view) {
  stdlib::FileHostOptions options;
  options.provenance = std::move(provenance);
  options.quiet = quiet;
  if (view.size() == 3) options.render.view_direction = geom::Vec3(view[0], view[1], view[2]);
  return options;
}

void add_script_options(CLI::App& command, ScriptOptions& args, const char* quiet_help) {
  command.add_option("script", args.script, "The .fish script")->required();
  command.add_option("-D,--define", args.defines,
                     "Override a param: -D name=value (the value is a fish expression)");
  command.add_option("--out", args.out, "Folder for the outputs (default: the script's folder)");
  command.add_flag("--timings", args.timings, "Print how long each binding took");
  command.add_flag("-q,--quiet", args.quiet, quiet_help);
  command.add_flag("--all-warnings", args.all_warnings,
                   "Print each warning raised inside a module (a library's own calls), not one "
                   "summary per call of the script");
  command
      .add_option("--view", args.view,
                  "render: direction from the mesh towards the camera, X Y Z (default 1 1.5 1)")
      ->expected(3);
}

lang::Diagnostics shown_diagnostics(const lang::Diagnostics& diagnostics,
                                    const ScriptOptions& args) {
  lang::Diagnostics shown = args.quiet ? lang::without_remarks(diagnostics) : diagnostics;
  return args.all_warnings ? shown : lang::summarised(shown);
}

void add_limit_options(CLI::App& command, LimitArguments& args) {
  command.add_option(
      "--limit", args.settings,
      "Raise a resource limit: --limit name=N (elements, string_bytes, steps, iterations, ribs, "
      "samples, grid_points, faces, variants, json_depth; docs/language.md, \"Limits\")");
  command.add_option(
      "--allow-path", args.allowed,
      "Let the script also read and write inside DIR (by default it writes only inside --out or "
      "its folder and reads only inside its folder)");
}

lang::ResourceLimits resource_limits(const LimitArguments& args) {
  lang::ResourceLimits limits;
  for (const auto& setting : args.settings)
    if (auto error = lang::set_limit(limits, setting)) throw InputError{*error};
  limits.files.allowed = args.allowed;
  return limits;
}

}  // namespace fishbone::cli
