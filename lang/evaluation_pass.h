#pragma once
// Internal to the interpreter: one evaluation pass over a linked, checked program. Definitions are
// evaluated in dependency order (an explicit stack: a long chain of bindings cannot overflow the
// C++ stack), each through the cache: its key is the structure of its expression plus the labels
// and structures of the fns it reaches and the fingerprints of the bindings it reads.
//
// An error is reported once, at the binding that failed; what depends on it is skipped silently.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lang/cache.h"
#include "lang/call_memo.h"
#include "lang/diagnostics.h"
#include "lang/evaluator.h"
#include "lang/program.h"

namespace fishbone::lang {

class EvaluationPass : public TopLevel {
 public:
  struct Settings {
    EvaluationLimits limits;
    std::uint64_t generation = 0;            // marks the cache entries this pass uses
    std::uint64_t* volatile_runs = nullptr;  // counts evaluations whose inputs had no stamp
    std::vector<std::string>* input_stamps = nullptr;  // collects what the inputs read, if set
    CallMemo* memo = nullptr;                          // of pure builtin calls (lang/call_memo.h)
  };

  EvaluationPass(const Program& program, EvaluationCache& cache, Settings settings,
                 std::vector<EvaluationRecord>& records, Diagnostics& diagnostics);

  const Value& value_of(std::size_t definition) const override;

  // Evaluates `roots` and everything they need (a fn root: what it reads). False when any failed.
  bool evaluate_definitions(const std::vector<std::size_t>& roots);
  // Evaluates `expr` of `unit` after what it reads. Literals and names are evaluated directly;
  // anything else is cached and recorded under its source text.
  std::optional<Value> evaluate_expression(const ExprPtr& expr, std::size_t unit);

 private:
  struct Reach {
    std::vector<std::size_t> bindings;  // bindings and params read, directly or through fns
    std::vector<std::size_t> fns;       // fns reachable
  };
  enum class State { pending, ok, failed };

  const Reach& reach_of(std::size_t definition);
  Reach reach(const std::vector<std::size_t>& direct) const;
  std::vector<std::size_t> dependency_order(const std::vector<std::size_t>& roots);
  void evaluate_definition(std::size_t definition);
  bool inputs_failed(const Reach& reach) const;
  Fingerprint key_of(std::uint64_t tag, const Expr& expr, const Reach& reach) const;
  // Evaluates through the cache; the value and the fingerprint readers key on.
  std::optional<std::pair<Value, Fingerprint>> compute(const ExprPtr& expr, std::size_t unit,
                                                       const Fingerprint& key,
                                                       const std::string& label);

  const Program& program_;
  EvaluationCache& cache_;
  Settings settings_;
  std::vector<EvaluationRecord>& records_;
  Diagnostics& diagnostics_;
  Evaluator evaluator_;
  std::vector<State> states_;
  std::vector<std::optional<Value>> values_;
  std::vector<Fingerprint> fingerprints_;
  std::vector<std::optional<Reach>> reaches_;
};

}  // namespace fishbone::lang
