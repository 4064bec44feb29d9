// Stitching a patch in (geom/stitch/surface_path.h, geom/stitch/stitch.h): topology on closed and
// open shapes, the errors, and the figures of the method on the blend box and the cylinder. The
// cut alone is tested in test_mesh_cut.cpp, the seam in test_stitch_seam.cpp.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/validate.h"
#include "geom/method/grid.h"
#include "geom/method/patch.h"
#include "geom/method/ribs.h"
#include "geom/method/trajectory.h"
#include "geom/metrics/metrics.h"
#include "geom/profile/profile.h"
#include "geom/profile/reshape.h"
#include "geom/shapes/shapes.h"
#include "geom/stitch/mesh_cut.h"
#include "geom/stitch/stitch.h"
#include "geom/stitch/surface_path.h"
#include "tests/cut_fixtures.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using namespace fishbone::test;

namespace {

// ---- the blend box edge of the acceptance figures --------------------------------------------

struct EdgeCase {
  Shape shape;
  Ribs ribs;
  Grid grid;
};

EdgeCase blend_edge(std::size_t faces, std::uint64_t seed, Sampling sampling = Sampling::random,
                    std::size_t ribs = 60, std::size_t samples = 17, double width = 0.5) {
  EdgeCase setup{blend_box({}, {faces, sampling, seed}), {}, {}};
  const double c = 0.7 + 0.3 / std::sqrt(2.0);
  CutOptions options;
  options.stations = StationSpec::by_count(ribs);
  options.reach = 0.8;
  setup.ribs =
      cut(setup.shape.mesh, make_backbone({Vec3(-1.5, c, c), Vec3(1.5, c, c)}, {}), options);
  const std::vector<double> a(setup.ribs.ribs.size(), -width), b(setup.ribs.ribs.size(), width);
  setup.grid = make_grid(setup.shape.mesh, setup.ribs, a, b, {samples});
  return setup;
}

void check_watertight(const Mesh& mesh, int boundary_loops, int genus) {
  const ValidationReport report = validate(mesh);
  CHECK(report.manifold);
  CHECK(report.components == 1);
  CHECK(report.boundary_loops == boundary_loops);
  CHECK(report.genus == genus);
  CHECK(report.degenerate_faces == 0);
  CHECK(report.isolated_vertices == 0);
  if (boundary_loops == 0) CHECK(report.closed);
  // No duplicate vertices: every position once.
  std::vector<std::tuple<double, double, double>> positions;
  for (const VertexHandle v : mesh.vertices()) {
    const Vec3& p = mesh.point(v);
    positions.emplace_back(p[0], p[1], p[2]);
  }
  std::sort(positions.begin(), positions.end());
  CHECK(std::adjacent_find(positions.begin(), positions.end()) == positions.end());
  // No T-junctions: an edge with one face lies on a boundary loop of the input only.
  std::size_t open_edges = 0;
  for (const EdgeHandle e : mesh.edges()) open_edges += mesh.is_boundary(e) ? 1 : 0;
  if (boundary_loops == 0) CHECK(open_edges == 0);
}

// The patch of the same grid with every sample moved onto the exact surface: the best a patch
// of this resolution can be (its normal noise is the pattern's own, see the report).
Mesh ideal_patch(const Grid& grid, const ReferenceSurface& reference) {
  Grid ideal = grid;
  for (GridSample& s : ideal.samples) s.position = reference.closest(s.position).point;
  return patch_mesh(ideal);
}

// Largest distance of the input's surface (faces sampled on a fine barycentric grid) to the
// reference, over the given faces.
double surface_distance(const Mesh& mesh, const ReferenceSurface& reference,
                        const std::vector<FaceHandle>& faces) {
  double worst = 0;
  const int k = 12;
  for (const FaceHandle f : faces) {
    const auto c = face_corners(mesh, f);
    for (int i = 0; i <= k; ++i)
      for (int j = 0; i + j <= k; ++j) {
        const double u = static_cast<double>(i) / k, v = static_cast<double>(j) / k;
        const Vec3 p = (1 - u - v) * mesh.point(c[0]) + u * mesh.point(c[1]) + v * mesh.point(c[2]);
        worst = std::max(worst, reference.closest(p).distance);
      }
  }
  return worst;
}

}  // namespace

// ---- stitch: the blend box edge -------------------------------------------------------------

TEST_CASE("stitch: blend box edge into its own mesh, closed, genus 0, noise and distances") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const EdgeCase setup = blend_edge(30000, seed);
    const Mesh& input = setup.shape.mesh;
    const ReferenceSurface& reference = *setup.shape.reference;
    const StitchResult result = stitch(input, setup.grid);
    CHECK(result.same_mesh);
    check_watertight(result.mesh, 0, 0);
    // Every grid sample is a vertex of the result, bit for bit, but those the stitch snapped
    // onto a target vertex or edge (they sit on the target's element there, at most 1e-3 of an
    // edge away).
    std::vector<std::tuple<double, double, double>> positions;
    for (const VertexHandle v : result.mesh.vertices()) {
      const Vec3& p = result.mesh.point(v);
      positions.emplace_back(p[0], p[1], p[2]);
    }
    std::sort(positions.begin(), positions.end());
    std::size_t missing = 0;
    for (const GridSample& s : setup.grid.samples)
      missing += std::binary_search(positions.begin(), positions.end(),
                                    std::make_tuple(s.position[0], s.position[1], s.position[2]))
                     ? 0
                     : 1;
    CHECK(missing <= result.snapped_points);
    // The patch is at least the grid's triangles (more where the seam kept crossings).
    CHECK(result.patch_faces.size() == 2 * 59 * 16 + result.fanned_crossings);

    const NoiseMetrics before = normal_noise(input, result.removed_faces);
    const NoiseMetrics after = normal_noise(result.mesh, result.patch_faces);
    const NoiseMetrics ideal = normal_noise(ideal_patch(setup.grid, reference));
    const ReferenceMetrics deviation_before =
        reference_metrics(input, reference, result.removed_faces);
    const ReferenceMetrics deviation_after =
        reference_metrics(result.mesh, reference, result.patch_faces);
    std::printf(
        "blend box 30k seed %llu: normal noise patch %.4f / region before %.4f = %.1f%% "
        "(ideal pattern %.4f), roughness %.4f / %.4f = %.1f%%, normal deviation %.3f / %.3f "
        "deg, crossings %zu (fanned %zu)\n",
        static_cast<unsigned long long>(seed), after.normal_noise, before.normal_noise,
        100 * after.normal_noise / before.normal_noise, ideal.normal_noise, after.roughness,
        before.roughness, 100 * after.roughness / before.roughness,
        deviation_after.normal_deviation_degrees.mean,
        deviation_before.normal_deviation_degrees.mean, result.boundary_crossings,
        result.fanned_crossings);
    // The patch is as quiet as the exact sampling of its pattern (the flat margins make H
    // bimodal, so neither is near 0), quieter and smoother than the region it replaced.
    CHECK(after.normal_noise <= 1.05 * ideal.normal_noise);
    CHECK(after.normal_noise < before.normal_noise);
    CHECK(after.roughness < 0.8 * before.roughness);
    // Face normals deviate from the exact normals about as those of the exact sampling of the
    // pattern do (the chord of a curved strip tilts its triangles by about a sixth of the
    // strip's angle), which is about what the input at this density has too.
    const ReferenceMetrics deviation_ideal =
        reference_metrics(ideal_patch(setup.grid, reference), reference);
    CHECK(deviation_after.normal_deviation_degrees.mean <=
          1.15 * deviation_ideal.normal_deviation_degrees.mean);
    // Samples lie on the input's faces, so no patch vertex is farther from the exact surface
    // than the input's own surface is.
    CHECK(deviation_after.vertex_distance.max <=
          1.02 * surface_distance(input, reference, result.removed_faces));
  }
}

TEST_CASE("stitch: the same inputs give the same mesh, bit for bit") {
  const EdgeCase setup = blend_edge(10000, 7, Sampling::random, 30, 9);
  const StitchResult a = stitch(setup.shape.mesh, setup.grid);
  const StitchResult b = stitch(setup.shape.mesh, setup.grid);
  REQUIRE(a.mesh.n_vertices() == b.mesh.n_vertices());
  REQUIRE(a.mesh.n_faces() == b.mesh.n_faces());
  for (const VertexHandle v : a.mesh.vertices()) CHECK(a.mesh.point(v) == b.mesh.point(v));
  for (const FaceHandle f : a.mesh.faces())
    CHECK(face_corners(a.mesh, f) == face_corners(b.mesh, f));
  CHECK(a.patch_faces == b.patch_faces);
  CHECK(a.removed_faces == b.removed_faces);
  // stitch_region names the same faces without building the result.
  CHECK(stitch_region(setup.shape.mesh, setup.grid) == a.removed_faces);
}

namespace {

void check_same_plan(const StitchPlan& a, const StitchPlan& b) {
  CHECK(a.edit.removed == b.edit.removed);
  CHECK(a.edit.new_points == b.edit.new_points);
  CHECK(a.edit.new_triangles == b.edit.new_triangles);
  CHECK(a.patch_from == b.patch_from);
  CHECK(a.layout.new_faces == b.layout.new_faces);
  CHECK(a.layout.new_vertices == b.layout.new_vertices);
  CHECK(a.layout.vertices.changes == b.layout.vertices.changes);
  CHECK(a.layout.edges.changes == b.layout.edges.changes);
  CHECK(a.layout.faces.changes == b.layout.faces.changes);
  CHECK(a.removed_faces == b.removed_faces);
  CHECK(a.boundary_crossings == b.boundary_crossings);
  CHECK(a.fanned_crossings == b.fanned_crossings);
  CHECK(a.snapped_points == b.snapped_points);
}

}  // namespace

TEST_CASE("stitch: a plan is the stitch without the build, and its steps reuse an unchanged cut") {
  const EdgeCase setup = blend_edge(20000, 4);
  const Mesh& mesh = setup.shape.mesh;
  const std::vector<double> a(setup.ribs.ribs.size(), -0.375), b(setup.ribs.ribs.size(), 0.375);
  ReshapeOptions taper;
  taper.taper = 1;
  std::vector<Grid> variants{setup.grid};
  for (const double radius : {0.25, 0.3, 0.2})
    variants.push_back(reshape(mesh, setup.ribs, setup.grid, a, b, fillet(radius), taper).grid);

  StitchOptions known;
  known.target_identity = identify(mesh);
  const StitchBoundary first_boundary = stitch_boundary(mesh, setup.grid, known);
  const RegionCut first_cut = cut_boundary(mesh, setup.grid, first_boundary, known);
  const StitchPlan first_plan = plan_stitch(mesh, setup.grid);
  const MendedSeam first_seam = mend_seam(mesh, setup.grid, first_boundary, first_cut, known);
  for (const Grid& grid : variants) {
    const StitchResult plain = stitch(mesh, grid);
    const StitchPlan plan = plan_stitch(mesh, grid);
    CHECK(plan.patch_faces() == plain.patch_faces);
    CHECK(plan.removed_faces == plain.removed_faces);
    CHECK(plan.layout.face_count == plain.mesh.n_faces());
    const std::unique_ptr<Mesh> stitched = build_stitch(mesh, plan);
    const Mesh& built = *stitched;
    REQUIRE(built.n_vertices() == plain.mesh.n_vertices());
    REQUIRE(built.n_faces() == plain.mesh.n_faces());
    std::size_t differ = 0;
    for (const VertexHandle v : built.vertices()) differ += built.point(v) != plain.mesh.point(v);
    for (const FaceHandle f : built.faces())
      differ += face_corners(built, f) != face_corners(plain.mesh, f);
    CHECK(differ == 0);
    // The patch's figures from the plan are the built mesh's.
    CHECK(normal_noise(new_faces_neighbourhood(mesh, plan.edit, plan.layout, plan.patch_from)) ==
          normal_noise(plain.mesh, plain.patch_faces));
    // Every radius keeps the grid's boundary (the taper keeps the end ribs, reshape the outer
    // columns), so the cut of the first grid's boundary serves it: the same plan, and the same
    // triangles, so the first layout too.
    const StitchBoundary boundary = stitch_boundary(mesh, grid, known);
    CHECK(boundary.loops == first_boundary.loops);
    StitchPlan reused = plan_stitch(mesh, grid, boundary, first_cut, known);
    CHECK(reused.edit.removed == first_plan.edit.removed);
    CHECK(reused.edit.new_points.size() == first_plan.edit.new_points.size());
    CHECK(reused.edit.new_triangles == first_plan.edit.new_triangles);
    reused.layout = first_plan.layout;
    check_same_plan(reused, plan);
    // The seam is mended alike (the interior samples are not read), and the plan from the first
    // grid's mended seam is the plan.
    const MendedSeam seam = mend_seam(mesh, grid, boundary, first_cut, known);
    CHECK(seam.outside == first_seam.outside);
    CHECK(seam.remaining == first_seam.remaining);
    StitchPlan mended = plan_stitch(mesh, grid, boundary, first_cut, first_seam, known);
    mended.layout = first_plan.layout;
    check_same_plan(mended, plan);
  }
  // Fanned at every crossing, the seam keeps them all: the plan with fan_crossings.
  StitchOptions fan = known;
  fan.fan_crossings = true;
  const MendedSeam kept = mend_seam(mesh, setup.grid, first_boundary, first_cut, fan);
  std::size_t kept_crossings = 0;
  for (const auto& list : kept.remaining) kept_crossings += list.size();
  StitchPlan fanned = plan_stitch(mesh, setup.grid, first_boundary, first_cut, kept, fan);
  CHECK(fanned.fanned_crossings == kept_crossings);
  CHECK(fanned.fanned_crossings == fanned.boundary_crossings);
  fanned.layout = stitch_layout(mesh, fanned);
  check_same_plan(fanned, plan_stitch(mesh, setup.grid, fan));
  // A seam of another cut (another count of steps) is refused.
  MendedSeam short_seam = first_seam;
  short_seam.remaining.pop_back();
  CHECK_THROWS_AS(plan_stitch(mesh, setup.grid, first_boundary, first_cut, short_seam, known),
                  ArgumentError);

  // Another boundary is another cut; composed, the steps are the plan.
  const std::vector<double> wide_a(setup.ribs.ribs.size(), -0.55),
      wide_b(setup.ribs.ribs.size(), 0.55);
  const Grid wide = make_grid(mesh, setup.ribs, wide_a, wide_b, {17});
  const StitchBoundary wide_boundary = stitch_boundary(mesh, wide, known);
  CHECK_FALSE(wide_boundary.loops == first_boundary.loops);
  StitchPlan composed =
      plan_stitch(mesh, wide, wide_boundary, cut_boundary(mesh, wide, wide_boundary, known), known);
  composed.layout = stitch_layout(mesh, composed);
  check_same_plan(composed, plan_stitch(mesh, wide));
  // A cut that is not the grid's boundary's is refused, not misread.
  RegionCut two_loops = first_cut;
  two_loops.loop_vertices.push_back({});
  CHECK_THROWS_AS(plan_stitch(mesh, setup.grid, first_boundary, two_loops, known), ArgumentError);
  RegionCut short_loop = first_cut;
  short_loop.loop_vertices[0].pop_back();
  CHECK_THROWS_AS(plan_stitch(mesh, setup.grid, first_boundary, short_loop, known), ArgumentError);
  CHECK_THROWS_AS(plan_stitch(mesh, wide, first_boundary, first_cut, known), ArgumentError);
}

TEST_CASE("stitch: a crossing just beside a seam vertex leaves no sliver") {
  // The LANGUAGE.md example's grid on 20k-face boxes: where the boundary path passes through a
  // target vertex and crosses an edge a hair's breadth after it (seed 7: 5.8e-5 away, 1.5e-3 of
  // the edge, just beyond the snap), the crossing's one cut piece lies between the seam and an
  // edge of the target; it is dropped and the seam runs along that edge. Before, the crossing
  // stayed and the patch fanned at it: a 0.05 degree triangle on each side of the seam. And
  // crossings whose chain cannot leave the seam whole leave it one by one (before, fans along
  // the end ribs, where the rib points crowd, held 0.3 degree triangles).
  double worst = 180;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Shape shape = blend_box({}, {20000, Sampling::random, seed});
    CutOptions options;
    options.stations = StationSpec::by_count(60);
    options.reach = 0.8;
    const Ribs ribs =
        cut(shape.mesh,
            make_backbone({Vec3(-1.5, 0.95, 0.95), Vec3(0, 0.96, 0.95), Vec3(1.5, 0.95, 0.95)}, {}),
            options);
    const Trajectory crest = crest_trajectory(ribs, Crest{});
    const Trajectory a = offset_trajectory(ribs, Offset{-0.5, crest});
    const Trajectory b = offset_trajectory(ribs, Offset{0.5, crest});
    const StitchResult result = stitch(shape.mesh, make_grid(shape.mesh, ribs, a.u, b.u, {17}));
    check_watertight(result.mesh, 0, 0);
    const QualityMetrics quality = triangle_quality(result.mesh, result.patch_faces);
    INFO("seed " << seed);
    CHECK(quality.min_angle_degrees.min >= 0.9);
    worst = std::min(worst, quality.min_angle_degrees.min);
  }
  std::printf(
      "stitch of the example's grid, 20k-face boxes, 8 seeds: smallest patch angle %.3f deg\n",
      worst);
}

TEST_CASE("stitch: fans at every crossing (DESIGN.md's step 5) are watertight too") {
  const EdgeCase setup = blend_edge(30000, 2);
  StitchOptions options;
  options.fan_crossings = true;
  const StitchResult fanned = stitch(setup.shape.mesh, setup.grid, options);
  check_watertight(fanned.mesh, 0, 0);
  CHECK(fanned.fanned_crossings == fanned.boundary_crossings);
  CHECK(fanned.patch_faces.size() == 2 * 59 * 16 + fanned.boundary_crossings);
  const StitchResult mended = stitch(setup.shape.mesh, setup.grid);
  CHECK(mended.fanned_crossings < mended.boundary_crossings / 4);
  const double noise_fanned = normal_noise(fanned.mesh, fanned.patch_faces).normal_noise;
  const double noise_mended = normal_noise(mended.mesh, mended.patch_faces).normal_noise;
  std::printf("blend box 30k: patch noise with fans %.4f, with crossings taken off the seam %.4f\n",
              noise_fanned, noise_mended);
  CHECK(noise_mended < noise_fanned);
}

TEST_CASE("stitch: every diagonal and the denser input stay watertight, figures at 120k") {
  const EdgeCase dense = blend_edge(120000, 1);
  for (const Diagonal diagonal :
       {Diagonal::forward, Diagonal::backward, Diagonal::alternate, Diagonal::shorter}) {
    StitchOptions options;
    options.patch.diagonal = diagonal;
    const StitchResult result = stitch(dense.shape.mesh, dense.grid, options);
    check_watertight(result.mesh, 0, 0);
    const double before = normal_noise(dense.shape.mesh, result.removed_faces).normal_noise;
    const double after = normal_noise(result.mesh, result.patch_faces).normal_noise;
    const double ideal = normal_noise(ideal_patch(dense.grid, *dense.shape.reference)).normal_noise;
    std::printf(
        "blend box 120k diagonal %d: patch noise %.4f / region before %.4f = %.1f%% "
        "(ideal pattern %.4f)\n",
        static_cast<int>(diagonal), after, before, 100 * after / before, ideal);
    if (diagonal == Diagonal::forward) CHECK(after <= 1.05 * ideal);
  }
}

// ---- stitch: other targets, rings, errors ---------------------------------------------------

TEST_CASE("stitch: a patch from the dense scan into a coarse decimated target") {
  const EdgeCase dense = blend_edge(300000, 3);
  const Shape coarse = blend_box({}, {20000, Sampling::decimated, 4});
  const StitchResult result = stitch(coarse.mesh, dense.grid);
  CHECK_FALSE(result.same_mesh);
  check_watertight(result.mesh, 0, 0);
  CHECK(result.max_projection_distance < 1e-3);
  const double before = normal_noise(coarse.mesh, result.removed_faces).normal_noise;
  const double after = normal_noise(result.mesh, result.patch_faces).normal_noise;
  const double standalone = normal_noise(patch_mesh(dense.grid)).normal_noise;
  const ReferenceMetrics deviation_before =
      reference_metrics(coarse.mesh, *coarse.reference, result.removed_faces);
  const ReferenceMetrics deviation_after =
      reference_metrics(result.mesh, *coarse.reference, result.patch_faces);
  std::printf(
      "dense 300k -> decimated 20k: patch noise %.4f (alone %.4f) / target region %.4f = "
      "%.1f%%; normal deviation %.3f / %.3f deg; farthest sample %.2e; crossings %zu "
      "(fanned %zu)\n",
      after, standalone, before, 100 * after / before,
      deviation_after.normal_deviation_degrees.mean, deviation_before.normal_deviation_degrees.mean,
      result.max_projection_distance, result.boundary_crossings, result.fanned_crossings);
  // The seam into the coarse target costs the patch little.
  CHECK(after <= 1.1 * standalone);
}

TEST_CASE("stitch: a whole-ring patch into an open cylinder keeps both boundary loops") {
  const Shape shape = cylinder({1, 4, 0}, {20000, Sampling::random, 5});
  CutOptions options;
  options.stations = StationSpec::by_count(16);
  options.reach = 4;
  const Ribs ribs =
      cut(shape.mesh, make_backbone({Vec3(1, 0, -1.5), Vec3(1, 0, 1.5)}, {}), options);
  const Grid grid = make_ring_grid(shape.mesh, ribs, std::vector<double>(16, 0.0), {17});
  const StitchResult result = stitch(shape.mesh, grid);
  check_watertight(result.mesh, 2, 0);
  CHECK(validate(result.mesh).euler_characteristic == 0);
  // Crossings leave the seam one by one where their whole chain cannot: before, 615 of the 617
  // stayed and the fans held needles of 0.007 degrees; now 114 stay, the thinnest angle is 1.75.
  std::printf("ring into its cylinder: crossings %zu (fanned %zu), smallest patch angle %.3f deg\n",
              result.boundary_crossings, result.fanned_crossings,
              triangle_quality(result.mesh, result.patch_faces).min_angle_degrees.min);
  CHECK(result.fanned_crossings < result.boundary_crossings / 2);
  CHECK(triangle_quality(result.mesh, result.patch_faces).min_angle_degrees.min >= 1);
  // The patch replaced the band between the end ribs: all removed faces lie between them.
  for (const FaceHandle f : result.removed_faces)
    CHECK(std::abs(face_centroid(shape.mesh, f)[2]) < 1.6);
  // Into another (coarser) cylinder too.
  const Shape other = cylinder({1, 4, 0}, {5000, Sampling::random, 9});
  const StitchResult into_other = stitch(other.mesh, grid);
  CHECK_FALSE(into_other.same_mesh);
  check_watertight(into_other.mesh, 2, 0);
}

TEST_CASE("stitch: errors: the region is not in the target, the region is not a disk") {
  const EdgeCase setup = blend_edge(20000, 8, Sampling::random, 30, 9);
  // A box that is narrower in y: its edge blend lies 0.2 away from the patch's boundary.
  const Shape narrow = blend_box({Vec3(4, 1.6, 2), 0.3}, {20000, Sampling::random, 8});
  const std::string missing = geometry_error_of([&] { stitch(narrow.mesh, setup.grid); });
  CHECK(missing.find("the target mesh does not contain the region") != std::string::npos);
  CHECK((missing.find("boundary sample (rib") != std::string::npos ||
         missing.find("cannot be re-traced") != std::string::npos));
  // The same box with a handle added inside the region (two faces near the middle of the patch
  // joined by a tube): the faces inside the boundary are no longer a disk.
  const Mesh& mesh = setup.shape.mesh;
  const GridSample& middle = setup.grid.at(15, 4);
  const Rib& rib = setup.ribs.ribs[15];
  const FaceHandle f = rib.faces[rib.segment_at(middle.u)];
  const Rib& next = setup.ribs.ribs[17];
  const FaceHandle g = next.faces[next.segment_at(setup.grid.at(17, 4).u)];
  const Mesh handled = with_handle(mesh, f, g);
  const std::string handle = geometry_error_of([&] { stitch(handled, setup.grid); });
  CHECK(handle.find("the region inside the patch boundary is not a disk") != std::string::npos);
  CHECK(handle.find("handle or a hole") != std::string::npos);
  // Bad options.
  StitchOptions bad;
  bad.snap = 0.5;
  CHECK_THROWS_AS(stitch(mesh, setup.grid, bad), ArgumentError);
}

TEST_CASE("stitch: a grid column on a sharp crease (the crest), odd sample counts") {
  // The crest of a crease that is a line of mesh edges is a rib point exactly; the grid's
  // middle column between crest - w and crest + w misses it by an ulp for some w. The sample
  // must still be that rib point (not a face point beside it on the edge): the cut then left a
  // zero-area sliver, or failed with "inconsistent cut", on anchor_dense's concave edge.
  for (const Sampling sampling : {Sampling::aligned, Sampling::random, Sampling::decimated}) {
    const Shape shape = crease({}, {5000, sampling, 3});
    CutOptions options;
    options.stations = StationSpec::by_count(20);
    options.reach = 0.5;
    const Ribs ribs = cut(shape.mesh, make_backbone(off_crease, {}), options);
    const Trajectory crest = crest_trajectory(ribs, {});
    for (const double w : {0.1, 0.13, 0.17, 0.23})
      for (const std::size_t m : {3, 5, 7, 9}) {
        const Trajectory a = offset_trajectory(ribs, {-w, crest});
        const Trajectory b = offset_trajectory(ribs, {w, crest});
        const Grid grid = make_grid(shape.mesh, ribs, a.u, b.u, {m});
        for (std::size_t i = 0; i < grid.rib_count; ++i)
          CHECK(grid.at(i, m / 2).where.kind == SurfacePoint::Kind::edge);
        INFO(sampling_name(sampling) << " w " << w << " m " << m);
        check_watertight(stitch(shape.mesh, grid).mesh, 1, 0);
      }
  }
}
