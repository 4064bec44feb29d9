// Resource limits (lang/limits.h) and walks over values that share their nodes: equality and
// hashing linear in the distinct nodes, printing and JSON stopped by the string_bytes limit,
// JSON strings always valid UTF-8.

#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "lang/errors.h"
#include "lang/interpreter.h"
#include "lang/json.h"
#include "lang/limits.h"
#include "lang/operators.h"
#include "lang_scripts/fake_geometry.h"

using namespace fishbone::lang;

namespace {

// [a, a] nested `levels` deep: levels + 1 distinct nodes, a tree of 2^levels leaves.
Value doubling(int levels, Value leaf = Value::list({})) {
  Value value = std::move(leaf);
  for (int i = 0; i < levels; ++i) value = Value::list({value, value});
  return value;
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("limits: equality and hashing of shared values are linear in the distinct nodes") {
  const Value x = doubling(60);  // 2^60 leaves: any walk of the tree would never end
  const Value y = doubling(60);  // the same tree, built apart (no node shared with x)
  CHECK(x == x);
  CHECK(x == y);
  CHECK(hash_value(x) == hash_value(y));
  CHECK_FALSE(x == doubling(59));
  CHECK_FALSE(x == doubling(60, Value::list({Value(1)})));
  CHECK(hash_value(x) != hash_value(doubling(59)));
  // A NaN inside: still not equal to itself, shared or not.
  const Value nan = doubling(50, Value::list({Value(std::nan(""))}));
  CHECK_FALSE(nan == nan);
  CHECK(nan.holds_nan());
  CHECK_FALSE(x.holds_nan());
  // Records compare in any field order, through shared nodes too.
  const Value r1 = Value::record(Record{{"a", x}, {"b", y}});
  const Value r2 = Value::record(Record{{"b", x}, {"a", y}});
  CHECK(r1 == r2);
  CHECK(hash_value(r1) == hash_value(r2));
}

TEST_CASE("limits: printing and JSON stop at the string_bytes limit") {
  const Value x = doubling(40);
  CHECK(error_of([&] { to_display(x); }) ==
        "the value's text is too long; the limit is 67108864 (raise it with --limit "
        "string_bytes=N)");
  CHECK(error_of([&] { to_json(x); }) ==
        "the JSON text is too long; the limit is 67108864 (raise it with --limit string_bytes=N)");
  CHECK(error_of([&] { to_display(doubling(3), 10); }) ==
        "the value's text is too long; the limit is 10 (raise it with --limit string_bytes=N)");
  CHECK(to_display(doubling(2), 1000) == "[[[], []], [[], []]]");
  CHECK(to_json(doubling(1), 0, 100) == "[[], []]");
}

TEST_CASE("limits: concatenation is bounded by elements and string_bytes") {
  ResourceLimits limits;
  limits.elements = 4;
  limits.string_bytes = 5;
  const Value three = Value::list({Value(1), Value(2), Value(3)});
  CHECK(apply_binary(BinaryOp::add, three, Value::list({Value(4)}), limits).as_list().size() == 4);
  CHECK(error_of([&] { apply_binary(BinaryOp::add, three, three, limits); }) ==
        "the list would have 6 elements; the limit is 4 (raise it with --limit elements=N)");
  CHECK(error_of([&] { apply_binary(BinaryOp::add, Value("abc"), Value("def"), limits); }) ==
        "the string would have 6 bytes; the limit is 5 (raise it with --limit string_bytes=N)");
}

TEST_CASE("limits: --limit name=N is parsed strictly") {
  ResourceLimits limits;
  CHECK_FALSE(set_limit(limits, "steps=1e6"));
  CHECK(limits.steps == 1000000);
  CHECK_FALSE(set_limit(limits, "ribs=250"));
  CHECK(limits.ribs == 250);
  CHECK(set_limit(limits, "steps=0") ==
        "--limit steps: the limit must be a whole number from 1 to 1e18, not '0'");
  CHECK(set_limit(limits, "steps=1.5") ==
        "--limit steps: the limit must be a whole number from 1 to 1e18, not '1.5'");
  CHECK(set_limit(limits, "steps=nan").has_value());
  CHECK(set_limit(limits, "steps") == "--limit takes name=N, not 'steps'");
  CHECK(set_limit(limits, "stepz=3")
            ->starts_with("--limit stepz=3: no such limit (the limits are "
                          "elements, string_bytes, steps,"));
  CHECK(limit_table().size() == 10);
}

TEST_CASE("limits: JSON strings are valid UTF-8, invalid bytes become U+FFFD") {
  CHECK(to_json(Value("caf\xc3\xa9")) == "\"caf\xc3\xa9\"");
  CHECK(to_json(Value("a\xff"
                      "b")) == "\"a\\ufffdb\"");
  CHECK(to_json(Value("\xc3")) == "\"\\ufffd\"");                        // truncated sequence
  CHECK(to_json(Value("\xc0\xaf")) == "\"\\ufffd\\ufffd\"");             // overlong '/'
  CHECK(to_json(Value("\xed\xa0\x80")) == "\"\\ufffd\\ufffd\\ufffd\"");  // a surrogate
  CHECK(to_json(Value("\xf4\x90\x80\x80")) == "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");  // > U+10FFFF
  CHECK(to_json(Value("\xf0\x9f\x90\x9f")) == "\"\xf0\x9f\x90\x9f\"");  // a fish, 4 bytes
  CHECK(to_json(Value(std::string("\x01\x7f", 2))) == "\"\\u0001\\u007f\"");
  CHECK(to_json(Value::record(Record{{"k\xfe", Value(1)}}), 0) == "{\"k\\ufffd\": 1}");
}

TEST_CASE("limits: the evaluator counts steps") {
  fake::World world;
  BuiltinTable table = fake::fake_table(world);
  MapModuleProvider modules;
  InterpreterOptions options;
  options.evaluation.resources.steps = 1000;
  Interpreter interpreter(table, modules, options);
  Diagnostics diagnostics;
  REQUIRE(interpreter.load("t.fish",
                           "fn f(n) = if n == 0 then 0 else f(n - 1) + f(n - 1)\nx = f(30)\n", "",
                           diagnostics));
  CHECK_FALSE(interpreter.evaluate("x", diagnostics));
  CHECK(diagnostics.format().find("error: the evaluation takes too many steps; the limit is 1000 "
                                  "(raise it with --limit steps=N)") != std::string::npos);
  Diagnostics small;
  CHECK(interpreter.evaluate("range(3)", small));
}

TEST_CASE("limits: every list element made costs a step, so steps bound memory") {
  fake::World world;
  BuiltinTable table = fake::fake_table(world);
  MapModuleProvider modules;
  InterpreterOptions options;
  options.evaluation.resources.steps = 100000;
  Interpreter interpreter(table, modules, options);
  Diagnostics diagnostics;
  REQUIRE(interpreter.load("t.fish", "x = 1\n", "", diagnostics));
  // 100 lists of 100 elements: about 10^4 steps, within the limit.
  CHECK(interpreter.evaluate("len(map(range(100), (i) => range(100)))", diagnostics));
  // 1000 lists of 1000: 10^6 elements, each a step: refused long before memory is at stake.
  Diagnostics big;
  CHECK_FALSE(interpreter.evaluate("len(map(range(1000), (i) => range(1000)))", big));
  CHECK(big.format().find("the evaluation takes too many steps; the limit is 100000") !=
        std::string::npos);
  Diagnostics joined;
  CHECK_FALSE(interpreter.evaluate("len(fold(range(1000), [], (a, i) => a + range(200)))", joined));
  CHECK(joined.format().find("too many steps") != std::string::npos);
}
