#include "lang/evaluator.h"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lang/call_binding.h"
#include "lang/call_memo.h"
#include "lang/operators.h"
#include "lang/suggest.h"

namespace fishbone::lang {

Environment::Environment(std::shared_ptr<const Environment> parent,
                         std::vector<std::pair<std::string, Value>> variables)
    : parent_(std::move(parent)),
      variables_(std::move(variables)),
      depth_(parent_ ? parent_->depth() : 0) {
  for (const auto& variable : variables_) depth_ = std::max(depth_, variable.second.depth());
}

const Value* Environment::find(std::string_view name) const {
  for (const Environment* frame = this; frame; frame = frame->parent_.get()) {
    for (const auto& [variable, value] : frame->variables_) {
      if (variable == name) return &value;
    }
  }
  return nullptr;
}

Closure::Closure(std::shared_ptr<const void> root, const Expr& lambda, EnvironmentPtr captured,
                 std::string unit, std::string name)
    : root_(std::move(root)),
      expr_(&lambda),
      captured_(std::move(captured)),
      unit_(std::move(unit)),
      name_(std::move(name)),
      depth_(captured_ ? captured_->depth() + 1 : 0) {
  if (depth_ > max_value_depth) {
    throw ValueError(
        fmt::format("value nested too deeply (the limit is {} levels)", max_value_depth));
  }
}

std::string Closure::describe() const {
  return name_.empty() ? "a lambda" : fmt::format("fn '{}'", name_);
}

std::string BuiltinCallable::describe() const {
  return fmt::format("builtin '{}'", builtin_->name);
}

namespace {

// An argument of a call, evaluated.
struct ArgumentValue {
  std::optional<std::string> name;
  SourceRange name_range;
  SourceRange value_range;
  Value value;
};

// Where evaluation happens: the locals in scope, the unit whose names apply, and the syntax tree
// that must stay alive while closures made here exist.
struct Scope {
  EnvironmentPtr locals;
  std::size_t unit = 0;
  std::shared_ptr<const void> root;
};

// Counts nesting for as long as it lives.
class DepthGuard {
 public:
  DepthGuard(std::size_t& depth, std::size_t limit, const SourceRange& range, const char* what)
      : depth_(depth) {
    if (++depth_ > limit) {
      --depth_;
      throw EvaluationError(range, fmt::format("{} (the limit is {})", what, limit));
    }
  }
  ~DepthGuard() { --depth_; }
  DepthGuard(const DepthGuard&) = delete;
  DepthGuard& operator=(const DepthGuard&) = delete;

 private:
  std::size_t& depth_;
};

std::vector<CallArgument> call_arguments(const std::vector<ArgumentValue>& arguments) {
  std::vector<CallArgument> slots;
  for (const auto& argument : arguments)
    slots.push_back({argument.name, argument.name_range, argument.value_range});
  return slots;
}

}  // namespace

class Evaluator::Impl {
 public:
  Impl(const Program& program, const TopLevel& top_level, EvaluationLimits limits, CallMemo* memo)
      : program_(program),
        top_level_(top_level),
        limits_(limits),
        memo_(memo),
        fn_values_(program.definitions().size()) {}

  Value evaluate(const ExprPtr& expr, std::size_t unit) {
    return eval(*expr, Scope{nullptr, unit, expr});
  }

  Value call(const Value& function, std::vector<Value> values, const SourceRange& call_site) {
    std::vector<ArgumentValue> arguments;
    for (auto& value : values)
      arguments.push_back({std::nullopt, call_site, call_site, std::move(value)});
    return call_value(function, std::move(arguments), call_site, call_site, "");
  }

  Observations take() { return std::exchange(observations_, Observations{}); }

  void observe_stamp(std::string stamp) { observations_.stamps.push_back(std::move(stamp)); }
  // A warning of a call written in a module also names the script's own call that led there
  // (the innermost call written outside every module), with a note there.
  void observe_warning(const SourceRange& range, std::string message) {
    Diagnostic warning{Severity::warning, range, std::move(message), {}, {}};
    const Frame* site = nullptr;
    if (in_module(range)) {
      for (auto frame = frames_.rbegin(); frame != frames_.rend() && site == nullptr; ++frame)
        if (!in_module(*frame->call_range)) site = &*frame;
    }
    if (site == nullptr) {
      observations_.warnings.add(std::move(warning));
      return;
    }
    warning.call_site = *site->call_range;
    warning.callee = site->name.empty() ? std::string("a lambda") : site->name;
    observations_.warnings.add(std::move(warning));
    observations_.warnings.note(*site->call_range,
                                site->name.empty()
                                    ? std::string("in a lambda called from here")
                                    : fmt::format("in fn '{}' called from here", site->name));
  }
  // A remark of a call written in a module (a library's own snap) is its author's business, not
  // the user's: only calls of the script itself remark.
  void observe_remark(const SourceRange& range, std::string message) {
    if (in_module(range)) return;
    observations_.warnings.remark(range, std::move(message));
  }

  bool in_module(const SourceRange& range) const {
    for (const Unit& unit : program_.units()) {
      if (unit.is_module && !unit.statements.empty() &&
          unit.statements.front()->range.file == range.file)
        return true;
    }
    return false;
  }

  const std::string& script_folder() const { return program_.script().folder; }
  const ResourceLimits& resource_limits() const { return limits_.resources; }

  // Adds `steps` to the run's count; over ResourceLimits::steps, an error at `range`.
  void count_steps(std::uint64_t steps, const SourceRange& range) {
    steps_ += steps;
    if (steps_ > limits_.resources.steps)
      throw EvaluationError(range, limit_message("the evaluation takes too many steps", "steps",
                                                 limits_.resources.steps));
  }
  // A list or string made by a builtin or an operator costs a step per element (per 16 bytes),
  // so the steps bound the memory a run can fill, not only its time: map(range(1e7), (i) =>
  // range(1e7)) stops after 10^7 elements instead of asking for 10^14.
  void charge(const Value& made, const SourceRange& range) {
    if (made.is_list()) count_steps(made.as_list().size(), range);
    if (made.is_string()) count_steps(made.as_string().size() / 16, range);
  }

 private:
  Value eval(const Expr& expr, const Scope& scope) {
    const DepthGuard guard(nesting_, limits_.max_nesting, expr.range,
                           "evaluation nested too deeply");
    count_steps(1, expr.range);
    if (limits_.interrupt && limits_.interrupt->load(std::memory_order_relaxed))
      throw EvaluationError(expr.range, "interrupted");
    return std::visit([&](const auto& node) { return visit(node, expr, scope); }, expr.node);
  }

  Value visit(const NumberLiteral& n, const Expr&, const Scope&) { return n.value; }
  Value visit(const StringLiteral& s, const Expr&, const Scope&) { return s.value; }
  Value visit(const BoolLiteral& b, const Expr&, const Scope&) { return b.value; }
  Value visit(const NameRef& name, const Expr& expr, const Scope& scope) {
    return lookup(name.name, expr.range, scope, NameRole::value);
  }

  Value lookup(const std::string& name, const SourceRange& range, const Scope& scope,
               NameRole role) {
    if (scope.locals) {
      if (const Value* local = scope.locals->find(name)) return *local;
    }
    const Resolution resolution = program_.resolve(scope.unit, name, role);
    switch (resolution.kind) {
      case Resolution::Kind::definition:
        return definition_value(resolution.definition);
      case Resolution::Kind::builtin:
        return Value::function(std::make_shared<const BuiltinCallable>(*resolution.builtin));
      case Resolution::Kind::constant:
        return resolution.constant->value;
      case Resolution::Kind::none:
        break;
    }
    throw EvaluationError(range, fmt::format("undefined name '{}'", name));
  }

  Value definition_value(std::size_t index) {
    const Definition& definition = program_.definition(index);
    if (definition.kind != DefinitionKind::function) return top_level_.value_of(index);
    if (!fn_values_[index]) {
      fn_values_[index] = Value::function(std::make_shared<const Closure>(
          definition.value, *definition.value, nullptr, program_.units()[definition.unit].identity,
          definition.name));
    }
    return *fn_values_[index];
  }

  Value visit(const VectorExpr& vector, const Expr&, const Scope& scope) {
    Vector components;
    for (const auto& component : vector.components) {
      const Value value = eval(*component, scope);
      if (!value.is_number()) {
        throw EvaluationError(component->range,
                              fmt::format("a vector's components must be numbers, not {}",
                                          with_article(type_name(value))));
      }
      components.push_back(value.as_number());
    }
    return Value::vector(std::move(components));
  }

  Value visit(const ListExpr& list, const Expr& expr, const Scope& scope) {
    List elements;
    for (const auto& element : list.elements) elements.push_back(eval(*element, scope));
    try {
      return Value::list(std::move(elements));
    } catch (const ValueError& error) {
      throw EvaluationError(expr.range, error.what());
    }
  }

  Value visit(const RecordExpr& record, const Expr& expr, const Scope& scope) {
    Record fields;
    for (const auto& field : record.fields) fields.set(field.name.name, eval(*field.value, scope));
    try {
      return Value::record(std::move(fields));
    } catch (const ValueError& error) {
      throw EvaluationError(expr.range, error.what());
    }
  }

  Value visit(const UnaryExpr& unary, const Expr& expr, const Scope& scope) {
    const Value operand = eval(*unary.operand, scope);
    try {
      return apply_unary(unary.op, operand);
    } catch (const ValueError& error) {
      throw EvaluationError(expr.range, error.what());
    }
  }

  bool boolean_operand(const Expr& operand, const Scope& scope, BinaryOp op) {
    const Value value = eval(operand, scope);
    if (!value.is_bool()) {
      throw EvaluationError(operand.range,
                            fmt::format("the operands of '{}' must be bools, not {}",
                                        operator_text(op), with_article(type_name(value))));
    }
    return value.as_bool();
  }

  Value visit(const BinaryExpr& binary, const Expr& expr, const Scope& scope) {
    if (binary.op == BinaryOp::logical_and || binary.op == BinaryOp::logical_or) {
      const bool left = boolean_operand(*binary.left, scope, binary.op);
      if (left == (binary.op == BinaryOp::logical_or)) return left;
      return boolean_operand(*binary.right, scope, binary.op);
    }
    const Value left = eval(*binary.left, scope);
    const Value right = eval(*binary.right, scope);
    try {
      Value result = apply_binary(binary.op, left, right, limits_.resources);
      charge(result, expr.range);
      return result;
    } catch (const ValueError& error) {
      throw EvaluationError(expr.range, error.what());
    }
  }

  Value visit(const IfExpr& conditional, const Expr&, const Scope& scope) {
    const Value condition = eval(*conditional.condition, scope);
    if (!condition.is_bool()) {
      throw EvaluationError(conditional.condition->range,
                            fmt::format("the condition of 'if' must be a bool, not {}",
                                        with_article(type_name(condition))));
    }
    return eval(condition.as_bool() ? *conditional.then_branch : *conditional.else_branch, scope);
  }

  Value visit(const LambdaExpr&, const Expr& expr, const Scope& scope) {
    try {
      return Value::function(std::make_shared<const Closure>(
          scope.root, expr, scope.locals, program_.units()[scope.unit].identity, ""));
    } catch (const ValueError& error) {
      throw EvaluationError(expr.range, error.what());
    }
  }

  Value visit(const LetExpr& let, const Expr&, const Scope& scope) {
    Scope inner = scope;
    for (const auto& binding : let.bindings) {
      std::vector<std::pair<std::string, Value>> local;
      local.emplace_back(binding.name.name, eval(*binding.value, inner));
      inner.locals = std::make_shared<const Environment>(inner.locals, std::move(local));
    }
    return eval(*let.body, inner);
  }

  Value visit(const IndexExpr& index, const Expr& expr, const Scope& scope) {
    const Value target = eval(*index.target, scope);
    const Value position = eval(*index.index, scope);
    if (!target.is_list() && !target.is_vector()) {
      throw EvaluationError(expr.range,
                            fmt::format("cannot index {}", with_article(type_name(target))));
    }
    if (!position.is_number()) {
      throw EvaluationError(index.index->range, fmt::format("the index must be a number, not {}",
                                                            with_article(type_name(position))));
    }
    const double i = position.as_number();
    if (i != std::floor(i)) {
      throw EvaluationError(
          index.index->range,
          fmt::format("the index must be a whole number, not {}", format_number(i)));
    }
    const std::size_t size = target.is_list() ? target.as_list().size() : target.as_vector().size();
    if (i < 0 || i >= static_cast<double>(size)) {
      throw EvaluationError(
          index.index->range,
          fmt::format("index {} is out of range for {} of {} {}", format_number(i),
                      with_article(type_name(target)), size,
                      target.is_list() ? (size == 1 ? "element" : "elements") : "components"));
    }
    const auto at = static_cast<std::size_t>(i);
    return target.is_list() ? target.as_list()[at] : Value(target.as_vector()[at]);
  }

  Value visit(const FieldExpr& field, const Expr&, const Scope& scope) {
    const Value target = eval(*field.target, scope);
    const std::string& name = field.field.name;
    if (target.is_vector()) return vector_field(target.as_vector(), field.field);
    std::optional<Record> record;
    if (target.is_record()) record = target.as_record();
    if (target.is_object()) record = target.as_object()->to_record();
    if (!record) {
      throw EvaluationError(field.field.range,
                            fmt::format("{} has no fields", with_article(type_name(target))));
    }
    if (const Value* value = record->find(name)) return *value;
    std::vector<std::string> names;
    for (const auto& f : record->fields()) names.push_back(f.first);
    throw EvaluationError(field.field.range,
                          fmt::format("the {} has no field '{}'{}", type_name(target), name,
                                      did_you_mean(name, names)));
  }

  static Value vector_field(const Vector& vector, const Identifier& field) {
    static const char* names[] = {"x", "y", "z"};
    for (std::size_t i = 0; i < std::min<std::size_t>(3, vector.size()); ++i) {
      if (field.name == names[i]) return vector[i];
    }
    throw EvaluationError(field.range, fmt::format("a vector of {} components has no field '{}'",
                                                   vector.size(), field.name));
  }

  Value visit(const CallExpr& call, const Expr& expr, const Scope& scope) {
    const auto* name = std::get_if<NameRef>(&call.callee->node);
    const Value callee = name ? lookup(name->name, call.callee->range, scope, NameRole::call)
                              : eval(*call.callee, scope);
    std::vector<ArgumentValue> arguments;
    for (const auto& argument : call.arguments) {
      ArgumentValue value{std::nullopt, {}, argument.value->range, eval(*argument.value, scope)};
      if (argument.name) {
        value.name = argument.name->name;
        value.name_range = argument.name->range;
      }
      arguments.push_back(std::move(value));
    }
    return call_value(callee, std::move(arguments), expr.range, call.callee->range,
                      name ? name->name : "");
  }

  Value call_value(const Value& callee, std::vector<ArgumentValue> arguments,
                   const SourceRange& call_range, const SourceRange& callee_range,
                   const std::string& written_name) {
    if (!callee.is_function()) {
      throw EvaluationError(callee_range,
                            written_name.empty()
                                ? fmt::format("cannot call {}", with_article(type_name(callee)))
                                : fmt::format("'{}' is not a function: it is {}", written_name,
                                              with_article(type_name(callee))));
    }
    const CallablePtr& function = callee.as_function();
    if (const auto* closure = dynamic_cast<const Closure*>(function.get())) {
      return call_closure(*closure, std::move(arguments), call_range, callee_range, written_name);
    }
    const auto& builtin = dynamic_cast<const BuiltinCallable&>(*function).builtin();
    return call_builtin(builtin, std::move(arguments), call_range, callee_range);
  }

  Value call_closure(const Closure& closure, std::vector<ArgumentValue> arguments,
                     const SourceRange& call_range, const SourceRange& callee_range,
                     const std::string& written_name) {
    const LambdaExpr& lambda = closure.lambda();
    std::vector<SignatureParameter> parameters;
    for (const auto& parameter : lambda.parameters) {
      parameters.push_back({parameter.name.name, parameter.default_value == nullptr, false});
    }
    const std::string callee = closure.name().empty()
                                   ? (written_name.empty() ? "the lambda" : written_name)
                                   : closure.name();
    const CallBinding binding =
        bind_call(callee, parameters, call_arguments(arguments), callee_range);
    if (!binding.problems.empty())
      throw EvaluationError(binding.problems.front().range, binding.problems.front().message);

    const DepthGuard guard(call_depth_, limits_.max_call_depth, call_range,
                           "recursion too deep: too many nested calls");
    const std::size_t unit = unit_of(closure, call_range);
    std::vector<std::pair<std::string, Value>> variables;
    for (std::size_t p = 0; p < parameters.size(); ++p) {
      if (!binding.arguments[p].empty()) {
        variables.emplace_back(parameters[p].name, arguments[binding.arguments[p].front()].value);
        continue;
      }
      // A default sees the parameters before it.
      const Scope defaults{std::make_shared<const Environment>(closure.captured(), variables), unit,
                           closure.root()};
      variables.emplace_back(parameters[p].name,
                             eval(*lambda.parameters[p].default_value, defaults));
    }
    const Scope body{std::make_shared<const Environment>(closure.captured(), std::move(variables)),
                     unit, closure.root()};
    const FrameGuard frame(frames_, {&call_range, closure.name()});
    try {
      return eval(*lambda.body, body);
    } catch (EvaluationError& error) {
      if (error.notes().size() < limits_.max_trace) {
        error.add_note(call_range,
                       closure.name().empty()
                           ? std::string("in a lambda called from here")
                           : fmt::format("in fn '{}' called from here", closure.name()));
      }
      throw;
    }
  }

  // The index, in this program, of the unit whose names the closure's body sees.
  std::size_t unit_of(const Closure& closure, const SourceRange& call_range) const {
    const auto& units = program_.units();
    for (std::size_t i = 0; i < units.size(); ++i) {
      if (units[i].identity == closure.unit()) return i;
    }
    throw EvaluationError(call_range, fmt::format("{} belongs to a module that is no longer used",
                                                  closure.describe()));
  }

  Value call_builtin(const Builtin& builtin, std::vector<ArgumentValue> arguments,
                     const SourceRange& call_range, const SourceRange& callee_range);

  const Program& program_;
  const TopLevel& top_level_;
  EvaluationLimits limits_;
  CallMemo* memo_;  // null: no call is memoized
  std::vector<std::optional<Value>> fn_values_;
  std::size_t nesting_ = 0;
  std::size_t call_depth_ = 0;
  std::uint64_t steps_ = 0;  // expression evaluations so far (ResourceLimits::steps)
  Observations observations_;
  // The closures being called, outermost first: where each was called from, and its name
  // (empty: a lambda). The call ranges live in the AST or in a builtin's context, which outlive
  // the call.
  struct Frame {
    const SourceRange* call_range;
    std::string name;
  };
  std::vector<Frame> frames_;
  class FrameGuard {
   public:
    FrameGuard(std::vector<Frame>& frames, Frame frame) : frames_(frames) {
      frames_.push_back(std::move(frame));
    }
    ~FrameGuard() { frames_.pop_back(); }
    FrameGuard(const FrameGuard&) = delete;
    FrameGuard& operator=(const FrameGuard&) = delete;

   private:
    std::vector<Frame>& frames_;
  };

 public:
  void mark_read_inputs() {
    observations_.read_inputs = true;
    ++observations_.input_reads;
  }

  std::optional<Fingerprint> fingerprint(const Value& value) const {
    if (memo_ == nullptr) return std::nullopt;
    return memo_->fingerprint(value);
  }

  Value memoized(const Fingerprint& key, const std::function<Value()>& compute) {
    if (memo_ == nullptr) return compute();
    if (const Value* hit = memo_->find(key)) return *hit;
    Value value = compute();
    memo_->remember(key, value);
    return value;
  }

 private:
  // The memo key of a call of `builtin` with these bound arguments: nothing without a memo or
  // when an argument has no fingerprint.
  std::optional<Fingerprint> call_key(const Builtin& builtin,
                                      const std::vector<Arguments::Entry>& entries) const {
    if (memo_ == nullptr) return std::nullopt;
    Hasher hasher;
    hasher.add("builtin call").add(builtin.name).add(entries.size());
    for (const auto& entry : entries) {
      if (!entry.value) {
        hasher.add(0u);
        continue;
      }
      const auto f = memo_->fingerprint(*entry.value);
      if (!f) return std::nullopt;
      // Written or defaulted: a builtin can tell them apart (Arguments::given).
      hasher.add(entry.given ? 2u : 1u).add(*f);
    }
    return hasher.finish();
  }
};

namespace {

// The CallContext of one builtin call.
class BuiltinCall : public CallContext {
 public:
  BuiltinCall(Evaluator::Impl& evaluator, SourceRange call_range, const std::string& folder)
      : evaluator_(evaluator), call_range_(std::move(call_range)), folder_(folder) {}

  Value call(const Value& function, std::vector<Value> arguments) override {
    return evaluator_.call(function, std::move(arguments), call_range_);
  }
  std::optional<Fingerprint> fingerprint(const Value& value) const override {
    return evaluator_.fingerprint(value);
  }
  Value memoized(const Fingerprint& key, const std::function<Value()>& compute) override {
    return evaluator_.memoized(key, compute);
  }
  const std::string& script_folder() const override { return folder_; }
  const SourceRange& call_range() const override { return call_range_; }
  const ResourceLimits& limits() const override { return evaluator_.resource_limits(); }
  void add_input_stamp(std::string stamp) override { evaluator_.observe_stamp(std::move(stamp)); }
  void warn(std::string message) override {
    evaluator_.observe_warning(call_range_, std::move(message));
  }
  void remark(std::string message) override {
    evaluator_.observe_remark(call_range_, std::move(message));
  }

 private:
  Evaluator::Impl& evaluator_;
  SourceRange call_range_;
  const std::string& folder_;
};

std::string argument_type_error(const ParameterSpec& spec, const std::string& builtin,
                                const Value& value) {
  return fmt::format("argument '{}' of '{}' must be {}, not {}", spec.name, builtin,
                     spec.type.describe(), type_of(value).describe());
}

// Binds evaluated arguments to a builtin's parameters, checking each against its type.
std::vector<Arguments::Entry> builtin_entries(const Builtin& builtin,
                                              std::vector<ArgumentValue>& arguments,
                                              const SourceRange& call_range,
                                              const SourceRange& callee_range) {
  std::vector<SignatureParameter> parameters;
  for (const auto& spec : builtin.parameters) {
    parameters.push_back(
        {spec.name, spec.presence == Presence::required, spec.presence == Presence::rest});
  }
  const CallBinding binding =
      bind_call(builtin.name, parameters, call_arguments(arguments), callee_range);
  if (!binding.problems.empty())
    throw EvaluationError(binding.problems.front().range, binding.problems.front().message);
  std::vector<Arguments::Entry> entries;
  for (std::size_t p = 0; p < builtin.parameters.size(); ++p) {
    const ParameterSpec& spec = builtin.parameters[p];
    Arguments::Entry entry{&spec, std::nullopt, call_range, false};
    const auto& bound = binding.arguments[p];
    for (const std::size_t a : bound) {
      if (!spec.type.accepts(arguments[a].value)) {
        throw EvaluationError(arguments[a].value_range,
                              argument_type_error(spec, builtin.name, arguments[a].value));
      }
    }
    if (spec.presence == Presence::rest) {
      List values;
      for (const std::size_t a : bound) values.push_back(arguments[a].value);
      entry.value = Value::list(std::move(values));
      entry.given = !bound.empty();
      if (!bound.empty())
        entry.range =
            span(arguments[bound.front()].value_range, arguments[bound.back()].value_range);
    } else if (!bound.empty()) {
      entry.value = arguments[bound.front()].value;
      entry.range = arguments[bound.front()].value_range;
      entry.given = true;
    } else if (spec.presence == Presence::defaulted) {
      entry.value = spec.default_value;
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

SourceRange error_range(const BuiltinError& error, const Arguments& arguments,
                        const Builtin& builtin) {
  std::optional<std::string> parameter = error.parameter();
  if (const auto index = error.parameter_index(); index && *index < builtin.parameters.size()) {
    parameter = builtin.parameters[*index].name;
  }
  if (!parameter) return arguments.call_range();
  for (const auto& spec : builtin.parameters) {
    if (spec.name == *parameter) return arguments.range(*parameter);
  }
  return arguments.call_range();
}

}  // namespace

Value Evaluator::Impl::call_builtin(const Builtin& builtin, std::vector<ArgumentValue> arguments,
                                    const SourceRange& call_range,
                                    const SourceRange& callee_range) {
  std::vector<Arguments::Entry> entries;
  try {
    entries = builtin_entries(builtin, arguments, call_range, callee_range);
  } catch (const ValueError& error) {
    throw EvaluationError(call_range, error.what());
  }
  // Identical pure calls with identical arguments give the same value (lang/call_memo.h).
  const std::optional<Fingerprint> key = call_key(builtin, entries);
  if (key && builtin.purity == Purity::pure) {
    if (const Value* hit = memo_->find(*key)) return *hit;
  }
  const Arguments bound(builtin, std::move(entries), call_range);
  const std::size_t warnings = observations_.warnings.warning_count();
  const std::size_t reads = observations_.input_reads;
  const std::size_t stamps = observations_.stamps.size();
  if (builtin.purity == Purity::reads_inputs) mark_read_inputs();
  BuiltinCall context(*this, call_range, script_folder());
  Value result;
  try {
    result = builtin.function(context, bound);
  } catch (const EvaluationError&) {
    throw;
  } catch (const BuiltinError& error) {
    throw EvaluationError(error_range(error, bound, builtin), error.what());
  } catch (const std::exception& error) {
    throw EvaluationError(call_range, error.what());
  }
  if (!builtin.result.accepts(result)) {
    throw EvaluationError(
        call_range,
        fmt::format("internal error: builtin '{}' returned {}, but its signature says {}",
                    builtin.name, type_of(result).describe(), builtin.result.describe()));
  }
  charge(result, call_range);
  if (key && observations_.warnings.warning_count() == warnings) {
    if (builtin.purity == Purity::pure && observations_.input_reads == reads) {
      memo_->remember(*key, result);
    } else if (builtin.purity == Purity::reads_inputs && observations_.input_reads == reads + 1 &&
               observations_.stamps.size() > stamps) {
      // Known by what it read: the same file read twice gives one name.
      Hasher hasher;
      hasher.add(*key).add("inputs");
      for (std::size_t s = stamps; s < observations_.stamps.size(); ++s)
        hasher.add(observations_.stamps[s]);
      memo_->name(result, hasher.finish());
    }
  }
  return result;
}

Evaluator::Evaluator(const Program& program, const TopLevel& top_level, EvaluationLimits limits,
                     CallMemo* memo)
    : impl_(std::make_unique<Impl>(program, top_level, limits, memo)) {}

Evaluator::~Evaluator() = default;

Value Evaluator::evaluate(const ExprPtr& expr, std::size_t unit) {
  return impl_->evaluate(expr, unit);
}

Value Evaluator::call(const Value& function, std::vector<Value> arguments,
                      const SourceRange& call_site) {
  return impl_->call(function, std::move(arguments), call_site);
}

Observations Evaluator::take_observations() {
  return impl_->take();
}

}  // namespace fishbone::lang
