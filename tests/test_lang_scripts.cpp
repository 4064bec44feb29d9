// Runs every tests/lang_scripts/*.fish with its inline expectations (the style of Wren and
// Crafting Interpreters):
//   # expect: TEXT            a line the run's effects print, in order (see RecordingHost)
//   # expect error: HEADER    a diagnostic, "file:line:col: error: message", in order
//   # expect warning: HEADER  (and "# expect note: HEADER") likewise
//   # define: NAME=VALUE      a -D override applied before the run
// Diagnostics of every kind must match exactly; a script with an error runs no effect.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lang/interpreter.h"
#include "lang/modules.h"
#include "lang_scripts/fake_geometry.h"

using namespace fishbone::lang;
namespace fs = std::filesystem;

namespace {

// Prints one line per effect: `report` one line per value (its display form), `save` and
// `render` "saved VALUE to PATH" / "rendered VALUE to PATH".
class RecordingHost : public EffectHost {
 public:
  void save(const Value& value, const std::string& path, const EffectContext&) override {
    lines.push_back(fmt::format("saved {} to {}", to_display(value), path));
  }
  void render(const Value& value, const std::string& path, const EffectContext&) override {
    lines.push_back(fmt::format("rendered {} to {}", to_display(value), path));
  }
  void report(const std::vector<ReportItem>& items, const EffectContext&) override {
    for (const auto& item : items) lines.push_back(to_display(item.value));
  }
  std::vector<std::string> lines;
};

struct Expectations {
  std::vector<std::string> output;
  std::vector<std::string> diagnostics;
  std::vector<std::string> defines;
};

Expectations expectations_of(const std::string& text) {
  Expectations expected;
  std::istringstream lines(text);
  std::string line;
  const std::vector<std::pair<std::string, std::string>> diagnostic_markers = {
      {"# expect error: ", ""}, {"# expect warning: ", ""}, {"# expect note: ", ""}};
  while (std::getline(lines, line)) {
    const auto at = line.find("# expect");
    const auto define = line.find("# define: ");
    if (define != std::string::npos) expected.defines.push_back(line.substr(define + 10));
    if (at == std::string::npos) continue;
    const std::string marker = line.substr(at);
    if (marker.rfind("# expect: ", 0) == 0) {
      expected.output.push_back(marker.substr(10));
    } else {
      for (const auto& [prefix, unused] : diagnostic_markers) {
        if (marker.rfind(prefix, 0) == 0)
          expected.diagnostics.push_back(marker.substr(prefix.size()));
      }
    }
  }
  return expected;
}

std::string read_file(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += "  " + line + "\n";
  return text;
}

// An embedded module, as stdlib would provide one.
const char* profiles_module = R"(# embedded test module
fn chamfer(d) = d * 2
fn rounded(r = 1) = r + 0.5
half_pi = pi / 2
)";

struct Outcome {
  std::vector<std::string> diagnostics;
  std::vector<std::string> output;
  std::string formatted;
};

Outcome run_script(const fs::path& path, const Expectations& expected) {
  fake::World world;
  world.inputs["mesh.obj"] = "v 0 0 0";
  const BuiltinTable table = fake::fake_table(world);
  MapModuleProvider embedded;
  embedded.add("profiles", profiles_module);
  FolderModuleProvider modules(&embedded);
  Interpreter interpreter(table, modules);
  Diagnostics diagnostics;
  RecordingHost host;
  if (interpreter.load(path.filename().string(), read_file(path), path.parent_path().string(),
                       diagnostics)) {
    bool defined = true;
    for (const auto& define : expected.defines)
      defined &= interpreter.set_param(define, diagnostics);
    if (defined) interpreter.run(host, diagnostics);
  }
  Outcome outcome;
  for (const auto& diagnostic : diagnostics.entries())
    outcome.diagnostics.push_back(diagnostic_header(diagnostic));
  outcome.output = host.lines;
  outcome.formatted = diagnostics.format();
  return outcome;
}

std::vector<fs::path> scripts() {
  std::vector<fs::path> paths;
  for (const auto& entry :
       fs::directory_iterator(fs::path(FISHBONE_SOURCE_DIR) / "tests" / "lang_scripts")) {
    if (entry.path().extension() == ".fish") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

}  // namespace

TEST_CASE("scripts: every script in tests/lang_scripts meets its inline expectations") {
  const auto paths = scripts();
  REQUIRE(paths.size() >= 20);
  for (const auto& path : paths) {
    DYNAMIC_SECTION(path.filename().string()) {
      const std::string text = read_file(path);
      const Expectations expected = expectations_of(text);
      const Outcome outcome = run_script(path, expected);
      INFO("script " << path.filename().string() << "\nexpected diagnostics:\n"
                     << joined(expected.diagnostics) << "actual diagnostics:\n"
                     << outcome.formatted << "expected output:\n"
                     << joined(expected.output) << "actual output:\n"
                     << joined(outcome.output));
      CHECK(outcome.diagnostics == expected.diagnostics);
      CHECK(outcome.output == expected.output);
      // A script must expect something: a test that checks nothing cannot fail.
      CHECK(expected.output.size() + expected.diagnostics.size() > 0);
    }
  }
}
