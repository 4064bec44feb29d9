#include "lang/evaluation_pass.h"

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

namespace fishbone::lang {
namespace {

constexpr std::uint64_t definition_tag = 1;
constexpr std::uint64_t expression_tag = 2;

bool is_trivial(const Expr& expr) {
  return std::holds_alternative<NumberLiteral>(expr.node) ||
         std::holds_alternative<StringLiteral>(expr.node) ||
         std::holds_alternative<BoolLiteral>(expr.node) ||
         std::holds_alternative<NameRef>(expr.node);
}

}  // namespace

const char* outcome_name(EvaluationRecord::Outcome outcome) {
  switch (outcome) {
    case EvaluationRecord::Outcome::computed:
      return "computed";
    case EvaluationRecord::Outcome::cached:
      return "cached";
    case EvaluationRecord::Outcome::failed:
      return "failed";
    case EvaluationRecord::Outcome::skipped:
      return "skipped";
  }
  return "computed";
}

EvaluationPass::EvaluationPass(const Program& program, EvaluationCache& cache, Settings settings,
                               std::vector<EvaluationRecord>& records, Diagnostics& diagnostics)
    : program_(program),
      cache_(cache),
      settings_(settings),
      records_(records),
      diagnostics_(diagnostics),
      evaluator_(program, *this, settings.limits, settings.memo),
      states_(program.definitions().size(), State::pending),
      values_(program.definitions().size()),
      fingerprints_(program.definitions().size()),
      reaches_(program.definitions().size()) {
  if (settings_.memo != nullptr) settings_.memo->begin(settings_.generation);
}

const Value& EvaluationPass::value_of(std::size_t definition) const {
  if (!values_[definition]) {
    throw EvaluationError(program_.definition(definition).name_range,
                          fmt::format("internal error: '{}' was read before it was evaluated",
                                      program_.label(definition)));
  }
  return *values_[definition];
}

EvaluationPass::Reach EvaluationPass::reach(const std::vector<std::size_t>& direct) const {
  Reach result;
  std::vector<std::size_t> stack(direct.rbegin(), direct.rend());
  while (!stack.empty()) {
    const std::size_t d = stack.back();
    stack.pop_back();
    if (program_.definition(d).kind != DefinitionKind::function) {
      if (std::find(result.bindings.begin(), result.bindings.end(), d) == result.bindings.end()) {
        result.bindings.push_back(d);
      }
      continue;
    }
    if (std::find(result.fns.begin(), result.fns.end(), d) != result.fns.end()) continue;
    result.fns.push_back(d);
    const auto& next = program_.definition(d).dependencies;
    stack.insert(stack.end(), next.rbegin(), next.rend());
  }
  return result;
}

const EvaluationPass::Reach& EvaluationPass::reach_of(std::size_t definition) {
  if (!reaches_[definition])
    reaches_[definition] = reach(program_.definition(definition).dependencies);
  return *reaches_[definition];
}

std::vector<std::size_t> EvaluationPass::dependency_order(const std::vector<std::size_t>& roots) {
  std::vector<std::size_t> order;
  std::vector<bool> visited(states_.size(), false);
  for (const std::size_t root : roots) {
    std::vector<std::size_t> starts{root};
    if (program_.definition(root).kind == DefinitionKind::function)
      starts = reach_of(root).bindings;
    for (const std::size_t start : starts) {
      if (visited[start]) continue;
      visited[start] = true;
      std::vector<std::pair<std::size_t, std::size_t>> frames{{start, 0}};  // (node, next input)
      while (!frames.empty()) {
        auto& [node, next] = frames.back();
        const auto& inputs = reach_of(node).bindings;
        if (next < inputs.size()) {
          const std::size_t input = inputs[next++];
          if (!visited[input]) {
            visited[input] = true;
            frames.push_back({input, 0});
          }
          continue;
        }
        order.push_back(node);
        frames.pop_back();
      }
    }
  }
  return order;
}

bool EvaluationPass::evaluate_definitions(const std::vector<std::size_t>& roots) {
  bool ok = true;
  for (const std::size_t d : dependency_order(roots)) {
    evaluate_definition(d);
    ok &= states_[d] == State::ok;
  }
  return ok;
}

bool EvaluationPass::inputs_failed(const Reach& reach) const {
  return std::any_of(reach.bindings.begin(), reach.bindings.end(),
                     [&](std::size_t d) { return states_[d] != State::ok; });
}

void EvaluationPass::evaluate_definition(std::size_t d) {
  if (states_[d] != State::pending) return;
  const Definition& definition = program_.definition(d);
  const Reach& reach = reach_of(d);
  if (inputs_failed(reach)) {
    states_[d] = State::failed;
    records_.push_back({program_.label(d), EvaluationRecord::Outcome::skipped, {}});
    return;
  }
  const auto result = compute(definition.value, definition.unit,
                              key_of(definition_tag, *definition.value, reach), program_.label(d));
  if (!result) {
    states_[d] = State::failed;
    return;
  }
  states_[d] = State::ok;
  values_[d] = result->first;
  fingerprints_[d] = result->second;
}

std::optional<Value> EvaluationPass::evaluate_expression(const ExprPtr& expr, std::size_t unit) {
  const Reach reach = this->reach(program_.dependencies_of(*expr, unit));
  if (!evaluate_definitions(reach.bindings)) return std::nullopt;
  if (!is_trivial(*expr)) {
    const auto result =
        compute(expr, unit, key_of(expression_tag, *expr, reach), one_line(expr->range.text()));
    if (!result) return std::nullopt;
    return result->first;
  }
  try {
    return evaluator_.evaluate(expr, unit);
  } catch (const EvaluationError& error) {
    error.report(diagnostics_);
  } catch (const std::exception& error) {
    diagnostics_.error(expr->range, fmt::format("internal error: {}", error.what()));
  }
  return std::nullopt;
}

Fingerprint EvaluationPass::key_of(std::uint64_t tag, const Expr& expr, const Reach& reach) const {
  // Sorted by label, not by index: indices change when the program does, labels do not.
  auto by_label = [&](std::vector<std::size_t> definitions) {
    std::sort(definitions.begin(), definitions.end(),
              [&](std::size_t a, std::size_t b) { return program_.label(a) < program_.label(b); });
    return definitions;
  };
  Hasher hasher;
  hasher.add(tag).add(structure_of(expr));
  for (const std::size_t fn : by_label(reach.fns)) {
    hasher.add(program_.label(fn)).add(structure_of(*program_.definition(fn).value));
  }
  for (const std::size_t binding : by_label(reach.bindings)) {
    hasher.add(program_.label(binding)).add(fingerprints_[binding]);
  }
  return hasher.finish();
}

std::optional<std::pair<Value, Fingerprint>> EvaluationPass::compute(const ExprPtr& expr,
                                                                     std::size_t unit,
                                                                     const Fingerprint& key,
                                                                     const std::string& label) {
  if (const auto cached = cache_.find(key); cached != cache_.end()) {
    cached->second.last_used = settings_.generation;
    // The calls that made it stay remembered while it is used.
    if (settings_.memo != nullptr) settings_.memo->touch(cached->second.value);
    records_.push_back({label, EvaluationRecord::Outcome::cached, {}});
    return std::pair{cached->second.value, cached->second.fingerprint};
  }
  const auto start = std::chrono::steady_clock::now();
  std::optional<Value> value;
  try {
    value = evaluator_.evaluate(expr, unit);
  } catch (const EvaluationError& error) {
    error.report(diagnostics_);
  } catch (const std::exception& error) {  // a bug: still an error, never a crash
    diagnostics_.error(expr->range, fmt::format("internal error: {}", error.what()));
  }
  const auto duration = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::steady_clock::now() - start);
  Observations observations = evaluator_.take_observations();
  diagnostics_.append(observations.warnings);
  if (settings_.input_stamps) {
    settings_.input_stamps->insert(settings_.input_stamps->end(), observations.stamps.begin(),
                                   observations.stamps.end());
  }
  if (!value) {
    records_.push_back({label, EvaluationRecord::Outcome::failed, duration});
    return std::nullopt;
  }
  records_.push_back({label, EvaluationRecord::Outcome::computed, duration});
  if (!observations.read_inputs) {
    cache_[key] = CacheEntry{*value, key, settings_.generation};
    return std::pair{*value, key};
  }
  // Read from outside: never cached itself; readers key on what was read.
  Hasher hasher;
  hasher.add(key).add("inputs");
  if (observations.stamps.empty()) hasher.add(++*settings_.volatile_runs);
  for (const auto& stamp : observations.stamps) hasher.add(stamp);
  return std::pair{*value, hasher.finish()};
}

}  // namespace fishbone::lang
