// `fishbone run` and `fishbone check` end to end: replays write the same bytes, a changed param
// writes a different mesh, a failing run writes no file, diagnostics have the
// file:line:col form, and the bundled examples run.
#include <catch2/catch.hpp>

#include <map>
#include <sstream>

#include "tests/cli_support.h"

using fishbone::test::read_file;
using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;
using fishbone::test::write_file;

namespace {

const std::string resample_script = R"(param samples = 9
part   = crease(angle = 100, faces = 4000, sampling = "random", seed = 5)
spine  = backbone(part, through = [(-0.7, 0.02, -0.01), (0.7, 0.02, -0.01)])
ribs   = cut(part, spine, count = 20, reach = 0.6)
crest  = trajectory(ribs, crest())
left   = trajectory(ribs, offset(-0.4, from = crest))
right  = trajectory(ribs, offset(0.4, from = crest))
grid   = resample(ribs, left, right, samples = samples)
result = stitch(part, grid)
save result to "result.obj"
save noise(result, grid) to "noise.json"
report noise(part, grid), noise(result, grid)
)";

}  // namespace

TEST_CASE("script: a run twice writes identical bytes, -D changes the result") {
  ScratchFolder folder("script-replay");
  write_file(folder / "crease.fish", resample_script);
  auto first = run_fishbone("run crease.fish --out one", folder.path());
  INFO(first.err);
  REQUIRE(first.status == 0);
  CHECK(first.out.find("normal_noise") != std::string::npos);
  REQUIRE(run_fishbone("run crease.fish --out two", folder.path()).status == 0);
  const std::string mesh = read_file(folder / "one/result.obj");
  CHECK(!mesh.empty());
  CHECK(mesh == read_file(folder / "two/result.obj"));
  CHECK(read_file(folder / "one/noise.json") == read_file(folder / "two/noise.json"));
  // Provenance: version and script hash, never a timestamp.
  CHECK(mesh.find("# made by fishbone " FISHBONE_VERSION " from crease.fish") == 0);

  REQUIRE(run_fishbone("run crease.fish --out three -D samples=13", folder.path()).status == 0);
  const std::string variant = read_file(folder / "three/result.obj");
  CHECK(variant != mesh);
  CHECK(variant.find("-D samples=13") != std::string::npos);
}

TEST_CASE("script: a failing run writes no file and reports file:line:col") {
  ScratchFolder folder("script-failure");
  // The reach is far too small for the ribs: an error in geometric terms at the call of cut.
  std::string script = resample_script;
  script.replace(script.find("reach = 0.6"), 11, "reach = 1e-9");
  write_file(folder / "bad.fish", script);
  auto run = run_fishbone("run bad.fish --out out", folder.path());
  CHECK(run.status == 1);
  CHECK(run.err.find("bad.fish:4:") != std::string::npos);
  CHECK(run.err.find("error:") != std::string::npos);
  CHECK(!std::filesystem::exists(folder / "out/result.obj"));
  CHECK(!std::filesystem::exists(folder / "out/noise.json"));
}

TEST_CASE("script: check finds errors without geometry, -D of an unknown param is an error") {
  ScratchFolder folder("script-check");
  write_file(folder / "good.fish", resample_script);
  CHECK(run_fishbone("check good.fish", folder.path()).status == 0);
  write_file(folder / "typo.fish", "part = blend_bx(faces = 1000)\nsave part to \"x.obj\"\n");
  auto typo = run_fishbone("check typo.fish", folder.path());
  CHECK(typo.status == 1);
  CHECK(typo.err.find("typo.fish:1:8: error:") != std::string::npos);
  CHECK(typo.err.find("blend_box") != std::string::npos);  // the suggestion
  CHECK(run_fishbone("run good.fish -D nosuch=3", folder.path()).status != 0);
  CHECK(run_fishbone("run missing.fish", folder.path()).status == 1);
}

TEST_CASE("script: the bundled anti-aliasing example runs and lowers the normal noise") {
  ScratchFolder folder("script-example");
  auto run = run_fishbone("run '" FISHBONE_SOURCE_DIR "/examples/anti_alias.fish' --out out",
                          folder.path());
  INFO(run.err);
  REQUIRE(run.status == 0);
  for (const char* file : {"anti_alias.obj", "anti_alias_before.obj", "anti_alias.json",
                           "anti_alias.png", "anti_alias_before.png"})
    CHECK(std::filesystem::file_size(folder / "out" / file) > 0);
}

TEST_CASE(
    "script: a sweep writes one folder per variant, equal to plain -D runs, sharing the cache") {
  ScratchFolder folder("script-sweep");
  write_file(folder / "crease.fish", resample_script);
  auto sweep =
      run_fishbone("run crease.fish --out sweep --sweep samples=7,9,11 --timings", folder.path());
  INFO(sweep.err);
  REQUIRE(sweep.status == 0);
  for (const char* samples : {"7", "9", "11"}) {
    INFO(samples);
    REQUIRE(run_fishbone(
                std::string("run crease.fish --out plain") + samples + " -D samples=" + samples,
                folder.path())
                .status == 0);
    const std::string variant =
        read_file(folder / ("sweep/samples=" + std::string(samples)) / "result.obj");
    CHECK(!variant.empty());
    CHECK(variant == read_file(folder / ("plain" + std::string(samples)) / "result.obj"));
  }
  // The generator, the ribs and the trajectories are evaluated once: the later variants take
  // them from the cache (the --timings record of each variant).
  std::size_t part_computed = 0, part_cached = 0, grid_computed = 0;
  std::istringstream lines(sweep.err);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  part ", 0) == 0)
      (line.find("computed") != std::string::npos ? part_computed : part_cached)++;
    if (line.rfind("  grid ", 0) == 0 && line.find("computed") != std::string::npos)
      ++grid_computed;
  }
  CHECK(part_computed == 1);
  CHECK(part_cached == 2);
  CHECK(grid_computed == 3);
  const std::string summary = read_file(folder / "sweep/sweep.json");
  CHECK(summary.find("\"name\": \"samples=11\"") != std::string::npos);
  CHECK(summary.find("\"normal_noise\"") != std::string::npos);
  CHECK(!read_file(folder / "sweep/sweep.txt").empty());
}

TEST_CASE("script: parameter sets from a file, one by name or all as variants") {
  ScratchFolder folder("script-sets");
  write_file(folder / "crease.fish", resample_script);
  write_file(folder / "sets.json", R"({"fileFormatVersion": "1", "parameterSets": {
      "coarse": {"samples": "7"}, "fine": {"samples": 11}}})");
  REQUIRE(run_fishbone("run crease.fish -p sets.json --out all", folder.path()).status == 0);
  CHECK(std::filesystem::exists(folder / "all/coarse/result.obj"));
  CHECK(std::filesystem::exists(folder / "all/fine/result.obj"));
  REQUIRE(run_fishbone("run crease.fish -p sets.json -P fine --out one", folder.path()).status ==
          0);
  REQUIRE(run_fishbone("run crease.fish -D samples=11 --out plain", folder.path()).status == 0);
  CHECK(read_file(folder / "one/result.obj") == read_file(folder / "plain/result.obj"));
  CHECK(read_file(folder / "all/fine/result.obj") == read_file(folder / "plain/result.obj"));
  auto unknown = run_fishbone("run crease.fish -p sets.json -P medium", folder.path());
  CHECK(unknown.status == 1);
  CHECK(unknown.err.find("coarse, fine") != std::string::npos);
}

namespace {

// The script of LANGUAGE.md, as docs/language.md quotes it word for word (its first fish block).
std::string language_example() {
  const std::string text = read_file(FISHBONE_SOURCE_DIR "/docs/language.md");
  const auto start = text.find("```fish\n") + 8;
  return text.substr(start, text.find("```", start) - start);
}

}  // namespace

TEST_CASE(
    "script: the LANGUAGE.md example runs as written, a radius change re-evaluates only edited and "
    "result") {
  ScratchFolder folder("script-language");
  const std::string script = language_example();
  REQUIRE(script.find("reshape(grid, inner[0], inner[1], fillet(radius))") != std::string::npos);
  write_file(folder / "box.fish", script);
  auto first = run_fishbone("run box.fish --out a", folder.path());
  INFO(first.err);
  REQUIRE(first.status == 0);
  REQUIRE(run_fishbone("run box.fish --out b", folder.path()).status == 0);
  const std::string mesh = read_file(folder / "a/box_rounded.obj");
  CHECK(mesh == read_file(folder / "b/box_rounded.obj"));
  CHECK(read_file(folder / "a/box_rounded.png") == read_file(folder / "b/box_rounded.png"));
  CHECK(read_file(folder / "a/box_rounded.json") == read_file(folder / "b/box_rounded.json"));

  REQUIRE(run_fishbone("run box.fish --out c -D radius=0.4", folder.path()).status == 0);
  CHECK(read_file(folder / "c/box_rounded.obj") != mesh);

  // One process, three radii: three folders equal to three -D runs, byte for byte; the
  // generator, the ribs and the trajectories are computed once, and every later variant
  // computes only what radius reaches.
  auto sweep =
      run_fishbone("run box.fish --out sweep --sweep radius=0.25,0.3,0.4 --timings", folder.path());
  REQUIRE(sweep.status == 0);
  REQUIRE(run_fishbone("run box.fish --out d -D radius=0.25", folder.path()).status == 0);
  REQUIRE(run_fishbone("run box.fish --out e -D radius=0.3", folder.path()).status == 0);
  CHECK(read_file(folder / "sweep/radius=0.25/box_rounded.obj") ==
        read_file(folder / "d/box_rounded.obj"));
  CHECK(read_file(folder / "sweep/radius=0.3/box_rounded.obj") ==
        read_file(folder / "e/box_rounded.obj"));
  CHECK(read_file(folder / "sweep/radius=0.4/box_rounded.obj") ==
        read_file(folder / "c/box_rounded.obj"));
  CHECK(read_file(folder / "d/box_rounded.obj") != read_file(folder / "e/box_rounded.obj"));
  std::map<std::string, int> computed_count;
  {
    std::istringstream lines(sweep.err);
    for (std::string line; std::getline(lines, line);) {
      std::istringstream words(line);
      std::string name, outcome;
      words >> name >> outcome;
      if (outcome == "computed") ++computed_count[name];
    }
  }
  for (const char* once : {"part", "spine", "ribs", "crest", "left", "right", "grid", "inner"})
    CHECK(computed_count[once] == 1);
  for (const char* each : {"radius", "edited", "result"}) CHECK(computed_count[each] == 3);
  const std::string second = sweep.err.substr(sweep.err.rfind("timings:"));
  std::vector<std::string> computed;
  std::istringstream lines(second);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string name, outcome;
    words >> name >> outcome;
    if (outcome == "computed" && name.find('(') == std::string::npos) computed.push_back(name);
  }
  CHECK(computed == std::vector<std::string>{"radius", "edited", "result"});
}

TEST_CASE("script: the report docs/language.md prints is the one the example prints") {
  ScratchFolder folder("script-language-report");
  write_file(folder / "box.fish", language_example());
  auto run = run_fishbone("run box.fish --out a -q", folder.path());
  INFO(run.err);
  REQUIRE(run.status == 0);
  // The block that starts with the report's header: every line of it but "..." is a line the
  // run printed, word for word.
  const std::string text = read_file(FISHBONE_SOURCE_DIR "/docs/language.md");
  const auto header = text.find("noise(part, grid)          noise(result, edited)\n");
  REQUIRE(header != std::string::npos);
  const auto start = text.rfind('\n', header) + 1;
  const std::string block = text.substr(start, text.find("```", start) - start);
  std::istringstream lines(block);
  std::size_t checked = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line == "...") continue;
    INFO(line);
    CHECK(run.out.find(line + "\n") != std::string::npos);
    ++checked;
  }
  CHECK(checked >= 9);
}
