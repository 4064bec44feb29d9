// The interpreter (lang/interpreter.h): declarative cached evaluation asserted through the
// evaluation records, all-or-nothing effects, -D overrides, REPL rebinding, input stamps, limits.

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "lang/interpreter.h"
#include "lang_scripts/fake_geometry.h"

using namespace fishbone::lang;

namespace {

class RecordingHost : public EffectHost {
 public:
  void save(const Value& value, const std::string& path, const EffectContext&) override {
    if (path == fail_on) throw std::runtime_error("disk full");
    lines.push_back(fmt::format("save {} {}", to_display(value), path));
  }
  void render(const Value& value, const std::string& path, const EffectContext&) override {
    lines.push_back(fmt::format("render {} {}", to_display(value), path));
  }
  void report(const std::vector<ReportItem>& items, const EffectContext&) override {
    for (const auto& item : items)
      lines.push_back(fmt::format("{} = {}", item.label, to_display(item.value)));
  }
  void commit() override { ++commits; }
  void rollback() override { ++rollbacks; }
  std::vector<std::string> lines;
  std::string fail_on;
  int commits = 0;
  int rollbacks = 0;
};

struct Session {
  fake::World world;
  BuiltinTable table = fake::fake_table(world);
  MapModuleProvider modules;
  Interpreter interpreter;
  Diagnostics diagnostics;
  RecordingHost host;

  explicit Session(InterpreterOptions options = {}) : interpreter(table, modules, options) {}

  void load(const std::string& text) {
    REQUIRE(interpreter.load("test.fish", text, "", diagnostics));
  }
  bool run() { return interpreter.run(host, diagnostics); }
  std::set<std::string> with_outcome(EvaluationRecord::Outcome outcome) const {
    std::set<std::string> names;
    for (const auto& record : interpreter.records()) {
      if (record.outcome == outcome) names.insert(record.name);
    }
    return names;
  }
  std::set<std::string> computed() const {
    return with_outcome(EvaluationRecord::Outcome::computed);
  }
  Value value(const std::string& expression) {
    const auto value = interpreter.evaluate(expression, diagnostics);
    INFO(diagnostics.format());
    REQUIRE(value);
    return *value;
  }
};

const char* pipeline = R"(param size = 2
param growth = 1
base = thing(size = size)
grown = grow(base, by = growth)
other = measure(thing(size = size + 10))
report measure(grown), other
)";

}  // namespace

TEST_CASE("interpreter: changing param p re-evaluates only what depends on it") {
  Session s;
  s.load(pipeline);
  REQUIRE(s.run());
  CHECK(s.computed() ==
        std::set<std::string>{"size", "growth", "base", "grown", "other", "measure(grown)"});
  CHECK(s.host.lines == std::vector<std::string>{"measure(grown) = {size = 3, volume = 27}",
                                                 "other = {size = 12, volume = 1728}"});
  s.world.calls.clear();

  REQUIRE(s.interpreter.set_param("growth=5", s.diagnostics));
  REQUIRE(s.run());
  CHECK(s.computed() == std::set<std::string>{"growth", "grown", "measure(grown)"});
  CHECK(s.with_outcome(EvaluationRecord::Outcome::cached) ==
        std::set<std::string>{"size", "base", "other"});
  CHECK(s.world.calls == std::map<std::string, int>{{"grow", 1}, {"measure", 1}});
  CHECK(s.host.lines.back() == "other = {size = 12, volume = 1728}");
  CHECK(s.host.lines[2] == "measure(grown) = {size = 7, volume = 343}");

  s.world.calls.clear();
  REQUIRE(s.interpreter.set_param("size=3", s.diagnostics));
  REQUIRE(s.run());
  CHECK(s.computed() == std::set<std::string>{"size", "base", "grown", "other", "measure(grown)"});
  CHECK(s.world.calls["thing"] == 2);
}

TEST_CASE("interpreter: records say how long each computed node took") {
  Session s;
  s.load(pipeline);
  REQUIRE(s.run());
  REQUIRE(!s.interpreter.records().empty());
  for (const auto& record : s.interpreter.records())
    CHECK(record.outcome == EvaluationRecord::Outcome::computed);
  CHECK(s.interpreter.records().front().name == "size");  // dependency order: inputs first

  // A builtin that sleeps 30 ms: its node's record says at least that; a cached node took no time.
  BuiltinModule pause("pause");
  pause.add(Builtin{"pause",
                    {required_param("ms", Type::number())},
                    Type::number(),
                    [](CallContext&, const Arguments& args) -> Value {
                      std::this_thread::sleep_for(std::chrono::milliseconds(args.integer("ms")));
                      return Value(args.number("ms"));
                    }});
  s.table.add_module(pause);
  s.load("slow = pause(30)\nreport slow\n");
  REQUIRE(s.run());
  const auto slow =
      std::find_if(s.interpreter.records().begin(), s.interpreter.records().end(),
                   [](const EvaluationRecord& record) { return record.name == "slow"; });
  REQUIRE(slow != s.interpreter.records().end());
  CHECK(slow->outcome == EvaluationRecord::Outcome::computed);
  CHECK(slow->duration >= std::chrono::milliseconds(30));
  REQUIRE(s.run());
  for (const auto& record : s.interpreter.records()) {
    CHECK(record.outcome == EvaluationRecord::Outcome::cached);
    CHECK(record.duration == std::chrono::nanoseconds(0));
  }
}

TEST_CASE("interpreter: reformatting a binding keeps its cached value") {
  Session s;
  s.load("x = measure(thing(size = 2))\nreport x\n");
  REQUIRE(s.run());
  s.load("x = measure( thing( size=2 ) )   # same expression\nreport x\n");
  REQUIRE(s.run());
  CHECK(s.computed().empty());
  CHECK(s.world.calls["measure"] == 1);
}

TEST_CASE("interpreter: a run is all or nothing") {
  Session s;
  s.load("good = thing()\nsave good to \"a.obj\"\nreport 1 / 0\nsave good to \"b.obj\"\n");
  CHECK_FALSE(s.run());
  CHECK(s.host.lines.empty());
  CHECK(s.host.commits == 0);
  REQUIRE(s.diagnostics.error_count() == 1);
  CHECK(diagnostic_header(s.diagnostics.entries().front()) ==
        "test.fish:3:8: error: division by zero");
}

TEST_CASE("interpreter: a failing effect rolls the host back and stops the run") {
  Session s;
  s.load("t = thing()\nsave t to \"a.obj\"\nsave t to \"b.obj\"\nsave t to \"c.obj\"\n");
  s.host.fail_on = "b.obj";
  CHECK_FALSE(s.run());
  CHECK(s.host.lines == std::vector<std::string>{"save <thing 1> a.obj"});
  CHECK(s.host.rollbacks == 1);
  CHECK(s.host.commits == 0);
  CHECK(s.diagnostics.format() ==
        "test.fish:3:1: error: disk full\nsave t to \"b.obj\"\n^~~~~~~~~~~~~~~~~\n");
}

TEST_CASE("interpreter: -D values are fish expressions") {
  Session s;
  s.load(
      "param radius = 0.25\nparam name = \"a\"\nparam size = (1, 1)\nreport radius, name, size\n");
  REQUIRE(s.interpreter.set_param("radius=0.4", s.diagnostics));
  REQUIRE(s.interpreter.set_param("name=\"str\"", s.diagnostics));
  REQUIRE(s.interpreter.set_param(" size = (2, 3) * 2 ", s.diagnostics));
  REQUIRE(s.run());
  CHECK(s.host.lines ==
        std::vector<std::string>{"radius = 0.4", "name = \"str\"", "size = (4, 6)"});
  const auto params = s.interpreter.params();
  REQUIRE(params.size() == 3);
  CHECK(params[0].name == "radius");
  CHECK(params[0].value == "0.4");
  CHECK(params[0].overridden);
}

TEST_CASE("interpreter: malformed and unknown -D overrides are errors") {
  Session s;
  s.load("param radius = 0.25\nreport radius\n");
  CHECK_FALSE(s.interpreter.set_param("radius", s.diagnostics));
  CHECK_FALSE(s.interpreter.set_param("radius=(1,", s.diagnostics));
  CHECK(s.diagnostics.format() ==
        "<command line>:1:1: error: expected name=value\nradius\n^~~~~~\n"
        "<command line>:1:11: error: expected an expression\nradius=(1,\n          ^\n");
  s.diagnostics.clear();
  REQUIRE(s.interpreter.set_param("raduis=1", s.diagnostics));
  CHECK_FALSE(s.run());
  CHECK(s.diagnostics.format() ==
        "<command line>:1:1: error: no param named 'raduis' in test.fish; did you mean 'radius'?\n"
        "raduis=1\n^~~~~~\n");
  CHECK(s.host.lines.empty());
}

TEST_CASE("interpreter: a rebinding replaces the old one and invalidates its dependents") {
  Session s;
  s.load("a = 1\nb = a * 10\nc = thing(size = b)\nd = 99\n");
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  REQUIRE(s.interpreter.execute("a = 2", s.host, s.diagnostics));
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  CHECK(s.computed() == std::set<std::string>{"a", "b", "c"});
  CHECK(to_display(s.value("c")) == "<thing 20>");
  CHECK(s.interpreter.script_text() == "a = 2\nb = a * 10\nc = thing(size = b)\nd = 99\n");

  REQUIRE(s.interpreter.execute("e = d + 1", s.host, s.diagnostics));
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  CHECK(s.computed() == std::set<std::string>{"e"});
  CHECK(s.interpreter.dependencies("c") == std::vector<std::string>{"b"});
  CHECK(s.interpreter.dependents("a") == std::vector<std::string>{"b"});
}

TEST_CASE("interpreter: a statement with an error leaves the state unchanged") {
  Session s;
  s.load("a = 1\nb = a + 1\n");
  const std::string before = s.interpreter.script_text();
  CHECK_FALSE(s.interpreter.execute("a = b", s.host, s.diagnostics));
  CHECK(diagnostic_header(s.diagnostics.entries().front()) ==
        "<input>:1:1: error: cycle among bindings: a -> b -> a");
  CHECK_FALSE(s.interpreter.execute("c = nope", s.host, s.diagnostics));
  CHECK_FALSE(s.interpreter.execute("c = (", s.host, s.diagnostics));
  CHECK(s.interpreter.script_text() == before);
  CHECK(s.value("b").as_number() == 2);
}

TEST_CASE("interpreter: effects typed at the REPL run at once and are not kept") {
  Session s;
  s.load("t = thing(size = 3)\n");
  REQUIRE(s.interpreter.execute("report t, measure(t).volume", s.host, s.diagnostics));
  CHECK(s.host.lines == std::vector<std::string>{"t = <thing 3>", "measure(t).volume = 27"});
  CHECK(s.interpreter.script_text() == "t = thing(size = 3)\n");
}

TEST_CASE("interpreter: the session as a script replays to the same state") {
  Session s;
  s.load("param r = 1\nfn f(x) = x * r\ny = f(3)\n");
  REQUIRE(s.interpreter.set_param("r=5", s.diagnostics));
  REQUIRE(s.interpreter.execute("z = y + f(1)", s.host, s.diagnostics));
  const std::string saved = s.interpreter.script_text();
  CHECK(saved == "param r = 5\nfn f(x) = x * r\ny = f(3)\nz = y + f(1)\n");
  Session replay;
  replay.load(saved);
  CHECK(replay.value("z") == s.value("z"));
  CHECK(replay.value("z").as_number() == 20);
}

TEST_CASE("interpreter: builtins that read inputs re-run, keyed by their input stamps") {
  Session s;
  s.world.inputs["file"] = "one";
  s.load("text = read_input(\"file\")\nsized = thing(size = len(text))\nreport measure(sized)\n");
  REQUIRE(s.run());
  CHECK(s.computed() == std::set<std::string>{"text", "sized", "measure(sized)"});
  REQUIRE(s.run());  // same stamp: only the input itself runs again
  CHECK(s.computed() == std::set<std::string>{"text"});
  CHECK(s.world.calls["read_input"] == 2);
  CHECK(s.world.calls["thing"] == 1);
  s.world.inputs["file"] = "three";
  REQUIRE(s.run());
  CHECK(s.computed() == std::set<std::string>{"text", "sized", "measure(sized)"});
  CHECK(s.host.lines.back() == "measure(sized) = {size = 5, volume = 125}");
}

TEST_CASE("interpreter: a builtin calls fish functions back through CallContext") {
  Session s;
  s.load("fn half(x) = x / 2\nt = apply(thing(size = 8), half)\nu = apply(t, s => s + 1)\n");
  CHECK(to_display(s.value("u")) == "<thing 5>");
  s.load("t = apply(thing(), s => s / 0)\n");
  CHECK_FALSE(s.interpreter.evaluate("t", s.diagnostics));
  CHECK(s.diagnostics.format() ==
        "test.fish:1:25: error: division by zero\n"
        "t = apply(thing(), s => s / 0)\n"
        "                        ^~~~~\n"
        "test.fish:1:5: note: in a lambda called from here\n"
        "t = apply(thing(), s => s / 0)\n"
        "    ^~~~~~~~~~~~~~~~~~~~~~~~~~\n");
}

TEST_CASE("interpreter: an error is reported once, and what depends on it is skipped") {
  Session s;
  s.load("a = 1 / 0\nb = a + 1\nc = b + 1\nd = 4\nreport c, d\n");
  CHECK_FALSE(s.run());
  CHECK(s.diagnostics.error_count() == 1);
  CHECK(s.with_outcome(EvaluationRecord::Outcome::failed) == std::set<std::string>{"a"});
  CHECK(s.with_outcome(EvaluationRecord::Outcome::skipped) == std::set<std::string>{"b", "c"});
  CHECK(s.computed() == std::set<std::string>{"d"});
}

TEST_CASE("interpreter: deep recursion is an error, never a crash") {
  Session s;
  s.load("fn depth(n) = if n == 0 then 0 else 1 + depth(n - 1)\n");
  CHECK(s.value("depth(150)").as_number() == 150);
  CHECK_FALSE(s.interpreter.evaluate("depth(100000)", s.diagnostics));
  REQUIRE(!s.diagnostics.empty());
  CHECK(s.diagnostics.entries().front().message ==
        "recursion too deep: too many nested calls (the limit is 200)");
  CHECK(s.diagnostics.entries().size() == 9);  // the error and a trace of 8 calls
}

TEST_CASE("interpreter: a long chain of bindings evaluates without deep recursion") {
  Session s;
  std::string text = "a0 = 0\n";
  for (int i = 1; i < 20000; ++i) text += fmt::format("a{} = a{} + 1\n", i, i - 1);
  s.load(text);
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  CHECK(s.value("a19999").as_number() == 19999);
  s.load("a0 = a19999\n" + text.substr(7));
  CHECK_FALSE(s.interpreter.check(s.diagnostics));
  CHECK(s.diagnostics.entries().back().message.starts_with(
      "cycle among bindings: a0 -> a19999 -> a19998"));
}

TEST_CASE("interpreter: values nobody uses any more leave the cache") {
  Session s;
  s.load("a = thing(size = 1)\nb = thing(size = 2)\n");
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  CHECK(s.interpreter.cache_size() == 2);
  s.load("a = thing(size = 1)\n");
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  CHECK(s.interpreter.cache_size() == 1);
  CHECK(s.computed().empty());
}

TEST_CASE("interpreter: names for completion and the script's own definitions") {
  Session s;
  s.load("param radius = 1\nfn f(x) = x\n");
  const auto names = s.interpreter.names();
  CHECK(std::find(names.begin(), names.end(), "radius") != names.end());
  CHECK(std::find(names.begin(), names.end(), "f") != names.end());
  CHECK(std::find(names.begin(), names.end(), "sqrt") != names.end());
  CHECK(std::is_sorted(names.begin(), names.end()));
}

TEST_CASE("interpreter: syntax errors stop before the checks") {
  Session s;
  CHECK_FALSE(s.interpreter.load("test.fish", "a = (\nb = undefined\n", "", s.diagnostics));
  CHECK(s.diagnostics.error_count() == 1);
  CHECK_FALSE(s.interpreter.check(s.diagnostics));
  CHECK_FALSE(s.run());
  CHECK(s.diagnostics.error_count() == 1);
}

TEST_CASE("interpreter: a cached closure still sees its module after the modules are reordered") {
  Session s;
  s.modules.add("a", "fn unrelated() = 1\n");
  s.modules.add("b", "fn make() = x => x + k\nk = 100\n");
  s.load("use \"a\"\nuse \"b\"\nh = make()\nr = h(1)\n");
  CHECK(s.value("r").as_number() == 101);
  s.load("use \"b\"\nuse \"a\"\nh = make()\nr = h(2)\n");
  CHECK(s.value("r").as_number() == 102);
  CHECK(s.with_outcome(EvaluationRecord::Outcome::cached).count("h") == 1);
}

TEST_CASE("interpreter: deeply nested expressions inside recursion hit the nesting limit") {
  Session s;
  // Each call nests 60 negations deep: the total nesting limit stops it before the call limit.
  s.load("fn f(n) = if n == 0 then 0 else " + std::string(60, '-') + "(1 + f(n - 1))\n");
  CHECK(s.value("f(10)").as_number() == 10);
  CHECK_FALSE(s.interpreter.evaluate("f(150)", s.diagnostics));
  REQUIRE(!s.diagnostics.empty());
  CHECK(s.diagnostics.entries().front().message ==
        "evaluation nested too deeply (the limit is 2000)");
}

TEST_CASE("interpreter: a snapshot puts the definitions and overrides back, the cache stays") {
  Session s;
  s.load(pipeline);
  REQUIRE(s.interpreter.set_param("growth=3", s.diagnostics));
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  const std::string text = s.interpreter.script_text();
  const auto snapshot = s.interpreter.snapshot();
  NullEffectHost none;
  REQUIRE(s.interpreter.execute("grown = grow(base, by = growth * 2)", none, s.diagnostics));
  REQUIRE(s.interpreter.set_param("size=5", s.diagnostics));
  CHECK(s.interpreter.script_text() != text);
  s.interpreter.restore(snapshot);
  CHECK(s.interpreter.script_text() == text);
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  CHECK(s.computed().empty());  // every value of the restored state is still cached
}

TEST_CASE("interpreter: a failed evaluation evicts nothing from the cache") {
  Session s;
  s.load("a = thing(size = 1)\nb = thing(size = 2)\n");
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  s.load("a = thing(size = 1)\nc = 1 / 0\n");
  CHECK_FALSE(s.interpreter.evaluate_all(s.diagnostics));
  CHECK(s.interpreter.cache_size() == 2);  // b is still there for a state that has it
  s.load("a = thing(size = 1)\nb = thing(size = 2)\n");
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  CHECK(s.computed().empty());
}

TEST_CASE("interpreter: an interrupt stops the evaluation at the next node") {
  std::atomic<bool> interrupt{false};
  InterpreterOptions options;
  options.evaluation.interrupt = &interrupt;
  Session s(options);
  s.load("xs = map(range(1000), x => x * 2)\n");
  interrupt = true;
  CHECK_FALSE(s.interpreter.evaluate_all(s.diagnostics));
  CHECK(s.diagnostics.format().find("error: interrupted") != std::string::npos);
  interrupt = false;
  s.diagnostics.clear();
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  CHECK(s.value("xs[999]").as_number() == 1998);
}

TEST_CASE("interpreter: the input stamps of the last evaluation") {
  Session s;
  s.world.inputs["file"] = "one";
  s.load("text = read_input(\"file\")\n");
  REQUIRE(s.interpreter.evaluate_all(s.diagnostics));
  REQUIRE(s.interpreter.input_stamps().size() == 1);
  CHECK(s.interpreter.input_stamps().front().find("file") != std::string::npos);
}

TEST_CASE("interpreter: identical pure calls give the same object wherever they are evaluated") {
  Session s;
  s.load(
      "fn make(n) = thing(size = n)\n"
      "a = make(3)\n"
      "b = thing(size = 3)\n"
      "c = [thing(size = 1 + 2), thing(size = 4), thing(3)]\n"
      "d = grow(make(3), by = 2)\n"
      "e = grow(b, by = 2)\n"
      "f = thing()\n"
      "g = [thing(), thing(size = 1)]\n");
  const Value a = s.value("a"), b = s.value("b"), c = s.value("c"), d = s.value("d");
  CHECK(a.as_object() == b.as_object());               // in a fn and in a binding
  CHECK(c.as_list()[0].as_object() == a.as_object());  // an argument computed, not written
  CHECK(c.as_list()[2].as_object() == a.as_object());  // positional: the same bound call
  CHECK(c.as_list()[1].as_object() != a.as_object());
  CHECK(s.value("e").as_object() == d.as_object());  // objects as arguments: by the call
  // Left to its default or written: a builtin can tell (Arguments::given), so two calls.
  const Value f = s.value("f"), g = s.value("g");
  CHECK(g.as_list()[0].as_object() == f.as_object());
  CHECK(g.as_list()[1].as_object() != f.as_object());
  CHECK(s.world.calls["thing"] == 4);
  CHECK(s.world.calls["grow"] == 1);
  CHECK(s.interpreter.call_memo().hits() > 0);
}

TEST_CASE("interpreter: calls with a closure, an input read or a warning are not memoized") {
  Session s;
  s.world.inputs["file"] = "one";
  s.load(
      "fn half(x) = x / 2\n"
      "t = apply(thing(size = 8), half)\n"
      "u = [apply(thing(size = 8), half)]\n"
      "v = thing(size = len(read_input(\"file\")))\n"
      "w = noisy(thing(size = 5))\n"
      "x = [noisy(thing(size = 5))]\n"
      "report t, u, v, w, x\n");
  REQUIRE(s.run());
  CHECK(s.world.calls["apply"] == 2);  // a closure has no fingerprint
  CHECK(s.world.calls["noisy"] == 2);  // each call's warning is reported
  CHECK(s.diagnostics.warning_count() == 2);
  CHECK(s.value("t").as_object() != s.value("u").as_list()[0].as_object());
  // A number computed from an input is a number: thing(size = 3) is memoized as any other.
  CHECK(s.world.calls["thing"] == 3);
}

TEST_CASE("interpreter: the call memo lets go of what the last run did not use") {
  Session s;
  s.load("a = thing(size = 3)\nb = thing(size = 4)\nreport measure(a), measure(b)\n");
  REQUIRE(s.run());
  const std::size_t both = s.interpreter.call_memo().size();
  CHECK(both >= 2);
  s.load("a = thing(size = 3)\nreport measure(a)\n");
  REQUIRE(s.run());
  CHECK(s.interpreter.call_memo().size() == both - 1);
  s.load("a = thing(size = 3)\nb = thing(size = 4)\nreport measure(a), measure(b)\n");
  REQUIRE(s.run());
  CHECK(s.world.calls["thing"] == 3);  // size 4 again; size 3 stayed (binding cache and memo)
}

TEST_CASE("interpreter: warnings raised inside a module name the script's call and sum up there") {
  Session s;
  s.modules.add("lib", "fn shout(x) = noisy(x)\nfn twice(x) = shout(x) + noisy(x)\n");
  s.load("use \"lib\"\nr = map([1, 2, 3], x => twice(x))\nq = noisy(4)\nreport r, q\n");
  REQUIRE(s.run());
  // Each warning raised in the module: at the module's call, then a note at the script's call
  // that led there (the innermost one written in the script: twice, inside the lambda).
  std::vector<const Diagnostic*> warnings;
  for (std::size_t i = 0; i < s.diagnostics.entries().size(); ++i) {
    const Diagnostic& entry = s.diagnostics.entries()[i];
    if (entry.severity != Severity::warning) continue;
    warnings.push_back(&entry);
    if (entry.range.file->name() == "test.fish") {
      CHECK_FALSE(entry.call_site.valid());  // noisy(4), written in the script
      continue;
    }
    REQUIRE(entry.call_site.valid());
    CHECK(entry.call_site.text() == "twice(x)");
    CHECK(entry.callee == "twice");
    REQUIRE(i + 1 < s.diagnostics.entries().size());
    const Diagnostic& note = s.diagnostics.entries()[i + 1];
    CHECK(note.severity == Severity::note);
    CHECK(note.message == "in fn 'twice' called from here");
    CHECK(note.range.text() == "twice(x)");
  }
  CHECK(warnings.size() == 7);  // two per element in the module, one in the script
  const Diagnostics summary = summarised(s.diagnostics);
  REQUIRE(summary.warning_count() == 2);
  const Diagnostic& first = summary.entries().front();
  CHECK(first.range.text() == "twice(x)");
  CHECK(first.message ==
        "6 warnings inside 'twice' (lib.fish): 6 from noisy; the first: noisy says hello");
  CHECK(summary.entries()[1].severity == Severity::note);
  CHECK(summary.entries()[2].message == "noisy says hello");  // q's, as it was
  CHECK_FALSE(summary.entries()[2].call_site.valid());
}

TEST_CASE("interpreter: one warning inside a module stays as it was, with its note") {
  Session s;
  s.modules.add("lib", "fn shout(x) = noisy(x)\n");
  s.load("use \"lib\"\nr = shout(1)\nreport r\n");
  REQUIRE(s.run());
  const Diagnostics summary = summarised(s.diagnostics);
  REQUIRE(summary.entries().size() == 2);
  CHECK(summary.entries()[0].message == "noisy says hello");
  CHECK(summary.entries()[0].range.text() == "noisy(x)");
  CHECK(summary.entries()[1].message == "in fn 'shout' called from here");
  CHECK(summary.format() == s.diagnostics.format());
}
