// Grid, smoothing and patch (geom/method/grid.h, geom/method/smooth.h, geom/method/patch.h): the
// alignment of samples to ribs and trajectories, the errors, and the paper's ideal pattern in the
// limit (section 3: on a cylinder the normal jump across strips is 2 pi / n and the patch's normal
// noise vanishes as the input gets denser).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "geom/mesh/errors.h"
#include "geom/method/grid.h"
#include "geom/method/patch.h"
#include "geom/method/rib_range.h"
#include "geom/method/ribs.h"
#include "geom/method/smooth.h"
#include "geom/method/untangle.h"
#include "geom/metrics/metrics.h"
#include "geom/shapes/shapes.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using namespace fishbone::test;

namespace {

constexpr double pi = std::numbers::pi;

// The blend box of the acceptance tests: a backbone along the middle line of the blend of the
// long edge at y = z = +1 (blend 0.3), 60 ribs of reach 0.8.
struct EdgeSetup {
  Shape shape;
  Ribs ribs;
};

EdgeSetup blend_edge(std::size_t faces, std::uint64_t seed, std::size_t ribs = 60,
                     Sampling sampling = Sampling::random) {
  EdgeSetup setup{blend_box({}, {faces, sampling, seed}), {}};
  const double c = 0.7 + 0.3 / std::sqrt(2.0);
  const Backbone backbone = make_backbone({Vec3(-1.5, c, c), Vec3(1.5, c, c)}, {});
  CutOptions options;
  options.stations = StationSpec::by_count(ribs);
  options.reach = 0.8;
  setup.ribs = cut(setup.shape.mesh, backbone, options);
  return setup;
}

// A cylinder of radius 1 along z cut by planes z = const (the backbone runs on the surface
// along x = 1, y = 0, so every rib's origin is well defined), ribs closed (reach 4 > pi).
EdgeSetup cylinder_rings(std::size_t faces, std::uint64_t seed, std::size_t ribs) {
  EdgeSetup setup{cylinder({1, 4, 0}, {faces, Sampling::random, seed}), {}};
  const Backbone backbone = make_backbone({Vec3(1, 0, -1.5), Vec3(1, 0, 1.5)}, {});
  CutOptions options;
  options.stations = StationSpec::by_count(ribs);
  options.reach = 4;
  setup.ribs = cut(setup.shape.mesh, backbone, options);
  return setup;
}

std::vector<double> constant(const Ribs& ribs, double u) {
  return std::vector<double>(ribs.ribs.size(), u);
}

// u on every rib, except `value` on rib k.
std::vector<double> constant_but(const Ribs& ribs, double u, std::size_t k, double value) {
  std::vector<double> result;
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) result.push_back(i == k ? value : u);
  return result;
}

// Arc length along the rib polyline from u0 to u1 (u0 < u1), summed from the rib's points.
double polyline_length(const Rib& rib, double u0, double u1) {
  std::vector<Vec3> points{rib.position_at(u0)};
  for (const RibStep& step : rib_points_between(rib, u0, u1))
    points.push_back(rib.points[step.point].position);
  points.push_back(rib.position_at(u1));
  double length = 0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) length += (points[k + 1] - points[k]).norm();
  return length;
}

// The edge between two vertices of a mesh (the patch mesh's vertices are canonical samples in
// row-major order; `vertex_of` maps a sample index to the vertex).
EdgeHandle edge_between(const Mesh& mesh, VertexHandle a, VertexHandle b) {
  return mesh.edge_handle(mesh.find_halfedge(a, b));
}

}  // namespace

TEST_CASE("grid: sample (i, j) lies on rib i at trajectory j's u, at equal arc length") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const EdgeSetup setup = blend_edge(20000, seed, 30);
    const Mesh& mesh = setup.shape.mesh;
    const double size = bounds(mesh).diagonal();
    const std::size_t n = setup.ribs.ribs.size(), m = 17;
    // Trajectories that wander a little from rib to rib, a > b on purpose on one seed.
    std::vector<double> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = -0.5 + 0.05 * std::sin(0.7 * static_cast<double>(i + seed));
      b[i] = 0.45 + 0.05 * std::cos(0.3 * static_cast<double>(i));
      if (seed == 2) std::swap(a[i], b[i]);
    }
    const Grid grid = make_grid(mesh, setup.ribs, a, b, {m});
    REQUIRE(grid.rib_count == n);
    REQUIRE(grid.sample_count == m);
    REQUIRE(grid.samples.size() == n * m);
    CHECK(grid.source == identify(mesh));
    for (std::size_t i = 0; i < n; ++i) {
      const Rib& rib = setup.ribs.ribs[i];
      CHECK(grid.at(i, 0).u == a[i]);  // exactly the trajectories at both ends
      CHECK(grid.at(i, m - 1).u == b[i]);
      const double step = (b[i] - a[i]) / static_cast<double>(m - 1);
      for (std::size_t j = 0; j < m; ++j) {
        const GridSample& s = grid.at(i, j);
        // On rib i (<= 1e-12 x size), at the column's u, and its surface point is the same point.
        CHECK((s.position - rib.position_at(s.u)).norm() <= 1e-12 * size);
        CHECK(std::abs(s.u - (a[i] + step * static_cast<double>(j))) <=
              1e-12 * std::abs(b[i] - a[i]));
        CHECK((position(mesh, s.where) - s.position).norm() <= 1e-12 * size);
        CHECK(std::abs(rib.plane.signed_distance(s.position)) <= 1e-12 * size);
        // Equal arc length along the rib polyline between consecutive samples.
        if (j + 1 < m) {
          const double lo = std::min(s.u, grid.at(i, j + 1).u),
                       hi = std::max(s.u, grid.at(i, j + 1).u);
          CHECK(std::abs(polyline_length(rib, lo, hi) - std::abs(step)) <=
                1e-12 * std::abs(b[i] - a[i]));
        }
      }
    }
    // Column j is a trajectory: one u per rib.
    const std::vector<double> column = grid.column(5);
    for (std::size_t i = 0; i < n; ++i) CHECK(column[i] == grid.at(i, 5).u);
    CHECK(grid.planes.size() == n);
    CHECK(grid.t.front() == 0);
    CHECK(grid.t.back() == 1);
    CHECK(grid.first_rib.plane.point == setup.ribs.ribs.front().plane.point);
    CHECK(grid.last_rib.plane.point == setup.ribs.ribs.back().plane.point);
  }
}

TEST_CASE("grid: a > b gives the same strip with columns reversed and the same orientation") {
  const EdgeSetup setup = blend_edge(20000, 4, 20);
  const Mesh& mesh = setup.shape.mesh;
  const Grid forward =
      make_grid(mesh, setup.ribs, constant(setup.ribs, -0.4), constant(setup.ribs, 0.4), {9});
  const Grid backward =
      make_grid(mesh, setup.ribs, constant(setup.ribs, 0.4), constant(setup.ribs, -0.4), {9});
  CHECK(forward.flip != backward.flip);
  for (std::size_t i = 0; i < forward.rib_count; ++i)
    for (std::size_t j = 0; j < 9; ++j)
      CHECK((forward.at(i, j).position - backward.at(i, 8 - j).position).norm() <= 1e-15);
  // Both patches face the way the surface does: outward (the box is centred at the origin).
  for (const Grid* grid : {&forward, &backward}) {
    const Mesh patch = patch_mesh(*grid);
    for (const FaceHandle f : patch.faces())
      CHECK(OpenMesh::dot(face_normal(patch, f), face_centroid(patch, f)) > 0);
  }
}

TEST_CASE("grid: errors name the rib, the trajectory and what would work") {
  const EdgeSetup setup = blend_edge(20000, 1, 20);
  const Mesh& mesh = setup.shape.mesh;
  const Ribs& ribs = setup.ribs;
  const std::vector<double> far = constant_but(ribs, 0.5, 7, 0.95);  // beyond the reach 0.8
  const std::string off =
      geometry_error_of([&] { make_grid(mesh, ribs, constant(ribs, -0.5), far, {5}); });
  CHECK(off.find("trajectory b runs off rib 7 at u = 0.95") != std::string::npos);
  CHECK(off.find("the rib covers u in [") != std::string::npos);
  CHECK(off.find("reach >= ") != std::string::npos);

  const std::vector<double> crossing = constant_but(ribs, 0.5, 12, -0.6);
  const std::string cross =
      geometry_error_of([&] { make_grid(mesh, ribs, constant(ribs, -0.5), crossing, {5}); });
  CHECK(cross.find("trajectories a and b cross between ribs 11 and 12") != std::string::npos);
  const std::string same = geometry_error_of(
      [&] { make_grid(mesh, ribs, constant(ribs, 0.1), constant(ribs, 0.1), {5}); });
  CHECK(same.find("coincide on rib 0") != std::string::npos);
  CHECK(geometry_error_of([&] {
          make_ring_grid(mesh, ribs, constant(ribs, 0), {8});
        }).find("rib 0 is open") != std::string::npos);
  CHECK_THROWS_AS(make_grid(mesh, ribs, constant(ribs, -0.5), constant(ribs, 0.5), {1}),
                  ArgumentError);
  CHECK_THROWS_AS(make_grid(mesh, ribs, std::vector<double>(3, 0.0), constant(ribs, 0.5), {5}),
                  ArgumentError);
  // check_trajectory_values: the one check of a trajectory given to a grid stage.
  CHECK_THROWS_WITH(make_grid(mesh, ribs, std::vector<double>(3, 0.0), constant(ribs, 0.5), {5}),
                    "grid: trajectory a has 3 values, one per rib is needed (20 ribs)");
  CHECK(bad_parameter_of([&] {
          make_grid(mesh, ribs, constant(ribs, -0.5), constant_but(ribs, 0.5, 4, NAN), {5});
        }) == "b");
}

TEST_CASE("grid: ribs that overlap inside the grid are refused with the untangle advice") {
  // A rim blend around a small cylinder: the station planes all contain the axis, so ribs
  // running inwards over the top disk cross each other past the axis (0.44 from the rim).
  const Shape shape = curved_blend({0.5, 1.0, 0.3}, {20000, Sampling::random, 2});
  const double r = 0.2 + 0.3 * std::cos(pi / 4), z = 0.2 + 0.3 * std::sin(pi / 4);
  std::vector<Vec3> points;
  for (int k = 0; k <= 8; ++k) {
    const double angle = 0.25 * pi * k / 8.0;
    points.emplace_back(r * std::cos(angle), r * std::sin(angle), z);
  }
  CutOptions options;
  options.stations = StationSpec::by_count(8);
  options.reach = 1.0;
  const Ribs ribs = cut(shape.mesh, make_backbone(points, {}), options);
  const std::string message = geometry_error_of(
      [&] { make_grid(shape.mesh, ribs, constant(ribs, -0.7), constant(ribs, 0.7), {9}); });
  CHECK(message.find("ribs 0 and 1 overlap within the grid (u in [") != std::string::npos);
  CHECK(message.find("untangle the ribs (untangle(ribs, width = 0.7))") != std::string::npos);
  CHECK(message.find("beyond the other rib's plane") != std::string::npos);
  CHECK(overlaps(ribs, constant(ribs, -0.7), constant(ribs, 0.7)).size() == ribs.ribs.size() - 1);
  // A narrow grid on the rim itself does not reach the crossing.
  CHECK(overlaps(ribs, constant(ribs, -0.2), constant(ribs, 0.2)).empty());
  CHECK_NOTHROW(make_grid(shape.mesh, ribs, constant(ribs, -0.2), constant(ribs, 0.2), {9}));
}

TEST_CASE("grid: a ring grid closes every rib, column m - 1 is column 0 one turn later") {
  const EdgeSetup setup = cylinder_rings(20000, 3, 12);
  const Mesh& mesh = setup.shape.mesh;
  const std::size_t m = 17;
  const Grid grid = make_ring_grid(mesh, setup.ribs, constant(setup.ribs, 0.25), {m});
  REQUIRE(grid.ring);
  for (std::size_t i = 0; i < grid.rib_count; ++i) {
    const Rib& rib = setup.ribs.ribs[i];
    REQUIRE(rib.closed);
    CHECK(grid.at(i, m - 1).position == grid.at(i, 0).position);
    CHECK(grid.at(i, m - 1).where == grid.at(i, 0).where);
    CHECK(grid.at(i, m - 1).u == 0.25 + rib.length());
    for (std::size_t j = 0; j + 1 < m; ++j)
      CHECK(std::abs(grid.at(i, j).u - (0.25 + rib.length() * static_cast<double>(j) / 16.0)) <=
            1e-12);
  }
  const Mesh patch = patch_mesh(grid);
  CHECK(patch.n_vertices() == grid.rib_count * (m - 1));
  CHECK(patch.n_faces() == 2 * (grid.rib_count - 1) * (m - 1));
  const auto loops = patch_boundary(grid);
  REQUIRE(loops.size() == 2);
  CHECK(loops[0].size() == m - 1);
  CHECK(loops[1].size() == m - 1);
}

TEST_CASE("patch: diagonals, counts and the boundary loop with the patch on its left") {
  const EdgeSetup setup = blend_edge(20000, 5, 10);
  const Grid grid = make_grid(setup.shape.mesh, setup.ribs, constant(setup.ribs, -0.5),
                              constant(setup.ribs, 0.5), {6});
  for (const Diagonal diagonal :
       {Diagonal::forward, Diagonal::backward, Diagonal::alternate, Diagonal::shorter}) {
    const auto triangles = patch_triangles(grid, {diagonal});
    CHECK(triangles.size() == 2 * 9 * 5);
    const Mesh mesh = patch_mesh(grid, {diagonal});
    CHECK(mesh.n_faces() == 90);
    CHECK(mesh.n_vertices() == 60);
  }
  // forward splits every quad along (i, j) - (i + 1, j + 1); shorter picks the shorter one.
  const auto forward = patch_triangles(grid, {Diagonal::forward});
  const auto shorter = patch_triangles(grid, {Diagonal::shorter});
  for (std::size_t q = 0; q < forward.size() / 2; ++q) {
    const std::size_t i = q / 5, j = q % 5;
    const auto has = [](const PatchTriangle& t, std::size_t v) {
      return t[0] == v || t[1] == v || t[2] == v;
    };
    CHECK(has(forward[2 * q], grid.index(i, j)));
    CHECK(has(forward[2 * q], grid.index(i + 1, j + 1)));
    CHECK(has(forward[2 * q + 1], grid.index(i, j)));
    CHECK(has(forward[2 * q + 1], grid.index(i + 1, j + 1)));
    const double d1 = (grid.at(i + 1, j + 1).position - grid.at(i, j).position).norm();
    const double d2 = (grid.at(i, j + 1).position - grid.at(i + 1, j).position).norm();
    const bool forward_chosen = has(shorter[2 * q], grid.index(i, j)) &&
                                has(shorter[2 * q], grid.index(i + 1, j + 1)) &&
                                has(shorter[2 * q + 1], grid.index(i, j)) &&
                                has(shorter[2 * q + 1], grid.index(i + 1, j + 1));
    CHECK(forward_chosen == (d1 <= d2 * (1 + 1e-12)));
  }
  // The boundary runs a, last rib, b reversed, first rib reversed, with the patch on its left:
  // every boundary step is a halfedge of some patch triangle in that direction.
  const auto loops = patch_boundary(grid);
  REQUIRE(loops.size() == 1);
  CHECK(loops[0].size() == 2 * (10 - 1) + 2 * (6 - 1));
  CHECK(loops[0][0] == grid.index(0, 0));
  for (std::size_t k = 0; k < loops[0].size(); ++k) {
    const std::size_t from = loops[0][k], to = loops[0][(k + 1) % loops[0].size()];
    const bool found = std::any_of(forward.begin(), forward.end(), [&](const PatchTriangle& t) {
      for (int e = 0; e < 3; ++e)
        if (t[static_cast<std::size_t>(e)] == from &&
            t[static_cast<std::size_t>((e + 1) % 3)] == to)
          return true;
      return false;
    });
    CHECK(found);
  }
}

TEST_CASE("patch: the ideal pattern in the limit on a random cylinder (n = 16 strips)") {
  // Section 3: a regular n-gon swept along the axis has the normal jump 2 pi / n across strips
  // and 0 within. Resampled from a random mesh, the samples lie on the input's chords, off the
  // circle by O(h^2): the patch's normal noise falls with the square of the input's edge length
  // h, i.e. 10x per 10x faces, while the input keeps the jitter's tilts (falling only as h).
  const std::size_t n = 16;
  double previous = 0;
  for (const std::size_t faces : {5000, 50000}) {
    double patch_noise = 0, input_noise = 0, jump_error = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const EdgeSetup setup = cylinder_rings(faces, seed, 16);
      const Mesh& mesh = setup.shape.mesh;
      const Grid grid = make_ring_grid(mesh, setup.ribs, constant(setup.ribs, 0), {n + 1});
      const Mesh patch = patch_mesh(grid);
      patch_noise += normal_noise(patch).normal_noise / 3;
      std::vector<FaceHandle> region;
      for (const FaceHandle f : mesh.faces())
        if (std::abs(face_centroid(mesh, f)[2]) < 1.5) region.push_back(f);
      input_noise += normal_noise(mesh, region).normal_noise / 3;
      // Jumps across strips: the edges along trajectories, (i, j) - (i + 1, j).
      double sum = 0;
      std::size_t count = 0;
      for (std::size_t i = 0; i + 1 < grid.rib_count; ++i)
        for (std::size_t j = 0; j < n; ++j) {
          const VertexHandle a(static_cast<int>(i * n + j)), b(static_cast<int>((i + 1) * n + j));
          sum += normal_jump(patch, edge_between(patch, a, b));
          ++count;
        }
      jump_error = std::max(jump_error, std::abs(sum / static_cast<double>(count) - 2 * pi / n));
    }
    std::printf(
        "cylinder %zu faces: patch noise %.3e, input noise %.3e (ratio %.2f%%), "
        "mean jump across strips - 2 pi / n = %.2e\n",
        faces, patch_noise, input_noise, 100 * patch_noise / input_noise, jump_error);
    CHECK(jump_error <= 1e-3 * (2 * pi / n));
    if (faces == 50000) {
      CHECK(patch_noise <= 0.02 * input_noise);
      CHECK(patch_noise * 5 <= previous);  // at least 5x lower per 10x faces
    }
    previous = patch_noise;
  }
}

TEST_CASE("patch: on the ideal cylinder sampling every strip is exactly 2 pi / n") {
  // Samples exactly on the circle at the n-gon's corners (the limit of dense input): the patch
  // is the regular n-gon sweep, normal noise 0 up to rounding, for every diagonal.
  const std::size_t n = 12;
  Grid grid;
  grid.rib_count = 8;
  grid.sample_count = n + 1;
  grid.ring = true;
  grid.flip = true;  // i runs along +z, j counterclockwise: (i, j), (i + 1, j), ... faces inwards
  for (std::size_t i = 0; i < grid.rib_count; ++i)
    for (std::size_t j = 0; j <= n; ++j) {
      const double angle = 2 * pi * static_cast<double>(j % n) / static_cast<double>(n);
      grid.samples.push_back(
          GridSample{static_cast<double>(j),
                     Vec3(std::cos(angle), std::sin(angle), 0.3 * static_cast<double>(i)),
                     {}});
    }
  for (const Diagonal diagonal :
       {Diagonal::forward, Diagonal::backward, Diagonal::alternate, Diagonal::shorter}) {
    const Mesh patch = patch_mesh(grid, {diagonal});
    const NoiseMetrics noise = normal_noise(patch);
    CHECK(noise.normal_noise <= 1e-12);
    CHECK(std::abs(noise.mean_curvature.mean - 2 * pi / static_cast<double>(n)) <= 1e-12);
  }
}

TEST_CASE("smooth: samples stay on their ribs, in order, ends and boundary columns stay put") {
  const EdgeSetup setup = blend_edge(20000, 6, 30);
  const Mesh& mesh = setup.shape.mesh;
  const double size = bounds(mesh).diagonal();
  const std::size_t n = setup.ribs.ribs.size(), m = 9;
  // A wavy strip: the interior columns wander, smoothing along the trajectories straightens them.
  std::vector<double> a(n), b(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double wave = 0.08 * (i % 2 == 0 ? 1.0 : -1.0);
    a[i] = -0.5 + wave;
    b[i] = 0.5 + wave;
  }
  const Grid grid = make_grid(mesh, setup.ribs, a, b, {m});
  CHECK(smooth(mesh, setup.ribs, grid, {0, 0.5}).samples.size() == grid.samples.size());
  const auto roughness = [&](const Grid& g) {
    double sum = 0;
    for (std::size_t j = 1; j + 1 < m; ++j)
      for (std::size_t i = 1; i + 1 < n; ++i)
        sum +=
            (g.at(i - 1, j).position + g.at(i + 1, j).position - 2.0 * g.at(i, j).position).norm();
    return sum;
  };
  double previous = roughness(grid);
  for (const std::size_t iterations : {1, 4, 16}) {
    const Grid smoothed = smooth(mesh, setup.ribs, grid, {iterations, 0.5});
    for (std::size_t i = 0; i < n; ++i) {
      const Rib& rib = setup.ribs.ribs[i];
      for (std::size_t j = 0; j < m; ++j) {
        const GridSample& s = smoothed.at(i, j);
        CHECK((s.position - rib.position_at(s.u)).norm() <= 1e-12 * size);
        CHECK((position(mesh, s.where) - s.position).norm() <= 1e-12 * size);
        if (j + 1 < m) CHECK(s.u < smoothed.at(i, j + 1).u);
        const bool fixed = i == 0 || i == n - 1 || j == 0 || j == m - 1;
        if (fixed) CHECK(s.u == grid.at(i, j).u);
      }
    }
    const double now = roughness(smoothed);
    CHECK(now < previous);
    previous = now;
  }
  CHECK(previous < 0.5 * roughness(grid));
  CHECK_THROWS_AS(smooth(mesh, setup.ribs, grid, {1, 0}), ArgumentError);
  Ribs fewer = setup.ribs;
  fewer.ribs.pop_back();
  CHECK_THROWS_AS(smooth(mesh, fewer, grid, {}), GeometryError);
  // check_grid_sources: the one check that a stage got the grid's own mesh and ribs.
  CHECK(geometry_error_of([&] { smooth(mesh, fewer, grid, {}); }) ==
        fmt::format("smooth: the grid has {0} ribs but {1} ribs were given: pass the ribs the "
                    "grid was made from",
                    grid.rib_count, fewer.ribs.size()));
}

TEST_CASE("grid: the mesh identity tells meshes apart") {
  const Shape a = blend_box({}, {2000, Sampling::random, 1});
  const Shape b = blend_box({}, {2000, Sampling::random, 2});
  CHECK(identify(a.mesh) == identify(a.mesh));
  CHECK_FALSE(identify(a.mesh) == identify(b.mesh));
  Mesh moved = a.mesh;
  moved.set_point(VertexHandle(7), moved.point(VertexHandle(7)) + Vec3(1e-15, 0, 0));
  CHECK_FALSE(identify(a.mesh) == identify(moved));
}
