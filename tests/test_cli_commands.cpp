// The fishbone command as a user meets it: subcommands, exit statuses (0 done, 1 an error in the
// input or the geometry, 2 a usage error), messages, and files written whole or not at all.
#include <catch2/catch.hpp>

#include "tests/cli_support.h"

using fishbone::test::read_file;
using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;
using fishbone::test::write_file;

namespace {
const std::string data = FISHBONE_DATA_DIR;
}

TEST_CASE("cli: --version, --help and usage errors") {
  ScratchFolder folder("cli-usage");
  auto version = run_fishbone("--version", folder.path());
  CHECK(version.status == 0);
  CHECK(version.out == "fishbone " FISHBONE_VERSION "\n");

  auto help = run_fishbone("--help", folder.path());
  CHECK(help.status == 0);
  for (const char* subcommand : {"run", "check", "metrics", "render", "generate"})
    CHECK(help.out.find(subcommand) != std::string::npos);

  CHECK(run_fishbone("metrics --help", folder.path()).status == 0);
  CHECK(run_fishbone("", folder.path()).status == 2);
  CHECK(run_fishbone("frobnicate", folder.path()).status == 2);
  CHECK(run_fishbone("metrics", folder.path()).status == 2);
  CHECK(run_fishbone("metrics x.off --no-such-flag", folder.path()).status == 2);
  CHECK(run_fishbone("render x.off", folder.path()).status == 2);  // -o is required
}

TEST_CASE("cli: metrics of every real mesh in data/, text and JSON, no NaN") {
  ScratchFolder folder("cli-metrics");
  for (const char* name : {"fandisk.off", "joint.off", "part.off", "anchor_dense.off"}) {
    INFO(name);
    auto text = run_fishbone("metrics '" + data + "/" + name + "'", folder.path());
    CHECK(text.status == 0);
    CHECK(text.out.find("normal noise") != std::string::npos);
    CHECK(text.out.find("closed, manifold") != std::string::npos);
    auto json = run_fishbone("metrics --json '" + data + "/" + name + "'", folder.path());
    CHECK(json.status == 0);
    CHECK(json.err.empty());
    CHECK(json.out.find("\"normal_noise\": ") != std::string::npos);
    CHECK(json.out.find("\"genus\": ") != std::string::npos);
    CHECK(json.out.find("nan") == std::string::npos);
    CHECK(json.out.find("null") == std::string::npos);
  }
}

TEST_CASE("cli: metrics --reference compares with a ground-truth mesh, text and JSON") {
  ScratchFolder folder("cli-reference");
  const std::string clean = "'" + data + "/fandisk.off'";
  auto self = run_fishbone("metrics --json " + clean + " --reference " + clean, folder.path());
  CHECK(self.status == 0);
  CHECK(self.out.find("\"reference\": {") != std::string::npos);
  CHECK(self.out.find("\"sharp_edges\": 699") != std::string::npos);
  CHECK(self.out.find("\"within_fraction\": 1") != std::string::npos);
  CHECK(self.out.find("nan") == std::string::npos);
  auto text = run_fishbone(
      "metrics '" + data + "/fandisk_remeshed.off' --reference " + clean + " --band 0.02",
      folder.path());
  CHECK(text.status == 0);
  CHECK(text.out.find("against reference") != std::string::npos);
  CHECK(text.out.find("band 0.02") != std::string::npos);
  auto missing = run_fishbone("metrics " + clean + " --reference nowhere.off", folder.path());
  CHECK(missing.status == 1);
  CHECK(missing.err.find("nowhere.off") != std::string::npos);
  CHECK(run_fishbone("metrics " + clean + " --reference " + clean + " --band -1", folder.path())
            .status == 2);
}

TEST_CASE("cli: the builtin compare(mesh, reference) reports the same figures as metrics") {
  ScratchFolder folder("cli-compare");
  write_file(folder / "c.fish", "a = load(\"" + data +
                                    "/fandisk.off\")\n"
                                    "c = compare(a, a, band = 0.02)\n"
                                    "report c.band.angle_degrees, c.whole.distance\n");
  auto run = run_fishbone("run c.fish --allow-path '" + data + "'", folder.path());
  CHECK(run.status == 0);
  CHECK(run.out.find("within_fraction") != std::string::npos);
  CHECK(run.out.find("relative_max") != std::string::npos);
  write_file(folder / "bad.fish", "a = load(\"" + data +
                                      "/fandisk.off\")\n"
                                      "report compare(a, a, near = [(0, 0, 0)])\n");
  auto bad = run_fishbone("run bad.fish --allow-path '" + data + "'", folder.path());
  CHECK(bad.status == 1);
  CHECK(bad.err.find("near") != std::string::npos);
}

TEST_CASE("cli: a profile that leaves the rib's neighbourhood is an error naming the rib") {
  // Issue 10: sharp() on fandisk_remeshed's edge x = 0.4603 with a grid wider than the end face
  // below it (sides offset from the backbone, so they know nothing of the second edge there):
  // the tangents of rib 19 were taken on the second edge and the corner landed far away (a
  // spike 77 units long in the run, exit 0). Now an error, nothing written.
  ScratchFolder folder("cli-spike");
  write_file(
      folder / "spike.fish",
      "use \"profiles\"\n"
      "part = load(\"" +
          data +
          "/fandisk_remeshed.off\")\n"
          "picked = backbone(part, through = [(0.455, 0.25, 0.28), (0.455, 0.25, -0.1), "
          "(0.455, 0.25, -0.47)])\n"
          "ribs = cut(part, snap(picked, cut(part, picked, count = 40, reach = 0.11)), count = 40, "
          "reach = 0.11)\n"
          "grid = resample(ribs, trajectory(ribs, offset(-0.055)), trajectory(ribs, "
          "offset(0.055)), "
          "samples = 9)\n"
          "edited = reshape(grid, trajectory(ribs, offset(-0.04125)), "
          "trajectory(ribs, offset(0.04125)), sharp())\n"
          "save stitch(part, edited) to \"spike.off\"\n");
  auto run = run_fishbone("run spike.fish --allow-path '" + data + "' --out out", folder.path());
  CHECK(run.status == 1);
  CHECK(run.err.find("reshape: rib 19 (t = 0.4872): the sharp profile leaves the rib's "
                     "neighbourhood") != std::string::npos);
  CHECK(!std::filesystem::exists(folder / "out" / "spike.off"));
}

TEST_CASE("cli: run prints a builtin's remarks, --quiet leaves them out") {
  ScratchFolder folder("cli-remarks");
  write_file(folder / "snap.fish",
             "part = blend_box(size = (4, 2, 2), blend = 0.3, faces = 4000, sampling = \"random\", "
             "seed = 3)\n"
             "picked = backbone(part, through = [(-1.5, 0.95, 0.95), (1.5, 0.95, 0.95)])\n"
             "snapped = snap(picked, cut(part, picked, count = 20, reach = 0.8))\n"
             "report snapped\n");
  auto loud = run_fishbone("run snap.fish", folder.path());
  CHECK(loud.status == 0);
  CHECK(loud.err.find("snap.fish:3:11: remark: snap converged in ") != std::string::npos);
  auto quiet = run_fishbone("run snap.fish -q", folder.path());
  CHECK(quiet.status == 0);
  CHECK(quiet.err.find("remark") == std::string::npos);
  CHECK(quiet.out == loud.out);
  // The same snap inside a module's function: the module's business, no remark.
  write_file(
      folder / "snapping.fish",
      "fn snapped(part, picked) = snap(picked, cut(part, picked, count = 20, reach = 0.8))\n");
  write_file(folder / "module.fish",
             "use \"snapping\"\n"
             "part = blend_box(size = (4, 2, 2), blend = 0.3, faces = 4000, sampling = \"random\", "
             "seed = 3)\n"
             "report snapped(part, backbone(part, through = [(-1.5, 0.95, 0.95), (1.5, 0.95, "
             "0.95)]))\n");
  auto inside = run_fishbone("run module.fish", folder.path());
  CHECK(inside.status == 0);
  CHECK(inside.err.find("remark") == std::string::npos);
  CHECK(inside.out.find("snap.rounds") != std::string::npos);
}

TEST_CASE("cli: a missing or broken mesh is an error naming the file, exit status 1") {
  ScratchFolder folder("cli-broken");
  auto missing = run_fishbone("metrics nowhere.off", folder.path());
  CHECK(missing.status == 1);
  CHECK(missing.err.find("nowhere.off") != std::string::npos);

  write_file(folder / "broken.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 zero\n3 0 1 2\n");
  auto broken = run_fishbone("metrics broken.off", folder.path());
  CHECK(broken.status == 1);
  CHECK(broken.err.find("broken.off:5") != std::string::npos);

  // A usable mesh with defects: warnings on stderr, exit 0; --strict makes them errors.
  write_file(folder / "open.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  auto open = run_fishbone("metrics open.off", folder.path());
  CHECK(open.status == 0);
  CHECK(open.err.find("warning") != std::string::npos);
  CHECK(run_fishbone("metrics --strict open.off", folder.path()).status == 1);
}

TEST_CASE("cli: render writes the same PNG bytes twice, a failed render writes nothing") {
  ScratchFolder folder("cli-render");
  const std::string fandisk = "'" + data + "/fandisk.off'";
  REQUIRE(run_fishbone("render " + fandisk + " -o a.png --width 320 --height 240", folder.path())
              .status == 0);
  REQUIRE(run_fishbone("render " + fandisk + " -o b.png --width 320 --height 240", folder.path())
              .status == 0);
  const std::string a = read_file(folder / "a.png");
  CHECK(a.substr(1, 3) == "PNG");
  CHECK(a == read_file(folder / "b.png"));

  CHECK(run_fishbone("render " + fandisk + " -o c.jpg", folder.path()).status == 1);
  CHECK(run_fishbone("render " + fandisk + " -o missing/c.png", folder.path()).status == 1);
  CHECK(!std::filesystem::exists(folder / "c.jpg"));
  CHECK(!std::filesystem::exists(folder / "missing"));
}

TEST_CASE("cli: generate writes a shape, the same seed gives the same bytes") {
  ScratchFolder folder("cli-generate");
  REQUIRE(run_fishbone("generate crease --faces 2000 --sampling random --seed 3 -o a.obj",
                       folder.path())
              .status == 0);
  REQUIRE(run_fishbone("generate crease --faces 2000 --sampling random --seed 3 -o b.obj",
                       folder.path())
              .status == 0);
  REQUIRE(run_fishbone("generate crease --faces 2000 --sampling random --seed 4 -o c.obj",
                       folder.path())
              .status == 0);
  CHECK(read_file(folder / "a.obj") == read_file(folder / "b.obj"));
  CHECK(read_file(folder / "a.obj") != read_file(folder / "c.obj"));
  CHECK(run_fishbone("generate crease --sampling sideways -o d.obj", folder.path()).status == 2);
  auto bad = run_fishbone("generate blend_box --blend 5 -o d.obj", folder.path());
  CHECK(bad.status == 1);
  CHECK(bad.err.find("blend") != std::string::npos);
  // A geom::ArgumentError prints its own complete message, nothing added.
  CHECK(bad.err == "fishbone: error: blend_box: blend must be < min(size)/2 = 1 (got 5)\n");
  CHECK(!std::filesystem::exists(folder / "d.obj"));
}

TEST_CASE("cli: docs/builtins.md is the current output of `fishbone builtins --markdown`") {
  ScratchFolder folder("cli-builtins");
  auto listing = run_fishbone("builtins --markdown", folder.path());
  REQUIRE(listing.status == 0);
  CHECK(listing.out.find("### `blend_box(") != std::string::npos);
  CHECK(listing.out.find("### `reshape(") != std::string::npos);
  // When this fails after a change to a builtin: fishbone builtins --markdown > docs/builtins.md
  CHECK(listing.out == read_file(FISHBONE_SOURCE_DIR "/docs/builtins.md"));
}

TEST_CASE("cli: metrics --json says repaired only when the reader repaired something") {
  ScratchFolder folder("cli-repaired");
  auto clean = run_fishbone("metrics --json '" + data + "/fandisk.off'", folder.path());
  CHECK(clean.status == 0);
  CHECK(clean.out.find("\"repaired\": false") != std::string::npos);
  CHECK(clean.out.find("\"repaired\": true") == std::string::npos);
  // A tetrahedron with one degenerate face added (a repeated corner): removed, so repaired.
  write_file(folder / "tet.off",
             "OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n"
             "3 0 0 1\n");
  auto defect = run_fishbone("metrics --json tet.off", folder.path());
  CHECK(defect.status == 0);
  CHECK(defect.out.find("\"degenerate_faces\": 1") != std::string::npos);
  CHECK(defect.out.find("\"repaired\": true") != std::string::npos);
  write_file(folder / "tet.off",
             "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n");
  CHECK(run_fishbone("metrics --json tet.off", folder.path()).out.find("\"repaired\": false") !=
        std::string::npos);
}

TEST_CASE("cli: warnings raised inside a module are summed up at the script's call") {
  ScratchFolder folder("cli-module-warnings");
  // A mesh with two isolated vertices and a hole: load warns twice per call.
  write_file(folder / "t.off", "OFF\n5 1 0\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n6 6 6\n3 0 1 2\n");
  write_file(folder / "lib.fish", "fn get(p) = load(p)\n");
  write_file(folder / "s.fish",
             "use \"lib\"\nparts = map([1, 2], i => get(\"t.off\"))\nreport len(parts)\n");
  const auto summary = run_fishbone("run s.fish -q", folder.path());
  INFO(summary.err);
  REQUIRE(summary.status == 0);
  CHECK(summary.err.find("s.fish:2:26: warning: 4 warnings inside 'get' (lib.fish): 4 from load; "
                         "the first: t.off: 2 isolated vertices removed\n") == 0);
  CHECK(summary.err.find("lib.fish:") == std::string::npos);
  CHECK(summary.err.find("note: `fishbone run --all-warnings` lists each") != std::string::npos);
  const auto each = run_fishbone("run s.fish -q --all-warnings", folder.path());
  INFO(each.err);
  REQUIRE(each.status == 0);
  std::size_t raised = 0, notes = 0;
  for (std::size_t at = each.err.find("lib.fish:1:13: warning: t.off: "); at != std::string::npos;
       at = each.err.find("lib.fish:1:13: warning: t.off: ", at + 1))
    ++raised;
  for (std::size_t at = each.err.find("s.fish:2:26: note: in fn 'get' called from here");
       at != std::string::npos;
       at = each.err.find("s.fish:2:26: note: in fn 'get' called from here", at + 1))
    ++notes;
  CHECK(raised == 4);
  CHECK(notes == 4);
}
