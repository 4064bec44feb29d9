#include "stdlib/builtin_support.h"

#include <fmt/format.h>

namespace fishbone::stdlib {

lang::BuiltinModule with_argument_errors(const lang::BuiltinModule& module) {
  lang::BuiltinModule translated(module.name());
  for (lang::Builtin builtin : module.builtins()) {
    builtin.function = [function = std::move(builtin.function)](
                           lang::CallContext& context, const lang::Arguments& args) -> lang::Value {
      try {
        return function(context, args);
      } catch (const geom::ArgumentError& error) {
        throw lang::BuiltinError(error.parameter(), error.what());
      }
    };
    translated.add(std::move(builtin));
  }
  for (const lang::Constant& constant : module.constants()) translated.add_constant(constant);
  return translated;
}

std::size_t count_argument(const lang::Arguments& args, std::string_view name) {
  const std::int64_t value = args.integer(name);
  if (value < 0) args.fail(name, fmt::format("{} must be >= 0, not {}", name, value));
  return static_cast<std::size_t>(value);
}

}  // namespace fishbone::stdlib
