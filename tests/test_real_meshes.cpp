// The whole pipeline on the real meshes of data/ (issue #3, "Real meshes"): a feature
// given by a few picked points is snapped, resampled and stitched, and the result is closed,
// 2-manifold, one component, of the input's genus, with no degenerate face; every grid sample
// lies on its rib. Features (docs/method-grid-stitch.md, "Real meshes"):
//  - fandisk: the straight sharp edge at x = 0.4603, y = 0.25555 (90 degrees, between the end
//    face, only 0.03-0.09 wide there, and the back face);
//  - fandisk: the convex cylindrical blend (radius about 0.048) along y on the tall block;
//  - anchor_dense: the concave edge where the conical lug meets the plate (60-90 degrees,
//    curved where the cone meets it).
// The normal-noise figures are printed; what is asserted is what holds robustly: on the sharp
// edge every patch edge along the crest column keeps the input's 90 degrees, on the blend and
// the anchor's edge the roughness falls.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "geom/mesh/io.h"
#include "geom/mesh/mesh.h"
#include "geom/mesh/validate.h"
#include "geom/method/backbone.h"
#include "geom/method/grid.h"
#include "geom/method/ribs.h"
#include "geom/method/snap.h"
#include "geom/method/trajectory.h"
#include "geom/metrics/metrics.h"
#include "geom/stitch/stitch.h"

using namespace fishbone::geom;

namespace {

struct Feature {
  const char* name;
  const char* file;
  std::vector<Vec3> picks;
  std::size_t ribs;
  double reach;
  double width;  // the grid spans the crest -+ width
  std::size_t samples;
};

const Feature fandisk_edge{"fandisk sharp edge",
                           "fandisk.off",
                           {{0.455, 0.25, -0.45}, {0.455, 0.25, -0.1}, {0.455, 0.25, 0.25}},
                           30,
                           0.15,
                           0.025,
                           5};
const Feature fandisk_blend{"fandisk blend",
                            "fandisk.off",
                            {{-0.012, -0.14, 0.457}, {-0.012, 0.05, 0.457}, {-0.012, 0.22, 0.457}},
                            30,
                            0.12,
                            0.06,
                            9};
const Feature anchor_edge{
    "anchor lug-plate edge",
    "anchor_dense.off",
    {{-0.2, 0.16, 0.027}, {-0.08, 0.2, 0.027}, {0.05, 0.205, 0.027}, {0.3, 0.205, 0.027}},
    40,
    0.15,
    0.05,
    9};

LoadedMesh load(const char* file) {
  const std::filesystem::path path = std::filesystem::path(FISHBONE_DATA_DIR) / file;
  REQUIRE(std::filesystem::exists(path));
  return read_mesh(path);
}

struct Run {
  Ribs ribs;
  SnapResult snapped;
  Trajectory crest;
  Grid grid;
  StitchResult stitched;
};

// backbone through the picks -> cut -> snap -> cut again -> crest, crest -+ width -> grid ->
// stitch into the same mesh.
Run run_pipeline(const Mesh& mesh, const Feature& feature, std::size_t ribs, std::size_t samples) {
  CutOptions cut_options;
  cut_options.stations = StationSpec::by_count(ribs);
  cut_options.reach = feature.reach;
  const Backbone backbone = make_backbone(feature.picks, {});
  const Ribs first = cut(mesh, backbone, cut_options);
  SnapOptions snap_options;
  snap_options.stations = cut_options.stations;
  snap_options.cut_snapped = true;
  SnapResult snapped = snap(mesh, backbone, first, snap_options);
  REQUIRE(snapped.ribs.has_value());
  Ribs snapped_ribs = *snapped.ribs;
  Trajectory crest = crest_trajectory(snapped_ribs, {});
  const Trajectory a = offset_trajectory(snapped_ribs, {-feature.width, crest});
  const Trajectory b = offset_trajectory(snapped_ribs, {feature.width, crest});
  Grid grid = make_grid(mesh, snapped_ribs, a.u, b.u, {samples});
  StitchResult stitched = stitch(mesh, grid);
  return Run{std::move(snapped_ribs), std::move(snapped), std::move(crest), std::move(grid),
             std::move(stitched)};
}

void check_result(const Mesh& input, const Run& run) {
  const ValidationReport before = validate(input);
  const ValidationReport after = validate(run.stitched.mesh);
  CHECK(after.closed);
  CHECK(after.manifold);
  CHECK(after.components == 1);
  CHECK(after.genus == before.genus);
  CHECK(after.boundary_loops == 0);
  CHECK(after.degenerate_faces == 0);
  CHECK(after.isolated_vertices == 0);
  CHECK(run.stitched.same_mesh);
  CHECK_FALSE(run.stitched.patch_faces.empty());
}

// Every sample (i, j) lies on rib i: at its u, on the rib's plane, and its surface point on the
// input is the same point.
void check_samples_on_ribs(const Mesh& input, const Run& run) {
  const double size = bounds(input).diagonal();
  double worst = 0;
  for (std::size_t i = 0; i < run.grid.rib_count; ++i) {
    const Rib& rib = run.ribs.ribs[i];
    for (std::size_t j = 0; j < run.grid.sample_count; ++j) {
      const GridSample& sample = run.grid.at(i, j);
      worst = std::max({worst, (sample.position - rib.position_at(sample.u)).norm(),
                        std::abs(rib.plane.signed_distance(sample.position)),
                        (position(input, sample.where) - sample.position).norm()});
    }
  }
  CHECK(worst <= 1e-12 * size);
}

struct Figures {
  NoiseMetrics before, after;
};

Figures noise_figures(const Mesh& input, const Run& run, const Feature& feature) {
  Figures figures{normal_noise(input, run.stitched.removed_faces),
                  normal_noise(run.stitched.mesh, run.stitched.patch_faces)};
  std::printf(
      "%s (%zu ribs, %zu samples, width %.3g): snap %zu rounds (movement %.2e); faces "
      "%zu -> %zu; normal noise %.4f -> %.4f (%.0f%%); roughness %.4f -> %.4f (%.0f%%); "
      "crossings %zu (fanned %zu)\n",
      feature.name, run.grid.rib_count, run.grid.sample_count, feature.width,
      run.snapped.iterations, run.snapped.movement, figures.before.faces, figures.after.faces,
      figures.before.normal_noise, figures.after.normal_noise,
      100 * figures.after.normal_noise / figures.before.normal_noise, figures.before.roughness,
      figures.after.roughness, 100 * figures.after.roughness / figures.before.roughness,
      run.stitched.boundary_crossings, run.stitched.fanned_crossings);
  return figures;
}

// The vertex of `mesh` nearest p.
VertexHandle nearest_vertex(const Mesh& mesh, const Vec3& p) {
  VertexHandle best;
  double distance = std::numeric_limits<double>::infinity();
  for (const VertexHandle v : mesh.vertices())
    if (const double d = (mesh.point(v) - p).norm(); d < distance) {
      distance = d;
      best = v;
    }
  return best;
}

// Normal jumps (degrees) of the stitched mesh's edges between consecutive samples of column j.
std::vector<double> column_jumps(const Run& run, std::size_t j) {
  const Mesh& mesh = run.stitched.mesh;
  std::vector<double> jumps;
  for (std::size_t i = 0; i + 1 < run.grid.rib_count; ++i) {
    const VertexHandle a = nearest_vertex(mesh, run.grid.at(i, j).position);
    const VertexHandle b = nearest_vertex(mesh, run.grid.at(i + 1, j).position);
    const HalfedgeHandle h = mesh.find_halfedge(a, b);
    REQUIRE(h.is_valid());
    jumps.push_back(normal_jump(mesh, mesh.edge_handle(h)) * 180.0 / M_PI);
  }
  return jumps;
}

}  // namespace

TEST_CASE("real meshes: fandisk's straight sharp edge is snapped, resampled and stitched") {
  const LoadedMesh loaded = load(fandisk_edge.file);
  REQUIRE(loaded.warnings.empty());
  const Run run = run_pipeline(loaded.mesh, fandisk_edge, fandisk_edge.ribs, fandisk_edge.samples);
  // The snapped backbone lies on the edge line: the crest is the edge on every rib, although
  // the end face beside it is narrower than the crest's window.
  CHECK(run.snapped.converged);
  for (std::size_t i = 0; i < run.ribs.ribs.size(); ++i) {
    const Vec3 p = run.ribs.ribs[i].position_at(run.crest.u[i]);
    CHECK(std::hypot(p[0] - 0.4603, p[1] - 0.25555) <= 1e-9);
  }
  check_result(loaded.mesh, run);
  check_samples_on_ribs(loaded.mesh, run);
  noise_figures(loaded.mesh, run, fandisk_edge);
  // The crest column is the edge: every patch edge along it keeps the input's 90 degrees.
  for (const double jump : column_jumps(run, fandisk_edge.samples / 2))
    CHECK(std::abs(std::abs(jump) - 90.0) <= 0.5);
}

TEST_CASE("real meshes: fandisk's cylindrical blend is resampled with less roughness") {
  const LoadedMesh loaded = load(fandisk_blend.file);
  const Run run =
      run_pipeline(loaded.mesh, fandisk_blend, fandisk_blend.ribs, fandisk_blend.samples);
  CHECK(run.snapped.converged);
  check_result(loaded.mesh, run);
  check_samples_on_ribs(loaded.mesh, run);
  const Figures figures = noise_figures(loaded.mesh, run, fandisk_blend);
  CHECK(figures.after.roughness < figures.before.roughness);
  CHECK(figures.after.normal_noise < figures.before.normal_noise);
}

TEST_CASE("real meshes: anchor_dense's concave lug-plate edge is snapped, resampled and stitched") {
  const LoadedMesh loaded = load(anchor_edge.file);
  REQUIRE(loaded.warnings.empty());
  const Run run = run_pipeline(loaded.mesh, anchor_edge, anchor_edge.ribs, anchor_edge.samples);
  CHECK(run.snapped.converged);
  check_result(loaded.mesh, run);
  check_samples_on_ribs(loaded.mesh, run);
  const Figures figures = noise_figures(loaded.mesh, run, anchor_edge);
  CHECK(figures.after.roughness < figures.before.roughness);
  // Concave along the whole column (the cone meets the plate at 60-90 degrees).
  for (const double jump : column_jumps(run, anchor_edge.samples / 2)) CHECK(jump < -45.0);
}

TEST_CASE("real meshes: property: other rib and sample counts and widths stay watertight") {
  for (const Feature* feature : {&fandisk_edge, &fandisk_blend, &anchor_edge}) {
    const LoadedMesh loaded = load(feature->file);
    for (const std::size_t ribs : {20, 45, 60})
      for (const std::size_t samples : {5, 7, 13})
        for (const double scale : {0.5, 1.5}) {
          Feature variant = *feature;
          variant.width *= scale;
          INFO(feature->name << ": " << ribs << " ribs, " << samples << " samples, width "
                             << variant.width);
          const Run run = run_pipeline(loaded.mesh, variant, ribs, samples);
          check_result(loaded.mesh, run);
          check_samples_on_ribs(loaded.mesh, run);
        }
  }
}
