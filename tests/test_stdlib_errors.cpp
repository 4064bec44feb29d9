// Errors of the stdlib builtins as a script writer sees them: every precondition is checked once,
// by the geometry core, and its geom::ArgumentError is reported at the argument it names (at the
// call when the builtin has no parameter of that name); one test per precondition pins the text
// and the position.

#include <catch2/catch.hpp>

#include <memory>
#include <sstream>
#include <string>

#include "lang/diagnostics.h"
#include "lang/interpreter.h"
#include "lang/modules.h"
#include "stdlib/stdlib.h"

using namespace fishbone;

namespace {

const char* const setup =
    R"(part  = crease(angle = 100, faces = 2000, sampling = "random", seed = 5)
spine = backbone(part, through = [(-0.7, 0.02, -0.01), (0.7, 0.02, -0.01)])
ribs  = cut(part, spine, count = 12, reach = 0.6)
crest = trajectory(ribs, crest())
side  = trajectory(ribs, offset(0.3, from = crest))
)";

// The first error of evaluating `line` (the sixth line, after `setup`), as
// "file:line:col: error: message", or "(no error)".
std::string error_of(const std::string& line) {
  const auto builtins = stdlib::make_builtins();
  lang::MapModuleProvider embedded = stdlib::embedded_modules();
  lang::FolderModuleProvider modules{&embedded};
  lang::Interpreter interpreter{*builtins, modules};
  lang::Diagnostics diagnostics;
  REQUIRE(interpreter.load("bad.fish", setup + line + "\n", ".", diagnostics));
  REQUIRE(interpreter.check(diagnostics));
  if (interpreter.evaluate_all(diagnostics)) return "(no error)";
  std::istringstream lines(diagnostics.format());
  for (std::string text; std::getline(lines, text);)
    if (text.find(": error: ") != std::string::npos) return text;
  return "(no error line)";
}

}  // namespace

TEST_CASE("stdlib errors: a geometry precondition is reported at the argument it names") {
  CHECK(error_of("x = cut(part, spine, count = 12, reach = -1)") ==
        "bad.fish:6:42: error: reach must be > 0, got -1");
  CHECK(error_of("x = cut(part, spine, count = 1, reach = 0.6)") ==
        "bad.fish:6:30: error: stations: count must be at least 2, got 1");
  CHECK(error_of("x = cut(part, spine, step = 0, reach = 0.6)") ==
        "bad.fish:6:29: error: stations: step must be > 0, got 0");
  CHECK(error_of("x = cut(part, spine, adaptive = -5, reach = 0.6)") ==
        "bad.fish:6:33: error: stations: adaptive angle must be > 0 degrees, got -5");
  CHECK(error_of("x = snap(spine, ribs, tolerance = 0)") ==
        "bad.fish:6:35: error: snap: tolerance must be > 0, got 0");
  CHECK(error_of("x = untangle(ribs, width = -0.1)") ==
        "bad.fish:6:28: error: untangle: width must be > 0, got -0.1");
  CHECK(error_of("x = untangle(ribs, width = 0.1, filter = -1)") ==
        "bad.fish:6:42: error: untangle: filter must be >= 0 (0: the default), got -1");
  CHECK(error_of("x = crest(window = -1)") ==
        "bad.fish:6:20: error: crest: the window must be >= 0 (0: the default), got -1");
  CHECK(error_of("x = through([(0, 0, 0)])") ==
        "bad.fish:6:13: error: through: needs at least 2 points (got 1)");
  CHECK(error_of("x = resample(ribs, crest, side, samples = 1)") ==
        "bad.fish:6:43: error: grid: needs at least 2 samples per rib, got 1");
  CHECK(error_of("x = smooth(resample(ribs, crest, side, samples = 9), weight = 1.5)") ==
        "bad.fish:6:63: error: smooth: weight must be in (0, 1], got 1.5");
  CHECK(error_of("x = backbone(part, through = [(0, 0, 0)])") ==
        "bad.fish:6:30: error: backbone: needs at least 2 points, got 1");
  CHECK(error_of("x = backbone(part, through = [(-0.7, 0, 0), (0.7, 0, 0)], smoothing = 0.5)") ==
        "bad.fish:6:71: error: backbone: smoothing applies to fit = approximate only");
  CHECK(error_of("x = backbone(part, through = [(-0.7, 0, 0), (0.7, 0, 0)], fit = \"approximate\", "
                 "smoothing = -1)") ==
        "bad.fish:6:92: error: backbone: smoothing must be finite and >= 0");
}

TEST_CASE("stdlib errors: the generators' parameters are reported at their arguments") {
  CHECK(error_of("x = cylinder(radius = -1)") ==
        "bad.fish:6:23: error: cylinder: radius must be > 0 (got -1)");
  CHECK(error_of("x = blend_box(size = (4, 0, 2))") ==
        "bad.fish:6:22: error: blend_box: size[1] must be > 0 (got 0)");
  CHECK(error_of("x = crease(faces = 50)") ==
        "bad.fish:6:20: error: crease: face budget must be in [100, 50000000] (got 50)");
  CHECK(error_of("x = crease(sampling = \"jittered\")") ==
        "bad.fish:6:23: error: unknown sampling 'jittered': expected aligned, random or decimated");
}

TEST_CASE("stdlib errors: a count given as a negative number is an error at it") {
  CHECK(error_of("x = crease(faces = -5)") == "bad.fish:6:20: error: faces must be >= 0, not -5");
  CHECK(error_of("x = crease(seed = -1)") == "bad.fish:6:19: error: seed must be >= 0, not -1");
  // A name the builtin does not have (snap's `iterations` is SnapOptions::max_iterations): at
  // the call.
  CHECK(error_of("x = snap(spine, ribs, iterations = 0)") ==
        "bad.fish:6:5: error: snap: max_iterations must be >= 1");
}

TEST_CASE("stdlib errors: a grid's provenance decides what may follow it") {
  const std::string grid =
      "resample(ribs, trajectory(ribs, offset(-0.3, from = crest)), side, "
      "samples = 9)";
  const std::string reshaped = "reshape(" + grid +
                               ", trajectory(ribs, offset(-0.2, from = crest)), "
                               "trajectory(ribs, offset(0.2, from = crest)), fillet(0.05))";
  CHECK(error_of("use \"profiles\"\nx = smooth(" + grid + ")") == "(no error)");
  CHECK(error_of("use \"profiles\"\nx = smooth(" + reshaped + ")") ==
        "bad.fish:7:12: error: smooth keeps samples on the mesh's ribs, which would undo a "
        "reshape: smooth the grid before reshaping it");
}

TEST_CASE("stdlib errors: a profile element's fixed numbers are checked where they are written") {
  CHECK(error_of("x = arc(-0.5)") ==
        "bad.fish:6:9: error: arc element: its radius must be >= 0 (got -0.5)");
  CHECK(error_of("x = line(-1)") ==
        "bad.fish:6:10: error: line element: its length must be >= 0 (got -1)");
  CHECK(error_of("x = arc(0.2, turn = -30)") == "(no error)");  // a turn may be negative
  CHECK(error_of("x = arc(t => 0.1, turn = free())") == "(no error)");
}

TEST_CASE("stdlib errors: a trajectory must have been marched on the ribs it is used with") {
  const std::string other = "trajectory(cut(part, spine, count = 13, reach = 0.6), crest())";
  CHECK(error_of("x = untangle(ribs, width = 0.1, centre = " + other + ")") ==
        "bad.fish:6:42: error: this trajectory was marched on other ribs");
  CHECK(error_of("x = resample(ribs, " + other + ", side, samples = 9)") ==
        "bad.fish:6:20: error: this trajectory was marched on other ribs");
}

TEST_CASE("stdlib errors: resample's surface is \"faces\" or \"smooth\"") {
  CHECK(error_of("x = resample(ribs, crest, side, samples = 9, surface = \"smooth\")") ==
        "(no error)");
  CHECK(error_of("x = resample(ribs, crest, side, samples = 9, surface = \"spline\")") ==
        "bad.fish:6:56: error: unknown surface 'spline': expected \"faces\" (samples on the "
        "input's faces) or \"smooth\" (on a local smooth fit of the surface)");
}
