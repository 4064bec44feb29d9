// Tests of the shape generators (geom/shapes.h): topology, orientation, vertices on the exact
// surface, face budget, exact normal jumps of the aligned cylinder, the crease line, the
// reference surfaces' closest points, determinism and parameter checks.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/mesh.h"
#include "geom/shapes.h"

using namespace fishbone::geom;

namespace {

constexpr std::array<Sampling, 3> samplings{Sampling::aligned, Sampling::random,
                                            Sampling::decimated};
constexpr std::array<std::uint64_t, 3> seeds{1, 2, 12345};

// ---------------------------------------------------------------------------------------------
// Local measuring helpers (the metrics module belongs to someone else; these stay small).

double triangle_area(const Mesh& mesh, FaceHandle face) {
  auto corner = mesh.cfv_iter(face);
  const Vec3 a = mesh.point(*corner);
  const Vec3 b = mesh.point(*++corner);
  const Vec3 c = mesh.point(*++corner);
  return 0.5 * OpenMesh::cross(b - a, c - a).norm();
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b));
}

double min_triangle_angle(const Mesh& mesh, FaceHandle face) {
  std::array<Vec3, 3> p;
  int index = 0;
  for (auto vertex : mesh.fv_range(face)) p[static_cast<std::size_t>(index++)] = mesh.point(vertex);
  double smallest = M_PI;
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec3& o = p[k];
    smallest = std::min(smallest, angle_between(p[(k + 1) % 3] - o, p[(k + 2) % 3] - o));
  }
  return smallest;
}

// Signed angle between the two face normals of an interior edge: + convex, - concave.
double normal_jump(const Mesh& mesh, EdgeHandle edge) {
  const HalfedgeHandle h0 = mesh.halfedge_handle(edge, 0);
  const HalfedgeHandle h1 = mesh.halfedge_handle(edge, 1);
  const FaceHandle f0 = mesh.face_handle(h0);
  const FaceHandle f1 = mesh.face_handle(h1);
  const Vec3 n0 = face_normal(mesh, f0);
  const Vec3 n1 = face_normal(mesh, f1);
  const double angle = angle_between(n0, n1);
  const Vec3 across = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h1))) -
                      mesh.point(mesh.to_vertex_handle(h0));
  return OpenMesh::dot(n0, across) <= 0 ? angle : -angle;
}

double standard_deviation(const std::vector<double>& values) {
  double mean = 0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double sum = 0;
  for (double v : values) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(values.size()));
}

// Per interior face (no boundary edge): the sum of the signed normal jumps of its edges.
std::vector<double> discrete_mean_curvature(const Mesh& mesh) {
  std::vector<double> values;
  for (auto face : mesh.faces()) {
    double sum = 0;
    bool interior = true;
    for (auto edge : mesh.fe_range(face)) {
      if (mesh.is_boundary(edge)) {
        interior = false;
        break;
      }
      sum += normal_jump(mesh, edge);
    }
    if (interior) values.push_back(sum);
  }
  return values;
}

struct MeshReport {
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  long euler = 0;
  int boundary_loops = 0;
  bool edges_have_one_or_two_faces = true;
  bool vertices_are_manifold = true;  // at most one boundary gap per vertex, no isolated vertex
  bool duplicate_points = false;
  double min_area = INFINITY;
  double min_angle = INFINITY;
  double max_distance = 0;       // vertex to reference surface
  double min_normal_dot = 1;     // face normal . reference normal at the face centroid
  double min_normal_z = 1;       // z component of the face normals
  double signed_volume = 0;      // divergence theorem (meaningful for closed meshes)
  double diagonal = 0;
};

int count_boundary_loops(const Mesh& mesh) {
  std::set<int> seen;
  int loops = 0;
  for (auto halfedge : mesh.halfedges()) {
    if (!mesh.is_boundary(halfedge) || seen.count(halfedge.idx())) continue;
    ++loops;
    HalfedgeHandle walk = halfedge;
    do {
      seen.insert(walk.idx());
      walk = mesh.next_halfedge_handle(walk);
    } while (walk != halfedge && seen.size() <= mesh.n_halfedges());
  }
  return loops;
}

MeshReport inspect(const Shape& shape) {
  const Mesh& mesh = shape.mesh;
  MeshReport report;
  report.vertices = mesh.n_vertices();
  report.edges = mesh.n_edges();
  report.faces = mesh.n_faces();
  report.euler = static_cast<long>(report.vertices) - static_cast<long>(report.edges) +
                 static_cast<long>(report.faces);
  report.boundary_loops = count_boundary_loops(mesh);
  report.diagonal = bounds(mesh).diagonal();
  for (auto edge : mesh.edges()) {
    const int faces = (mesh.face_handle(mesh.halfedge_handle(edge, 0)).is_valid() ? 1 : 0) +
                      (mesh.face_handle(mesh.halfedge_handle(edge, 1)).is_valid() ? 1 : 0);
    if (faces < 1 || faces > 2) report.edges_have_one_or_two_faces = false;
  }
  std::vector<std::array<double, 3>> points;
  for (auto vertex : mesh.vertices()) {
    int gaps = 0;
    for (auto halfedge : mesh.voh_range(vertex)) gaps += mesh.is_boundary(halfedge) ? 1 : 0;
    if (gaps > 1 || mesh.valence(vertex) == 0) report.vertices_are_manifold = false;
    const Vec3& p = mesh.point(vertex);
    points.push_back({p[0], p[1], p[2]});
    report.max_distance = std::max(report.max_distance, shape.reference->closest(p).distance);
  }
  std::sort(points.begin(), points.end());
  report.duplicate_points = std::adjacent_find(points.begin(), points.end()) != points.end();
  for (auto face : mesh.faces()) {
    report.min_area = std::min(report.min_area, triangle_area(mesh, face));
    report.min_angle = std::min(report.min_angle, min_triangle_angle(mesh, face));
    const Vec3 normal = face_normal(mesh, face);
    const Vec3 reference = shape.reference->closest(face_centroid(mesh, face)).normal;
    report.min_normal_dot = std::min(report.min_normal_dot, OpenMesh::dot(normal, reference));
    report.min_normal_z = std::min(report.min_normal_z, normal[2]);
    auto corner = mesh.cfv_iter(face);
    const Vec3 a = mesh.point(*corner);
    const Vec3 b = mesh.point(*++corner);
    const Vec3 c = mesh.point(*++corner);
    report.signed_volume += OpenMesh::dot(a, OpenMesh::cross(b, c)) / 6;
  }
  return report;
}

// How a mesh's orientation is checked: every face normal within 90 degrees of the reference
// normal at its centroid, or (aliased crease: a triangle straddling a sharp crease may tilt
// towards the other square) every face normal pointing up (z > 0).
enum class Facing { reference, up };

// The properties every generated mesh must have.
void check_valid(const Shape& shape, std::size_t budget, int boundary_loops, long euler,
                 Facing facing = Facing::reference) {
  const MeshReport report = inspect(shape);
  INFO(shape.reference->describe() << ": V " << report.vertices << " E " << report.edges << " F "
                                   << report.faces);
  CHECK(report.edges_have_one_or_two_faces);
  CHECK(report.vertices_are_manifold);
  CHECK_FALSE(report.duplicate_points);
  CHECK(report.boundary_loops == boundary_loops);
  CHECK(report.euler == euler);
  CHECK(report.min_area > 0);
  CHECK(report.max_distance <= 1e-12 * report.diagonal);
  if (facing == Facing::reference) CHECK(report.min_normal_dot > 0);
  if (facing == Facing::up) CHECK(report.min_normal_z > 0);
  if (boundary_loops == 0) CHECK(report.signed_volume > 0);
  const double budget_error = std::abs(static_cast<double>(report.faces) -
                                       static_cast<double>(budget)) /
                              static_cast<double>(budget);
  CHECK(budget_error <= 0.10);
}

ShapeOptions options_for(std::size_t faces, Sampling sampling, std::uint64_t seed) {
  ShapeOptions options;
  options.faces = faces;
  options.sampling = sampling;
  options.seed = seed;
  return options;
}

bool same_points(const Mesh& a, const Mesh& b) {
  if (a.n_vertices() != b.n_vertices() || a.n_faces() != b.n_faces()) return false;
  for (auto vertex : a.vertices()) {
    if (a.point(vertex) != b.point(VertexHandle(vertex.idx()))) return false;
  }
  for (auto face : a.faces()) {
    auto ia = a.cfv_iter(face);
    auto ib = b.cfv_iter(FaceHandle(face.idx()));
    for (int k = 0; k < 3; ++k, ++ia, ++ib) {
      if (ia->idx() != ib->idx()) return false;
    }
  }
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Sampling names.

TEST_CASE("shapes: parse_sampling accepts the three names and rejects others") {
  CHECK(parse_sampling("aligned") == Sampling::aligned);
  CHECK(parse_sampling("random") == Sampling::random);
  CHECK(parse_sampling("decimated") == Sampling::decimated);
  for (Sampling sampling : samplings) CHECK(parse_sampling(sampling_name(sampling)) == sampling);
  CHECK_THROWS_AS(parse_sampling("Aligned"), std::invalid_argument);
  CHECK_THROWS_WITH(parse_sampling("jittered"),
                    "unknown sampling 'jittered': expected aligned, random or decimated");
}

// ---------------------------------------------------------------------------------------------
// Cylinder.

TEST_CASE("cylinder: every sampling and seed gives an open 2-manifold tube on the surface") {
  for (std::size_t budget : {100u, 1000u, 7000u}) {
    for (Sampling sampling : samplings) {
      for (std::uint64_t seed : seeds) {
        INFO("budget " << budget << " " << sampling_name(sampling) << " seed " << seed);
        check_valid(cylinder({}, options_for(budget, sampling, seed)), budget, 2, 0);
      }
    }
  }
}

TEST_CASE("cylinder: aligned normal jump is exactly 2 pi / n across strips and 0 within") {
  for (int segments : {3, 8, 25}) {
    CylinderParams params;
    params.segments = segments;
    const Shape shape = cylinder(params, options_for(2000, Sampling::aligned, 1));
    const Mesh& mesh = shape.mesh;
    const double expected = 2 * M_PI / segments;
    int across = 0;
    int within = 0;
    double worst = 0;
    for (auto edge : mesh.edges()) {
      if (mesh.is_boundary(edge)) continue;
      const Vec3 a = mesh.point(mesh.from_vertex_handle(mesh.halfedge_handle(edge, 0)));
      const Vec3 b = mesh.point(mesh.to_vertex_handle(mesh.halfedge_handle(edge, 0)));
      const bool strip_boundary = a[0] == b[0] && a[1] == b[1];  // a line along the axis
      const double jump = normal_jump(mesh, edge);
      worst = std::max(worst, std::abs(jump - (strip_boundary ? expected : 0.0)));
      (strip_boundary ? across : within) += 1;
    }
    INFO("segments " << segments);
    CHECK(worst <= 1e-12);
    // One axis-parallel edge per strip boundary and ring cell.
    CHECK(across == segments * (static_cast<int>(mesh.n_faces()) / (2 * segments)));
    CHECK(within > across);
  }
}

namespace {

// Around and along spacing of a generated cylinder (radius 1, length 4): n counted on the bottom
// ring, m from the vertex count n (m + 1).
struct CylinderSpacing {
  double around;
  double along;
};
CylinderSpacing cylinder_spacing(const Mesh& mesh) {
  long n = 0;
  for (auto vertex : mesh.vertices()) n += mesh.point(vertex)[2] == -2.0 ? 1 : 0;
  const long m = static_cast<long>(mesh.n_vertices()) / n - 1;
  return {2 * M_PI / static_cast<double>(n), 4.0 / static_cast<double>(m)};
}

}  // namespace

TEST_CASE("cylinder: aligned vertices lie on the circle and the budget picks isotropic cells") {
  const Shape shape = cylinder({}, options_for(20000, Sampling::aligned, 1));
  double worst = 0;
  for (auto vertex : shape.mesh.vertices()) {
    const Vec3& p = shape.mesh.point(vertex);
    worst = std::max(worst, std::abs(std::hypot(p[0], p[1]) - 1.0));
  }
  CHECK(worst <= 1e-15);
  const CylinderSpacing spacing = cylinder_spacing(shape.mesh);
  CHECK(spacing.along / spacing.around == Approx(1).epsilon(0.1));
}

TEST_CASE("cylinder: random sampling has far larger normal-noise than aligned") {
  const double aligned_noise =
      standard_deviation(discrete_mean_curvature(cylinder({}, options_for(4000, Sampling::aligned, 1)).mesh));
  const double random_noise =
      standard_deviation(discrete_mean_curvature(cylinder({}, options_for(4000, Sampling::random, 1)).mesh));
  const double decimated_noise = standard_deviation(
      discrete_mean_curvature(cylinder({}, options_for(4000, Sampling::decimated, 1)).mesh));
  INFO("std of H: aligned " << aligned_noise << " random " << random_noise << " decimated "
                            << decimated_noise);
  CHECK(aligned_noise <= 1e-12);
  CHECK(random_noise >= 0.05);
  CHECK(random_noise >= 100 * aligned_noise);
  CHECK(decimated_noise >= 100 * aligned_noise);
}

TEST_CASE("cylinder: fixed segments and stretched decimated grid") {
  CylinderParams params;
  params.segments = 10;
  const Shape shape = cylinder(params, options_for(1000, Sampling::decimated, 3));
  CHECK(shape.mesh.n_faces() == 1000);
  CHECK(shape.mesh.n_vertices() == 10 * 51);
  // Decimated without fixed segments: along spacing about 4x the around spacing.
  const Shape stretched = cylinder({}, options_for(20000, Sampling::decimated, 3));
  const CylinderSpacing spacing = cylinder_spacing(stretched.mesh);
  CHECK(spacing.along / spacing.around == Approx(decimated_stretch).epsilon(0.1));
}

// ---------------------------------------------------------------------------------------------
// Crease.

TEST_CASE("crease: every sampling and seed gives an open 2-manifold disk on the two planes") {
  for (bool aliased : {false, true}) {
    for (double angle : {30.0, 90.0, 150.0}) {
      for (Sampling sampling : samplings) {
        for (std::uint64_t seed : seeds) {
          INFO("angle " << angle << " aliased " << aliased << " " << sampling_name(sampling)
                        << " seed " << seed);
          CreaseParams params;
          params.angle_degrees = angle;
          params.aliased = aliased;
          for (std::size_t budget : {100u, 3000u}) {
            check_valid(crease(params, options_for(budget, sampling, seed)), budget, 1, 1,
                        aliased ? Facing::up : Facing::reference);
          }
        }
      }
    }
  }
}

namespace {

// Mesh edges whose two end points both lie on the crease line (y == 0 exactly).
int crease_edges(const Mesh& mesh) {
  int count = 0;
  for (auto edge : mesh.edges()) {
    const Vec3 a = mesh.point(mesh.from_vertex_handle(mesh.halfedge_handle(edge, 0)));
    const Vec3 b = mesh.point(mesh.to_vertex_handle(mesh.halfedge_handle(edge, 0)));
    if (a[1] == 0 && b[1] == 0 && a[2] == 0 && b[2] == 0) ++count;
  }
  return count;
}

// Faces with corners strictly on both sides of the crease.
int straddling_faces(const Mesh& mesh) {
  int count = 0;
  for (auto face : mesh.faces()) {
    bool negative = false;
    bool positive = false;
    for (auto vertex : mesh.fv_range(face)) {
      negative = negative || mesh.point(vertex)[1] < 0;
      positive = positive || mesh.point(vertex)[1] > 0;
    }
    count += negative && positive ? 1 : 0;
  }
  return count;
}

}  // namespace

TEST_CASE("crease: the crease is a line of mesh edges unless aliased") {
  for (Sampling sampling : samplings) {
    for (std::uint64_t seed : seeds) {
      INFO(sampling_name(sampling) << " seed " << seed);
      CreaseParams params;
      const Shape sharp = crease(params, options_for(4000, sampling, seed));
      // The crease edges chain from x = -1 to x = 1: their lengths add up to the side.
      double length = 0;
      for (auto edge : sharp.mesh.edges()) {
        const Vec3 a = sharp.mesh.point(sharp.mesh.from_vertex_handle(sharp.mesh.halfedge_handle(edge, 0)));
        const Vec3 b = sharp.mesh.point(sharp.mesh.to_vertex_handle(sharp.mesh.halfedge_handle(edge, 0)));
        if (a[1] == 0 && b[1] == 0 && a[2] == 0 && b[2] == 0) length += (a - b).norm();
      }
      CHECK(crease_edges(sharp.mesh) > 0);
      CHECK(length == Approx(2.0).epsilon(1e-12));
      CHECK(straddling_faces(sharp.mesh) == 0);
      params.aliased = true;
      const Shape aliased = crease(params, options_for(4000, sampling, seed));
      CHECK(crease_edges(aliased.mesh) == 0);
      CHECK(straddling_faces(aliased.mesh) > 0);
    }
  }
}

TEST_CASE("crease: normal jump across the crease edges is pi - angle") {
  for (double angle : {20.0, 90.0, 135.0}) {
    CreaseParams params;
    params.angle_degrees = angle;
    const Shape shape = crease(params, options_for(2000, Sampling::random, 7));
    const double expected = M_PI - angle * M_PI / 180;
    int checked = 0;
    for (auto edge : shape.mesh.edges()) {
      if (shape.mesh.is_boundary(edge)) continue;
      const Vec3 a = shape.mesh.point(shape.mesh.from_vertex_handle(shape.mesh.halfedge_handle(edge, 0)));
      const Vec3 b = shape.mesh.point(shape.mesh.to_vertex_handle(shape.mesh.halfedge_handle(edge, 0)));
      const bool on_crease = a[1] == 0 && b[1] == 0;
      const double jump = normal_jump(shape.mesh, edge);
      CHECK(std::abs(jump - (on_crease ? expected : 0.0)) <= 1e-9);
      checked += on_crease ? 1 : 0;
    }
    CHECK(checked > 10);
  }
}

TEST_CASE("crease: reference closest point, normal and tie rule") {
  CreaseParams params;
  params.angle_degrees = 90;
  params.size = 2;
  const Shape shape = crease(params, options_for(100, Sampling::aligned, 1));
  const double h = std::sqrt(0.5);
  // A point above the square y > 0 projects along its normal (0, h, h).
  const Vec3 on_plane(0.3, 0.5 * h, -0.5 * h);
  const ClosestPoint above = shape.reference->closest(on_plane + 0.25 * Vec3(0, h, h));
  CHECK((above.point - on_plane).norm() <= 1e-15);
  CHECK((above.normal - Vec3(0, h, h)).norm() <= 1e-15);
  CHECK(above.distance == Approx(0.25));
  // Straight above the ridge: nearest is the crease line; the normal is one of the squares'.
  const ClosestPoint ridge = shape.reference->closest(Vec3(0.1, 0, 1));
  CHECK((ridge.point - Vec3(0.1, 0, 0)).norm() <= 1e-15);
  CHECK(ridge.distance == Approx(1));
  CHECK(ridge.normal[2] == Approx(h));
  // Beyond the square's far edge: clamped to the boundary.
  const ClosestPoint outside = shape.reference->closest(Vec3(5, 3 * h, -3 * h));
  CHECK((outside.point - Vec3(1, 2 * h, -2 * h)).norm() <= 1e-14);
}

// ---------------------------------------------------------------------------------------------
// Blend box.

TEST_CASE("blend_box: every sampling and seed gives a closed genus-0 2-manifold on the surface") {
  for (std::size_t budget : {100u, 1000u, 6000u}) {
    for (Sampling sampling : samplings) {
      for (std::uint64_t seed : seeds) {
        INFO("budget " << budget << " " << sampling_name(sampling) << " seed " << seed);
        check_valid(blend_box({}, options_for(budget, sampling, seed)), budget, 0, 2);
        BlendBoxParams cube;
        cube.size = Vec3(1, 1, 1);
        cube.blend = 0.45;
        check_valid(blend_box(cube, options_for(budget, sampling, seed)), budget, 0, 2);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Curved blend.

TEST_CASE("curved_blend: every sampling and seed gives a closed genus-0 2-manifold on the surface") {
  for (std::size_t budget : {100u, 1000u, 6000u}) {
    for (Sampling sampling : samplings) {
      for (std::uint64_t seed : seeds) {
        INFO("budget " << budget << " " << sampling_name(sampling) << " seed " << seed);
        check_valid(curved_blend({}, options_for(budget, sampling, seed)), budget, 0, 2);
        CurvedBlendParams tight;  // a blend almost as large as the radius
        tight.radius = 1;
        tight.height = 3;
        tight.blend = 0.9;
        check_valid(curved_blend(tight, options_for(budget, sampling, seed)), budget, 0, 2);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Determinism and parameter checks.

TEST_CASE("shapes: the same seed gives the same mesh, another seed another") {
  for (Sampling sampling : {Sampling::random, Sampling::decimated}) {
    INFO(sampling_name(sampling));
    CHECK(same_points(cylinder({}, options_for(3000, sampling, 5)).mesh,
                      cylinder({}, options_for(3000, sampling, 5)).mesh));
    CHECK_FALSE(same_points(cylinder({}, options_for(3000, sampling, 5)).mesh,
                            cylinder({}, options_for(3000, sampling, 6)).mesh));
    CHECK(same_points(crease({}, options_for(3000, sampling, 5)).mesh,
                      crease({}, options_for(3000, sampling, 5)).mesh));
    CHECK_FALSE(same_points(crease({}, options_for(3000, sampling, 5)).mesh,
                            crease({}, options_for(3000, sampling, 6)).mesh));
  }
  // Aligned ignores the seed.
  CHECK(same_points(cylinder({}, options_for(3000, Sampling::aligned, 5)).mesh,
                    cylinder({}, options_for(3000, Sampling::aligned, 6)).mesh));
}

TEST_CASE("shapes: bad parameters are rejected with a clear message") {
  const ShapeOptions ok = options_for(1000, Sampling::aligned, 1);
  CHECK_THROWS_WITH(cylinder({-1, 4, 0}, ok), "cylinder: radius must be > 0 (got -1)");
  CHECK_THROWS_WITH(cylinder({1, 0, 0}, ok), "cylinder: length must be > 0 (got 0)");
  CHECK_THROWS_WITH(cylinder({1, 4, 2}, ok),
                    "cylinder: segments must be 0 (from the budget) or >= 3 (got 2)");
  CHECK_THROWS_WITH(cylinder({1, 4, 600}, ok),
                    "cylinder: 600 segments need a face budget of at least 1200 (got 1000)");
  CHECK_THROWS_AS(cylinder({NAN, 4, 0}, ok), std::invalid_argument);
  CHECK_THROWS_WITH(cylinder({}, options_for(99, Sampling::aligned, 1)),
                    "cylinder: face budget must be in [100, 50000000] (got 99)");
  CHECK_THROWS_AS(cylinder({}, options_for(50'000'001, Sampling::aligned, 1)),
                  std::invalid_argument);
  CHECK_THROWS_WITH(crease({180, 2, false}, ok),
                    "crease: angle must be in (0, 180) degrees (got 180)");
  CHECK_THROWS_AS(crease({0, 2, false}, ok), std::invalid_argument);
  CHECK_THROWS_WITH(crease({90, -2, false}, ok), "crease: size must be > 0 (got -2)");
}
