#pragma once
// Fake "geometry" builtins for the language tests: an opaque `thing` with a size, a `gadget`, a
// `metrics`-like object with fields, a builtin that calls a fish function back, one with
// mutually exclusive optional arguments, one that reads inputs (with stamps) and one that warns.
// Every call is counted, so tests can see what the cache saved.

#include <map>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "lang/builtins.h"

namespace fake {

using namespace fishbone::lang;

struct Thing : Object {
  explicit Thing(double s) : size(s) {}
  std::string_view type_name() const override { return "thing"; }
  std::string describe() const override { return fmt::format("<thing {}>", format_number(size)); }
  double size;
};

struct Gadget : Object {
  std::string_view type_name() const override { return "gadget"; }
};

struct Metrics : Object {
  explicit Metrics(double s) : size(s) {}
  std::string_view type_name() const override { return "metrics"; }
  std::optional<Record> to_record() const override {
    return Record{{"size", size}, {"volume", size * size * size}};
  }
  double size;
};

// What the fake builtins saw: calls per builtin, and the "files" read_input reads.
struct World {
  std::map<std::string, int> calls;
  std::map<std::string, std::string> inputs;
  int total_calls() const {
    int total = 0;
    for (const auto& [name, count] : calls) total += count;
    return total;
  }
};

inline Value thing_value(double size) {
  return Value::object(std::make_shared<const Thing>(size));
}

inline double size_of(const Arguments& args, std::string_view name) {
  return args.object<Thing>(name)->size;
}

inline BuiltinModule fake_module(World& world) {
  BuiltinModule module("fake");
  const Type thing = Type::object("thing");
  auto counted = [&world](std::string name, BuiltinFunction function) {
    return [&world, name, function](CallContext& context, const Arguments& args) {
      ++world.calls[name];
      return function(context, args);
    };
  };
  module.add({"thing",
              {default_param("size", Type::number(), 1)},
              thing,
              counted("thing",
                      [](CallContext&, const Arguments& args) -> Value {
                        const double size = args.number("size");
                        if (size <= 0)
                          args.fail("size", fmt::format("the size must be positive, not {}",
                                                        format_number(size)));
                        return thing_value(size);
                      }),
              "a thing of the given size"});
  module.add({"grow",
              {required_param("thing", thing), default_param("by", Type::number(), 1)},
              thing,
              counted("grow", [](CallContext&, const Arguments& args) -> Value {
                return thing_value(size_of(args, "thing") + args.number("by"));
              })});
  module.add({"measure",
              {required_param("thing", thing)},
              Type::record(),
              counted("measure", [](CallContext&, const Arguments& args) -> Value {
                const double size = size_of(args, "thing");
                return Value::record(Record{{"size", size}, {"volume", size * size * size}});
              })});
  module.add({"metrics",
              {required_param("thing", thing)},
              Type::object("metrics"),
              counted("metrics", [](CallContext&, const Arguments& args) -> Value {
                return Value::object(std::make_shared<const Metrics>(size_of(args, "thing")));
              })});
  module.add({"gadget",
              {required_param("thing", thing)},
              Type::object("gadget"),
              counted("gadget", [](CallContext&, const Arguments&) -> Value {
                return Value::object(std::make_shared<const Gadget>());
              })});
  module.add({"apply",
              {required_param("thing", thing), required_param("f", Type::function())},
              thing,
              counted("apply", [](CallContext& context, const Arguments& args) -> Value {
                return thing_value(
                    context.call_number(args.function("f"), {size_of(args, "thing")}));
              })});
  module.add({"pick",
              {required_param("thing", thing), optional_param("small", Type::number()),
               optional_param("large", Type::number())},
              Type::number(),
              counted("pick", [](CallContext&, const Arguments& args) -> Value {
                const auto which = args.exactly_one_of({"small", "large"});
                return args.number(which) * (which == "small" ? 1 : 100);
              })});
  module.add({"read_input",
              {required_param("name", Type::string())},
              Type::string(),
              counted("read_input",
                      [&world](CallContext& context, const Arguments& args) -> Value {
                        const auto found = world.inputs.find(args.string("name"));
                        if (found == world.inputs.end()) {
                          args.fail("name",
                                    fmt::format("no input named '{}'", args.string("name")));
                        }
                        context.add_input_stamp(found->first + ":" + found->second);
                        return found->second;
                      }),
              "",
              Purity::reads_inputs});
  module.add({"noisy",
              {required_param("x", Type::any())},
              Type::any(),
              counted("noisy", [](CallContext& context, const Arguments& args) -> Value {
                context.warn("noisy says hello");
                return args.get("x");
              })});
  return module;
}

inline BuiltinTable fake_table(World& world) {
  BuiltinTable table;
  table.add_module(core_module());
  table.add_module(fake_module(world));
  return table;
}

}  // namespace fake
