#pragma once
// `fishbone repl`: statements against the live, declarative state of one interpreter.
//
// An input is a statement, an expression or a `:command`. A statement replaces the definition of
// its name (a param's new value becomes an override, as `:set`), then the session re-evaluates
// what the change reaches and prints those nodes with their times; an effect (save, render,
// report) runs at once; an expression prints its value. A statement that fails (a syntax or
// check error, or an evaluation error where the state evaluated before) leaves the state exactly
// as it was. Values and messages for the user go to `out`, diagnostics to `err`.

#include <atomic>
#include <chrono>
#include <csignal>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "cli/app.h"
#include "cli/line_reader.h"
#include "cli/script_session.h"
#include "stdlib/file_host.h"

namespace fishbone::cli {

struct ReplOptions {
  std::string out;  // output folder of effects (empty: the script's folder)
  bool quiet = false;
  std::vector<double> view;  // render's view direction (empty: the default)
};

class Repl {
 public:
  Repl(ScriptSession& session, Console& console, ReplOptions options);

  // Loads and checks a script, replacing the session's statements (the overrides stay; :load
  // clears them first). False, with the state unchanged, when it cannot be read, parsed or
  // checked. evaluate() evaluates it.
  bool load(const std::string& path);
  // Adds a -D override before the first evaluation (false on a malformed one).
  bool define(const std::string& assignment);
  // Evaluates the session (after load and define) and prints a summary.
  bool evaluate();

  // One complete input. False when it failed (reported).
  bool handle(const std::string& input);
  bool quit_requested() const { return quit_; }

  // Tab completion: names, builtins, keywords, the named arguments of the builtin or fn whose
  // call is open, and `:commands` (with names after :show, :deps and :set).
  Completions complete(std::string_view before_cursor);

  // Reads and handles inputs until the end of input or :quit; a line with open brackets
  // continues on the next (prompt "...>"). The exit status: 0, or 1 when reading without a
  // terminal and an input failed.
  int loop(LineReader& reader);

  // The commands (`:name argument`), each reporting its own errors.
  bool cmd_help(const std::string& argument);
  bool cmd_load(const std::string& argument);
  bool cmd_reload(const std::string& argument);
  bool cmd_set(const std::string& argument);
  bool cmd_show(const std::string& argument);
  bool cmd_deps(const std::string& argument);
  bool cmd_time(const std::string& argument);
  bool cmd_save(const std::string& argument);
  bool cmd_quit(const std::string& argument);

 private:
  bool statement(const std::string& text);
  bool expression(const std::string& text);
  bool command(const std::string& text);
  // Evaluates every binding; prints what was re-evaluated. On an error where the state before
  // evaluated cleanly, restores `before` and says so.
  bool settle(const lang::Interpreter::Snapshot& before, const char* what);
  void print_value(const std::string& label, const lang::Value& value);
  void print_diagnostics(const lang::Diagnostics& diagnostics);
  std::string provenance() const;
  std::string script_name() const;

  ScriptSession& session_;
  Console& console_;
  ReplOptions options_;
  std::string script_path_;  // empty: no script loaded
  bool state_ok_ = true;     // the current state evaluated without errors
  bool quit_ = false;
  std::set<std::string> shown_warnings_;
  std::chrono::nanoseconds last_total_{0};            // of the last evaluation of the state
  std::vector<lang::EvaluationRecord> last_records_;  // its records
  // The last save's formatted chunks, reused by the next save of the same file.
  std::shared_ptr<stdlib::FormatCaches> format_caches_ = std::make_shared<stdlib::FormatCaches>();
  std::shared_ptr<stdlib::RenderCaches> render_caches_ = std::make_shared<stdlib::RenderCaches>();
};

// The flag a SIGINT sets while a ReplInterrupts lives (the evaluator stops at the next node).
std::atomic<bool>& interrupt_flag();

// Catches SIGINT (Ctrl-C) for as long as it lives: it sets interrupt_flag() and interrupts a
// blocking read instead of ending the program.
class ReplInterrupts {
 public:
  ReplInterrupts();
  ~ReplInterrupts();
  ReplInterrupts(const ReplInterrupts&) = delete;
  ReplInterrupts& operator=(const ReplInterrupts&) = delete;

 private:
  struct sigaction previous_ {};
};

}  // namespace fishbone::cli
