#pragma once
// The interpreter: one script with its modules, its -D overrides and its evaluation cache. It is
// the object the command line and the REPL drive; it holds all state (no globals).
//
// Evaluation is declarative and on demand: bindings and params form a dependency graph; a run
// evaluates what the effects need, in dependency order, and runs the effects in source order
// once everything they need has a value. Each binding's value is cached under a key made of its
// expression's structure and the fingerprints of everything it reads (bindings, fns), so after a
// change only what lies downstream of it is evaluated again. The records of the last evaluation
// say what was computed, taken from the cache, failed or skipped, and how long each took.
//
// Builtins that read inputs (Purity::reads_inputs, e.g. `load`) run on every evaluation; their
// input stamps (say, the file's content hash) decide whether what is computed from them is
// still valid.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/builtins.h"
#include "lang/cache.h"
#include "lang/call_memo.h"
#include "lang/checker.h"
#include "lang/diagnostics.h"
#include "lang/effects.h"
#include "lang/evaluator.h"
#include "lang/fingerprint.h"
#include "lang/modules.h"
#include "lang/parser.h"
#include "lang/program.h"

namespace fishbone::lang {

struct InterpreterOptions {
  ParseLimits parse;
  EvaluationLimits evaluation;
  CheckOptions check;
};

struct ParamInfo {
  std::string name;
  std::string value;  // the expression as written (the -D text when overridden)
  bool overridden = false;
};

class Interpreter {
 public:
  // `builtins` and `modules` must outlive the interpreter.
  Interpreter(const BuiltinTable& builtins, ModuleProvider& modules,
              InterpreterOptions options = {});

  // ---- The script
  // Parses `text` as the script `name` (as diagnostics show it) in `folder`, replacing the
  // previous script; the cache and the -D overrides are kept. False on syntax errors (every one
  // is reported; the checks wait until the script parses).
  bool load(std::string name, std::string text, std::string folder, Diagnostics& diagnostics);
  // `-D name=value`: the value is parsed as a fish expression and replaces the param's default.
  // False on a malformed assignment; an unknown name is reported by check().
  bool set_param(std::string_view assignment, Diagnostics& diagnostics);
  void clear_params() {
    overrides_.clear();
    dirty_ = true;
  }
  // Links and checks the script (no evaluation). False when there are errors.
  bool check(Diagnostics& diagnostics);

  // ---- Evaluation
  // Evaluates what the effects need and runs the effects through `host`, all or nothing. Once
  // every value is evaluated, what the run did not use (the last variant's values) leaves the
  // cache before the effects run, so a save can reuse a stitched mesh only the cache held
  // (stdlib/objects.h); a run that fails before that keeps what the last good one needs.
  bool run(EffectHost& host, Diagnostics& diagnostics);
  // Evaluates every binding and param of the script (the REPL after a change).
  bool evaluate_all(Diagnostics& diagnostics);
  // The value of an expression (a name, or any expression) in the script's scope.
  std::optional<Value> evaluate(std::string_view expression, Diagnostics& diagnostics);
  // What the last evaluation did, in evaluation order.
  const std::vector<EvaluationRecord>& records() const { return records_; }
  // What the inputs read in the last evaluation (CallContext::add_input_stamp; for `load`,
  // "path:size:hash"), in evaluation order.
  const std::vector<std::string>& input_stamps() const { return input_stamps_; }

  // ---- The REPL
  // One statement: a binding, param or fn replaces the definition of that name (or adds one) and
  // invalidates what depends on it; `use` adds a module; an effect runs at once. On an error the
  // state is unchanged and false is returned.
  bool execute(std::string_view statement, EffectHost& host, Diagnostics& diagnostics);
  // The definitions `name` refers to directly / that refer to `name` directly (labels, sorted).
  std::vector<std::string> dependencies(std::string_view name);
  std::vector<std::string> dependents(std::string_view name);
  // Every name the script sees (for completion), sorted.
  std::vector<std::string> names();
  std::vector<ParamInfo> params() const;
  // The session as a script that replays to the same state: its statements in order, overridden
  // params written with their current value.
  std::string script_text() const;
  std::size_t cache_size() const { return cache_.size(); }
  // The memo of pure builtin calls (lang/call_memo.h), kept like the cache.
  const CallMemo& call_memo() const { return memo_; }

 private:
  struct Override {
    std::string name;
    std::string text;  // the value as written
    ParamOverride parsed;
  };

 public:
  // The session's definitions (script name and folder, statements, -D overrides; not the cache),
  // so that a REPL statement that fails can put the state back exactly as it was.
  class Snapshot {
    friend class Interpreter;
    std::string name, folder;
    std::vector<StatementPtr> statements;
    bool syntax_errors = false;
    std::vector<Override> overrides;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& snapshot);

 private:
  ScriptInput input(std::vector<StatementPtr> statements) const;
  std::optional<Program> checked_program(std::vector<StatementPtr> statements,
                                         Diagnostics& diagnostics, bool warn_unused) const;
  void refresh();  // relinks and checks after a change (diagnostics kept for delivery)
  bool ensure_program(Diagnostics& diagnostics);
  void evict_unused();
  // `evict`: once every effect's values are at hand, what this evaluation did not use is let go
  // before the effects run (a whole run; a statement's effect uses only part of the script).
  bool run_effects(const Program& program, const std::vector<const Statement*>& effects,
                   EffectHost& host, Diagnostics& diagnostics, bool evict = false);

  const BuiltinTable& builtins_;
  ModuleProvider& modules_;
  InterpreterOptions options_;

  std::string name_ = "<script>";
  std::string folder_;
  std::vector<StatementPtr> statements_;
  bool syntax_errors_ = false;
  std::vector<Override> overrides_;

  std::optional<Program> program_;
  Diagnostics program_diagnostics_;
  bool dirty_ = true;
  bool delivered_ = false;

  EvaluationCache cache_;
  CallMemo memo_;
  std::uint64_t generation_ = 0;
  std::uint64_t volatile_runs_ = 0;
  std::vector<EvaluationRecord> records_;
  std::vector<std::string> input_stamps_;
};

}  // namespace fishbone::lang
