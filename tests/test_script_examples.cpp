// The bundled examples (examples/*.fish), run as a user runs them, with their results checked
// in the meshes they write: a sharpened edge on the box's edge line, arcs of the requested
// radius (fixed, varying along the feature, changed by -D), a three-arc blend with its radii
// and turns, every result closed and 2-manifold.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "geom/mesh/io.h"
#include "geom/mesh/validate.h"
#include "tests/cli_support.h"

using fishbone::test::json_numbers;
using fishbone::test::read_file;
using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;

namespace {

using fishbone::geom::Mesh;
using fishbone::geom::Vec3;

std::string example(const std::string& name) {
  return "'" FISHBONE_SOURCE_DIR "/examples/" + name + "'";
}

// Runs an example into the scratch folder and reads back the mesh it wrote.
Mesh run_example(const ScratchFolder& folder, const std::string& args, const std::string& mesh) {
  const auto result = run_fishbone("run " + args + " --out out -q", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  auto loaded = fishbone::geom::read_mesh(folder / ("out/" + mesh));
  return std::move(loaded.mesh);
}

void check_closed_manifold(const Mesh& mesh) {
  const auto report = fishbone::geom::validate(mesh);
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.components == 1);
  CHECK(report.genus == 0);
  CHECK(report.degenerate_faces == 0);
}

// The box's long edge y = z = 1 (size (4, 2, 2)): its two faces are the planes y = 1 and z = 1.
bool on_a_face(const Vec3& p) {
  return std::abs(p[1] - 1) <= 1e-9 || std::abs(p[2] - 1) <= 1e-9;
}

// The vertices of the edited part of the edge: inside the ribs that follow the profile fully
// (|x| < 1.44: ribs 1..58 of 60 between x = -1.5 and 1.5) and near the edge.
std::vector<Vec3> edge_vertices(const Mesh& mesh) {
  std::vector<Vec3> points;
  for (const auto v : mesh.vertices()) {
    const Vec3& p = mesh.point(v);
    if (std::abs(p[0]) < 1.44 && p[1] > 0.55 && p[2] > 0.55) points.push_back(p);
  }
  return points;
}

// The radius of the fillet through p tangent to both faces: the circle of radius r centred at
// (1 - r, 1 - r) in (y, z) passes through p where r = a + b + sqrt(2ab), a = 1 - y, b = 1 - z.
// (The rib planes tilt a little about z with the backbone's bend; that changes it by < 1e-3 r.)
double fillet_radius_through(const Vec3& p) {
  const double a = 1 - p[1], b = 1 - p[2];
  return a + b + std::sqrt(2 * a * b);
}

}  // namespace

TEST_CASE(
    "examples: sharpen puts a sample of every rib on the box's edge line, both sides planar") {
  const ScratchFolder folder("example-sharpen");
  const Mesh mesh = run_example(folder, example("sharpen.fish"), "box_sharpened.obj");
  check_closed_manifold(mesh);
  std::size_t on_edge = 0, off_faces = 0;
  for (const Vec3& p : edge_vertices(mesh)) {
    if (std::abs(p[1] - 1) <= 1e-9 && std::abs(p[2] - 1) <= 1e-9) ++on_edge;
    if (!on_a_face(p)) ++off_faces;
  }
  CHECK(on_edge >= 56);  // one per rib with |x| < 1.44
  CHECK(off_faces == 0);
  const std::string grid = read_file(folder / "out/box_sharpened_grid.json");
  for (const double r : json_numbers(grid, "radius_max")) CHECK(r == 0);
  for (const double turn : json_numbers(grid, "turn_min")) CHECK(turn == Approx(90).margin(1e-9));
}

TEST_CASE("examples: round -D radius=0.4 writes arcs of radius 0.4, the default 0.25") {
  for (const double radius : {0.25, 0.4}) {
    const ScratchFolder folder("example-round");
    const std::string args = example("round.fish") + (radius == 0.4 ? " -D radius=0.4" : "");
    const Mesh mesh = run_example(folder, args, "box_rounded.obj");
    check_closed_manifold(mesh);
    std::size_t on_arc = 0;
    for (const Vec3& p : edge_vertices(mesh)) {
      if (on_a_face(p)) continue;
      INFO("vertex (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
      CHECK(fillet_radius_through(p) == Approx(radius).epsilon(1e-3));
      ++on_arc;
    }
    CHECK(on_arc >= 56 * 3);
  }
}

TEST_CASE("examples: variable_radius gives every rib the radius 0.1 + 0.2 t") {
  const ScratchFolder folder("example-variable");
  const Mesh mesh = run_example(folder, example("variable_radius.fish"), "box_variable_radius.obj");
  check_closed_manifold(mesh);
  std::size_t on_arc = 0;
  for (const Vec3& p : edge_vertices(mesh)) {
    if (on_a_face(p)) continue;
    const double t = (p[0] + 1.5) / 3;  // the backbone runs from x = -1.5 to 1.5, nearly straight
    INFO("vertex (" << p[0] << ", " << p[1] << ", " << p[2] << "), t " << t);
    CHECK(fillet_radius_through(p) == Approx(0.1 + 0.2 * t).margin(3e-3));
    ++on_arc;
  }
  CHECK(on_arc >= 56 * 3);
  // The solved radii over the full ribs: t from 1/59 to 58/59.
  const std::string grid = read_file(folder / "out/box_variable_radius_grid.json");
  const auto radius_min = json_numbers(grid, "radius_min"),
             radius_max = json_numbers(grid, "radius_max");
  REQUIRE(radius_min.size() == 1);
  REQUIRE(radius_max.size() == 1);
  CHECK(radius_min[0] == Approx(0.1 + 0.2 / 59).epsilon(1e-12));
  CHECK(radius_max[0] == Approx(0.3 - 0.2 / 59).epsilon(1e-12));
}

TEST_CASE(
    "examples: three_arc solves arcs r1, r2, r1 turning (90 - angle) / 2, angle, (90 - angle) / "
    "2") {
  for (const double angle : {40.0, 30.0}) {
    const ScratchFolder folder("example-three-arc");
    const std::string args =
        example("three_arc.fish") + (angle == 30 ? " -D angle=30 -D r2=0.5" : "");
    const Mesh mesh = run_example(folder, args, "box_three_arc.obj");
    check_closed_manifold(mesh);
    const double r2 = angle == 30 ? 0.5 : 0.3;
    const std::string grid = read_file(folder / "out/box_three_arc_grid.json");
    const auto radius_min = json_numbers(grid, "radius_min"),
               radius_max = json_numbers(grid, "radius_max");
    const auto turn_min = json_numbers(grid, "turn_min"), turn_max = json_numbers(grid, "turn_max");
    REQUIRE(radius_min.size() == 3);
    const double radii[3] = {0.1, r2, 0.1}, turns[3] = {(90 - angle) / 2, angle, (90 - angle) / 2};
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(radius_min[k] == Approx(radii[k]).epsilon(1e-12));
      CHECK(radius_max[k] == Approx(radii[k]).epsilon(1e-12));
      CHECK(turn_min[k] == Approx(turns[k]).margin(1e-9));
      CHECK(turn_max[k] == Approx(turns[k]).margin(1e-9));
    }
  }
}

// ---- the paper's figures (docs/figures/) -----------------------------------------------------

namespace {

std::string figure(const std::string& name) {
  return "'" FISHBONE_SOURCE_DIR "/docs/figures/" + name + "'";
}

}  // namespace

TEST_CASE(
    "figures: Figure 7 and 10 round an aliased crease exactly where the ribs follow the profile") {
  const ScratchFolder folder("figure-7");
  const Mesh rounded = run_example(folder, figure("fig7_round.fish"), "fig7_rounded.obj");
  const auto report = fishbone::geom::validate(rounded);
  CHECK(report.manifold);
  CHECK(report.boundary_loops == 1);  // the crease is an open sheet
  CHECK(report.degenerate_faces == 0);
  // Planes through the x axis with normals (0, +-cos a, sin a), a = 50 degrees (dihedral 100);
  // the fillet of radius 0.3 is centred on (y, z) = (0, -0.3 / sin a).
  const double a = 50 * M_PI / 180, r = 0.3, centre = -r / std::sin(a);
  std::size_t on_arc = 0, off = 0;
  for (const auto v : rounded.vertices()) {
    const Vec3& p = rounded.point(v);
    // Ribs 4..35 of 40 (taper 4) lie in |x| < 0.636; the edited region is near the crease.
    if (std::abs(p[0]) > 0.6 || std::abs(p[1]) > 0.5) continue;
    const double plane = std::abs(std::abs(p[1]) * std::cos(a) + p[2] * std::sin(a));
    const double arc = std::abs(std::hypot(p[1], p[2] - centre) - r);
    if (arc <= 1e-9) ++on_arc;
    if (plane > 1e-9 && arc > 1e-9) ++off;
  }
  CHECK(off == 0);
  CHECK(on_arc >= 32 * 5);
  const Mesh three = run_example(folder, figure("fig10_three_arc.fish"), "fig10_three_arc.obj");
  CHECK(fishbone::geom::validate(three).manifold);
}

TEST_CASE(
    "figures: Figure 8 sharpens the whole upper rim onto the top plane, the mesh stays closed") {
  const ScratchFolder folder("figure-8");
  const Mesh mesh = run_example(folder, figure("fig8_sharpen.fish"), "fig8_sharpened.obj");
  check_closed_manifold(mesh);
  // The sharp corner of every rib of the upper rim (120 all round a closed backbone, none
  // tapered) lies on the top plane z = 0.5 (the top disk's vertices are on it exactly) near the
  // wall (radius 2; its chords a little in), in every twelfth of the ring.
  std::size_t corners = 0;
  std::vector<std::size_t> sectors(12, 0);
  for (const auto v : mesh.vertices()) {
    const Vec3& p = mesh.point(v);
    if (std::abs(p[2] - 0.5) <= 1e-9 && std::hypot(p[0], p[1]) > 1.95) {
      ++corners;
      const double turn = std::atan2(p[1], p[0]) / (2 * M_PI) + 1;
      ++sectors[static_cast<std::size_t>(12 * turn) % 12];
    }
  }
  CHECK(corners >= 120);
  for (const std::size_t count : sectors) CHECK(count >= 9);
}

TEST_CASE("examples: real_mesh resamples a blend of fandisk, closed and manifold, quieter") {
  const ScratchFolder folder("example-real");
  // The mesh is in data/, beside the examples' folder: the script may read there only when
  // allowed (a script reads only inside its own folder by default).
  const Mesh mesh =
      run_example(folder, example("real_mesh.fish") + " --allow-path '" FISHBONE_DATA_DIR "'",
                  "real_fandisk.off");
  check_closed_manifold(mesh);  // fandisk is closed, one component, genus 0
  const std::string noise = read_file(folder / "out/real_fandisk_noise.json");
  const auto before =
      json_numbers(read_file(folder / "out/real_fandisk_noise_before.json"), "normal_noise");
  const auto after = json_numbers(noise, "normal_noise");
  const auto along = json_numbers(noise, "along_feature_variation");
  REQUIRE(before.size() == 1);
  REQUIRE(after.size() == 1);
  REQUIRE(along.size() == 1);
  CHECK(after[0] < 0.8 * before[0]);  // measured: 0.169 -> 0.122
  // The jumps along each column of the patch barely vary (the blend's facets are ~0.2 rad).
  CHECK(along[0] < 0.005);
}
