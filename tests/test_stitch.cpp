// Cutting a region out of a mesh and stitching a patch in (geom/stitch/mesh_cut.h, geom/stitch/surface_path.h,
// geom/stitch/stitch.h): exact areas on a flat mesh, topology on closed and open shapes, the errors,
// and the figures of the method on the blend box and the cylinder.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/method/grid.h"
#include "geom/stitch/mesh_cut.h"
#include "geom/metrics/metrics.h"
#include "geom/method/patch.h"
#include "geom/profile/profile.h"
#include "geom/profile/reshape.h"
#include "geom/method/ribs.h"
#include "geom/shapes/shapes.h"
#include "geom/stitch/stitch.h"
#include "geom/stitch/surface_path.h"
#include "geom/method/trajectory.h"
#include "geom/mesh/validate.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using namespace fishbone::test;

namespace {

// ---- a flat mesh with exact answers ---------------------------------------------------------

// cols x rows unit squares in z = 0, each split along (i, j) - (i + 1, j + 1), normal +z.
Mesh flat_grid(int cols, int rows) {
  Mesh mesh;
  std::vector<VertexHandle> v;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) v.push_back(mesh.add_vertex(Vec3(i, j, 0)));
  const auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j * (cols + 1) + i)]; };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return mesh;
}

// The face point of the flat grid at (x, y) (strictly inside a face).
SurfacePoint flat_point(const Mesh& mesh, double x, double y) {
  for (const FaceHandle f : mesh.faces()) {
    const auto c = face_corners(mesh, f);
    const Vec3 a = mesh.point(c[0]), b = mesh.point(c[1]), d = mesh.point(c[2]);
    const double det = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
    const double w1 = ((x - a[0]) * (d[1] - a[1]) - (y - a[1]) * (d[0] - a[0])) / det;
    const double w2 = ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) / det;
    if (w1 > 0 && w2 > 0 && w1 + w2 < 1) return SurfacePoint::in_face(f, Vec3(1 - w1 - w2, w1, w2));
  }
  FAIL("no face holds the point");
  return {};
}

// A closed loop through the given face points, embedded with plane paths between them.
std::vector<CutPoint> traced_loop(const Mesh& mesh, const std::vector<std::array<double, 2>>& corners) {
  std::vector<CutPoint> loop;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const auto& p = corners[k];
    const auto& q = corners[(k + 1) % corners.size()];
    const SurfacePoint a = flat_point(mesh, p[0], p[1]), b = flat_point(mesh, q[0], q[1]);
    loop.push_back(CutPoint{a, position(mesh, a), k});
    const PlanePath path = trace_plane_path(mesh, a, position(mesh, a), b, position(mesh, b));
    REQUIRE(path.reached);
    for (const SurfacePoint& s : path.crossings) loop.push_back(CutPoint{s, position(mesh, s), k});
  }
  return loop;
}

double area_of(const IndexedTriangles& soup) {
  double area = 0;
  for (const auto& t : soup.triangles) {
    const Vec3& a = soup.points[static_cast<std::size_t>(t[0])];
    const Vec3& b = soup.points[static_cast<std::size_t>(t[1])];
    const Vec3& c = soup.points[static_cast<std::size_t>(t[2])];
    area += 0.5 * OpenMesh::cross(b - a, c - a)[2];  // signed: a flipped piece would subtract
  }
  return area;
}

double polygon_area(const std::vector<std::array<double, 2>>& p) {
  double area = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& a = p[k];
    const auto& b = p[(k + 1) % p.size()];
    area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
  }
  return area;
}

// Adds a handle to a mesh: faces f and g are removed and their corner loops joined by a tube of
// six triangles, so the mesh's genus grows by one (the tube's shape does not matter here).
Mesh with_handle(const Mesh& mesh, FaceHandle f, FaceHandle g) {
  IndexedTriangles soup;
  for (const VertexHandle v : mesh.vertices()) soup.points.push_back(mesh.point(v));
  for (const FaceHandle h : mesh.faces()) {
    if (h == f || h == g) continue;
    const auto c = face_corners(mesh, h);
    soup.triangles.push_back({c[0].idx(), c[1].idx(), c[2].idx()});
  }
  const auto p = face_corners(mesh, f), q = face_corners(mesh, g);
  const int a = p[0].idx(), b = p[1].idx(), c = p[2].idx();
  const int d = q[0].idx(), e = q[1].idx(), x = q[2].idx();
  for (const std::array<int, 3>& t : {std::array<int, 3>{a, b, d}, {a, d, e}, {b, c, x}, {b, x, d},
                                      {c, a, e}, {c, e, x}})
    soup.triangles.push_back(t);
  BuiltMesh built = build_mesh(soup);
  REQUIRE(built.report.faces_dropped == 0);
  REQUIRE(built.report.vertex_copies == 0);
  REQUIRE(built.report.degenerate_faces == 0);
  INFO("loops " << built.report.boundary_loops << " genus " << built.report.genus);
  REQUIRE(built.report.genus == validate(mesh).genus + 1);
  return std::move(built.mesh);
}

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
  setup.ribs = cut(setup.shape.mesh, make_backbone({Vec3(-1.5, c, c), Vec3(1.5, c, c)}, {}), options);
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

// ---- mesh cut ------------------------------------------------------------------------------

TEST_CASE("cut_region: a loop along grid lines removes exactly the faces inside") {
  const Mesh mesh = flat_grid(10, 10);
  std::vector<CutPoint> loop;
  const auto add = [&](int i, int j) {
    const VertexHandle v(j * 11 + i);
    loop.push_back(CutPoint{SurfacePoint::at_vertex(v), mesh.point(v), 0});
  };
  for (int i = 2; i < 6; ++i) add(i, 2);
  for (int j = 2; j < 6; ++j) add(6, j);
  for (int i = 6; i > 2; --i) add(i, 6);
  for (int j = 6; j > 2; --j) add(2, j);
  const std::vector<std::vector<CutPoint>> loops{loop};
  const RegionCut cut = cut_region(mesh, loops);
  CHECK(cut.removed_faces.size() == 32);
  CHECK(cut.outside.triangles.size() == 200 - 32);
  CHECK(cut.snapped_points == 0);
  CHECK(std::abs(area_of(cut.outside) - (100 - 16)) <= 1e-12);
  for (std::size_t k = 0; k < loop.size(); ++k) CHECK(cut.loop_vertices[0][k] == loop[k].where.vertex.idx());
}

TEST_CASE("cut_region: a traced polygon through faces removes exactly its area, no T-junctions") {
  const Mesh mesh = flat_grid(10, 10);
  const std::vector<std::array<double, 2>> corners{{2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}, {4.1, 6.05}, {2.45, 7.3}};
  const std::vector<std::vector<CutPoint>> loops{traced_loop(mesh, corners)};
  const RegionCut cut = cut_region(mesh, loops);
  CHECK(std::abs(area_of(cut.outside) - (100 - polygon_area(corners))) <= 1e-12);
  // Every triangle outside keeps the orientation (positive area), and the result is a manifold
  // with one hole whose boundary has exactly the loop's vertices.
  for (const auto& t : cut.outside.triangles) {
    const Vec3& a = cut.outside.points[static_cast<std::size_t>(t[0])];
    const Vec3& b = cut.outside.points[static_cast<std::size_t>(t[1])];
    const Vec3& c = cut.outside.points[static_cast<std::size_t>(t[2])];
    CHECK(OpenMesh::cross(b - a, c - a)[2] > 0);
  }
  const BuiltMesh built = build_mesh(cut.outside);
  CHECK(built.report.faces_dropped == 0);
  CHECK(built.report.vertex_copies == 0);
  CHECK(built.report.boundary_loops == 2);
  // The hole's boundary has one edge per distinct loop vertex (crossings through a vertex of the
  // grid merge).
  std::vector<int> distinct = cut.loop_vertices[0];
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  CHECK(built.report.boundary_loop_edges == std::vector<int>{static_cast<int>(distinct.size()), 40});
  CHECK(built.report.genus == 0);
}

TEST_CASE("cut_region: a loop point close to a vertex snaps onto it") {
  const Mesh mesh = flat_grid(10, 10);
  const std::vector<std::array<double, 2>> corners{{2.0002, 2.0001}, {7.5, 2.6}, {5.5, 6.4}};
  const std::vector<std::vector<CutPoint>> loops{traced_loop(mesh, corners)};
  const RegionCut cut = cut_region(mesh, loops);
  CHECK(cut.snapped_points >= 1);
  CHECK(cut.loop_vertices[0][0] == 2 * 11 + 2);  // the vertex at (2, 2)
  // The vertex stays where it is (the cut pieces stay in their faces' planes).
  CHECK(cut.outside.points[2 * 11 + 2] == Vec3(2, 2, 0));
  RegionCutOptions exact;
  exact.snap = 0;
  CHECK(cut_region(mesh, loops, exact).snapped_points == 0);
}

TEST_CASE("cut_region: errors in geometric terms") {
  const Mesh mesh = flat_grid(10, 10);
  RegionCutOptions options;
  options.describe_piece = [](std::size_t piece) { return "side " + std::to_string(piece); };
  // A figure eight crosses itself.
  const std::vector<std::vector<CutPoint>> eight{
      traced_loop(mesh, {{2.3, 2.2}, {7.6, 7.7}, {7.7, 2.4}, {2.2, 7.55}})};
  const std::string crossing = geometry_error_of([&] { cut_region(mesh, eight, options); });
  CHECK(crossing.find("the patch boundary is not simple: side 0 crosses side 2") != std::string::npos);
  // Two points in no common face.
  std::vector<std::vector<CutPoint>> broken{traced_loop(mesh, {{2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}})};
  broken[0].erase(broken[0].begin() + 2);
  CHECK(geometry_error_of([&] { cut_region(mesh, broken, options); }).find("the patch boundary is broken between") !=
        std::string::npos);
  // A hole in the region: the region reaches a boundary of the mesh.
  Mesh holed = flat_grid(10, 10);
  holed.delete_face(FaceHandle(2 * (5 * 10 + 5)), false);
  holed.garbage_collection();
  const std::vector<std::vector<CutPoint>> around{traced_loop(holed, {{2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}, {2.1, 7.2}})};
  CHECK(geometry_error_of([&] { cut_region(holed, around, options); })
            .find("the region inside the patch boundary reaches a boundary of the target mesh") !=
        std::string::npos);
  // A handle inside the region: not a disk.
  const Mesh handled = with_handle(mesh, FaceHandle(2 * (3 * 10 + 3)), FaceHandle(2 * (5 * 10 + 6) + 1));
  const std::vector<std::vector<CutPoint>> ring{traced_loop(handled, {{2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}, {2.1, 7.2}})};
  const std::string handle = geometry_error_of([&] { cut_region(handled, ring, options); });
  CHECK(handle.find("the region inside the patch boundary is not a disk: its Euler characteristic is -1") !=
        std::string::npos);
}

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
    const ReferenceMetrics deviation_before = reference_metrics(input, reference, result.removed_faces);
    const ReferenceMetrics deviation_after = reference_metrics(result.mesh, reference, result.patch_faces);
    std::printf("blend box 30k seed %llu: normal noise patch %.4f / region before %.4f = %.1f%% "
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
    const ReferenceMetrics deviation_ideal = reference_metrics(ideal_patch(setup.grid, reference), reference);
    CHECK(deviation_after.normal_deviation_degrees.mean <= 1.15 * deviation_ideal.normal_deviation_degrees.mean);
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
  for (const FaceHandle f : a.mesh.faces()) CHECK(face_corners(a.mesh, f) == face_corners(b.mesh, f));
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
  for (const Grid& grid : variants) {
    const StitchResult plain = stitch(mesh, grid);
    const StitchPlan plan = plan_stitch(mesh, grid);
    CHECK(plan.patch_faces() == plain.patch_faces);
    CHECK(plan.removed_faces == plain.removed_faces);
    CHECK(plan.layout.face_count == plain.mesh.n_faces());
    Mesh built;
    build_stitch(mesh, plan, built);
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
  }

  // Another boundary is another cut; composed, the steps are the plan.
  const std::vector<double> wide_a(setup.ribs.ribs.size(), -0.55), wide_b(setup.ribs.ribs.size(), 0.55);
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
  CHECK_THROWS_AS(plan_stitch(mesh, setup.grid, first_boundary, two_loops, known),
                  std::invalid_argument);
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
    const Ribs ribs = cut(shape.mesh, make_backbone({Vec3(-1.5, 0.95, 0.95), Vec3(0, 0.96, 0.95),
                                                     Vec3(1.5, 0.95, 0.95)}, {}), options);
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
  std::printf("stitch of the example's grid, 20k-face boxes, 8 seeds: smallest patch angle %.3f deg\n", worst);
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
  for (const Diagonal diagonal : {Diagonal::forward, Diagonal::backward, Diagonal::alternate, Diagonal::shorter}) {
    StitchOptions options;
    options.patch.diagonal = diagonal;
    const StitchResult result = stitch(dense.shape.mesh, dense.grid, options);
    check_watertight(result.mesh, 0, 0);
    const double before = normal_noise(dense.shape.mesh, result.removed_faces).normal_noise;
    const double after = normal_noise(result.mesh, result.patch_faces).normal_noise;
    const double ideal = normal_noise(ideal_patch(dense.grid, *dense.shape.reference)).normal_noise;
    std::printf("blend box 120k diagonal %d: patch noise %.4f / region before %.4f = %.1f%% "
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
  const ReferenceMetrics deviation_before = reference_metrics(coarse.mesh, *coarse.reference, result.removed_faces);
  const ReferenceMetrics deviation_after = reference_metrics(result.mesh, *coarse.reference, result.patch_faces);
  std::printf("dense 300k -> decimated 20k: patch noise %.4f (alone %.4f) / target region %.4f = "
              "%.1f%%; normal deviation %.3f / %.3f deg; farthest sample %.2e; crossings %zu "
              "(fanned %zu)\n",
              after, standalone, before, 100 * after / before,
              deviation_after.normal_deviation_degrees.mean,
              deviation_before.normal_deviation_degrees.mean, result.max_projection_distance,
              result.boundary_crossings, result.fanned_crossings);
  // The seam into the coarse target costs the patch little.
  CHECK(after <= 1.1 * standalone);
}

TEST_CASE("stitch: a whole-ring patch into an open cylinder keeps both boundary loops") {
  const Shape shape = cylinder({1, 4, 0}, {20000, Sampling::random, 5});
  CutOptions options;
  options.stations = StationSpec::by_count(16);
  options.reach = 4;
  const Ribs ribs = cut(shape.mesh, make_backbone({Vec3(1, 0, -1.5), Vec3(1, 0, 1.5)}, {}), options);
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
  for (const FaceHandle f : result.removed_faces) CHECK(std::abs(face_centroid(shape.mesh, f)[2]) < 1.6);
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
  CHECK_THROWS_AS(stitch(mesh, setup.grid, bad), std::invalid_argument);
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
