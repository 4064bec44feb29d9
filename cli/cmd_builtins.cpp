// fishbone builtins [--markdown]: every builtin function and constant with its signature, as
// the checker sees them. docs/builtins.md is this command's --markdown output (a test keeps the
// two equal).
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <map>
#include <ostream>

#include "cli/app.h"
#include "cli/run_support.h"
#include "stdlib/stdlib.h"

namespace fishbone::cli {
namespace {

std::string parameter_text(const lang::ParameterSpec& parameter) {
  switch (parameter.presence) {
    case lang::Presence::required:
      return parameter.name;
    case lang::Presence::defaulted:
      return fmt::format("{} = {}", parameter.name, lang::to_display(*parameter.default_value));
    case lang::Presence::optional:
      return fmt::format("{} = (absent)", parameter.name);
    case lang::Presence::rest:
      return parameter.name + "...";
  }
  return parameter.name;
}

}  // namespace

std::string signature(const lang::Builtin& builtin) {
  std::string text = builtin.name + "(";
  for (std::size_t i = 0; i < builtin.parameters.size(); ++i)
    text += (i ? ", " : "") + parameter_text(builtin.parameters[i]);
  return text + ")";
}

namespace {

std::string markdown(const lang::BuiltinTable& table) {
  std::map<std::string, std::vector<std::string>> by_module;
  for (const auto& name : table.names()) by_module[table.module_of(name)].push_back(name);
  std::string text =
      "# Builtins\n\n"
      "Every builtin function and constant of fishbone, by module, as `fishbone builtins "
      "--markdown`\nprints them (this file is that output; a test keeps it current). Angles are "
      "in degrees.\nThe modules written in .fish (`use \"profiles\"`) are described in "
      "docs/language.md and\nstdlib/*.fish.\n";
  for (const auto& [module, names] : by_module) {
    text += fmt::format("\n## Module `{}`\n", module);
    for (const auto& name : names) {
      if (const auto* constant = table.find_constant(name)) {
        text += fmt::format("\n### `{}`\n\n{} = {}\n", name, constant->doc,
                            lang::to_display(constant->value));
        continue;
      }
      const lang::Builtin& builtin = *table.find_function(name);
      text += fmt::format("\n### `{}` -> {}\n\n", signature(builtin), builtin.result.describe());
      if (!builtin.doc.empty()) text += builtin.doc + ".\n\n";
      for (const auto& parameter : builtin.parameters)
        text += fmt::format("- `{}`: {}{}\n", parameter.name, parameter.type.describe(),
                            parameter.doc.empty() ? "" : "; " + parameter.doc);
    }
  }
  return text;
}

}  // namespace

Subcommand add_builtins_command(CLI::App& app) {
  auto as_markdown = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "builtins", "List every builtin function of the language with its signature");
  command->add_flag("--markdown", *as_markdown, "Print the reference page docs/builtins.md");
  Action action = [as_markdown](Console& console) -> int {
    const auto table = stdlib::make_builtins();
    if (*as_markdown) {
      console.out << markdown(*table);
      return exit_done;
    }
    for (const auto& name : table->names())
      if (const auto* builtin = table->find_function(name))
        console.out << fmt::format("{:<60} {}\n", signature(*builtin), builtin->result.describe());
    return exit_done;
  };
  return {command, action};
}

}  // namespace fishbone::cli
