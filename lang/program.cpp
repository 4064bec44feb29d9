#include "lang/program.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "lang/suggest.h"

namespace fishbone::lang {

const char* kind_name(DefinitionKind kind) {
  switch (kind) {
    case DefinitionKind::binding:
      return "binding";
    case DefinitionKind::param:
      return "param";
    case DefinitionKind::function:
      return "fn";
  }
  return "binding";
}

const Definition* Program::visible(std::size_t unit, std::string_view name) const {
  const auto index = visible_index(unit, name);
  return index ? &definitions_[*index] : nullptr;
}

std::optional<std::size_t> Program::visible_index(std::size_t unit, std::string_view name) const {
  const Unit& scope = units_[unit];
  if (const auto own = scope.own.find(name); own != scope.own.end()) return own->second;
  if (const auto imported = scope.imported.find(name); imported != scope.imported.end()) {
    return imported->second;
  }
  return std::nullopt;
}

Resolution Program::resolve(std::size_t unit, std::string_view name, NameRole role) const {
  const auto index = visible_index(unit, name);
  const Builtin* builtin = builtins_->find_function(name);
  const Constant* constant = builtins_->find_constant(name);
  const bool is_fn = index && definitions_[*index].kind == DefinitionKind::function;
  if (role == NameRole::call) {
    if (is_fn) return {Resolution::Kind::definition, *index, nullptr, nullptr};
    if (builtin) return {Resolution::Kind::builtin, 0, builtin, nullptr};
  }
  if (index) return {Resolution::Kind::definition, *index, nullptr, nullptr};
  if (constant) return {Resolution::Kind::constant, 0, nullptr, constant};
  if (builtin) return {Resolution::Kind::builtin, 0, builtin, nullptr};
  return {};
}

std::vector<std::string> Program::visible_names(std::size_t unit) const {
  std::vector<std::string> names = builtins_->names();
  for (const auto& [name, index] : units_[unit].own) names.push_back(name);
  for (const auto& [name, index] : units_[unit].imported) names.push_back(name);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::vector<std::size_t> Program::dependencies_of(const Expr& expr, std::size_t unit) const {
  std::vector<std::size_t> dependencies;
  for (const Reference& reference : free_references(expr)) {
    const Resolution resolution = resolve(unit, reference.name, reference.role);
    if (resolution.kind != Resolution::Kind::definition) continue;
    if (std::find(dependencies.begin(), dependencies.end(), resolution.definition) ==
        dependencies.end()) {
      dependencies.push_back(resolution.definition);
    }
  }
  return dependencies;
}

std::string Program::label(std::size_t definition) const {
  const Definition& d = definitions_[definition];
  if (d.unit == 0) return d.name;
  return fmt::format("{}:{}", module_stem(units_[d.unit].name), d.name);
}

// Builds a Program in steps: load the units, collect definitions, import, apply overrides,
// resolve dependencies.
class Linker {
 public:
  Linker(const BuiltinTable& builtins, ModuleProvider& modules, Diagnostics& diagnostics,
         const ParseLimits& limits)
      : modules_(modules), diagnostics_(diagnostics), limits_(limits) {
    program_.builtins_ = &builtins;
  }

  Program link(const ScriptInput& script) {
    Unit main;
    main.name = script.name;
    main.folder = script.folder;
    main.statements = script.statements;
    program_.units_.push_back(std::move(main));
    for (std::size_t unit = 0; unit < program_.units_.size(); ++unit) load_uses(unit);
    for (std::size_t unit = 0; unit < program_.units_.size(); ++unit) define(unit);
    for (std::size_t unit = 0; unit < program_.units_.size(); ++unit) import(unit);
    apply_overrides(script.overrides);
    for (auto& definition : program_.definitions_) {
      definition.dependencies = program_.dependencies_of(*definition.value, definition.unit);
    }
    return std::move(program_);
  }

 private:
  Unit& unit(std::size_t index) { return program_.units_[index]; }

  void load_uses(std::size_t index) {
    const std::vector<StatementPtr> statements = unit(index).statements;
    for (const StatementPtr& statement : statements) {
      const auto* use = std::get_if<UseStatement>(&statement->node);
      if (!use) continue;
      if (const auto used = load_module(index, *use)) {
        auto& uses = unit(index).uses;
        if (std::find(uses.begin(), uses.end(), *used) == uses.end()) uses.push_back(*used);
      }
    }
  }

  std::optional<std::size_t> load_module(std::size_t from, const UseStatement& use) {
    const std::string folder = unit(from).folder;
    const auto source = modules_.find(use.module, folder);
    if (!source) {
      const std::filesystem::path name(use.module);
      const bool leaves =
          name.is_absolute() ||
          std::any_of(name.begin(), name.end(), [](const auto& p) { return p == ".."; });
      diagnostics_.error(
          use.module_range,
          leaves ? fmt::format("cannot find module '{}' (modules are looked up "
                               "below the using file's folder: no absolute path, "
                               "no '..')",
                               use.module)
                 : fmt::format("cannot find module '{}'{}", use.module,
                               did_you_mean(module_stem(use.module), modules_.available(folder))));
      return std::nullopt;
    }
    for (std::size_t i = 1; i < program_.units_.size(); ++i) {
      if (program_.units_[i].identity == source->identity) {
        if (i == from) {
          diagnostics_.error(use.module_range, fmt::format("module '{}' uses itself", use.module));
          return std::nullopt;
        }
        return i;
      }
    }
    const Script parsed =
        parse_script(make_source(source->name, source->text), diagnostics_, limits_);
    Unit module;
    module.name = source->name;
    module.identity = source->identity;
    module.folder = source->folder;
    module.is_module = true;
    module.statements = parsed.statements;
    program_.units_.push_back(std::move(module));
    return program_.units_.size() - 1;
  }

  void define(std::size_t index) {
    for (const StatementPtr& statement : unit(index).statements) {
      if (unit(index).is_module && is_effect(*statement)) {
        diagnostics_.error(
            statement->range,
            fmt::format("a module cannot have '{}' statements; effects belong in the script",
                        statement_keyword(*statement)));
      }
      if (const auto* binding = std::get_if<BindingStatement>(&statement->node)) {
        if (binding->is_param && unit(index).is_module) {
          diagnostics_.error(
              binding->name.range,
              "a module cannot declare params; only the script's params can be set with -D");
        }
        add_definition(index, statement,
                       binding->is_param ? DefinitionKind::param : DefinitionKind::binding,
                       binding->name, binding->value);
      } else if (const auto* fn = std::get_if<FnStatement>(&statement->node)) {
        if (program_.builtins().find_function(fn->name.name) ||
            program_.builtins().find_constant(fn->name.name)) {
          diagnostics_.error(
              fn->name.range,
              fmt::format("'{}' is a builtin; a fn cannot redefine it", fn->name.name));
          continue;
        }
        add_definition(index, statement, DefinitionKind::function, fn->name, fn->function);
      }
    }
  }

  void add_definition(std::size_t index, const StatementPtr& statement, DefinitionKind kind,
                      const Identifier& name, const ExprPtr& value) {
    auto& own = unit(index).own;
    if (const auto first = own.find(name.name); first != own.end()) {
      diagnostics_.error(name.range, fmt::format("duplicate definition of '{}'", name.name));
      diagnostics_.note(program_.definitions_[first->second].name_range,
                        fmt::format("'{}' is first defined here", name.name));
      return;
    }
    own.emplace(name.name, program_.definitions_.size());
    program_.definitions_.push_back(
        Definition{kind, name.name, index, statement, name.range, value, false, {}});
  }

  void import(std::size_t index) {
    for (const std::size_t used : unit(index).uses) {
      for (const auto& [name, definition] : unit(used).own)
        import_name(index, used, name, definition);
    }
  }

  void import_name(std::size_t index, std::size_t used, const std::string& name,
                   std::size_t definition) {
    const std::string module = module_stem(unit(used).name);
    const SourceRange& there = program_.definitions_[definition].name_range;
    if (const auto own = unit(index).own.find(name); own != unit(index).own.end()) {
      diagnostics_.error(program_.definitions_[own->second].name_range,
                         fmt::format("'{}' is already defined by module '{}'", name, module));
      diagnostics_.note(there, fmt::format("'{}' is defined here", name));
      return;
    }
    auto& imported = unit(index).imported;
    if (const auto other = imported.find(name);
        other != imported.end() && other->second != definition) {
      const Definition& first = program_.definitions_[other->second];
      diagnostics_.error(there, fmt::format("'{}' is defined by both module '{}' and module '{}'",
                                            name, module_stem(unit(first.unit).name), module));
      diagnostics_.note(first.name_range, fmt::format("'{}' is also defined here", name));
      return;
    }
    imported.emplace(name, definition);
  }

  void apply_overrides(const std::vector<ParamOverride>& overrides) {
    std::vector<std::string> params;
    for (const auto& [name, index] : unit(0).own) {
      if (program_.definitions_[index].kind == DefinitionKind::param) params.push_back(name);
    }
    for (const ParamOverride& override : overrides) {
      const auto found = unit(0).own.find(override.name);
      if (found == unit(0).own.end()) {
        diagnostics_.error(override.name_range,
                           fmt::format("no param named '{}' in {}{}", override.name, unit(0).name,
                                       did_you_mean(override.name, params)));
        continue;
      }
      Definition& definition = program_.definitions_[found->second];
      if (definition.kind != DefinitionKind::param) {
        diagnostics_.error(override.name_range,
                           fmt::format("'{}' is a {}, not a param; only params can be set with -D",
                                       override.name, kind_name(definition.kind)));
        diagnostics_.note(definition.name_range,
                          fmt::format("'{}' is defined here", override.name));
        continue;
      }
      definition.value = override.value;
      definition.overridden = true;
    }
  }

  Program program_;
  ModuleProvider& modules_;
  Diagnostics& diagnostics_;
  ParseLimits limits_;
};

Program link_program(const ScriptInput& script, const BuiltinTable& builtins,
                     ModuleProvider& modules, Diagnostics& diagnostics, const ParseLimits& limits) {
  return Linker(builtins, modules, diagnostics, limits).link(script);
}

}  // namespace fishbone::lang
