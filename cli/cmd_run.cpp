// fishbone run SCRIPT.fish [-D name=value]... [--out DIR] [--timings] [--quiet] [--all-warnings]
//              [--sweep name=v1,v2...]... [-p sets.json [-P name]]
// fishbone check SCRIPT.fish [-D name=value]... [--json]
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <ostream>

#include "cli/app.h"
#include "cli/check_json.h"
#include "cli/parameter_sets.h"
#include "cli/run_support.h"
#include "cli/script_session.h"
#include "geom/mesh/io.h"
#include "geom/mesh/output_files.h"
#include "lang/cache.h"
#include "lang/json.h"
#include "lang/limits.h"
#include "lang/report.h"
#include "stdlib/file_host.h"

namespace fishbone::cli {
namespace {

struct RunArguments : ScriptOptions {
  std::vector<std::string> sweeps;
  std::string parameter_file;
  std::string parameter_set;
  LimitArguments limit_arguments;  // --limit name=N, --allow-path DIR
  lang::ResourceLimits limits;     // with them applied
  bool json = false;               // check --json
};

// Applies the --limit and --allow-path settings; throws InputError for a malformed one.
void apply_limits(RunArguments& args) {
  args.limits = resource_limits(args.limit_arguments);
}

// The interpreter's options for a run with these limits.
lang::InterpreterOptions interpreter_options(const lang::ResourceLimits& limits) {
  lang::InterpreterOptions options;
  options.evaluation.resources = limits;
  return options;
}

// Loads the script; the exit status when that failed.
std::optional<int> load(ScriptSession& session, const RunArguments& args,
                        lang::Diagnostics& diagnostics, Console& console) {
  if (session.load_file(args.script, diagnostics)) return std::nullopt;
  console.err << format_diagnostics(diagnostics);
  return exit_error;
}

// Replaces the -D overrides; the exit status (usage) when one is malformed.
std::optional<int> set_params(ScriptSession& session, const std::vector<std::string>& assignments,
                              lang::Diagnostics& diagnostics, Console& console) {
  session.interpreter().clear_params();
  for (const auto& assignment : assignments) {
    if (!session.interpreter().set_param(assignment, diagnostics)) {
      console.err << format_diagnostics(diagnostics);
      return exit_usage;
    }
  }
  return std::nullopt;
}

// The file host that also keeps what `report` showed (for a sweep's summary).
class RecordingHost : public stdlib::FileEffectHost {
 public:
  using FileEffectHost::FileEffectHost;
  void report(const std::vector<lang::ReportItem>& items,
              const lang::EffectContext& context) override {
    reported.insert(reported.end(), items.begin(), items.end());
    FileEffectHost::report(items, context);
  }
  std::vector<lang::ReportItem> reported;
};

std::filesystem::path create_folder(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error)
    throw InputError{"cannot create the output folder " + folder.string() + ": " + error.message()};
  return folder;
}

struct VariantOutcome {
  bool ok = false;
  int status = exit_error;  // the exit status of this evaluation alone
  std::vector<lang::ReportItem> reports;
  std::string errors;
};

// One evaluation of the loaded script with `assignments` as its -D overrides, writing into
// `folder` (empty: the script's folder).
VariantOutcome run_variant(ScriptSession& session, const RunArguments& args,
                           const std::vector<std::string>& assignments,
                           const std::filesystem::path& folder, Console& console) {
  lang::Diagnostics diagnostics;
  VariantOutcome outcome;
  if (auto status = set_params(session, assignments, diagnostics, console)) {
    outcome.errors = format_diagnostics(diagnostics);
    outcome.status = *status;
    return outcome;
  }
  stdlib::FileHostOptions options;
  options.provenance = provenance(args.script, session.text(), assignments);
  options.quiet = args.quiet;
  options.limits = args.limits;
  if (!args.view.empty())
    options.render.view_direction = geom::Vec3(args.view[0], args.view[1], args.view[2]);
  if (!folder.empty()) options.output_folder = create_folder(folder);
  RecordingHost host(options, console.out);
  outcome.ok = session.interpreter().run(host, diagnostics);
  outcome.status = outcome.ok ? exit_done : exit_error;
  diagnostics = shown_diagnostics(diagnostics, args);
  if (!diagnostics.empty()) {
    outcome.errors = format_diagnostics(diagnostics);
    console.err << outcome.errors;
  }
  if (args.timings) print_timings(session.interpreter(), console.err);
  outcome.reports = std::move(host.reported);
  return outcome;
}

// sweep.json and sweep.txt: every variant's parameters, status and reported values.
void write_summary(const std::filesystem::path& folder, const std::vector<Variant>& variants,
                   const std::vector<VariantOutcome>& outcomes) {
  lang::List entries;
  std::string text;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    lang::Record parameters;
    for (const auto& assignment : variants[i].assignments) {
      const auto equals = assignment.find('=');
      parameters.set(assignment.substr(0, equals), assignment.substr(equals + 1));
    }
    lang::Record reports;
    std::vector<lang::ReportItem> table;
    for (const auto& item : outcomes[i].reports) {
      reports.set(item.label, item.value);
      table.push_back(item);
    }
    entries.push_back(
        lang::Value::record(lang::Record{{"name", variants[i].name},
                                         {"parameters", lang::Value::record(parameters)},
                                         {"ok", outcomes[i].ok},
                                         {"errors", outcomes[i].errors},
                                         {"reports", lang::Value::record(reports)}}));
    text += fmt::format("== {} ({})\n", variants[i].name, outcomes[i].ok ? "ok" : "failed");
    text += outcomes[i].ok
                ? (table.empty() ? std::string("(no report)\n") : lang::format_report(table))
                : outcomes[i].errors;
    text += "\n";
  }
  const std::string json =
      lang::to_json(lang::Value::record(lang::Record{{"variants", lang::Value::list(entries)}}));
  const std::string json_file = json + "\n";
  const geom::OutputFile files[] = {{folder / "sweep.json", json_file},
                                    {folder / "sweep.txt", text}};
  geom::write_files_atomically(files);
}

int run_variants(ScriptSession& session, const RunArguments& args,
                 const std::vector<Variant>& variants, Console& console) {
  std::filesystem::path base = args.out.empty() ? std::filesystem::path(args.script).parent_path()
                                                : std::filesystem::path(args.out);
  if (base.empty()) base = ".";
  create_folder(base);
  std::vector<VariantOutcome> outcomes;
  bool ok = true;
  for (const auto& variant : variants) {
    std::vector<std::string> assignments = args.defines;
    assignments.insert(assignments.end(), variant.assignments.begin(), variant.assignments.end());
    // Even with --quiet: the label of the variant's report tables.
    console.out << "variant " << variant.name << '\n';
    outcomes.push_back(run_variant(session, args, assignments, base / variant.name, console));
    ok &= outcomes.back().ok;
  }
  write_summary(base, variants, outcomes);
  if (!args.quiet) console.out << "wrote " << (base / "sweep.json").string() << " and sweep.txt\n";
  return ok ? exit_done : exit_error;
}

}  // namespace

Subcommand add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand("run", "Evaluate a .fish script and run its effects");
  add_script_options(*command, *args, "Print only reports and errors");
  command->add_option("--sweep", args->sweeps,
                      "Design variants: --sweep name=v1,v2,... (several give the product); each "
                      "variant's outputs go to a folder named after its parameters");
  command->add_option("-p,--parameter-file", args->parameter_file,
                      "Parameter sets (OpenSCAD's JSON format): every set is a variant");
  command->add_option("-P,--parameter-set", args->parameter_set, "Run only this set of -p");
  add_limit_options(*command, args->limit_arguments);

  Action action = [args](Console& console) -> int {
    if (!args->sweeps.empty() && !args->parameter_file.empty())
      throw InputError{"give either --sweep or -p, not both"};
    if (!args->parameter_set.empty() && args->parameter_file.empty())
      throw InputError{"-P names a set of the parameter file given with -p"};
    apply_limits(*args);
    ScriptSession session(interpreter_options(args->limits));
    lang::Diagnostics diagnostics;
    if (auto status = load(session, *args, diagnostics, console)) return *status;
    if (!args->sweeps.empty())
      return run_variants(session, *args, sweep_variants(args->sweeps, args->limits), console);
    if (!args->parameter_file.empty()) {
      auto variants =
          parameter_set_variants(args->parameter_file, args->parameter_set, args->limits);
      if (!args->parameter_set.empty()) {  // one set: a plain run with its values
        std::vector<std::string> assignments = args->defines;
        assignments.insert(assignments.end(), variants.front().assignments.begin(),
                           variants.front().assignments.end());
        return run_variant(session, *args, assignments, args->out, console).status;
      }
      return run_variants(session, *args, variants, console);
    }
    return run_variant(session, *args, args->defines, args->out, console).status;
  };
  return {command, action};
}

Subcommand add_check_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand(
      "check", "Parse a .fish script and check names, arity and types (no geometry)");
  command->add_option("script", args->script, "The .fish script")->required();
  command->add_option("-D,--define", args->defines, "Override a param: -D name=value");
  add_limit_options(*command, args->limit_arguments);
  command->add_flag("--json", args->json,
                    "Print the diagnostics as one JSON object on stdout (for editors)");

  Action action = [args](Console& console) -> int {
    apply_limits(*args);
    if (args->json) return check_as_json(args->script, args->defines, console.out);
    ScriptSession session(interpreter_options(args->limits));
    lang::Diagnostics diagnostics;
    if (auto status = load(session, *args, diagnostics, console)) return *status;
    if (auto status = set_params(session, args->defines, diagnostics, console)) return *status;
    const bool ok = session.interpreter().check(diagnostics);
    if (!diagnostics.empty()) console.err << format_diagnostics(diagnostics);
    if (ok) console.out << args->script << ": ok\n";
    return ok ? exit_done : exit_error;
  };
  return {command, action};
}

}  // namespace fishbone::cli
