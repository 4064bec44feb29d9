// Tests of the shape generators (geom/shapes/shapes.h): topology, orientation, vertices on the
// exact surface, face budget, exact normal jumps of the aligned cylinder, the crease line, the
// reference surfaces' closest points, determinism and parameter checks.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/shapes/shapes.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using namespace fishbone::test;

namespace {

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
  double max_distance = 0;    // vertex to reference surface
  double min_normal_dot = 1;  // face normal . reference normal at the face centroid
  double min_normal_z = 1;    // z component of the face normals
  double signed_volume = 0;   // divergence theorem (meaningful for closed meshes)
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
// `volume` checks only the signed volume: the coarsest random curved blend (96 faces, cells
// spanning 45 degrees of the rim) can fold single triangles (docs/shapes.md).
enum class Facing { reference, up, volume };

// The properties every generated mesh must have.
void check_valid(const Shape& shape, std::size_t budget, int boundary_loops, long euler,
                 Facing facing = Facing::reference, double min_angle_degrees = 0) {
  const MeshReport report = inspect(shape);
  INFO(shape.reference->describe()
       << ": V " << report.vertices << " E " << report.edges << " F " << report.faces);
  CHECK(report.edges_have_one_or_two_faces);
  CHECK(report.vertices_are_manifold);
  CHECK_FALSE(report.duplicate_points);
  CHECK(report.boundary_loops == boundary_loops);
  CHECK(report.euler == euler);
  CHECK(report.min_area > 0);
  CHECK(report.min_angle * 180 / M_PI > min_angle_degrees);
  CHECK(report.max_distance <= 1e-12 * report.diagonal);
  if (facing == Facing::reference) CHECK(report.min_normal_dot > 0);
  if (facing == Facing::up) CHECK(report.min_normal_z > 0);
  if (boundary_loops == 0) CHECK(report.signed_volume > 0);
  const double budget_error =
      std::abs(static_cast<double>(report.faces) - static_cast<double>(budget)) /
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
  CHECK_THROWS_AS(parse_sampling("Aligned"), ArgumentError);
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
        const double floor = sampling == Sampling::aligned ? 30 : 0;
        check_valid(cylinder({}, options_for(budget, sampling, seed)), budget, 2, 0,
                    Facing::reference, floor);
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
  const double aligned_noise = standard_deviation(
      discrete_mean_curvature(cylinder({}, options_for(4000, Sampling::aligned, 1)).mesh));
  const double random_noise = standard_deviation(
      discrete_mean_curvature(cylinder({}, options_for(4000, Sampling::random, 1)).mesh));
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

TEST_CASE("cylinder: random jitter is up to 0.4 spacing in both directions, boundary only around") {
  const Shape aligned = cylinder({}, options_for(6000, Sampling::aligned, 1));
  const CylinderSpacing spacing = cylinder_spacing(aligned.mesh);
  const Shape random = cylinder({}, options_for(6000, Sampling::random, 9));
  double largest_around = 0;
  double largest_along = 0;
  bool boundary_stays = true;
  for (auto vertex : random.mesh.vertices()) {
    const Vec3& p = random.mesh.point(vertex);
    const double around = std::atan2(p[1], p[0]) / spacing.around;
    const double along = (p[2] + 2) / spacing.along;
    largest_around = std::max(largest_around, std::abs(around - std::round(around)));
    largest_along = std::max(largest_along, std::abs(along - std::round(along)));
    if (std::round(along) == 0) boundary_stays = boundary_stays && p[2] == -2.0;
  }
  CHECK(largest_around <= 0.4 + 1e-9);
  CHECK(largest_around > 0.39);
  CHECK(largest_along <= 0.4 + 1e-9);
  CHECK(largest_along > 0.39);
  CHECK(boundary_stays);
}

TEST_CASE("cylinder: decimated rings are regular n-gons, each turned by its own phase") {
  CylinderParams params;
  params.segments = 12;
  const Shape shape = cylinder(params, options_for(1200, Sampling::decimated, 4));
  const double step = 2 * M_PI / 12;
  std::map<double, std::vector<double>> rings;  // z -> offsets of its points within a step
  for (auto vertex : shape.mesh.vertices()) {
    const Vec3& p = shape.mesh.point(vertex);
    double offset = std::fmod(std::atan2(p[1], p[0]) / step + 12, 1.0);
    rings[p[2]].push_back(offset);
  }
  CHECK(rings.size() == 51);
  std::set<long> phases;
  for (const auto& [z, offsets] : rings) {
    CHECK(offsets.size() == 12);
    double spread = 0;
    for (double offset : offsets) {
      double difference = std::abs(offset - offsets.front());
      spread = std::max(spread, std::min(difference, 1 - difference));
    }
    CHECK(spread <= 1e-9);
    phases.insert(std::lround(offsets.front() * 1000));
  }
  CHECK(phases.size() > 40);  // the phases differ from ring to ring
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
            // Aliased: triangles straddling the fold are chords across it, thinner in 3D.
            const double floor = sampling != Sampling::aligned ? 0 : aliased ? 10 : 30;
            check_valid(crease(params, options_for(budget, sampling, seed)), budget, 1, 1,
                        aliased ? Facing::up : Facing::reference, floor);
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
        const Vec3 a =
            sharp.mesh.point(sharp.mesh.from_vertex_handle(sharp.mesh.halfedge_handle(edge, 0)));
        const Vec3 b =
            sharp.mesh.point(sharp.mesh.to_vertex_handle(sharp.mesh.halfedge_handle(edge, 0)));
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
      const Vec3 a =
          shape.mesh.point(shape.mesh.from_vertex_handle(shape.mesh.halfedge_handle(edge, 0)));
      const Vec3 b =
          shape.mesh.point(shape.mesh.to_vertex_handle(shape.mesh.halfedge_handle(edge, 0)));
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
        // Aligned: coarse grids have anisotropic blend strips; from 1000 faces on, >= 10 deg.
        const double floor = sampling == Sampling::aligned && budget >= 1000 ? 10 : 0;
        check_valid(blend_box({}, options_for(budget, sampling, seed)), budget, 0, 2,
                    Facing::reference, floor);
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

TEST_CASE(
    "curved_blend: every sampling and seed gives a closed genus-0 2-manifold on the surface") {
  for (std::size_t budget : {100u, 1000u, 6000u}) {
    for (Sampling sampling : samplings) {
      for (std::uint64_t seed : seeds) {
        INFO("budget " << budget << " " << sampling_name(sampling) << " seed " << seed);
        const Facing facing =
            sampling == Sampling::random && budget < 200 ? Facing::volume : Facing::reference;
        const double floor = sampling == Sampling::aligned && budget >= 1000 ? 10 : 0;
        check_valid(curved_blend({}, options_for(budget, sampling, seed)), budget, 0, 2, facing,
                    floor);
        CurvedBlendParams tight;  // a blend almost as large as the radius
        tight.radius = 1;
        tight.height = 3;
        tight.blend = 0.9;
        check_valid(curved_blend(tight, options_for(budget, sampling, seed)), budget, 0, 2);
      }
    }
  }
}

namespace {

bool near(const Vec3& a, const Vec3& b, double tolerance) {
  return (a - b).norm() <= tolerance;
}

}  // namespace

TEST_CASE("blend_box: reference closest point on faces, edges, corners and from inside") {
  const Shape shape = blend_box({}, options_for(100, Sampling::aligned, 1));  // a = (1.7, .7, .7)
  const ClosestPoint top = shape.reference->closest(Vec3(0.5, 0.2, 3));
  CHECK(near(top.point, Vec3(0.5, 0.2, 1), 1e-15));
  CHECK(near(top.normal, Vec3(0, 0, 1), 0));
  CHECK(top.distance == Approx(2));
  const ClosestPoint edge = shape.reference->closest(Vec3(3, 0.1, 3));
  const Vec3 edge_normal = Vec3(1.3, 0, 2.3).normalized();
  CHECK(near(edge.normal, edge_normal, 1e-15));
  CHECK(near(edge.point, Vec3(1.7, 0.1, 0.7) + 0.3 * edge_normal, 1e-15));
  const ClosestPoint corner = shape.reference->closest(Vec3(5, -5, 5));
  const Vec3 corner_normal = Vec3(3.3, -4.3, 4.3).normalized();
  CHECK(near(corner.point, Vec3(1.7, -0.7, 0.7) + 0.3 * corner_normal, 1e-15));
  CHECK(corner.distance == Approx(Vec3(3.3, -4.3, 4.3).norm() - 0.3));
  const ClosestPoint inside = shape.reference->closest(Vec3(1.5, 0.1, 0));
  CHECK(near(inside.point, Vec3(2, 0.1, 0), 1e-15));
  CHECK(near(inside.normal, Vec3(1, 0, 0), 0));
  CHECK(inside.distance == Approx(0.5));
  // Between the flat face and the inner box's boundary: still the flat face.
  const ClosestPoint below = shape.reference->closest(Vec3(-0.3, 0.2, 0.9));
  CHECK(near(below.point, Vec3(-0.3, 0.2, 1), 1e-15));
}

TEST_CASE("blend_box: aligned edge blends are planar strips with exact normal jumps") {
  // Edges along y inside the +x +z blend: every line along y between strips turns by the arc
  // step pi / (4k) (k segments per half quarter-arc), the seam lines by half of it; edges
  // within a strip do not turn.
  const Shape shape = blend_box({}, options_for(6000, Sampling::aligned, 1));
  const Mesh& mesh = shape.mesh;
  const double ax = 1.7;
  const double az = 0.7;
  const double ay = 0.7;
  // Count the arc's interior points on one row (y = 0 is not a row in general: use y = -a_y).
  int arc_points = 0;
  for (auto vertex : mesh.vertices()) {
    const Vec3& p = mesh.point(vertex);
    arc_points += p[1] == -ay && p[0] > ax && p[2] > az ? 1 : 0;
  }
  const int segments = arc_points + 1;  // 2k
  const double step = M_PI / 2 / segments;
  int lines = 0;
  double worst = 0;
  for (auto edge : mesh.edges()) {
    const Vec3 a = mesh.point(mesh.from_vertex_handle(mesh.halfedge_handle(edge, 0)));
    const Vec3 b = mesh.point(mesh.to_vertex_handle(mesh.halfedge_handle(edge, 0)));
    const bool in_band = a[0] >= ax && b[0] >= ax && a[2] >= az && b[2] >= az &&
                         std::abs(a[1]) < ay && std::abs(b[1]) < ay;
    if (!in_band) continue;
    const bool along = a[0] == b[0] && a[2] == b[2];
    const bool seam = along && (a[0] == ax || a[2] == az);
    const double expected = !along ? 0 : seam ? step / 2 : step;
    worst = std::max(worst, std::abs(normal_jump(mesh, edge) - expected));
    lines += along ? 1 : 0;
  }
  CHECK(segments >= 4);
  CHECK(lines > 0);
  CHECK(worst <= 1e-12);
}

TEST_CASE("curved_blend: reference closest point on disks, rims, wall and from inside") {
  const Shape shape = curved_blend({}, options_for(100, Sampling::aligned, 1));  // R' 1.7, H' .2
  const ClosestPoint axis = shape.reference->closest(Vec3(0, 0, 5));
  CHECK(near(axis.point, Vec3(0, 0, 0.5), 1e-15));
  CHECK(near(axis.normal, Vec3(0, 0, 1), 0));
  CHECK(axis.distance == Approx(4.5));
  const ClosestPoint wall = shape.reference->closest(Vec3(0, -3, 0.1));
  CHECK(near(wall.point, Vec3(0, -2, 0.1), 1e-15));
  CHECK(near(wall.normal, Vec3(0, -1, 0), 1e-15));
  const ClosestPoint rim = shape.reference->closest(Vec3(3, 0, -3));
  const double length = std::hypot(1.3, 2.8);
  CHECK(near(rim.normal, Vec3(1.3 / length, 0, -2.8 / length), 1e-15));
  CHECK(near(rim.point, Vec3(1.7 + 0.3 * 1.3 / length, 0, -0.2 - 0.3 * 2.8 / length), 1e-15));
  const ClosestPoint inside = shape.reference->closest(Vec3(0.3, 0.4, 0.1));
  CHECK(near(inside.point, Vec3(0.3, 0.4, 0.5), 1e-15));
  CHECK(inside.distance == Approx(0.4));
  const ClosestPoint side = shape.reference->closest(Vec3(1.6, 0, 0));
  CHECK(near(side.point, Vec3(2, 0, 0), 1e-15));
  CHECK(near(side.normal, Vec3(1, 0, 0), 0));
}

TEST_CASE("cylinder: reference closest point projects radially and clamps to the ends") {
  const Shape shape = cylinder({}, options_for(100, Sampling::aligned, 1));
  const ClosestPoint outside = shape.reference->closest(Vec3(3, 4, 1));
  CHECK(near(outside.point, Vec3(0.6, 0.8, 1), 1e-15));
  CHECK(near(outside.normal, Vec3(0.6, 0.8, 0), 1e-15));
  CHECK(outside.distance == Approx(4));
  const ClosestPoint beyond = shape.reference->closest(Vec3(0, 0.5, -7));
  CHECK(near(beyond.point, Vec3(0, 1, -2), 1e-15));
  CHECK(beyond.distance == Approx(std::hypot(0.5, 5)));
}

namespace {

// Largest angle between a face normal and the exact normal at the face's centroid.
double worst_normal_angle(const Shape& shape) {
  double worst = 0;
  for (auto face : shape.mesh.faces()) {
    const Vec3 normal = face_normal(shape.mesh, face);
    const Vec3 exact = shape.reference->closest(face_centroid(shape.mesh, face)).normal;
    worst = std::max(worst, angle_between(normal, exact));
  }
  return worst;
}

}  // namespace

TEST_CASE("shapes: reference normals agree with the face normals of fine aligned meshes") {
  struct Case {
    const char* name;
    Shape coarse;
    Shape fine;
  };
  const std::size_t coarse = 20000;
  const std::size_t fine = 80000;  // half the spacing
  Case cases[] = {
      {"cylinder", cylinder({}, options_for(coarse, Sampling::aligned, 1)),
       cylinder({}, options_for(fine, Sampling::aligned, 1))},
      {"blend_box", blend_box({}, options_for(coarse, Sampling::aligned, 1)),
       blend_box({}, options_for(fine, Sampling::aligned, 1))},
      {"curved_blend", curved_blend({}, options_for(coarse, Sampling::aligned, 1)),
       curved_blend({}, options_for(fine, Sampling::aligned, 1))},
  };
  for (const Case& c : cases) {
    const double at_coarse = worst_normal_angle(c.coarse);
    const double at_fine = worst_normal_angle(c.fine);
    INFO(c.name << ": worst face-normal error " << at_coarse << " rad at " << coarse << " faces, "
                << at_fine << " at " << fine);
    CHECK(at_coarse < 0.15);
    CHECK(at_fine < 0.6 * at_coarse);  // first order: halves with the spacing
  }
  CHECK(worst_normal_angle(crease({}, options_for(coarse, Sampling::aligned, 1))) <= 1e-12);
}

TEST_CASE("shapes: decimated grids are stretched 4x along the feature") {
  // Crease: rows across the crease at x = const; count them on the boundary s = size.
  const Shape sharp = crease({}, options_for(20000, Sampling::decimated, 1));
  std::set<double> rows;
  long across = 0;
  for (auto vertex : sharp.mesh.vertices()) {
    const Vec3& p = sharp.mesh.point(vertex);
    rows.insert(p[0]);
    across += p[0] == -1.0 ? 1 : 0;
  }
  const double along_spacing = 2.0 / static_cast<double>(rows.size() - 1);
  const double across_spacing = 4.0 / static_cast<double>(across - 1);
  CHECK(along_spacing / across_spacing == Approx(decimated_stretch).epsilon(0.1));
  // Blend box: rows along the +x +z edge blend vs the arc spacing on its end row.
  for (Sampling sampling : {Sampling::aligned, Sampling::decimated}) {
    const Shape box = blend_box({}, options_for(60000, sampling, 1));
    std::set<double> edge_rows;
    int arc_points = 0;
    for (auto vertex : box.mesh.vertices()) {
      const Vec3& p = box.mesh.point(vertex);
      if (p[0] > 1.7 && p[2] > 0.7 && std::abs(p[1]) <= 0.7) edge_rows.insert(p[1]);
      arc_points += p[1] == -0.7 && p[0] > 1.7 && p[2] > 0.7 ? 1 : 0;
    }
    const double row_spacing = 1.4 / static_cast<double>(edge_rows.size() - 1);
    const double arc_spacing = M_PI * 0.3 / 2 / (arc_points + 1);
    INFO(sampling_name(sampling) << ": row spacing " << row_spacing << " arc spacing "
                                 << arc_spacing);
    CHECK(row_spacing / arc_spacing ==
          Approx(sampling == Sampling::decimated ? decimated_stretch : 1.0).epsilon(0.15));
  }
}

namespace {

// Discrete mean curvature of the interior faces whose three corners satisfy `keep` (given the
// exact normal there).
std::vector<double> mean_curvature_where(const Shape& shape,
                                         const std::function<bool(const Vec3&)>& keep) {
  const Mesh& mesh = shape.mesh;
  std::vector<double> values;
  for (auto face : mesh.faces()) {
    bool inside = true;
    for (auto vertex : mesh.fv_range(face)) {
      inside = inside && keep(shape.reference->closest(mesh.point(vertex)).normal);
    }
    for (auto edge : mesh.fe_range(face)) inside = inside && !mesh.is_boundary(edge);
    if (!inside) continue;
    double sum = 0;
    for (auto edge : mesh.fe_range(face)) sum += normal_jump(mesh, edge);
    values.push_back(sum);
  }
  return values;
}

}  // namespace

TEST_CASE("shapes: random sampling spreads the discrete mean curvature far more than aligned") {
  // Measured where the aligned pattern is regular: the whole cylinder, the box's edge blends
  // (normal with exactly one zero component) and the curved blend's rims (0 < |n_z| < 1).
  struct Case {
    const char* name;
    std::function<Shape(Sampling)> make;
    std::function<bool(const Vec3&)> keep;
    double ratio;  // random / aligned at least
  };
  const std::size_t budget = 20000;
  auto any = [](const Vec3&) { return true; };
  auto edge_blend = [](const Vec3& n) {
    int zeros = 0;
    for (int i = 0; i < 3; ++i) zeros += std::abs(n[i]) < 1e-12 ? 1 : 0;
    return zeros == 1;
  };
  auto rim = [](const Vec3& n) { return std::abs(n[2]) > 1e-9 && std::abs(n[2]) < 1 - 1e-9; };
  const Case cases[] = {
      {"cylinder", [&](Sampling s) { return cylinder({}, options_for(budget, s, 3)); }, any, 1e6},
      {"blend_box edge blends",
       [&](Sampling s) { return blend_box({}, options_for(budget, s, 3)); }, edge_blend, 5},
      {"curved_blend rims", [&](Sampling s) { return curved_blend({}, options_for(budget, s, 3)); },
       rim, 5},
  };
  for (const Case& c : cases) {
    const double aligned =
        standard_deviation(mean_curvature_where(c.make(Sampling::aligned), c.keep));
    const double random =
        standard_deviation(mean_curvature_where(c.make(Sampling::random), c.keep));
    INFO(c.name << ": std of H aligned " << aligned << " random " << random << " ratio "
                << random / aligned);
    CHECK(random > c.ratio * aligned);
    CHECK(random > 0.05);
  }
}

TEST_CASE("shapes: large budgets are met within 3%") {
  const std::size_t budget = 200000;
  auto check_count = [&](const Shape& shape) {
    const double error =
        std::abs(static_cast<double>(shape.mesh.n_faces()) - static_cast<double>(budget)) /
        static_cast<double>(budget);
    INFO(shape.reference->describe() << ": " << shape.mesh.n_faces() << " faces");
    CHECK(error <= 0.03);
  };
  check_count(cylinder({}, options_for(budget, Sampling::random, 1)));
  check_count(crease({}, options_for(budget, Sampling::decimated, 1)));
  check_count(blend_box({}, options_for(budget, Sampling::aligned, 1)));
  check_count(curved_blend({}, options_for(budget, Sampling::random, 1)));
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
  for (Sampling sampling : {Sampling::random, Sampling::decimated}) {
    INFO(sampling_name(sampling));
    CHECK(same_points(blend_box({}, options_for(3000, sampling, 5)).mesh,
                      blend_box({}, options_for(3000, sampling, 5)).mesh));
    CHECK_FALSE(same_points(blend_box({}, options_for(3000, sampling, 5)).mesh,
                            blend_box({}, options_for(3000, sampling, 6)).mesh));
    CHECK(same_points(curved_blend({}, options_for(3000, sampling, 5)).mesh,
                      curved_blend({}, options_for(3000, sampling, 5)).mesh));
    CHECK_FALSE(same_points(curved_blend({}, options_for(3000, sampling, 5)).mesh,
                            curved_blend({}, options_for(3000, sampling, 6)).mesh));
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
  CHECK_THROWS_AS(cylinder({NAN, 4, 0}, ok), ArgumentError);
  CHECK_THROWS_WITH(cylinder({}, options_for(99, Sampling::aligned, 1)),
                    "cylinder: face budget must be in [100, 50000000] (got 99)");
  CHECK_THROWS_AS(cylinder({}, options_for(50'000'001, Sampling::aligned, 1)), ArgumentError);
  CHECK_THROWS_WITH(crease({180, 2, false}, ok),
                    "crease: angle must be in (0, 180) degrees (got 180)");
  CHECK_THROWS_AS(crease({0, 2, false}, ok), ArgumentError);
  CHECK_THROWS_WITH(crease({90, -2, false}, ok), "crease: size must be > 0 (got -2)");
  CHECK_THROWS_WITH(blend_box({Vec3(4, 2, 2), 1}, ok),
                    "blend_box: blend must be < min(size)/2 = 1 (got 1)");
  CHECK_THROWS_WITH(blend_box({Vec3(4, 0, 2), 0.3}, ok), "blend_box: size[1] must be > 0 (got 0)");
  CHECK_THROWS_WITH(blend_box({Vec3(4, 2, 2), 0}, ok), "blend_box: blend must be > 0 (got 0)");
  CHECK_THROWS_WITH(curved_blend({2, 1, 0.5}, ok),
                    "curved_blend: blend must be < min(radius, height/2) = 0.5 (got 0.5)");
  CHECK_THROWS_WITH(curved_blend({-2, 1, 0.3}, ok), "curved_blend: radius must be > 0 (got -2)");
  CHECK_THROWS_WITH(curved_blend({2, INFINITY, 0.3}, ok),
                    "curved_blend: height must be > 0 (got inf)");
  CHECK_THROWS_AS(blend_box({}, options_for(10, Sampling::aligned, 1)), ArgumentError);
  // Each names its parameter as the script's generators spell it.
  CHECK(bad_parameter_of([&] { cylinder({1, 4, 2}, ok); }) == "segments");
  CHECK(bad_parameter_of([&] { blend_box({Vec3(4, 0, 2), 0.3}, ok); }) == "size");
  CHECK(bad_parameter_of([&] { crease({180, 2, false}, ok); }) == "angle");
  CHECK(bad_parameter_of([&] { cylinder({}, options_for(99, Sampling::aligned, 1)); }) == "faces");
  CHECK(bad_parameter_of([] { parse_sampling("jittered"); }) == "sampling");
}
