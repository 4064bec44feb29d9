// The example script of LANGUAGE.md works as written: it parses, checks against stub signatures
// of the geometry builtins (the real ones come from stdlib), runs with stub implementations,
// and after `-D radius=0.4` only what depends on `radius` is evaluated again.

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "lang/interpreter.h"

using namespace fishbone::lang;

namespace {

// The script of LANGUAGE.md ("A script"), as docs/language.md quotes it (its first fish block).
std::string language_example() {
  std::ifstream in(FISHBONE_SOURCE_DIR "/docs/language.md", std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::size_t start = text.find("```fish\n");
  REQUIRE(start != std::string::npos);
  const std::size_t body = start + 8;
  return text.substr(body, text.find("```", body) - body);
}

const char* profiles_stub = R"(# stand-in for stdlib/profiles.fish
fn chamfer(width) = three_arc(width, width, 90)
)";

// A geometric value of the stubs: its type and how it was made.
struct Stub : Object {
  Stub(std::string type_, std::string made_) : type(std::move(type_)), made(std::move(made_)) {}
  std::string_view type_name() const override { return type; }
  std::string describe() const override { return fmt::format("<{} {}>", type, made); }
  std::optional<Record> to_record() const override {
    if (type != "metrics") return std::nullopt;
    return Record{{"normal_noise", 0.125}, {"faces", 20000}};
  }
  std::string type;
  std::string made;
};

struct Calls {
  std::map<std::string, int> count;
};

BuiltinTable stub_table(Calls& calls) {
  const Type mesh = Type::object("mesh");
  const Type backbone = Type::object("backbone");
  const Type ribs = Type::object("ribs");
  const Type trajectory = Type::object("trajectory");
  const Type criterion = Type::object("criterion");
  const Type grid = Type::object("grid");
  const Type profile = Type::object("profile");
  const Type metrics = Type::object("metrics");
  const Type number = Type::number();
  BuiltinModule geometry("geometry stubs");
  auto add = [&](std::string name, std::vector<ParameterSpec> parameters, Type result,
                 std::string type) {
    geometry.add({name, std::move(parameters), std::move(result),
                  [&calls, name, type](CallContext&, const Arguments&) -> Value {
                    ++calls.count[name];
                    return Value::object(std::make_shared<const Stub>(type, name));
                  }});
  };
  add("blend_box",
      {default_param("size", Type::vector(3), Value::vector({4, 2, 2})),
       default_param("blend", number, 0.3), default_param("faces", number, 20000),
       default_param("sampling", Type::string(), "aligned"), default_param("seed", number, 1)},
      mesh, "mesh");
  add("backbone",
      {required_param("mesh", mesh), required_param("through", Type::list_of(Type::vector(3))),
       default_param("fit", Type::string(), "interpolate"), default_param("smoothing", number, 0)},
      backbone, "backbone");
  add("cut",
      {required_param("mesh", mesh), required_param("backbone", backbone),
       optional_param("count", number), optional_param("step", number),
       optional_param("adaptive", number), default_param("reach", number, 1)},
      ribs, "ribs");
  add("trajectory", {required_param("ribs", ribs), required_param("criterion", criterion)},
      trajectory, "trajectory");
  add("crest", {}, criterion, "criterion");
  add("offset", {required_param("distance", number), optional_param("from", trajectory)}, criterion,
      "criterion");
  add("resample",
      {required_param("ribs", ribs), required_param("a", trajectory),
       required_param("b", trajectory), default_param("samples", number, 9)},
      grid, "grid");
  add("reshape",
      {required_param("grid", grid), required_param("a", trajectory),
       required_param("b", trajectory), required_param("profile", profile)},
      grid, "grid");
  add("fillet", {required_param("radius", number | Type::function())}, profile, "profile");
  add("three_arc",
      {required_param("r1", number), required_param("r2", number), required_param("angle", number)},
      profile, "profile");
  add("stitch", {required_param("mesh", mesh), required_param("grid", grid)}, mesh, "mesh");
  add("noise", {required_param("mesh", mesh), optional_param("grid", grid)}, metrics, "metrics");
  BuiltinTable table;
  table.add_module(core_module());
  table.add_module(geometry);
  return table;
}

struct Log : EffectHost {
  void save(const Value& value, const std::string& path, const EffectContext&) override {
    lines.push_back(fmt::format("save {} {}", to_display(value), path));
  }
  void render(const Value& value, const std::string& path, const EffectContext&) override {
    lines.push_back(fmt::format("render {} {}", to_display(value), path));
  }
  void report(const std::vector<ReportItem>& items, const EffectContext&) override {
    lines.push_back(format_report(items));
  }
  std::vector<std::string> lines;
};

std::set<std::string> computed(const Interpreter& interpreter) {
  std::set<std::string> names;
  for (const auto& record : interpreter.records()) {
    if (record.outcome == EvaluationRecord::Outcome::computed) names.insert(record.name);
  }
  return names;
}

struct Fixture {
  Calls calls;
  BuiltinTable table = stub_table(calls);
  MapModuleProvider modules;
  Interpreter interpreter{table, modules};
  Fixture() { modules.add("profiles", profiles_stub); }
};

}  // namespace

TEST_CASE("example: the LANGUAGE.md script parses and checks without a diagnostic") {
  Fixture f;
  Diagnostics diagnostics;
  REQUIRE(f.interpreter.load("box.fish", language_example(), "", diagnostics));
  CHECK(f.interpreter.check(diagnostics));
  INFO(diagnostics.format());
  CHECK(diagnostics.empty());
  CHECK(f.calls.count.empty());  // checking touches no geometry
}

TEST_CASE("example: the LANGUAGE.md script runs its effects in order") {
  Fixture f;
  Diagnostics diagnostics;
  Log log;
  REQUIRE(f.interpreter.load("box.fish", language_example(), "", diagnostics));
  REQUIRE(f.interpreter.run(log, diagnostics));
  INFO(diagnostics.format());
  CHECK(diagnostics.empty());
  REQUIRE(log.lines.size() == 4);
  CHECK(log.lines[0] == "save <mesh stitch> box_rounded.obj");
  CHECK(log.lines[1] == "save <metrics noise> box_rounded.json");
  CHECK(log.lines[2] == "render <mesh stitch> box_rounded.png");
  CHECK(log.lines[3] ==
        "              noise(part, grid)  noise(result, edited)\n"
        "normal_noise              0.125                  0.125\n"
        "faces                     20000                  20000\n");
  // `crest()` calls the builtin although a binding is named crest; noise(result, edited) is
  // computed once for save and report.
  CHECK(f.calls.count["crest"] == 1);
  CHECK(f.calls.count["noise"] == 2);
  CHECK(f.calls.count["trajectory"] == 5);
}

TEST_CASE("example: after -D radius=0.4 only edited and result re-evaluate") {
  Fixture f;
  Diagnostics diagnostics;
  Log log;
  REQUIRE(f.interpreter.load("box.fish", language_example(), "", diagnostics));
  REQUIRE(f.interpreter.run(log, diagnostics));
  const auto first = computed(f.interpreter);
  CHECK(first.count("part") == 1);
  CHECK(first.count("grid") == 1);
  f.calls.count.clear();

  REQUIRE(f.interpreter.set_param("radius=0.4", diagnostics));
  REQUIRE(f.interpreter.run(log, diagnostics));
  INFO(diagnostics.format());
  CHECK(computed(f.interpreter) ==
        std::set<std::string>{"radius", "edited", "result", "noise(result, edited)"});
  CHECK(f.calls.count ==
        std::map<std::string, int>{{"fillet", 1}, {"noise", 1}, {"reshape", 1}, {"stitch", 1}});

  f.calls.count.clear();
  REQUIRE(f.interpreter.run(log, diagnostics));  // nothing changed: everything is cached
  CHECK(computed(f.interpreter).empty());
  CHECK(f.calls.count.empty());
}

TEST_CASE("example: examples/round.fish is the LANGUAGE.md script, word for word") {
  std::ifstream in(FISHBONE_SOURCE_DIR "/examples/round.fish", std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  CHECK(buffer.str().find(language_example()) != std::string::npos);
}
