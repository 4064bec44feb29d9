#pragma once
// What `fishbone run`, `repl` and `watch` share besides the session (script_session.h): the
// provenance text of outputs, the timings table, the file host's options from run's flags, and
// builtin signatures as `fishbone builtins` prints them.

#include <iosfwd>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "lang/builtins.h"
#include "lang/interpreter.h"
#include "lang/limits.h"
#include "stdlib/file_host.h"

namespace fishbone::cli {

// "made by fishbone 0.1.0 from box.fish (fnv1a-64 0123abcd...) with -D radius=0.4": the
// overrides sorted by name, so the same parameters give the same text in any order.
std::string provenance(const std::string& script, const std::string& script_text,
                       std::vector<std::string> assignments);

// "timings:" and one line per record of the interpreter's last evaluation.
void print_timings(const lang::Interpreter& interpreter, std::ostream& out);
void print_timings(const std::vector<lang::EvaluationRecord>& records, std::ostream& out);

// The records of the last evaluation that computed something, as one line:
// "edited 12.1 ms, result 3.0 ms" (empty when everything came from the cache).
std::string computed_summary(const lang::Interpreter& interpreter);

// "reshape(grid, a, b, profile, taper = 1)" (defined in cmd_builtins.cpp).
std::string signature(const lang::Builtin& builtin);

// The options run and watch share: the script, -D, --out, --timings, -q, --all-warnings and
// --view.
struct ScriptOptions {
  std::string script;
  std::vector<std::string> defines;  // -D name=value
  std::string out;
  bool timings = false;
  bool quiet = false;
  bool all_warnings = false;  // each warning raised inside a module, not one per call site
  std::vector<double> view;   // empty or 3 numbers
};
// Adds them to `command`; `quiet_help` says what -q leaves printed.
void add_script_options(CLI::App& command, ScriptOptions& args, const char* quiet_help);

// --limit name=N and --allow-path DIR, as run, check, watch and repl take them.
struct LimitArguments {
  std::vector<std::string> settings;  // --limit name=N
  std::vector<std::string> allowed;   // --allow-path DIR
};
void add_limit_options(CLI::App& command, LimitArguments& args);
// The limits with the settings applied; throws InputError for a malformed one.
lang::ResourceLimits resource_limits(const LimitArguments& args);

// The file host's options from run's --quiet and --view flags (`view` empty or 3 numbers).
// What run and watch print of a run's diagnostics: without remarks under -q, the warnings raised
// inside modules summarised per call site unless --all-warnings (lang::summarised).
lang::Diagnostics shown_diagnostics(const lang::Diagnostics& diagnostics,
                                    const ScriptOptions& args);

stdlib::FileHostOptions host_options(std::string provenance, bool quiet,
                                     const std::vector<double>& view);

}  // namespace fishbone::cli
