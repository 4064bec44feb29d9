#pragma once
// A linked program: the script and the modules it uses (transitively), their definitions, and how
// every name resolves. Linking reports the errors of the program's shape: missing modules,
// duplicate definitions (with a note at the first), name clashes between a script and its
// modules, params or effects in a module, a fn named like a builtin, -D overrides of unknown
// names. The checker (checker.h) then checks the expressions.
//
// Scoping: a unit (the script or a module) sees its own top-level bindings, params and fns, the
// top-level definitions of the modules it `use`s (not those they use in turn), and every builtin.
// Bindings are order-independent. Names resolve by role:
//   - a callee `f(...)` is a fn or builtin named f when there is one, else a binding named f
//     (holding a function); so `crest = trajectory(ribs, crest())` calls the builtin `crest`;
//   - a value `f` is a binding, param or fn named f when there is one, else a builtin.
// Lambda and fn parameters shadow all of these.

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "lang/ast.h"
#include "lang/builtins.h"
#include "lang/diagnostics.h"
#include "lang/modules.h"
#include "lang/parser.h"
#include "lang/references.h"

namespace fishbone::lang {

enum class DefinitionKind { binding, param, function };

// "binding", "param" or "fn".
const char* kind_name(DefinitionKind kind);

struct Definition {
  DefinitionKind kind = DefinitionKind::binding;
  std::string name;
  std::size_t unit = 0;
  StatementPtr statement;
  SourceRange name_range;
  // What is evaluated: a binding's or param's expression (a -D override replaces a param's
  // default), or a fn's LambdaExpr.
  ExprPtr value;
  bool overridden = false;
  // The definitions `value` refers to, resolved, each once, in order of first reference.
  std::vector<std::size_t> dependencies;
};

struct Unit {
  std::string name;      // "box.fish", "profiles.fish"
  std::string identity;  // the module identity (ModuleSource::identity); "" for the script
  std::string folder;
  bool is_module = false;
  std::vector<StatementPtr> statements;
  std::vector<std::size_t> uses;                             // used units, in `use` order
  std::map<std::string, std::size_t, std::less<>> own;       // name -> definition
  std::map<std::string, std::size_t, std::less<>> imported;  // name -> definition in a used module
};

struct Resolution {
  enum class Kind { none, definition, builtin, constant };
  Kind kind = Kind::none;
  std::size_t definition = 0;
  const Builtin* builtin = nullptr;
  const Constant* constant = nullptr;
};

// A `-D name=value`: the value expression replaces the param's default.
struct ParamOverride {
  std::string name;
  SourceRange name_range;
  ExprPtr value;
};

// The script to link: its statements (parsed), its name and folder, and the -D overrides.
struct ScriptInput {
  std::string name;
  std::string folder;
  std::vector<StatementPtr> statements;
  std::vector<ParamOverride> overrides;
};

class Program {
 public:
  const BuiltinTable& builtins() const { return *builtins_; }
  const std::vector<Unit>& units() const { return units_; }
  const Unit& script() const { return units_.front(); }
  const std::vector<Definition>& definitions() const { return definitions_; }
  const Definition& definition(std::size_t index) const { return definitions_[index]; }

  // The definition named `name` that `unit` sees (its own, or a used module's), if any.
  const Definition* visible(std::size_t unit, std::string_view name) const;
  std::optional<std::size_t> visible_index(std::size_t unit, std::string_view name) const;
  Resolution resolve(std::size_t unit, std::string_view name, NameRole role) const;
  // Every name `unit` sees (definitions and builtins), sorted: the candidates for suggestions.
  std::vector<std::string> visible_names(std::size_t unit) const;
  // The definitions the free names of `expr` resolve to in `unit`, each once.
  std::vector<std::size_t> dependencies_of(const Expr& expr, std::size_t unit) const;
  // "radius" for the script's definitions, "profiles:chamfer" for a module's.
  std::string label(std::size_t definition) const;

 private:
  friend class Linker;
  const BuiltinTable* builtins_ = nullptr;
  std::vector<Unit> units_;
  std::vector<Definition> definitions_;
};

// Links the script with its modules (found through `modules`, parsed with `limits`); every
// problem goes to `diagnostics`. The program is usable (for checking) even when there are errors.
Program link_program(const ScriptInput& script, const BuiltinTable& builtins,
                     ModuleProvider& modules, Diagnostics& diagnostics,
                     const ParseLimits& limits = {});

}  // namespace fishbone::lang
