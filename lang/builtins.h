#pragma once
// Builtins: typed C++ functions that scripts call by name. They are registered by module in
// tables (a BuiltinModule per library: "core" from lang, the geometry modules from stdlib) that
// the checker reads for signatures and the evaluator calls. This is the only way geometry reaches
// the language.
//
// A builtin must be a pure function of its arguments (results are cached by the interpreter),
// unless it says it reads inputs (Purity::reads_inputs, e.g. `load`): see CallContext.
//
//   BuiltinModule geometry("geometry");
//   geometry.add({"blend_box",
//                 {default_param("size", Type::vector(3), Value::vector({4, 2, 2})),
//                  default_param("blend", Type::number(), 0.3),
//                  default_param("faces", Type::number(), 20000),
//                  default_param("sampling", Type::string(), "random"),
//                  default_param("seed", Type::number(), 7)},
//                 Type::object("mesh"),
//                 [](CallContext& context, const Arguments& args) -> Value {
//                   const double blend = args.number("blend");
//                   if (blend <= 0) args.fail("blend", "the blend radius must be positive");
//                   ...
//                 }});

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/errors.h"
#include "lang/fingerprint.h"
#include "lang/limits.h"
#include "lang/source.h"
#include "lang/types.h"
#include "lang/value.h"

namespace fishbone::lang {

// How a parameter may be left out of a call.
enum class Presence {
  required,   // must be given
  defaulted,  // takes `default_value` when not given
  optional,   // absent when not given (Arguments::has is false): for mutually exclusive options
  rest,       // collects the remaining positional arguments into a list (last parameter only)
};

struct ParameterSpec {
  std::string name;
  Type type = Type::any();  // for `rest`: the type of each element
  Presence presence = Presence::required;
  std::optional<Value> default_value;
  std::string doc;
};

ParameterSpec required_param(std::string name, Type type, std::string doc = {});
ParameterSpec default_param(std::string name, Type type, Value default_value, std::string doc = {});
ParameterSpec optional_param(std::string name, Type type, std::string doc = {});
ParameterSpec rest_param(std::string name, Type element_type, std::string doc = {});

class CallContext;
class Arguments;
using BuiltinFunction = std::function<Value(CallContext&, const Arguments&)>;

enum class Purity {
  pure,          // the result depends on the arguments only
  reads_inputs,  // the result also depends on something outside (a file): see add_input_stamp
};

struct Builtin {
  Builtin(std::string name_, std::vector<ParameterSpec> parameters_, Type result_,
          BuiltinFunction function_, std::string doc_ = {}, Purity purity_ = Purity::pure)
      : name(std::move(name_)),
        parameters(std::move(parameters_)),
        result(std::move(result_)),
        function(std::move(function_)),
        doc(std::move(doc_)),
        purity(purity_) {}

  std::string name;
  std::vector<ParameterSpec> parameters;
  Type result = Type::any();
  BuiltinFunction function;
  std::string doc;
  Purity purity = Purity::pure;
};

// A named value provided by a module (`pi`).
struct Constant {
  Constant(std::string name_, Value value_, std::string doc_ = {})
      : name(std::move(name_)), value(std::move(value_)), doc(std::move(doc_)) {}

  std::string name;
  Value value;
  std::string doc;
};

// The arguments of one builtin call, bound to its parameters and checked against their types
// (a builtin never sees a value its signature rejects). Getters take a parameter name.
class Arguments {
 public:
  struct Entry {
    const ParameterSpec* spec = nullptr;
    std::optional<Value> value;  // empty for an absent optional parameter
    SourceRange range;           // the argument as written; the call's range when not written
    bool given = false;          // written in the call (false for defaults)
  };

  Arguments(const Builtin& builtin, std::vector<Entry> entries, SourceRange call_range);

  const Builtin& builtin() const { return *builtin_; }
  // Whether the parameter has a value (written or defaulted).
  bool has(std::string_view name) const;
  // Whether the argument was written in the call.
  bool given(std::string_view name) const;
  // Throw BuiltinError (at the call) when the parameter has no value.
  const Value& get(std::string_view name) const;
  double number(std::string_view name) const;
  // A number that must be a whole number (an error at the argument otherwise).
  std::int64_t integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& string(std::string_view name) const;
  const Vector& vector(std::string_view name) const;
  const List& list(std::string_view name) const;  // also the values of a rest parameter
  const Record& record(std::string_view name) const;
  // A function value: call it with CallContext::call.
  const Value& function(std::string_view name) const { return get(name); }
  // The object as T; an error at the argument when it is not one.
  template <typename T>
  std::shared_ptr<const T> object(std::string_view name) const {
    auto object = get(name).as<T>();
    if (!object) fail(name, "has the wrong object type for this builtin");
    return object;
  }
  // Where the argument is in the script (the call when it was not written).
  const SourceRange& range(std::string_view name) const;
  const SourceRange& call_range() const { return call_range_; }

  // Throws BuiltinError at the argument: `args.fail("radius", "must be positive")`.
  [[noreturn]] void fail(std::string_view name, const std::string& message) const;
  // The one parameter of `names` that has a value; an error at the call when none or several
  // do ("give exactly one of count, step or adaptive").
  std::string_view exactly_one_of(std::initializer_list<std::string_view> names) const;
  // The parameter of `names` that has a value, if any; an error when several do.
  std::optional<std::string_view> at_most_one_of(
      std::initializer_list<std::string_view> names) const;

 private:
  const Entry& entry(std::string_view name) const;

  const Builtin* builtin_;
  std::vector<Entry> entries_;
  SourceRange call_range_;
};

// What a running builtin may ask of the interpreter.
class CallContext {
 public:
  virtual ~CallContext() = default;

  // Calls the fish function `function` with positional `arguments`. An error inside it is an
  // EvaluationError that must be let through (it carries the script position and trace).
  virtual Value call(const Value& function, std::vector<Value> arguments) = 0;
  // `call`, requiring a number result (an error at the call otherwise).
  double call_number(const Value& function, std::vector<Value> arguments);

  // The folder of the script, for resolving relative input paths.
  virtual const std::string& script_folder() const = 0;
  // The call being evaluated.
  virtual const SourceRange& call_range() const = 0;
  // For Purity::reads_inputs builtins: record what was read (say "path:content-hash"). When the
  // stamps of a re-run equal the previous ones, values computed from the result stay cached; a
  // reads_inputs builtin that records no stamp invalidates everything downstream on every run.
  virtual void add_input_stamp(std::string stamp) = 0;
  // A warning at the call, reported with the run's diagnostics (never printed by the builtin).
  virtual void warn(std::string message) = 0;
  // A remark at the call: what the builtin did, when nothing is wrong ("snap converged in 3
  // rounds ..."); printed unless --quiet, never cached with the value, and only for a call
  // written in the script itself (not inside a module's function).
  virtual void remark(std::string message) = 0;
  // The run's resource limits (counts, sizes; lang/limits.h).
  virtual const ResourceLimits& limits() const { return default_limits(); }

  // The interpreter's call memo (lang/call_memo.h), for a builtin made of pure steps that are
  // worth reusing on their own (the stitch: the cut of an unchanged boundary, then the build).
  // The fingerprint the memo knows `value` by, if any (an argument's, to key a step on).
  virtual std::optional<Fingerprint> fingerprint(const Value& value) const = 0;
  // The value of the pure step whose inputs `key` fingerprints (the builtin hashes into it
  // everything the step reads): the memo's for `key` if it has one, else compute()'s,
  // remembered when it holds an object.
  virtual Value memoized(const Fingerprint& key, const std::function<Value()>& compute) = 0;
};

// The builtins and constants of one library, in registration order.
class BuiltinModule {
 public:
  explicit BuiltinModule(std::string name) : name_(std::move(name)) {}

  BuiltinModule& add(Builtin builtin);
  BuiltinModule& add_constant(Constant constant);

  const std::string& name() const { return name_; }
  const std::vector<Builtin>& builtins() const { return builtins_; }
  const std::vector<Constant>& constants() const { return constants_; }

 private:
  std::string name_;
  std::vector<Builtin> builtins_;
  std::vector<Constant> constants_;
};

// Every builtin visible to scripts (all modules share one namespace; no `use` is needed). The
// table must outlive the interpreters that use it.
class BuiltinTable {
 public:
  // Throws std::invalid_argument when a name is registered twice or a signature is malformed
  // (a rest parameter that is not last, a default of the wrong type, a duplicate parameter).
  void add_module(const BuiltinModule& module);

  const Builtin* find_function(std::string_view name) const;
  const Constant* find_constant(std::string_view name) const;
  // The module that registered `name` ("" when none).
  std::string module_of(std::string_view name) const;
  // Every function and constant name, sorted.
  std::vector<std::string> names() const;

 private:
  struct Entry {
    std::shared_ptr<const Builtin> function;
    std::shared_ptr<const Constant> constant;
    std::string module;
  };
  std::map<std::string, Entry, std::less<>> entries_;
};

// The "core" module of pure language builtins (math with angles in degrees, vectors, lists,
// strings): see docs/language.md for the list.
BuiltinModule core_module();

}  // namespace fishbone::lang
