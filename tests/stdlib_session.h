#pragma once
// A script loaded and checked with the whole stdlib (its builtins and embedded modules), for the
// tests that evaluate expressions against it or run it.

#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "lang/diagnostics.h"
#include "lang/effects.h"
#include "lang/interpreter.h"
#include "lang/modules.h"
#include "stdlib/stdlib.h"

namespace fishbone::test {

struct StdlibSession {
  std::unique_ptr<lang::BuiltinTable> builtins = stdlib::make_builtins();
  lang::MapModuleProvider embedded = stdlib::embedded_modules();
  lang::FolderModuleProvider modules{&embedded};
  lang::Interpreter interpreter{*builtins, modules};
  lang::NullEffectHost host;
  lang::Diagnostics diagnostics;

  // `name` is the script's file name in messages; it is read from ".".
  StdlibSession(const std::string& name, const std::string& text) {
    REQUIRE(interpreter.load(name, text, ".", diagnostics));
    REQUIRE(interpreter.check(diagnostics));
  }
  // The value of an expression, which must evaluate.
  lang::Value value(const std::string& expression) {
    const auto v = interpreter.evaluate(expression, diagnostics);
    INFO(diagnostics.format());
    REQUIRE(v.has_value());
    return *v;
  }
  // The object of type T an expression gives.
  template <typename T>
  std::shared_ptr<const T> object(const std::string& expression) {
    auto object = value(expression).as<T>();
    REQUIRE(object != nullptr);
    return object;
  }
  // The error an expression gives (it must not evaluate).
  std::string error(const std::string& expression) {
    diagnostics.clear();
    CHECK_FALSE(interpreter.evaluate(expression, diagnostics).has_value());
    return diagnostics.format();
  }
};

}  // namespace fishbone::test
