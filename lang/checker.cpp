#include "lang/checker.h"

#include <algorithm>
#include <deque>
#include <set>

#include <fmt/format.h>

#include "lang/call_binding.h"
#include "lang/suggest.h"

namespace fishbone::lang {
namespace {

using Components = std::vector<std::vector<std::size_t>>;

// Strongly connected components of the definition graph (edges: dependencies), by Tarjan's
// algorithm with an explicit stack, so a long chain of bindings cannot overflow the C++ stack.
Components strongly_connected_components(const Program& program) {
  const std::size_t n = program.definitions().size();
  constexpr std::size_t unvisited = static_cast<std::size_t>(-1);
  std::vector<std::size_t> index(n, unvisited), low(n, 0);
  std::vector<bool> on_stack(n, false);
  std::vector<std::size_t> stack;
  Components components;
  std::size_t counter = 0;
  for (std::size_t root = 0; root < n; ++root) {
    if (index[root] != unvisited) continue;
    std::vector<std::pair<std::size_t, std::size_t>> frames{{root, 0}};  // (node, next edge)
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!frames.empty()) {
      auto& [node, edge] = frames.back();
      const auto& edges = program.definition(node).dependencies;
      if (edge < edges.size()) {
        const std::size_t next = edges[edge++];
        if (index[next] == unvisited) {
          index[next] = low[next] = counter++;
          stack.push_back(next);
          on_stack[next] = true;
          frames.push_back({next, 0});
        } else if (on_stack[next]) {
          low[node] = std::min(low[node], index[next]);
        }
        continue;
      }
      const std::size_t finished = node;
      frames.pop_back();
      if (!frames.empty())
        low[frames.back().first] = std::min(low[frames.back().first], low[finished]);
      if (low[finished] != index[finished]) continue;
      std::vector<std::size_t> component;
      std::size_t member = 0;
      do {
        member = stack.back();
        stack.pop_back();
        on_stack[member] = false;
        component.push_back(member);
      } while (member != finished);
      std::sort(component.begin(), component.end());
      components.push_back(std::move(component));
    }
  }
  return components;
}

// The shortest cycle through `start` inside `members`, as definition indices, start first.
std::vector<std::size_t> cycle_through(const Program& program, std::size_t start,
                                       const std::vector<std::size_t>& members) {
  std::map<std::size_t, std::size_t> parent;
  std::deque<std::size_t> queue{start};
  parent[start] = start;
  while (!queue.empty()) {
    const std::size_t node = queue.front();
    queue.pop_front();
    for (const std::size_t next : program.definition(node).dependencies) {
      if (!std::binary_search(members.begin(), members.end(), next)) continue;
      if (next == start) {
        std::vector<std::size_t> path{node};
        while (path.back() != start) path.push_back(parent[path.back()]);
        std::reverse(path.begin(), path.end());
        return path;
      }
      if (parent.emplace(next, node).second) queue.push_back(next);
    }
  }
  return {start};
}

// Inferred types of every binding and param (nothing where unknown), in dependency order.
class TypeTable {
 public:
  TypeTable(const Program& program, const std::vector<bool>& cyclic)
      : program_(program), types_(program.definitions().size()) {
    std::vector<bool> done(types_.size(), false);
    for (std::size_t root = 0; root < types_.size(); ++root) fill(root, cyclic, done);
  }

  std::optional<Type> infer(const Expr& expr, std::size_t unit,
                            const std::vector<std::string>& locals) const {
    return std::visit([&](const auto& node) { return visit(node, unit, locals); }, expr.node);
  }

 private:
  // Post-order over binding dependencies with an explicit stack.
  void fill(std::size_t root, const std::vector<bool>& cyclic, std::vector<bool>& done) {
    std::vector<std::pair<std::size_t, std::size_t>> frames{{root, 0}};
    while (!frames.empty()) {
      auto& [node, edge] = frames.back();
      if (done[node] || cyclic[node] ||
          program_.definition(node).kind == DefinitionKind::function) {
        done[node] = true;
        frames.pop_back();
        continue;
      }
      const auto& edges = program_.definition(node).dependencies;
      if (edge < edges.size()) {
        const std::size_t next = edges[edge++];
        if (!done[next]) frames.push_back({next, 0});
        continue;
      }
      const Definition& definition = program_.definition(node);
      types_[node] = infer(*definition.value, definition.unit, {});
      done[node] = true;
      frames.pop_back();
    }
  }

  using Locals = std::vector<std::string>;
  static bool is_local(const Locals& locals, const std::string& name) {
    return std::find(locals.begin(), locals.end(), name) != locals.end();
  }

  std::optional<Type> visit(const NumberLiteral&, std::size_t, const Locals&) const {
    return Type::number();
  }
  std::optional<Type> visit(const StringLiteral&, std::size_t, const Locals&) const {
    return Type::string();
  }
  std::optional<Type> visit(const BoolLiteral&, std::size_t, const Locals&) const {
    return Type::boolean();
  }
  std::optional<Type> visit(const VectorExpr& v, std::size_t, const Locals&) const {
    return Type::vector(v.components.size());
  }
  std::optional<Type> visit(const ListExpr&, std::size_t, const Locals&) const {
    return Type::list();
  }
  std::optional<Type> visit(const RecordExpr&, std::size_t, const Locals&) const {
    return Type::record();
  }
  std::optional<Type> visit(const LambdaExpr&, std::size_t, const Locals&) const {
    return Type::function();
  }
  std::optional<Type> visit(const LetExpr& let, std::size_t unit, const Locals& locals) const {
    Locals inner = locals;
    for (const auto& binding : let.bindings) inner.push_back(binding.name.name);
    return infer(*let.body, unit, inner);
  }
  std::optional<Type> visit(const IndexExpr&, std::size_t, const Locals&) const {
    return std::nullopt;
  }
  std::optional<Type> visit(const FieldExpr&, std::size_t, const Locals&) const {
    return std::nullopt;
  }

  std::optional<Type> visit(const NameRef& name, std::size_t unit, const Locals& locals) const {
    if (is_local(locals, name.name)) return std::nullopt;
    const Resolution resolution = program_.resolve(unit, name.name, NameRole::value);
    switch (resolution.kind) {
      case Resolution::Kind::definition:
        if (program_.definition(resolution.definition).kind == DefinitionKind::function)
          return Type::function();
        return types_[resolution.definition];
      case Resolution::Kind::builtin:
        return Type::function();
      case Resolution::Kind::constant:
        return type_of(resolution.constant->value);
      case Resolution::Kind::none:
        return std::nullopt;
    }
    return std::nullopt;
  }

  std::optional<Type> visit(const CallExpr& call, std::size_t unit, const Locals& locals) const {
    const auto* callee = std::get_if<NameRef>(&call.callee->node);
    if (!callee || is_local(locals, callee->name)) return std::nullopt;
    const Resolution resolution = program_.resolve(unit, callee->name, NameRole::call);
    if (resolution.kind != Resolution::Kind::builtin || resolution.builtin->result.is_any())
      return std::nullopt;
    return resolution.builtin->result;
  }

  std::optional<Type> visit(const UnaryExpr& unary, std::size_t unit, const Locals& locals) const {
    if (unary.op == UnaryOp::logical_not) return Type::boolean();
    return infer(*unary.operand, unit, locals);
  }

  std::optional<Type> visit(const IfExpr& conditional, std::size_t unit,
                            const Locals& locals) const {
    const auto a = infer(*conditional.then_branch, unit, locals);
    const auto b = infer(*conditional.else_branch, unit, locals);
    if (a && b && a->describe() == b->describe()) return a;
    return std::nullopt;
  }

  std::optional<Type> visit(const BinaryExpr& binary, std::size_t unit,
                            const Locals& locals) const {
    switch (binary.op) {
      case BinaryOp::add:
      case BinaryOp::subtract:
      case BinaryOp::multiply:
      case BinaryOp::divide:
      case BinaryOp::remainder:
        break;
      default:
        return Type::boolean();
    }
    const auto left = infer(*binary.left, unit, locals);
    const auto right = infer(*binary.right, unit, locals);
    if (!left || !right) return std::nullopt;
    const Type number = Type::number();
    if (left->describe() == number.describe() && right->describe() == number.describe())
      return number;
    return std::nullopt;
  }

  const Program& program_;
  std::vector<std::optional<Type>> types_;
};

class ExpressionChecker {
 public:
  ExpressionChecker(const Program& program, const TypeTable& types, Diagnostics& diagnostics,
                    std::size_t unit)
      : program_(program), types_(types), diagnostics_(diagnostics), unit_(unit) {}

  void check(const Expr& expr) { walk(expr); }

  std::optional<Type> infer(const Expr& expr) const { return types_.infer(expr, unit_, locals_); }

 private:
  void walk(const Expr& expr) {
    std::visit([&](const auto& node) { visit(node, expr); }, expr.node);
  }

  bool is_local(const std::string& name) const {
    return std::find(locals_.begin(), locals_.end(), name) != locals_.end();
  }

  void undefined(const std::string& name, const SourceRange& range) {
    std::vector<std::string> candidates = program_.visible_names(unit_);
    candidates.insert(candidates.end(), locals_.begin(), locals_.end());
    diagnostics_.error(range,
                       fmt::format("undefined name '{}'{}", name, did_you_mean(name, candidates)));
  }

  void visit(const NumberLiteral&, const Expr&) {}
  void visit(const StringLiteral&, const Expr&) {}
  void visit(const BoolLiteral&, const Expr&) {}
  void visit(const NameRef& name, const Expr& expr) {
    if (is_local(name.name)) return;
    if (program_.resolve(unit_, name.name, NameRole::value).kind == Resolution::Kind::none) {
      undefined(name.name, expr.range);
    }
  }
  void visit(const VectorExpr& vector, const Expr&) {
    for (const auto& component : vector.components) walk(*component);
  }
  void visit(const ListExpr& list, const Expr&) {
    for (const auto& element : list.elements) walk(*element);
  }
  void visit(const RecordExpr& record, const Expr&) {
    for (const auto& field : record.fields) walk(*field.value);
  }
  void visit(const UnaryExpr& unary, const Expr&) { walk(*unary.operand); }
  void visit(const BinaryExpr& binary, const Expr&) {
    walk(*binary.left);
    walk(*binary.right);
  }
  void visit(const IfExpr& conditional, const Expr&) {
    walk(*conditional.condition);
    walk(*conditional.then_branch);
    walk(*conditional.else_branch);
  }
  void visit(const IndexExpr& index, const Expr&) {
    walk(*index.target);
    walk(*index.index);
  }
  void visit(const FieldExpr& field, const Expr&) { walk(*field.target); }

  void visit(const LambdaExpr& lambda, const Expr&) {
    check_parameters(lambda);
    const std::size_t outer = locals_.size();
    for (const auto& parameter : lambda.parameters) {
      if (parameter.default_value) walk(*parameter.default_value);
      locals_.push_back(parameter.name.name);
    }
    walk(*lambda.body);
    locals_.resize(outer);
  }

  void visit(const LetExpr& let, const Expr&) {
    const std::size_t outer = locals_.size();
    std::set<std::string> seen;
    for (const auto& binding : let.bindings) {
      if (!seen.insert(binding.name.name).second) {
        diagnostics_.error(binding.name.range,
                           fmt::format("'{}' is bound twice in this let", binding.name.name));
      }
      walk(*binding.value);
      locals_.push_back(binding.name.name);
    }
    walk(*let.body);
    locals_.resize(outer);
  }

  void check_parameters(const LambdaExpr& lambda) {
    std::set<std::string> seen;
    bool defaulted = false;
    for (const auto& parameter : lambda.parameters) {
      if (!seen.insert(parameter.name.name).second) {
        diagnostics_.error(parameter.name.range,
                           fmt::format("parameter '{}' appears twice", parameter.name.name));
      }
      if (defaulted && !parameter.default_value) {
        diagnostics_.error(
            parameter.name.range,
            fmt::format("parameter '{}' needs a default value: it follows a parameter with one",
                        parameter.name.name));
      }
      defaulted |= parameter.default_value != nullptr;
    }
  }

  void visit(const CallExpr& call, const Expr&) {
    check_callee(call);
    for (const auto& argument : call.arguments) walk(*argument.value);
  }

  void check_callee(const CallExpr& call) {
    const auto* name = std::get_if<NameRef>(&call.callee->node);
    if (!name) {
      walk(*call.callee);
      not_callable(*call.callee, "cannot call");
      return;
    }
    if (is_local(name->name)) return;
    const Resolution resolution = program_.resolve(unit_, name->name, NameRole::call);
    switch (resolution.kind) {
      case Resolution::Kind::none:
        undefined(name->name, call.callee->range);
        return;
      case Resolution::Kind::builtin:
        check_builtin_call(call, name->name, *resolution.builtin);
        return;
      case Resolution::Kind::constant:
        diagnostics_.error(call.callee->range,
                           fmt::format("'{}' is not a function: it is {}", name->name,
                                       with_article(type_name(resolution.constant->value))));
        return;
      case Resolution::Kind::definition:
        break;
    }
    const Definition& definition = program_.definition(resolution.definition);
    if (const auto* lambda = std::get_if<LambdaExpr>(&definition.value->node)) {
      check_lambda_call(call, name->name, *lambda);
    } else {
      not_callable(*call.callee, fmt::format("'{}' is not a function: it is", name->name));
    }
  }

  void not_callable(const Expr& callee, const std::string& prefix) {
    const auto type = infer(callee);
    if (type && !type->overlaps(Type::function())) {
      diagnostics_.error(callee.range, fmt::format("{} {}", prefix, type->describe()));
    }
  }

  static std::vector<CallArgument> call_arguments(const CallExpr& call) {
    std::vector<CallArgument> arguments;
    for (const auto& argument : call.arguments) {
      CallArgument slot;
      if (argument.name) {
        slot.name = argument.name->name;
        slot.name_range = argument.name->range;
      }
      slot.value_range = argument.value->range;
      arguments.push_back(std::move(slot));
    }
    return arguments;
  }

  CallBinding bind(const CallExpr& call, const std::string& callee,
                   const std::vector<SignatureParameter>& parameters) {
    CallBinding binding = bind_call(callee, parameters, call_arguments(call), call.callee->range);
    for (const auto& problem : binding.problems) diagnostics_.error(problem.range, problem.message);
    return binding;
  }

  void check_lambda_call(const CallExpr& call, const std::string& callee,
                         const LambdaExpr& lambda) {
    std::vector<SignatureParameter> parameters;
    for (const auto& parameter : lambda.parameters) {
      parameters.push_back({parameter.name.name, parameter.default_value == nullptr, false});
    }
    bind(call, callee, parameters);
  }

  void check_builtin_call(const CallExpr& call, const std::string& callee, const Builtin& builtin) {
    std::vector<SignatureParameter> parameters;
    for (const auto& spec : builtin.parameters) {
      parameters.push_back(
          {spec.name, spec.presence == Presence::required, spec.presence == Presence::rest});
    }
    const CallBinding binding = bind(call, callee, parameters);
    for (std::size_t p = 0; p < parameters.size(); ++p) {
      for (const std::size_t a : binding.arguments[p]) {
        check_argument_type(*call.arguments[a].value, builtin.parameters[p], callee);
      }
    }
  }

  void check_argument_type(const Expr& argument, const ParameterSpec& spec,
                           const std::string& callee) {
    const auto type = infer(argument);
    if (!type || spec.type.overlaps(*type)) return;
    diagnostics_.error(argument.range,
                       fmt::format("argument '{}' of '{}' must be {}, not {}", spec.name, callee,
                                   spec.type.describe(), type->describe()));
  }

  const Program& program_;
  const TypeTable& types_;
  Diagnostics& diagnostics_;
  std::size_t unit_;
  std::vector<std::string> locals_;
};

class Checker {
 public:
  Checker(const Program& program, Diagnostics& diagnostics, const CheckOptions& options)
      : program_(program),
        diagnostics_(diagnostics),
        options_(options),
        cyclic_(program.definitions().size(), false) {}

  void check() {
    check_cycles();
    const TypeTable types(program_, cyclic_);
    for (std::size_t unit = 0; unit < program_.units().size(); ++unit) {
      for (const StatementPtr& statement : program_.units()[unit].statements) {
        check_statement(*statement, ExpressionChecker(program_, types, diagnostics_, unit));
      }
    }
    if (options_.warn_unused && !diagnostics_.has_errors()) warn_unused();
  }

 private:
  void check_cycles() {
    for (const auto& component : strongly_connected_components(program_)) {
      const std::size_t first = component.front();
      const auto& edges = program_.definition(first).dependencies;
      const bool self_loop = std::find(edges.begin(), edges.end(), first) != edges.end();
      if (component.size() == 1 && !self_loop) continue;
      const auto start = std::find_if(component.begin(), component.end(), [&](std::size_t d) {
        return program_.definition(d).kind != DefinitionKind::function;
      });
      if (start == component.end()) continue;  // mutually recursive fns are fine
      for (const std::size_t member : component) cyclic_[member] = true;
      std::string path;
      for (const std::size_t d : cycle_through(program_, *start, component))
        path += program_.label(d) + " -> ";
      path += program_.label(*start);
      diagnostics_.error(program_.definition(*start).name_range,
                         fmt::format("cycle among bindings: {}", path));
    }
  }

  void check_statement(const Statement& statement, ExpressionChecker expressions) {
    if (const auto* binding = std::get_if<BindingStatement>(&statement.node)) {
      expressions.check(*binding->value);
      if (const Definition* definition = definition_of(statement, binding->name.name)) {
        if (definition->overridden) expressions.check(*definition->value);
      }
    } else if (const auto* fn = std::get_if<FnStatement>(&statement.node)) {
      expressions.check(*fn->function);
    } else if (const auto* save = std::get_if<SaveStatement>(&statement.node)) {
      check_output(expressions, *save->value, *save->path, "save");
    } else if (const auto* render = std::get_if<RenderStatement>(&statement.node)) {
      check_output(expressions, *render->value, *render->path, "render");
    } else if (const auto* report = std::get_if<ReportStatement>(&statement.node)) {
      for (const auto& value : report->values) expressions.check(*value);
    }
  }

  // The definition made by `statement` (none for a duplicate, which defines nothing).
  const Definition* definition_of(const Statement& statement, const std::string& name) const {
    for (const auto& unit : program_.units()) {
      const auto found = unit.own.find(name);
      if (found == unit.own.end()) continue;
      const Definition& definition = program_.definition(found->second);
      if (definition.statement.get() == &statement) return &definition;
    }
    return nullptr;
  }

  void check_output(ExpressionChecker& expressions, const Expr& value, const Expr& path,
                    const char* keyword) {
    expressions.check(value);
    expressions.check(path);
    const auto type = expressions.infer(path);
    if (type && !type->overlaps(Type::string())) {
      diagnostics_.error(path.range, fmt::format("the path of '{}' must be a string, not {}",
                                                 keyword, type->describe()));
    }
  }

  void warn_unused() {
    std::set<std::size_t> used;
    for (std::size_t d = 0; d < program_.definitions().size(); ++d) {
      for (const std::size_t dependency : program_.definition(d).dependencies) {
        if (dependency != d) used.insert(dependency);
      }
    }
    for (std::size_t unit = 0; unit < program_.units().size(); ++unit) {
      for (const StatementPtr& statement : program_.units()[unit].statements) {
        for (const Expr* expr : effect_expressions(*statement)) {
          for (const std::size_t d : program_.dependencies_of(*expr, unit)) used.insert(d);
        }
      }
    }
    for (std::size_t d = 0; d < program_.definitions().size(); ++d) {
      const Definition& definition = program_.definition(d);
      if (definition.unit == 0 && used.count(d) == 0) {
        diagnostics_.warning(definition.name_range,
                             fmt::format("'{}' is never used", definition.name));
      }
    }
  }

  static std::vector<const Expr*> effect_expressions(const Statement& statement) {
    if (const auto* save = std::get_if<SaveStatement>(&statement.node))
      return {save->value.get(), save->path.get()};
    if (const auto* render = std::get_if<RenderStatement>(&statement.node)) {
      return {render->value.get(), render->path.get()};
    }
    std::vector<const Expr*> exprs;
    if (const auto* report = std::get_if<ReportStatement>(&statement.node)) {
      for (const auto& value : report->values) exprs.push_back(value.get());
    }
    return exprs;
  }

  const Program& program_;
  Diagnostics& diagnostics_;
  CheckOptions options_;
  std::vector<bool> cyclic_;
};

}  // namespace

void check_program(const Program& program, Diagnostics& diagnostics, const CheckOptions& options) {
  Checker(program, diagnostics, options).check();
}

}  // namespace fishbone::lang
