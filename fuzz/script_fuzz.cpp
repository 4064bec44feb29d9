// Fuzz target: a script through the parser, the checker and (when it checks) the evaluator with
// the core builtins, under limits small enough that every input finishes fast. A crash, a
// sanitizer report or an exception other than the language's own errors is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lang/builtins.h"
#include "lang/interpreter.h"
#include "lang/modules.h"

namespace {

const fishbone::lang::BuiltinTable& table() {
  static const fishbone::lang::BuiltinTable builtins = [] {
    fishbone::lang::BuiltinTable t;
    t.add_module(fishbone::lang::core_module());
    return t;
  }();
  return builtins;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fishbone::lang;
  MapModuleProvider modules;
  InterpreterOptions options;
  options.evaluation.resources.steps = 20000;
  options.evaluation.resources.elements = 10000;
  options.evaluation.resources.string_bytes = 1 << 16;
  Interpreter interpreter(table(), modules, options);
  Diagnostics diagnostics;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (!interpreter.load("fuzz.fish", text, "", diagnostics)) return 0;
  if (!interpreter.check(diagnostics)) return 0;
  interpreter.evaluate_all(diagnostics);
  (void)diagnostics.format();  // every message formats (positions inside the text)
  return 0;
}
