// Finding features from the language and the command line: the `features` builtin's records,
// `fishbone features` (text, JSON, --fish) and the repair script it writes, run as a user runs
// it: on the aliased fandisk it sharpens every crease found in one run, the result a closed
// 2-manifold of the input's genus.
#include <catch2/catch.hpp>

#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "geom/mesh/io.h"
#include "geom/mesh/validate.h"
#include "geom/metrics/compare.h"
#include "stdlib/feature_record.h"
#include "tests/cli_support.h"

using fishbone::test::read_file;
using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;
using fishbone::test::write_file;

namespace {

const std::string data = FISHBONE_DATA_DIR;

// The "angle mean" of a `fishbone metrics --reference` line that starts with `label`.
double mean_angle(const std::string& metrics, const std::string& label) {
  const std::size_t line = metrics.find("\n" + label);
  REQUIRE(line != std::string::npos);
  const std::size_t at = metrics.find("angle mean ", line);
  REQUIRE(at != std::string::npos);
  return std::stod(metrics.substr(at + 11));
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++count;
  return count;
}

}  // namespace

TEST_CASE("features: the builtin gives one record per feature, ready for a backbone") {
  ScratchFolder folder("features-builtin");
  write_file(
      folder / "box.fish",
      R"(part  = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
found = features(part)
first = found[0]
spine = backbone(part, through = first.through)
report len(found), first.kind, first.radius, first.closed, len(first.through) > 3, first.width > 0
save found to "found.json"
)");
  const auto result = run_fishbone("run box.fish --out out", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  CHECK(result.out.find("len(found)") != std::string::npos);
  CHECK(result.out.find("12") != std::string::npos);
  CHECK(result.out.find("blend") != std::string::npos);
  const std::string json = read_file(folder / "out/found.json");
  CHECK(count_of(json, "\"kind\": \"blend\"") == 12);
  for (const char* field : {"\"points\"", "\"through\"", "\"closed\"", "\"length\"", "\"angle\"",
                            "\"radius\"", "\"start\"", "\"end\"", "\"corner\"", "\"meets\"",
                            "\"room_left\"", "\"room_right\"", "\"spacing\"", "\"width\""})
    CHECK(json.find(field) != std::string::npos);
}

TEST_CASE("features: options out of range are errors at the argument") {
  ScratchFolder folder("features-errors");
  write_file(
      folder / "bad.fish",
      "part = crease(faces = 2000)\nfound = features(part, min_angle = 200)\nreport len(found)\n");
  auto result = run_fishbone("run bad.fish", folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.find(
            "bad.fish:2:36: error: min_angle must be an angle in degrees in [0, 180], not 200") !=
        std::string::npos);
  write_file(folder / "box.fish",
             "part = crease(faces = 2000)\nfound = features(part, region = [(0, 0, 0)])\nreport "
             "len(found)\n");
  result = run_fishbone("run box.fish", folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.find("the region is a box given by two corners") != std::string::npos);
}

TEST_CASE("features: fishbone features lists, writes JSON, and refuses what it cannot do") {
  ScratchFolder folder("features-cli");
  auto result =
      run_fishbone("features '" + data + "/fandisk_remeshed.off' --min-angle 60", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  CHECK(result.out.find("features\n") != std::string::npos);
  CHECK(result.out.find("crease") != std::string::npos);
  result = run_fishbone("features '" + data + "/anchor_remeshed.off' --json", folder.path());
  REQUIRE(result.status == 0);
  CHECK(result.out.rfind("[", 0) == 0);
  CHECK(count_of(result.out, "\"kind\": ") >= 20);
  result = run_fishbone("features '" + data + "/fandisk.off' --min-angle 90 --max-angle 60",
                        folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.find("--min-angle 90 is larger than --max-angle 60") != std::string::npos);
  result = run_fishbone("features '" + data + "/fandisk.off' --fish repair.txt", folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.find("must end in .fish") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(folder / "repair.txt"));
  // A script named like the module it uses would load itself.
  result = run_fishbone("features '" + data + "/fandisk.off' --fish repair.fish", folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.find("would load itself") != std::string::npos);
  result = run_fishbone("features missing.off", folder.path());
  CHECK(result.status == 1);
}

TEST_CASE("features: the written script sharpens every crease of the aliased fandisk in one run") {
  // As a user works: the mesh and the script in one folder (a script reads inside its folder).
  ScratchFolder folder("features-fish");
  std::filesystem::copy_file(data + "/fandisk_remeshed.off", folder / "fandisk_remeshed.off");
  auto result = run_fishbone(
      "features fandisk_remeshed.off --min-angle 60 --fish fandisk_repair.fish", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  const std::string script = read_file(folder / "fandisk_repair.fish");
  CHECK(script.find("use \"repair\"") != std::string::npos);
  CHECK(script.find("found = features(part, min_angle = 60)") != std::string::npos);
  const std::size_t found = count_of(script, "= sharpen(");
  CHECK(found >= 25);  // one binding per crease
  // Feature 1's mitred end at the narrow end face's corner: its last ribs cross the corner's
  // staircase at a grazing angle and the resampled grid folds (a face 170 degrees off); resample
  // refuses it, and the trial falls back to the narrower grid.
  CHECK(result.err.find("the repair of feature 1 with mitred corner ends fails (resample: the "
                        "grid folds between ribs") != std::string::npos);
  CHECK(script.find("\nrepaired_1 = sharpen(repaired_0, found[1], mitred = true, width = 0.7 * "
                    "found[1].width)") != std::string::npos);
  // (Feature 20's mitred start at its corner with feature 12 put a bump 0.017 outside the end
  // face at full width when feature 12 stopped short of its corners, its rib 1's tangent read on
  // 12's staircase; reshape refuses such a rib, and the largest distance below shows none is
  // left. Since the records hold the short edges between corners, feature 12 is mitred too.)
  result = run_fishbone("run fandisk_repair.fish --out out -q", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  const auto repaired = fishbone::geom::read_mesh(folder / "out/fandisk_remeshed_repaired.off");
  const auto report = fishbone::geom::validate(repaired.mesh);
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.components == 1);
  CHECK(report.genus == 0);  // fandisk's
  CHECK(report.degenerate_faces == 0);
  CHECK(repaired.mesh.n_faces() != 45322);  // every crease was resampled
  // Last, the corner points are rebuilt from the sharpened sides (docs/corners.md).
  CHECK(script.find("\nrepaired = sharpen_corners(repaired_33, found)\n") != std::string::npos);
  CHECK(script.find("save repaired to \"fandisk_remeshed_repaired.off\"") != std::string::npos);
  const auto truth = fishbone::geom::read_mesh(data + "/fandisk.off");
  const auto input = fishbone::geom::read_mesh(data + "/fandisk_remeshed.off");
  const auto before = fishbone::geom::compare(input.mesh, truth.mesh);
  const auto after = fishbone::geom::compare(repaired.mesh, truth.mesh);
  WARN("fandisk_remeshed against fandisk: whole "
       << before.whole.angle.mean << " -> " << after.whole.angle.mean << " deg, band "
       << before.band.angle.mean << " -> " << after.band.angle.mean << " deg");
  // Against the clean original (measured: 1.545 -> 0.3032 degrees whole, 8.47 -> 0.576 in the
  // band; 0.3125 and 0.634 with the corners' balls at their narrowest feature's half-width and
  // their curved sectors left on the tangent plane, docs/corners.md "The ball's radius"; 0.316
  // and 0.652 with the sides' tangents fitted by parabolas): the short creases between corners
  // recorded,
  // the corners re-triangulated where moving their vertices would fold a face, free ends reached
  // where the trial finds it works, only the edited middle stitched; 0.409 and 1.10 before them;
  // 0.463 and 1.44 without the corners' rebuild, 0.49 and 1.53 with every middle rebuilt from
  // tangents at 0.75 of the half-width). Issue 11's goals: 0.2x whole, 0.1x in the band.
  CHECK(after.whole.angle.mean < 0.2 * before.whole.angle.mean);
  CHECK(after.band.angle.mean < 0.08 * before.band.angle.mean);
  // No bump: the largest distance to fandisk.off (measured 0.0050, the input's own; 0.0170 with
  // feature 20's mitred start at full width, its rib 1 read on feature 12's staircase).
  WARN("largest distance to fandisk.off: " << before.whole.distance.max << " -> "
                                           << after.whole.distance.max);
  CHECK(after.whole.distance.max < 1.2 * before.whole.distance.max);
  // No grid turned over: the largest angle to fandisk.off's normals (measured 89.6 degrees, a
  // crease-line sliver of 4e-7 at a corner, in one of its two planes; 70.0 with the corners'
  // balls at their narrowest feature's half-width; 86.5 with the sides' tangents fitted by
  // parabolas; 127.4 before the corners were
  // re-triangulated where the vertex move folds a face, at the corners (0.147, -0.218, 0.218) and
  // (0.054, -0.256, 0.005), where the mitred grids copy the source's staircase; 136.8 with the
  // corner at (0.460, 0.256, 0.308) rebuilt onto the plane of a curved sector, not its tangent
  // plane; 131 when the corner at (0.460, 0.181, 0.149) was rebuilt by splits along crease 6's line
  // that turned a face beyond its radius over; 167 with feature 1's folded grid).
  CHECK(after.whole.angle.max < 100);
  // No sliver: the corners' rebuild refuses a corner whose splits along its crease lines would
  // leave one (measured 1.1e-9; a face of 2.5e-21 before it did).
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto f : repaired.mesh.faces()) {
    auto v = repaired.mesh.cfv_begin(f);
    const auto a = repaired.mesh.point(*v++), b = repaired.mesh.point(*v++);
    const auto c = repaired.mesh.point(*v);
    smallest = std::min(smallest, 0.5 * OpenMesh::cross(b - a, c - a).norm());
  }
  WARN("smallest face of the repaired fandisk: " << smallest);
  CHECK(smallest > 1e-10);
}

TEST_CASE("features: fold repairs every blend of a box with the repair module") {
  ScratchFolder folder("features-fold");
  write_file(folder / "box.fish", R"(use "repair"
part     = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
repaired = fold(features(part), part, (m, f) => anti_alias(m, f))
save repaired to "box.off"
)");
  const auto result = run_fishbone("run box.fish --out out -q", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  const auto repaired = fishbone::geom::read_mesh(folder / "out/box.off");
  const auto report = fishbone::geom::validate(repaired.mesh);
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.genus == 0);
}

TEST_CASE(
    "features: the bundled example repairs the aliased fandisk in one run, with its pictures") {
  ScratchFolder folder("features-example");
  const auto result =
      run_fishbone("run '" FISHBONE_SOURCE_DIR "/examples/repair_part.fish' --allow-path '" + data +
                       "' --out out -q",
                   folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  CHECK(result.out.find("len(found)") != std::string::npos);
  // The mean angle to the ground truth's normals falls, whole and near the sharp edges
  // (measured: 1.55 -> 0.3032 degrees whole, 8.47 -> 0.576 in the band, the corners rebuilt last:
  // the figures of the script `fishbone features --fish` writes).
  const auto figure = [&](const std::string& label) {
    const std::size_t at = result.out.find(label);
    REQUIRE(at != std::string::npos);
    const std::size_t end = result.out.find('\n', at);
    const std::string line = result.out.substr(at, end - at);
    return std::stod(line.substr(line.find_last_of(' ') + 1));
  };
  CHECK(figure("after.whole.angle_degrees.mean") < 0.2 * figure("before.whole.angle_degrees.mean"));
  CHECK(figure("after.band.angle_degrees.mean") < 0.08 * figure("before.band.angle_degrees.mean"));
  const auto repaired = fishbone::geom::read_mesh(folder / "out/fandisk_repaired.off");
  const auto report = fishbone::geom::validate(repaired.mesh);
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.genus == 0);
  for (const char* picture :
       {"fandisk_features.png", "fandisk_before_after.png", "fandisk_close_up.png"})
    CHECK(std::filesystem::file_size(folder / "out" / picture) > 10000);
}

TEST_CASE(
    "features: through stops further from a corner where another feature leaves it at an acute "
    "angle") {
  // anchor_remeshed's plate edge (feature 2, y = -0.2, z = 0.0217) meets the beam's slanted
  // edge (feature 23) at 45 degrees at x = 0.4978: a rib of reach 2 w orthogonal to the plate
  // edge reaches the slanted edge within 2 w / tan(45) of the corner, so `through` starts
  // that far away (it started a half-width w away, and the written script failed in snap
  // there: the first ribs' crest was the slanted edge's). Across a 90-degree corner the trim
  // stays w (fandisk_remeshed's end-face edge, feature 1).
  ScratchFolder folder("features-corner-trim");
  write_file(folder / "trim.fish",
             "anchor = features(load(\"" + data +
                 "/anchor_remeshed.off\"))\n"
                 "fandisk = features(load(\"" +
                 data +
                 "/fandisk_remeshed.off\"), min_angle = 60)\n"
                 "fn trimmed(f) = length(f.through[0] - f.start.point) / f.width\n"
                 "report trimmed(anchor[2]), anchor[2].start.meets, trimmed(fandisk[1])\n");
  const auto result =
      run_fishbone("run trim.fish --allow-path '" + data + "' --out out", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  std::istringstream lines(result.out);
  std::string line;
  std::vector<double> values;
  while (std::getline(lines, line)) {
    const auto at = line.find_last_of(' ');
    if (line.find("trimmed(") != std::string::npos && at != std::string::npos)
      values.push_back(std::stod(line.substr(at + 1)));
  }
  REQUIRE(values.size() == 2);
  // 2 w / tan(45 degrees) along the polyline; measured 1.86 w straight from the corner.
  CHECK(values[0] >= 1.8);
  CHECK(values[1] == Approx(1).margin(0.05));
}

TEST_CASE("features: the written anchor script repairs every feature found, in one run") {
  // anchor_remeshed (default options): 26 features, every repair runs; those with a mitred
  // corner end are tried up to their corners first, and where that fails (features 4 and 6,
  // measured) written short of them. (Before the records were cut at T-junctions and where the
  // angle changes, one record spanned the 90- and 45-degree creases at x = 0.5; two holes' rims
  // were traced open and joined across the plate to its outline; and two corners of the beam's
  // hole, in line with its slanted edges, were joined into one: 5 of 24 repairs failed.)
  ScratchFolder folder("features-anchor");
  std::filesystem::copy_file(data + "/anchor_remeshed.off", folder / "anchor_remeshed.off");
  auto result =
      run_fishbone("features anchor_remeshed.off --fish anchor_repair.fish", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  CHECK(result.err.find("the script skips it") == std::string::npos);
  CHECK(result.err.find("the repair of feature 4 with mitred corner ends fails") !=
        std::string::npos);
  const std::string script = read_file(folder / "anchor_repair.fish");
  CHECK(script.find("# Skipped: ") == std::string::npos);
  CHECK(count_of(script, "= sharpen(") >= 26);
  CHECK(count_of(script, ", mitred = true") >= 8);
  CHECK(script.find("\nrepaired_4 = sharpen(repaired_3, found[4])   #") != std::string::npos);
  result = run_fishbone("run anchor_repair.fish --out out -q", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  const auto repaired = fishbone::geom::read_mesh(folder / "out/anchor_remeshed_repaired.off");
  const auto report = fishbone::geom::validate(repaired.mesh);
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.components == 1);
  CHECK(report.genus == 4);  // anchor_remeshed's
  CHECK(report.degenerate_faces == 0);
  // Against the clean original (measured: 1.73 -> 0.614 degrees whole, 7.98 -> 1.285 in the band
  // (0.623 and 1.33 with the corners' balls at their narrowest feature's half-width);
  // 0.725 and 1.67 before this session's four branches; 0.76 and 1.83 without the corners'
  // rebuild; 0.78 and 1.95 with every middle rebuilt from tangents at 0.75 of the half-width,
  // 0.81 and 2.12 with every grid short of its corners).
  const auto before = run_fishbone(
      "metrics anchor_remeshed.off --reference '" + data + "/anchor_dense.off'", folder.path());
  const auto after = run_fishbone(
      "metrics out/anchor_remeshed_repaired.off --reference '" + data + "/anchor_dense.off'",
      folder.path());
  REQUIRE(before.status == 0);
  REQUIRE(after.status == 0);
  const double whole_before = mean_angle(before.out, "against reference");
  const double whole_after = mean_angle(after.out, "against reference");
  const double band_before = mean_angle(before.out, "band ");
  const double band_after = mean_angle(after.out, "band ");
  WARN("anchor_remeshed against anchor_dense: whole " << whole_before << " -> " << whole_after
                                                      << " deg, band " << band_before << " -> "
                                                      << band_after << " deg");
  CHECK(whole_after < 0.38 * whole_before);
  CHECK(band_after < 0.18 * band_before);
  // Without the trial the script is written as found: mitred wherever a record says so.
  result =
      run_fishbone("features anchor_remeshed.off --no-trial --fish untried.fish", folder.path());
  REQUIRE(result.status == 0);
  CHECK(read_file(folder / "untried.fish")
            .find("\nrepaired_4 = sharpen(repaired_3, found[4], mitred = true)") !=
        std::string::npos);
}

TEST_CASE("features: the written script runs unchanged, skipping the repairs that fail") {
  // With min_angle = 60, anchor_remeshed's feature 1 (the plate's edge at y = -0.3125) fails in
  // snap with mitred ends: the writer tries every repair as `run` would and writes the ones that
  // fail so some other way (or, failing every way, commented out with the reason: none here
  // since the records hold the short edges between corners; feature 6, the plate's valley along
  // the beam, failed every way before); the script runs.
  ScratchFolder folder("features-anchor-skips");
  std::filesystem::copy_file(data + "/anchor_remeshed.off", folder / "anchor_remeshed.off");
  auto result =
      run_fishbone("features anchor_remeshed.off --min-angle 60 --fish sixty.fish", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  CHECK(result.err.find("the repair of feature 1 with mitred corner ends fails (snap") !=
        std::string::npos);
  const std::string script = read_file(folder / "sixty.fish");
  CHECK(script.find("\nrepaired_1 = sharpen(repaired_0, found[1]") != std::string::npos);
  CHECK(script.find("\nrepaired_1 = sharpen(repaired_0, found[1], mitred = true)   #") ==
        std::string::npos);
  CHECK(count_of(script, "# Skipped: ") <= 3);
  result = run_fishbone("run sixty.fish --out out -q", folder.path());
  INFO(result.err);
  CHECK(result.status == 0);
  // Without the trial the script is written as found, and stops at feature 1.
  result = run_fishbone(
      "features anchor_remeshed.off --min-angle 60 --no-trial --fish untried.fish", folder.path());
  REQUIRE(result.status == 0);
  const std::string untried = read_file(folder / "untried.fish");
  CHECK(untried.find("# Skipped: ") == std::string::npos);
  CHECK(untried.find("\nrepaired_1 = sharpen(repaired_0, found[1], mitred = true)") !=
        std::string::npos);
  result = run_fishbone("run untried.fish --out out -q", folder.path());
  CHECK(result.status == 1);
}

TEST_CASE("features: the written script rebuilds the corners last, or says why it skips that") {
  fishbone::geom::Feature f;
  f.points = {{0, 0, 0}, {1, 0, 0}};
  f.length = 1;
  f.angle = 90;
  f.end.corner = true;
  f.end.point = {1, 0, 0};
  std::string script = fishbone::stdlib::repair_script("part.off", "", {f});
  CHECK(script.find("\nrepaired = sharpen_corners(repaired_0, found)\n\nsave repaired to "
                    "\"part_repaired.off\"\n") != std::string::npos);
  script = fishbone::stdlib::repair_script("part.off", "", {f}, {}, "no good");
  CHECK(script.find("# Skipped: it failed when fishbone wrote this script (no good).\n"
                    "# repaired = sharpen_corners(repaired_0, found)\nrepaired = repaired_0\n") !=
        std::string::npos);
  // Without a corner there is no such step.
  f.end.corner = false;
  script = fishbone::stdlib::repair_script("part.off", "", {f});
  CHECK(script.find("sharpen_corners") == std::string::npos);
  CHECK(script.find("save repaired_0 to \"part_repaired.off\"") != std::string::npos);
}

TEST_CASE("features: sharpen_corners refuses what is no feature record and a bad scale") {
  ScratchFolder folder("features-corners-bad");
  write_file(folder / "bad.fish",
             "part = blend_box(faces = 2000)\nx = sharpen_corners(part, [{kind = \"crease\"}])\n"
             "save x to \"x.off\"\n");
  auto result = run_fishbone("run bad.fish", folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.find("entry 0 is not a feature record of features(...): it has no field "
                        "`points`") != std::string::npos);
  write_file(folder / "scale.fish",
             "part = blend_box(faces = 2000)\nx = sharpen_corners(part, features(part), scale = "
             "0)\nsave x to \"x.off\"\n");
  result = run_fishbone("run scale.fish", folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.find("scale must be > 0, got 0") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(folder / "x.off"));
}
