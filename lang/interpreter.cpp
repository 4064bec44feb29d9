#include "lang/interpreter.h"

#include <algorithm>

#include <fmt/format.h>

#include "lang/evaluation_pass.h"

namespace fishbone::lang {
namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

// The name a statement defines, if it defines one.
std::optional<std::string> defined_name(const Statement& statement) {
  if (const auto* binding = std::get_if<BindingStatement>(&statement.node))
    return binding->name.name;
  if (const auto* fn = std::get_if<FnStatement>(&statement.node)) return fn->name.name;
  return std::nullopt;
}

std::vector<StatementPtr> with_statement(std::vector<StatementPtr> statements,
                                         const StatementPtr& statement) {
  if (const auto name = defined_name(*statement)) {
    for (auto& existing : statements) {
      if (defined_name(*existing) == name) {
        existing = statement;
        return statements;
      }
    }
  }
  if (const auto* use = std::get_if<UseStatement>(&statement->node)) {
    for (const auto& existing : statements) {
      const auto* other = std::get_if<UseStatement>(&existing->node);
      if (other && module_stem(other->module) == module_stem(use->module)) return statements;
    }
  }
  statements.push_back(statement);
  return statements;
}

std::vector<std::string> labels(const Program& program,
                                const std::vector<std::size_t>& definitions) {
  std::vector<std::string> names;
  for (const std::size_t d : definitions) names.push_back(program.label(d));
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

Interpreter::Interpreter(const BuiltinTable& builtins, ModuleProvider& modules,
                         InterpreterOptions options)
    : builtins_(builtins), modules_(modules), options_(options) {}

bool Interpreter::load(std::string name, std::string text, std::string folder,
                       Diagnostics& diagnostics) {
  Diagnostics parse;
  Script script = parse_script(make_source(name, std::move(text)), parse, options_.parse);
  name_ = std::move(name);
  folder_ = std::move(folder);
  statements_ = std::move(script.statements);
  syntax_errors_ = parse.has_errors();
  dirty_ = true;
  diagnostics.append(parse);
  return !syntax_errors_;
}

bool Interpreter::set_param(std::string_view assignment, Diagnostics& diagnostics) {
  const auto file = make_source("<command line>", std::string(assignment));
  const auto equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    diagnostics.error(range_of(file, 0, assignment.size()), "expected name=value");
    return false;
  }
  const std::string_view name = trim(assignment.substr(0, equals));
  const auto name_begin = static_cast<std::size_t>(name.data() - assignment.data());
  const ExprPtr value =
      parse_expression(file, diagnostics, equals + 1, std::nullopt, options_.parse);
  if (!value) return false;
  Override override{std::string(name), std::string(trim(assignment.substr(equals + 1))),
                    ParamOverride{std::string(name),
                                  range_of(file, name_begin, name_begin + name.size()), value}};
  const auto existing = std::find_if(overrides_.begin(), overrides_.end(),
                                     [&](const Override& o) { return o.name == override.name; });
  if (existing != overrides_.end()) {
    *existing = std::move(override);
  } else {
    overrides_.push_back(std::move(override));
  }
  dirty_ = true;
  return true;
}

ScriptInput Interpreter::input(std::vector<StatementPtr> statements) const {
  ScriptInput script{name_, folder_, std::move(statements), {}};
  for (const auto& override : overrides_) script.overrides.push_back(override.parsed);
  return script;
}

std::optional<Program> Interpreter::checked_program(std::vector<StatementPtr> statements,
                                                    Diagnostics& diagnostics,
                                                    bool warn_unused) const {
  Diagnostics found;
  Program program =
      link_program(input(std::move(statements)), builtins_, modules_, found, options_.parse);
  CheckOptions check = options_.check;
  check.warn_unused = check.warn_unused && warn_unused;
  check_program(program, found, check);
  diagnostics.append(found);
  if (found.has_errors()) return std::nullopt;
  return program;
}

void Interpreter::refresh() {
  if (!dirty_ || syntax_errors_) return;
  program_diagnostics_.clear();
  program_ = checked_program(statements_, program_diagnostics_, true);
  dirty_ = false;
  delivered_ = false;
}

bool Interpreter::ensure_program(Diagnostics& diagnostics) {
  if (syntax_errors_) return false;
  refresh();
  if (!delivered_) {
    diagnostics.append(program_diagnostics_);
    delivered_ = true;
  }
  return program_.has_value();
}

bool Interpreter::check(Diagnostics& diagnostics) {
  delivered_ = false;
  return ensure_program(diagnostics);
}

void Interpreter::evict_unused() {
  std::erase_if(cache_, [&](const auto& entry) { return entry.second.last_used != generation_; });
  memo_.evict_unused();
}

bool Interpreter::evaluate_all(Diagnostics& diagnostics) {
  if (!ensure_program(diagnostics)) return false;
  records_.clear();
  input_stamps_.clear();
  ++generation_;
  EvaluationPass pass(*program_, cache_,
                      {options_.evaluation, generation_, &volatile_runs_, &input_stamps_, &memo_},
                      records_, diagnostics);
  std::vector<std::size_t> roots;
  for (std::size_t d = 0; d < program_->definitions().size(); ++d) {
    const Definition& definition = program_->definition(d);
    if (definition.unit == 0 && definition.kind != DefinitionKind::function) roots.push_back(d);
  }
  const bool ok = pass.evaluate_definitions(roots);
  if (ok) evict_unused();  // a failed evaluation keeps what the last good state needs
  return ok;
}

Interpreter::Snapshot Interpreter::snapshot() const {
  Snapshot snapshot;
  snapshot.name = name_;
  snapshot.folder = folder_;
  snapshot.statements = statements_;
  snapshot.syntax_errors = syntax_errors_;
  snapshot.overrides = overrides_;
  return snapshot;
}

void Interpreter::restore(const Snapshot& snapshot) {
  name_ = snapshot.name;
  folder_ = snapshot.folder;
  statements_ = snapshot.statements;
  syntax_errors_ = snapshot.syntax_errors;
  overrides_ = snapshot.overrides;
  dirty_ = true;
}

bool Interpreter::run(EffectHost& host, Diagnostics& diagnostics) {
  if (!ensure_program(diagnostics)) return false;
  std::vector<const Statement*> effects;
  for (const auto& statement : statements_) {
    if (is_effect(*statement)) effects.push_back(statement.get());
  }
  return run_effects(*program_, effects, host, diagnostics, true);
}

namespace {

struct PreparedEffect {
  const Statement* statement = nullptr;
  std::vector<Value> values;
  std::string path;
};

std::vector<ExprPtr> values_of(const Statement& statement) {
  if (const auto* save = std::get_if<SaveStatement>(&statement.node)) return {save->value};
  if (const auto* render = std::get_if<RenderStatement>(&statement.node)) return {render->value};
  return std::get<ReportStatement>(statement.node).values;
}

ExprPtr path_of(const Statement& statement) {
  if (const auto* save = std::get_if<SaveStatement>(&statement.node)) return save->path;
  if (const auto* render = std::get_if<RenderStatement>(&statement.node)) return render->path;
  return nullptr;
}

// Evaluates what the effect needs; nothing when something failed (reported).
std::optional<PreparedEffect> prepare(const Statement& statement, EvaluationPass& pass,
                                      Diagnostics& diagnostics) {
  PreparedEffect effect{&statement, {}, {}};
  bool ok = true;
  for (const auto& expr : values_of(statement)) {
    auto value = pass.evaluate_expression(expr, 0);
    ok &= value.has_value();
    if (value) effect.values.push_back(std::move(*value));
  }
  if (const ExprPtr path = path_of(statement)) {
    const auto value = pass.evaluate_expression(path, 0);
    if (value && !value->is_string()) {
      diagnostics.error(path->range,
                        fmt::format("the path of '{}' must be a string, not {}",
                                    statement_keyword(statement), with_article(type_name(*value))));
    }
    ok &= value && value->is_string();
    if (ok) effect.path = value->as_string();
  }
  if (!ok) return std::nullopt;
  return effect;
}

void perform(const PreparedEffect& effect, EffectHost& host, const EffectContext& context) {
  const Statement& statement = *effect.statement;
  if (std::holds_alternative<SaveStatement>(statement.node)) {
    host.save(effect.values.front(), effect.path, context);
  } else if (std::holds_alternative<RenderStatement>(statement.node)) {
    host.render(effect.values.front(), effect.path, context);
  } else {
    const auto& exprs = std::get<ReportStatement>(statement.node).values;
    std::vector<ReportItem> items;
    for (std::size_t i = 0; i < exprs.size(); ++i)
      items.push_back({one_line(exprs[i]->range.text()), effect.values[i]});
    host.report(items, context);
  }
}

}  // namespace

bool Interpreter::run_effects(const Program& program, const std::vector<const Statement*>& effects,
                              EffectHost& host, Diagnostics& diagnostics, bool evict) {
  records_.clear();
  input_stamps_.clear();
  ++generation_;
  EvaluationPass pass(program, cache_,
                      {options_.evaluation, generation_, &volatile_runs_, &input_stamps_, &memo_},
                      records_, diagnostics);
  std::vector<PreparedEffect> prepared;
  bool ok = true;
  for (const Statement* statement : effects) {
    auto effect = prepare(*statement, pass, diagnostics);
    ok &= effect.has_value();
    if (effect) prepared.push_back(std::move(*effect));
  }
  if (!ok) return false;  // all or nothing: no effect runs (and the cache keeps the last state)
  if (evict) evict_unused();
  for (const auto& effect : prepared) {
    try {
      perform(effect, host, EffectContext{folder_, effect.statement->range});
    } catch (const std::exception& error) {
      diagnostics.error(effect.statement->range, error.what());
      host.rollback();
      return false;
    }
  }
  host.commit();
  return true;
}

std::optional<Value> Interpreter::evaluate(std::string_view expression, Diagnostics& diagnostics) {
  if (syntax_errors_) return std::nullopt;
  const auto file = make_source("<input>", std::string(expression));
  const ExprPtr expr = parse_expression(file, diagnostics, 0, std::nullopt, options_.parse);
  if (!expr) return std::nullopt;
  // Checked as a report statement of the script, so names resolve in its scope.
  auto query = std::make_shared<const Statement>(Statement{ReportStatement{{expr}}, expr->range});
  std::vector<StatementPtr> statements = statements_;
  statements.push_back(query);
  const auto program = checked_program(std::move(statements), diagnostics, false);
  if (!program) return std::nullopt;
  records_.clear();
  input_stamps_.clear();
  ++generation_;
  EvaluationPass pass(*program, cache_,
                      {options_.evaluation, generation_, &volatile_runs_, &input_stamps_, &memo_},
                      records_, diagnostics);
  return pass.evaluate_expression(expr, 0);
}

bool Interpreter::execute(std::string_view statement_text, EffectHost& host,
                          Diagnostics& diagnostics) {
  if (syntax_errors_) {
    diagnostics.error({}, "the script has syntax errors; fix them and load it again");
    return false;
  }
  Diagnostics syntax;
  const Script parsed =
      parse_script(make_source("<input>", std::string(statement_text)), syntax, options_.parse);
  diagnostics.append(syntax);
  if (syntax.has_errors()) return false;
  for (const StatementPtr& statement : parsed.statements) {
    if (is_effect(*statement)) {
      std::vector<StatementPtr> statements = statements_;
      statements.push_back(statement);
      const auto program = checked_program(std::move(statements), diagnostics, false);
      if (!program || !run_effects(*program, {statement.get()}, host, diagnostics)) return false;
      continue;
    }
    std::vector<StatementPtr> candidate = with_statement(statements_, statement);
    if (!checked_program(candidate, diagnostics, false)) return false;
    statements_ = std::move(candidate);
    if (const auto* binding = std::get_if<BindingStatement>(&statement->node)) {
      std::erase_if(overrides_, [&](const Override& o) { return o.name == binding->name.name; });
    }
    dirty_ = true;
  }
  return true;
}

std::vector<std::string> Interpreter::dependencies(std::string_view name) {
  refresh();
  if (!program_) return {};
  const auto index = program_->visible_index(0, name);
  if (!index) return {};
  return labels(*program_, program_->definition(*index).dependencies);
}

std::vector<std::string> Interpreter::dependents(std::string_view name) {
  refresh();
  if (!program_) return {};
  const auto index = program_->visible_index(0, name);
  if (!index) return {};
  std::vector<std::size_t> readers;
  for (std::size_t d = 0; d < program_->definitions().size(); ++d) {
    const auto& dependencies = program_->definition(d).dependencies;
    if (d != *index &&
        std::find(dependencies.begin(), dependencies.end(), *index) != dependencies.end()) {
      readers.push_back(d);
    }
  }
  return labels(*program_, readers);
}

std::vector<std::string> Interpreter::names() {
  refresh();
  if (program_) return program_->visible_names(0);
  std::vector<std::string> names = builtins_.names();
  for (const auto& statement : statements_) {
    if (const auto name = defined_name(*statement)) names.push_back(*name);
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::vector<ParamInfo> Interpreter::params() const {
  std::vector<ParamInfo> params;
  for (const auto& statement : statements_) {
    const auto* binding = std::get_if<BindingStatement>(&statement->node);
    if (!binding || !binding->is_param) continue;
    ParamInfo info{binding->name.name, std::string(binding->value->range.text()), false};
    for (const auto& override : overrides_) {
      if (override.name == info.name) info = {info.name, override.text, true};
    }
    params.push_back(std::move(info));
  }
  return params;
}

std::string Interpreter::script_text() const {
  std::string text;
  for (const auto& statement : statements_) {
    const auto* binding = std::get_if<BindingStatement>(&statement->node);
    const auto override =
        std::find_if(overrides_.begin(), overrides_.end(), [&](const Override& o) {
          return binding && binding->is_param && o.name == binding->name.name;
        });
    if (override != overrides_.end()) {
      text += fmt::format("param {} = {}\n", binding->name.name, override->text);
    } else {
      text += fmt::format("{}\n", statement->range.text());
    }
  }
  return text;
}

}  // namespace fishbone::lang
