#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/io.h"
#include "geom/mesh/validate.h"
#include "geom/metrics/metrics.h"
#include "geom/shapes/shapes.h"
#include "tests/mesh_fixtures.h"

using namespace fishbone::geom;
using fishbone::test::cube;

namespace {

constexpr double pi = std::numbers::pi;

double uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

// An open n-gon cylinder (prism) of `rows` rows around the z axis, vertices exactly on the circle
// of `radius`, each quad split along the same diagonal, outward orientation. `jitter` > 0 moves
// every vertex along the surface by up to jitter * spacing (angle and height): random sampling.
Mesh prism(int n, int rows, double radius = 1, double height = 2, double jitter = 0,
           std::uint64_t seed = 1) {
  std::mt19937_64 engine(seed);
  Mesh mesh;
  std::vector<VertexHandle> vertices;
  const double step = 2 * pi / n, row_height = height / rows;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i < n; ++i) {
      double angle = step * i, z = row_height * j;
      if (jitter > 0) {
        angle += (2 * uniform01(engine) - 1) * jitter * step;
        if (j > 0 && j < rows) z += (2 * uniform01(engine) - 1) * jitter * row_height;
      }
      vertices.push_back(
          mesh.add_vertex(Vec3(radius * std::cos(angle), radius * std::sin(angle), z)));
    }
  auto at = [&](int i, int j) { return vertices[static_cast<std::size_t>(j * n + (i % n))]; };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return mesh;
}

// A flat (cols x rows) grid of unit squares in the plane z = `z`, normal +z.
Mesh grid(int cols, int rows, double z = 0) {
  Mesh mesh;
  std::vector<VertexHandle> vertices;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) vertices.push_back(mesh.add_vertex(Vec3(i, j, z)));
  auto at = [&](int i, int j) { return vertices[static_cast<std::size_t>(j * (cols + 1) + i)]; };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return mesh;
}

Mesh tetrahedron() {
  Mesh mesh;
  const auto a = mesh.add_vertex(Vec3(1, 1, 1)), b = mesh.add_vertex(Vec3(1, -1, -1)),
             c = mesh.add_vertex(Vec3(-1, 1, -1)), d = mesh.add_vertex(Vec3(-1, -1, 1));
  mesh.add_face(a, b, c);
  mesh.add_face(a, c, d);
  mesh.add_face(a, d, b);
  mesh.add_face(b, d, c);
  return mesh;
}

// Two squares meeting along the x axis, both rising by 45 degrees away from it; `valley` puts
// them above the axis (a concave fold for the upward normals), otherwise below (convex ridge).
Mesh fold(bool valley) {
  Mesh mesh;
  const double s = valley ? 1 : -1;
  const auto a = mesh.add_vertex(Vec3(0, 0, 0)), b = mesh.add_vertex(Vec3(1, 0, 0));
  const auto c = mesh.add_vertex(Vec3(1, 1, s)), d = mesh.add_vertex(Vec3(0, 1, s));
  const auto e = mesh.add_vertex(Vec3(0, -1, s)), f = mesh.add_vertex(Vec3(1, -1, s));
  mesh.add_face(a, b, c);
  mesh.add_face(a, c, d);
  mesh.add_face(a, e, f);
  mesh.add_face(a, f, b);
  return mesh;
}

Mesh translated(Mesh mesh, const Vec3& offset) {
  for (auto vertex : mesh.vertices()) mesh.set_point(vertex, mesh.point(vertex) + offset);
  return mesh;
}

// Faces of the prism away from its two boundary rows.
std::vector<FaceHandle> interior_rows(const Mesh& mesh, int n, int rows) {
  std::vector<FaceHandle> faces;
  for (auto face : mesh.faces()) {
    const int row = face.idx() / (2 * n);
    if (row > 0 && row < rows - 1) faces.push_back(face);
  }
  return faces;
}

// An infinite cylinder around the z axis: the analytic reference of prism().
class CylinderReference : public ReferenceSurface {
 public:
  explicit CylinderReference(double radius) : radius_(radius) {}
  ClosestPoint closest(const Vec3& q) const override {
    const double r = std::hypot(q[0], q[1]);
    const Vec3 normal = r > 0 ? Vec3(q[0] / r, q[1] / r, 0) : Vec3(1, 0, 0);
    return {Vec3(radius_ * normal[0], radius_ * normal[1], q[2]), normal, std::abs(r - radius_)};
  }
  std::string describe() const override { return "cylinder"; }

 private:
  double radius_;
};

Mesh points(const std::vector<Vec3>& positions) {
  Mesh mesh;
  for (const Vec3& p : positions) mesh.add_vertex(p);
  return mesh;
}

Mesh triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  Mesh mesh;
  mesh.add_face(mesh.add_vertex(a), mesh.add_vertex(b), mesh.add_vertex(c));
  return mesh;
}

}  // namespace

TEST_CASE("metrics: aligned n-gon cylinder has jumps 2 pi / n across strips and 0 within") {
  for (int n : {3, 6, 17, 64, 301}) {
    const int rows = 5;
    const Mesh mesh = prism(n, rows, 1.7, 3.0);
    std::size_t across = 0, within = 0;
    for (auto edge : mesh.edges()) {
      if (mesh.is_boundary(edge)) {
        CHECK(normal_jump(mesh, edge) == 0);
        continue;
      }
      const auto h = mesh.halfedge_handle(edge, 0);
      const Vec3 direction =
          mesh.point(mesh.to_vertex_handle(h)) - mesh.point(mesh.from_vertex_handle(h));
      const bool generator = direction[0] == 0 && direction[1] == 0;  // parallel to the axis
      const double jump = normal_jump(mesh, edge);
      if (generator) {
        ++across;
        CHECK(std::abs(jump - 2 * pi / n) <= 1e-12);
      } else {
        ++within;
        CHECK(std::abs(jump) <= 1e-12);
      }
    }
    CHECK(across == static_cast<std::size_t>(n * rows));
    CHECK(within > 0);

    const NoiseMetrics all = normal_noise(mesh);
    CHECK(all.normal_noise <= 1e-12);
    CHECK(std::abs(all.mean_curvature.mean - 2 * pi / n) <= 1e-12);
    const NoiseMetrics interior = normal_noise(mesh, interior_rows(mesh, n, rows));
    CHECK(interior.faces == static_cast<std::size_t>(2 * n * (rows - 2)));
    CHECK(interior.normal_noise <= 1e-12);
    CHECK(interior.roughness <= 1e-12);
    CHECK(std::abs(interior.normal_jump.max - 2 * pi / n) <= 1e-12);
    CHECK(std::abs(interior.normal_jump.min) <= 1e-12);
  }
}

TEST_CASE("metrics: convex edges are positive, concave edges negative") {
  const Mesh box = cube();
  std::size_t right_angles = 0;
  for (auto edge : box.edges()) {
    const double jump = normal_jump(box, edge);
    if (std::abs(jump) > 1e-12) {
      CHECK(std::abs(jump - pi / 2) <= 1e-12);
      ++right_angles;
    }
  }
  CHECK(right_angles == 12);
  for (auto face : box.faces()) CHECK(std::abs(mean_curvature(box, face) - pi) <= 1e-12);

  for (bool valley : {true, false}) {
    const Mesh mesh = fold(valley);
    std::size_t creases = 0;
    for (auto edge : mesh.edges()) {
      const double jump = normal_jump(mesh, edge);
      const auto h = mesh.halfedge_handle(edge, 0);
      const Vec3 a = mesh.point(mesh.from_vertex_handle(h)),
                 b = mesh.point(mesh.to_vertex_handle(h));
      if (a[1] == 0 && b[1] == 0 && a[2] == 0 && b[2] == 0 && !mesh.is_boundary(edge)) {
        ++creases;
        CHECK(std::abs(jump - (valley ? -pi / 2 : pi / 2)) <= 1e-12);
      } else {
        CHECK(std::abs(jump) <= 1e-12);
      }
    }
    CHECK(creases == 1);
  }
}

TEST_CASE("metrics: regular tetrahedron jumps are pi minus the dihedral angle") {
  const Mesh mesh = tetrahedron();
  const double expected = pi - std::acos(1.0 / 3.0);
  for (auto edge : mesh.edges()) CHECK(std::abs(normal_jump(mesh, edge) - expected) <= 1e-12);
  const std::vector<double> h = mean_curvatures(mesh);
  REQUIRE(h.size() == 4);
  for (double value : h) CHECK(std::abs(value - 3 * expected) <= 1e-12);
  const NoiseMetrics noise = normal_noise(mesh);
  CHECK(noise.normal_jump.count == 6);
  CHECK(noise.normal_noise <= 1e-12);
}

TEST_CASE("metrics: a flat plane has no jumps, no curvature, no noise") {
  const Mesh mesh = grid(7, 5);
  for (auto edge : mesh.edges()) CHECK(normal_jump(mesh, edge) == 0);
  const NoiseMetrics noise = normal_noise(mesh);
  CHECK(noise.faces == 70);
  CHECK(noise.normal_jump.count == mesh.n_edges() - 24);
  CHECK(noise.normal_jump.max == 0);
  CHECK(noise.mean_curvature.max == 0);
  CHECK(noise.normal_noise == 0);
  CHECK(noise.roughness == 0);
}

TEST_CASE("metrics: random sampling of a cylinder gives normal noise, aligned none") {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const Mesh aligned = prism(32, 16, 1, 2);
    const Mesh random = prism(32, 16, 1, 2, 0.3, seed);
    const NoiseMetrics a = normal_noise(aligned), r = normal_noise(random);
    CHECK(a.normal_noise <= 1e-12);
    CHECK(r.normal_noise > 0.05);
    CHECK(r.roughness > 0.05);
    CHECK(r.normal_jump.std_dev > a.normal_jump.std_dev);
  }
}

TEST_CASE("metrics: a face set is a set: order and duplicates do not change the bits") {
  const Mesh mesh = prism(12, 6, 1, 2, 0.3, 7);
  std::vector<FaceHandle> faces = interior_rows(mesh, 12, 6);
  const NoiseMetrics first = normal_noise(mesh, faces);
  std::vector<FaceHandle> shuffled = faces;
  std::reverse(shuffled.begin(), shuffled.end());
  shuffled.insert(shuffled.end(), faces.begin(), faces.begin() + 5);
  const NoiseMetrics second = normal_noise(mesh, shuffled);
  CHECK(first.faces == second.faces);
  CHECK(first.normal_noise == second.normal_noise);
  CHECK(first.roughness == second.roughness);
  CHECK(first.normal_jump.mean == second.normal_jump.mean);
  CHECK(first.normal_jump_histogram.counts == second.normal_jump_histogram.counts);
}

TEST_CASE(
    "metrics: a face reads the same from any first corner, so its mesh may list it either way") {
  ShapeOptions options;
  options.sampling = Sampling::random;
  options.faces = 3000;
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    options.seed = seed;
    const Mesh mesh = blend_box({}, options).mesh;
    // The same faces, in the same order, each listed from another corner.
    std::mt19937_64 engine(seed);
    IndexedTriangles soup;
    for (const VertexHandle v : mesh.vertices()) soup.points.push_back(mesh.point(v));
    for (const FaceHandle f : mesh.faces()) {
      std::array<int, 3> t{};
      std::size_t k = 0;
      for (const VertexHandle v : mesh.fv_range(f)) t[k++] = v.idx();
      std::rotate(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(engine() % 3), t.end());
      soup.triangles.push_back(t);
    }
    const BuiltMesh rotated = build_mesh(soup);
    REQUIRE(rotated.mesh.n_faces() == mesh.n_faces());
    std::vector<FaceHandle> region;
    for (int f = 100; f < 900; f += 2) region.push_back(FaceHandle(f));
    CHECK(normal_noise(rotated.mesh) == normal_noise(mesh));
    CHECK(normal_noise(rotated.mesh, region) == normal_noise(mesh, region));
    CHECK(triangle_quality(rotated.mesh, region) == triangle_quality(mesh, region));
    CHECK(mean_curvatures(rotated.mesh) == mean_curvatures(mesh));
    for (const FaceHandle f : region)
      CHECK(mean_curvature(mesh, f) == mean_curvatures(mesh)[static_cast<std::size_t>(f.idx())]);
    // An edge's jump is the same bits whichever way its first halfedge runs (faces listed in
    // the reverse order create most edges the other way round).
    std::reverse(soup.triangles.begin(), soup.triangles.end());
    const BuiltMesh reversed_mesh = build_mesh(soup);
    const Mesh& other = reversed_mesh.mesh;
    std::size_t reversed = 0, differ = 0;
    for (const EdgeHandle e : mesh.edges()) {
      const HalfedgeHandle h = mesh.halfedge_handle(e, 0);
      const HalfedgeHandle g =
          other.find_halfedge(mesh.from_vertex_handle(h), mesh.to_vertex_handle(h));
      REQUIRE(g.is_valid());
      reversed += other.halfedge_handle(other.edge_handle(g), 0) != g;
      differ += normal_jump(other, other.edge_handle(g)) != normal_jump(mesh, e);
    }
    CHECK(reversed > 0);
    CHECK(differ == 0);

    // A region's neighbourhood gives the mesh's figures, bit for bit; so does the whole mesh.
    const FaceNeighbourhood around = face_neighbourhood(mesh, region);
    CHECK(around.members == region.size());
    CHECK(around.faces.size() > around.members);  // the faces next to the region
    CHECK(normal_noise(around) == normal_noise(mesh, region));
    CHECK(triangle_quality(around) == triangle_quality(mesh, region));
    std::vector<FaceHandle> all(mesh.faces().begin(), mesh.faces().end());
    const FaceNeighbourhood whole = face_neighbourhood(mesh, all);
    CHECK(whole.faces.size() == whole.members);
    CHECK(normal_noise(whole) == normal_noise(mesh));
  }
}

TEST_CASE("metrics: an inconsistent face neighbourhood is rejected") {
  FaceNeighbourhood n;
  n.faces.push_back({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, {-1, 3, -1}});
  n.members = 1;
  CHECK_THROWS_AS(normal_noise(n), ArgumentError);
  n.faces[0].across = {-1, 0, -1};  // itself
  CHECK_THROWS_AS(normal_noise(n), ArgumentError);
  n.members = 2;
  CHECK_THROWS_AS(triangle_quality(n), ArgumentError);
  n.members = 1;
  n.faces[0].across = {-1, -1, -1};
  CHECK(normal_noise(n).faces == 1);
  CHECK(normal_noise(n).normal_noise == 0);
}

TEST_CASE("metrics: interior edges of a region, histogram bins") {
  const Mesh box = cube();
  NoiseOptions options;
  options.histogram_bins = 4;  // bins of pi / 2 over [-pi, pi]
  const NoiseMetrics noise = normal_noise(box, options);
  CHECK(noise.normal_jump.count == 18);
  REQUIRE(noise.normal_jump_histogram.counts.size() == 4);
  CHECK(noise.normal_jump_histogram.lower == -pi);
  CHECK(noise.normal_jump_histogram.upper == pi);
  // 6 diagonals (jump exactly 0: bin 2) and 12 cube edges at pi/2 (bin 3 starts at pi/2;
  // rounding may put them at the top of bin 2).
  const auto& c = noise.normal_jump_histogram.counts;
  CHECK(c[0] == 0);
  CHECK(c[1] == 0);
  CHECK(c[2] + c[3] == 18);
  CHECK(c[2] >= 6);

  // Two faces of the cube: the one edge between them is their only interior edge.
  const NoiseMetrics pair =
      normal_noise(box, std::vector<FaceHandle>{FaceHandle(0), FaceHandle(1)});
  CHECK(pair.faces == 2);
  CHECK(pair.normal_jump.count == 1);

  const Histogram h = histogram(std::vector<double>{-5, 0, 0.5, 1, 5}, 0, 1, 2);
  CHECK(h.counts == std::vector<std::size_t>{2, 3});
  CHECK_THROWS_AS(histogram(std::vector<double>{}, 1, 1, 3), ArgumentError);
  CHECK_THROWS_AS(histogram(std::vector<double>{}, 0, 1, 0), ArgumentError);
}

TEST_CASE("metrics: statistics of a list, and of an empty list") {
  const Statistics s = statistics(std::vector<double>{4, 1, 3, 2});
  CHECK(s.count == 4);
  CHECK(s.mean == 2.5);
  CHECK(s.min == 1);
  CHECK(s.max == 4);
  CHECK(s.median == 2.5);
  CHECK(s.std_dev == Approx(std::sqrt(1.25)));
  CHECK(s.rms == Approx(std::sqrt(7.5)));
  CHECK(statistics(std::vector<double>{3, 9, 1}).median == 3);

  const Statistics empty = statistics(std::vector<double>{});
  CHECK(empty.count == 0);
  CHECK(empty.mean == 0);
  CHECK(empty.rms == 0);
  CHECK(empty.std_dev == 0);
  CHECK(empty.min == 0);
  CHECK(empty.median == 0);
  CHECK(empty.max == 0);
}

TEST_CASE("metrics: empty face sets and empty meshes give zeros, not NaN") {
  const Mesh mesh = cube();
  const NoiseMetrics noise = normal_noise(mesh, std::vector<FaceHandle>{});
  CHECK(noise.faces == 0);
  CHECK(noise.normal_noise == 0);
  CHECK(noise.roughness == 0);
  CHECK(noise.normal_jump.count == 0);
  const QualityMetrics quality = triangle_quality(mesh, std::vector<FaceHandle>{});
  CHECK(quality.min_angle_degrees.count == 0);
  CHECK(quality.aspect_ratio.mean == 0);
  const ReferenceMetrics reference =
      reference_metrics(mesh, CylinderReference(1), std::vector<FaceHandle>{});
  CHECK(reference.vertex_distance.count == 0);
  CHECK(reference.relative_max_distance == 0);

  const Mesh nothing;
  const MeshMetrics metrics = measure(nothing);
  CHECK(metrics.counts.faces == 0);
  CHECK(metrics.noise.normal_noise == 0);
  CHECK(metrics.quality.aspect_ratio.max == 0);
  CHECK(hausdorff_one_sided(nothing, mesh).samples == 0);
  CHECK_THROWS_AS(hausdorff_one_sided(mesh, nothing), GeometryError);
}

TEST_CASE("metrics: degenerate faces are skipped and counted") {
  Mesh mesh = grid(2, 1);
  // A needle of zero area hanging off the grid's boundary edge (0,0)-(1,0).
  const auto a = VertexHandle(0), b = VertexHandle(1);
  const auto c = mesh.add_vertex(Vec3(0.5, 0, 0));
  mesh.add_face(b, a, c);
  const NoiseMetrics noise = normal_noise(mesh);
  CHECK(noise.faces == 5);
  CHECK(noise.degenerate_faces == 1);
  CHECK(noise.mean_curvature.count == 4);
  CHECK(noise.normal_noise == 0);
  CHECK(triangle_quality(mesh).degenerate_faces == 1);
  CHECK(count_elements(mesh).degenerate_faces == 1);
  for (auto edge : mesh.edges()) CHECK(normal_jump(mesh, edge) == 0);
}

TEST_CASE("metrics: bad face handles throw GeometryError") {
  const Mesh mesh = cube();
  CHECK_THROWS_AS(normal_noise(mesh, std::vector<FaceHandle>{FaceHandle(12)}), GeometryError);
  CHECK_THROWS_AS(triangle_quality(mesh, std::vector<FaceHandle>{FaceHandle()}), GeometryError);
}

TEST_CASE("metrics: triangle quality of equilateral and right triangles") {
  const Mesh equilateral = triangle(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, std::sqrt(3.0), 0));
  const QualityMetrics q = triangle_quality(equilateral);
  CHECK(q.min_angle_degrees.min == Approx(60).epsilon(1e-12));
  CHECK(q.aspect_ratio.max == Approx(1).epsilon(1e-12));

  const Mesh right = triangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  const QualityMetrics r = triangle_quality(right);
  CHECK(r.min_angle_degrees.mean == Approx(45).epsilon(1e-12));
  CHECK(r.aspect_ratio.median == Approx(std::sqrt(3.0)).epsilon(1e-12));

  // A needle 10 long and 0.1 high: area 0.5, aspect sqrt(3) * 10^2 / (4 * 0.5).
  const Mesh needle = triangle(Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(5, 0.1, 0));
  CHECK(triangle_quality(needle).aspect_ratio.max ==
        Approx(std::sqrt(3.0) * 100 / 2).epsilon(1e-9));
}

TEST_CASE("metrics: element counts") {
  const MeshCounts box = count_elements(cube());
  CHECK(box.vertices == 8);
  CHECK(box.faces == 12);
  CHECK(box.edges == 18);
  CHECK(box.boundary_edges == 0);
  const MeshCounts plane = count_elements(grid(3, 2));
  CHECK(plane.vertices == 12);
  CHECK(plane.faces == 12);
  CHECK(plane.edges == 23);
  CHECK(plane.boundary_edges == 10);
}

TEST_CASE("metrics: reference metrics against an analytic cylinder") {
  const int n = 24;
  const Mesh mesh = prism(n, 4, 1, 2);
  const ReferenceMetrics exact = reference_metrics(mesh, CylinderReference(1));
  CHECK(exact.vertex_distance.count == mesh.n_vertices());
  CHECK(exact.vertex_distance.max <= 1e-15);
  // Each face has two corners on one generator and one on the next, so its centroid sits a
  // third of the way across the strip: the reference normal there is tilted from the strip's
  // normal by atan(tan(pi / n) / 3).
  const double tilt = std::atan(std::tan(pi / n) / 3) * 180 / pi;
  CHECK(exact.normal_deviation_degrees.count == mesh.n_faces());
  CHECK(std::abs(exact.normal_deviation_degrees.mean - tilt) <= 1e-10);
  CHECK(std::abs(exact.normal_deviation_degrees.max - tilt) <= 1e-10);
  CHECK(std::abs(exact.normal_deviation_degrees.rms - tilt) <= 1e-10);

  const Mesh bigger = prism(n, 4, 1.01, 2);
  const ReferenceMetrics off = reference_metrics(bigger, CylinderReference(1));
  CHECK(std::abs(off.vertex_distance.mean - 0.01) <= 1e-12);
  CHECK(std::abs(off.vertex_distance.max - 0.01) <= 1e-12);
  const double diagonal = bounds(bigger).diagonal();
  CHECK(std::abs(off.relative_max_distance - 0.01 / diagonal) <= 1e-12);

  const Mesh jittered = prism(n, 4, 1, 2, 0.3, 5);
  const ReferenceMetrics noisy = reference_metrics(jittered, CylinderReference(1));
  CHECK(noisy.vertex_distance.max <= 1e-15);  // jitter stays on the surface
  CHECK(noisy.normal_deviation_degrees.max > tilt);
}

TEST_CASE("metrics: point-to-triangle distance in every region") {
  const Mesh t = triangle(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0));
  struct Case {
    Vec3 point;
    double distance;
  };
  const Case cases[] = {
      {Vec3(0.5, 0.5, 3), 3},            // over the face
      {Vec3(0.5, 0.5, -2), 2},           // under the face
      {Vec3(-3, -4, 0), 5},              // vertex a region
      {Vec3(5, -4, 0), 5},               // vertex b region
      {Vec3(0, 5, 0), 3},                // vertex c region
      {Vec3(1, -2, 0), 2},               // edge ab region
      {Vec3(-1, 1, 1), std::sqrt(2.0)},  // edge ca region
      {Vec3(2, 2, 0), std::sqrt(2.0)},   // edge bc region
      {Vec3(1, 1, 0), 0},                // on edge bc
  };
  for (const Case& c : cases) {
    const HausdorffResult result = hausdorff_one_sided(points({c.point}), t);
    CHECK(result.samples == 1);
    CHECK(std::abs(result.max - c.distance) <= 1e-14);
    CHECK(std::abs(result.mean - c.distance) <= 1e-14);
  }
  // A zero-area triangle is its segment.
  const Mesh segment = triangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0));
  CHECK(std::abs(hausdorff_one_sided(points({Vec3(1.5, 3, 4)}), segment).max - 5) <= 1e-14);
}

TEST_CASE("metrics: Hausdorff of a mesh to itself is 0, to a translated copy the translation") {
  const Mesh plane = grid(20, 10);
  const HausdorffDistance self = hausdorff(plane, plane);
  CHECK(self.max <= 1e-12);
  CHECK(self.a_to_b.mean <= 1e-12);
  CHECK(self.a_to_b.samples == plane.n_vertices() + 4 * plane.n_faces());

  const Mesh shifted = translated(plane, Vec3(0, 0, 0.25));
  const HausdorffDistance shift = hausdorff(plane, shifted);
  CHECK(std::abs(shift.a_to_b.max - 0.25) <= 1e-12);
  CHECK(std::abs(shift.a_to_b.mean - 0.25) <= 1e-12);
  CHECK(std::abs(shift.b_to_a.max - 0.25) <= 1e-12);
  CHECK(std::abs(shift.max - 0.25) <= 1e-12);

  const Mesh cylinder = prism(40, 10, 1, 2, 0.3, 3);
  CHECK(hausdorff(cylinder, cylinder).max <= 1e-12);
  // Aligned prisms of radii 1.5 and 1 with the same angles: an outer vertex is nearest to the
  // inner vertex below it (0.5); every sample of the inner mesh is nearest to the parallel
  // outer face, 0.5 cos(pi / n) away.
  const int n = 40;
  const Mesh outer = prism(n, 10, 1.5, 2), inner = prism(n, 10, 1.0, 2);
  const HausdorffDistance rings = hausdorff(outer, inner);
  CHECK(std::abs(rings.a_to_b.max - 0.5) <= 1e-12);
  CHECK(rings.a_to_b.mean < 0.5);
  CHECK(rings.a_to_b.mean > 0.5 * std::cos(pi / n) - 1e-12);
  CHECK(std::abs(rings.b_to_a.max - 0.5 * std::cos(pi / n)) <= 1e-12);
  CHECK(std::abs(rings.b_to_a.mean - 0.5 * std::cos(pi / n)) <= 1e-12);
  CHECK(rings.max == rings.a_to_b.max);
}

TEST_CASE("metrics: Hausdorff via the tree equals the brute-force minimum") {
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const Mesh target = prism(20, 8, 1, 2, 0.35, seed);
    std::mt19937_64 engine(seed);
    std::vector<Vec3> queries;
    for (int i = 0; i < 200; ++i)
      queries.push_back(
          Vec3(4 * uniform01(engine) - 2, 4 * uniform01(engine) - 2, 4 * uniform01(engine) - 1));
    for (const Vec3& q : queries) {
      double brute = 1e300;
      for (auto face : target.faces()) {
        auto v = target.cfv_iter(face);
        const Vec3 a = target.point(*v), b = target.point(*++v), c = target.point(*++v);
        brute = std::min(brute, hausdorff_one_sided(points({q}), triangle(a, b, c)).max);
      }
      CHECK(hausdorff_one_sided(points({q}), target).max == brute);
    }
  }
}

TEST_CASE("metrics: measure collects every figure") {
  const Mesh mesh = prism(16, 4, 1, 2);
  MetricsOptions options;
  options.reference = std::make_shared<CylinderReference>(1.0);
  const Mesh copy = translated(mesh, Vec3(0, 0, 0));
  options.input = &copy;
  const MeshMetrics metrics = measure(mesh, options);
  CHECK(metrics.counts.faces == 128);
  CHECK(metrics.noise.faces == 128);
  CHECK(metrics.noise.normal_noise <= 1e-12);
  REQUIRE(metrics.reference.has_value());
  CHECK(metrics.reference->vertex_distance.max <= 1e-15);
  REQUIRE(metrics.hausdorff.has_value());
  CHECK(metrics.hausdorff->max <= 1e-12);

  options.faces = interior_rows(mesh, 16, 4);
  const MeshMetrics region = measure(mesh, options);
  CHECK(region.counts.faces == 128);
  CHECK(region.noise.faces == 64);
  CHECK(region.quality.min_angle_degrees.count == 64);
  CHECK(region.reference->normal_deviation_degrees.count == 64);
}

TEST_CASE("metrics: generated cylinders: random sampling has far more normal noise than aligned") {
  // Figures at 5000 faces, seeds 1-3 (docs/metrics.md): aligned ~1e-14, decimated ~1e-3,
  // random ~0.1 radians.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ShapeOptions options;
    options.faces = 5000;
    options.seed = seed;
    options.sampling = Sampling::aligned;
    const Shape aligned = cylinder(CylinderParams{}, options);
    options.sampling = Sampling::random;
    const Shape random = cylinder(CylinderParams{}, options);
    options.sampling = Sampling::decimated;
    const Shape decimated = cylinder(CylinderParams{}, options);
    const NoiseMetrics a = normal_noise(aligned.mesh), r = normal_noise(random.mesh),
                       d = normal_noise(decimated.mesh);
    CHECK(a.normal_noise <= 1e-12);
    CHECK(a.roughness <= 1e-12);
    CHECK(r.normal_noise >= 0.03);
    CHECK(r.roughness >= 0.01);
    CHECK(d.normal_noise > a.normal_noise);
    CHECK(d.normal_noise < r.normal_noise / 10);
    // The vertices of all three lie on the surface; only the normals differ.
    const ReferenceMetrics ra = reference_metrics(aligned.mesh, *aligned.reference);
    const ReferenceMetrics rr = reference_metrics(random.mesh, *random.reference);
    CHECK(ra.relative_max_distance <= 1e-12);
    CHECK(rr.relative_max_distance <= 1e-12);
    CHECK(rr.normal_deviation_degrees.rms > 2 * ra.normal_deviation_degrees.rms);
  }
  CylinderParams params;
  params.segments = 48;
  ShapeOptions options;
  options.faces = 4000;
  const NoiseMetrics exact = normal_noise(cylinder(params, options).mesh);
  CHECK(std::abs(exact.normal_jump.max - 2 * pi / 48) <= 1e-12);
  CHECK(exact.normal_noise <= 1e-12);
}

TEST_CASE("metrics: the real meshes of data/ match the figures of their README") {
  // data/README.md: "Sharp" = dihedral angle of 60 degrees or more, i.e. a normal
  // jump of at least 60 degrees; joint.off has median aspect ratio 17.6.
  struct Expected {
    const char* name;
    std::size_t vertices, faces, sharp;
  };
  for (const Expected& e :
       {Expected{"fandisk.off", 6475, 12946, 699}, Expected{"joint.off", 221, 446, 225},
        Expected{"part.off", 175, 346, 160}, Expected{"anchor_dense.off", 3793, 7598, 844}}) {
    const Mesh mesh = read_mesh(std::string(FISHBONE_DATA_DIR) + "/" + e.name).mesh;
    const MeshCounts counts = count_elements(mesh);
    CHECK(counts.vertices == e.vertices);
    CHECK(counts.faces == e.faces);
    CHECK(counts.boundary_edges == 0);
    std::size_t sharp = 0;
    for (auto edge : mesh.edges()) sharp += std::abs(normal_jump(mesh, edge)) >= pi / 3;
    CHECK(sharp == e.sharp);
    if (std::string(e.name) == "joint.off")
      CHECK(triangle_quality(mesh).aspect_ratio.median == Approx(17.6).margin(0.05));
  }
}
