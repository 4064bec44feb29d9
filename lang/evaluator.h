#pragma once
// The evaluator: computes the value of an expression of a linked, checked program. It is a
// separate pass over the AST (nodes never evaluate themselves). Top-level names are read from a
// TopLevel table that the interpreter fills in dependency order; the evaluator itself never
// evaluates a binding, so it holds no cache and no global state.
//
// Errors throw EvaluationError at the failing expression or argument; an error inside a user
// function carries a short trace of notes ("in fn 'f' called from here"). Recursion deeper than
// the limits is an error, never a stack overflow.

#include <atomic>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lang/builtins.h"
#include "lang/errors.h"
#include "lang/limits.h"
#include "lang/program.h"
#include "lang/value.h"

namespace fishbone::lang {

// Lambda and fn parameters in scope: a chain of frames, shared by the closures that capture it.
class Environment {
 public:
  Environment(std::shared_ptr<const Environment> parent,
              std::vector<std::pair<std::string, Value>> variables);
  const Value* find(std::string_view name) const;
  // The deepest value held here or in a parent frame.
  std::size_t depth() const { return depth_; }

 private:
  std::shared_ptr<const Environment> parent_;
  std::vector<std::pair<std::string, Value>> variables_;
  std::size_t depth_ = 0;
};
using EnvironmentPtr = std::shared_ptr<const Environment>;

// A fish function: a lambda or a fn, with the parameters it captured. `root` keeps the syntax
// tree that holds the lambda alive. The unit whose names its body sees is kept by identity
// (Unit::identity), not by index: a cached closure may be called by a later program whose units
// are numbered differently. Throws ValueError when what it captures nests too deeply.
class Closure : public Callable {
 public:
  Closure(std::shared_ptr<const void> root, const Expr& lambda, EnvironmentPtr captured,
          std::string unit, std::string name);
  std::string describe() const override;  // "fn 'chamfer'" or "a lambda"
  std::size_t depth() const override { return depth_; }

  const LambdaExpr& lambda() const { return std::get<LambdaExpr>(expr_->node); }
  const Expr& expr() const { return *expr_; }
  const std::shared_ptr<const void>& root() const { return root_; }
  const EnvironmentPtr& captured() const { return captured_; }
  const std::string& unit() const { return unit_; }
  const std::string& name() const { return name_; }  // empty for a lambda

 private:
  std::shared_ptr<const void> root_;
  const Expr* expr_;
  EnvironmentPtr captured_;
  std::string unit_;
  std::string name_;
  std::size_t depth_;
};

// A builtin used as a value (`map(xs, sqrt)`).
class BuiltinCallable : public Callable {
 public:
  explicit BuiltinCallable(const Builtin& builtin) : builtin_(&builtin) {}
  std::string describe() const override;  // "builtin 'sqrt'"
  const Builtin& builtin() const { return *builtin_; }

 private:
  const Builtin* builtin_;
};

// The values of bindings and params during one evaluation pass.
class TopLevel {
 public:
  virtual ~TopLevel() = default;
  // The value of binding or param `definition` (evaluated before anything that reads it).
  virtual const Value& value_of(std::size_t definition) const = 0;
};

struct EvaluationLimits {
  std::size_t max_call_depth = 200;  // nested calls of fish functions
  std::size_t max_nesting = 2000;    // nested expression evaluations, calls included
  std::size_t max_trace = 8;         // trace notes kept on an error
  ResourceLimits resources;          // sizes, steps, counts (lang/limits.h)
  // When set and true, evaluation stops at the next node with the error "interrupted" (the
  // REPL's Ctrl-C; a builtin already running finishes first).
  const std::atomic<bool>* interrupt = nullptr;
};

// What an evaluation observed besides its value.
struct Observations {
  bool read_inputs = false;         // a Purity::reads_inputs builtin ran
  std::size_t input_reads = 0;      // how many ran
  std::vector<std::string> stamps;  // what those builtins read (CallContext::add_input_stamp)
  Diagnostics warnings;             // CallContext::warn and remark
};

class CallMemo;

class Evaluator {
 public:
  // With a memo, pure builtin calls go through it (lang/call_memo.h); it must outlive the
  // evaluator.
  Evaluator(const Program& program, const TopLevel& top_level, EvaluationLimits limits = {},
            CallMemo* memo = nullptr);
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  // The value of `expr` as written in `unit`, with no locals. Throws EvaluationError.
  Value evaluate(const ExprPtr& expr, std::size_t unit);
  // Calls a function value with positional arguments (for builtins calling back).
  Value call(const Value& function, std::vector<Value> arguments, const SourceRange& call_site);
  // The observations since the last call, which are cleared.
  Observations take_observations();

  class Impl;  // defined in evaluator.cpp

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace fishbone::lang
