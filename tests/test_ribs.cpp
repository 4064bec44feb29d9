// Ribs by local tracing (DESIGN.md, "Ribs by local tracing", "Seeding a rib", "Tracing").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/random.h"
#include "geom/method/backbone.h"
#include "geom/method/face_locator.h"
#include "geom/method/plane_cut.h"
#include "geom/method/ribs.h"
#include "geom/shapes/shapes.h"

using namespace fishbone::geom;

namespace {

// ---------------------------------------------------------------------------------------------
// Meshes built in code

// Open cylinder, axis z, `n` vertices per ring at angles 2 pi i / n, rings at z0 + (z1 - z0) j /
// rings. Quads split along a fixed diagonal, or at random with `seed` != 0.
Mesh make_cylinder(int n, int rings, double radius, double z0, double z1, std::uint64_t seed = 0) {
  Mesh mesh;
  RandomEngine engine(seed);
  std::vector<std::vector<VertexHandle>> grid(static_cast<std::size_t>(rings) + 1);
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * std::numbers::pi * i / n;
      grid[static_cast<std::size_t>(j)].push_back(mesh.add_vertex(
          Vec3(radius * std::cos(angle), radius * std::sin(angle), z0 + (z1 - z0) * j / rings)));
    }
  for (std::size_t j = 0; j < static_cast<std::size_t>(rings); ++j)
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      const std::size_t next = (i + 1) % static_cast<std::size_t>(n);
      const VertexHandle a = grid[j][i], b = grid[j][next], c = grid[j + 1][next],
                         d = grid[j + 1][i];
      if (seed != 0 && coin_flip(engine)) {
        mesh.add_face(a, b, d);
        mesh.add_face(b, c, d);
      } else {
        mesh.add_face(a, b, c);
        mesh.add_face(a, c, d);
      }
    }
  return mesh;
}

// Two planes meeting along the x axis at a dihedral angle, symmetric about y = 0, the crease on
// top: z = -|y| tan((180 - angle) / 2). Grid nx x (2 ny) cells over x in [x0, x1], y in
// [-width, width], the crease a line of mesh edges. With `seed` != 0 the vertices jitter by up to
// 0.4 of the spacing (crease vertices only along x, boundary vertices only along the boundary)
// and diagonals are random.
Mesh make_crease(int nx, int ny, double x0, double x1, double width, double angle_degrees = 90,
                 std::uint64_t seed = 0) {
  Mesh mesh;
  RandomEngine engine(seed);
  const double slope = std::tan((180 - angle_degrees) / 2 * std::numbers::pi / 180);
  const double hx = (x1 - x0) / nx, hy = width / ny;
  std::vector<std::vector<VertexHandle>> grid(static_cast<std::size_t>(nx) + 1);
  for (int i = 0; i <= nx; ++i)
    for (int j = -ny; j <= ny; ++j) {
      double x = x0 + hx * i, y = hy * j;
      if (seed != 0) {
        if (i > 0 && i < nx) x += uniform(engine, -0.4, 0.4) * hx;
        if (j != 0 && std::abs(j) != ny) y += uniform(engine, -0.4, 0.4) * hy;
      }
      grid[static_cast<std::size_t>(i)].push_back(
          mesh.add_vertex(Vec3(x, y, -std::abs(y) * slope)));
    }
  for (std::size_t i = 0; i < static_cast<std::size_t>(nx); ++i)
    for (std::size_t j = 0; j < static_cast<std::size_t>(2 * ny); ++j) {
      const VertexHandle a = grid[i][j], b = grid[i + 1][j], c = grid[i + 1][j + 1],
                         d = grid[i][j + 1];
      if (seed != 0 && coin_flip(engine)) {
        mesh.add_face(a, b, d);
        mesh.add_face(b, c, d);
      } else {
        mesh.add_face(a, b, c);
        mesh.add_face(a, c, d);
      }
    }
  return mesh;
}

// A flat grid in z = height over [x0, x1] x [y0, y1], n x m cells.
void add_flat_grid(Mesh& mesh, int n, int m, double x0, double x1, double y0, double y1,
                   double height) {
  std::vector<std::vector<VertexHandle>> grid(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= m; ++j)
      grid[static_cast<std::size_t>(i)].push_back(
          mesh.add_vertex(Vec3(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * j / m, height)));
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
    for (std::size_t j = 0; j < static_cast<std::size_t>(m); ++j) {
      mesh.add_face(grid[i][j], grid[i + 1][j], grid[i + 1][j + 1]);
      mesh.add_face(grid[i][j], grid[i + 1][j + 1], grid[i][j + 1]);
    }
}

// ---------------------------------------------------------------------------------------------
// Checks every rib must pass

double mesh_size(const Mesh& mesh) {
  return bounds(mesh).diagonal();
}

// `reach` > 0: also check that an end at the reach is past it, and only the last crossing is.
void check_rib_invariants(const Mesh& mesh, const Rib& rib, double reach = 0) {
  const double size = mesh_size(mesh);
  if (reach > 0 && !rib.closed) {
    if (rib.start == RibEnd::reach) CHECK(rib.u_min() <= -reach);
    if (rib.end == RibEnd::reach) CHECK(rib.u_max() >= reach);
    CHECK(rib.points[1].u > -reach);
    CHECK(rib.points[rib.points.size() - 2].u < reach);
    CHECK(rib.length() <= 2 * reach + 2 * size);
  }
  REQUIRE(rib.points.size() >= 2);
  REQUIRE(rib.faces.size() == rib.points.size() - 1);
  for (std::size_t k = 0; k < rib.points.size(); ++k) {
    const RibPoint& point = rib.points[k];
    REQUIRE(point.where.kind == SurfacePoint::Kind::edge);
    CHECK(point.position == position(mesh, point.where));
    // On the mesh: on its edge segment, and on the plane.
    const HalfedgeHandle h = mesh.halfedge_handle(point.where.edge, 0);
    const Vec3 a = mesh.point(mesh.from_vertex_handle(h)), b = mesh.point(mesh.to_vertex_handle(h));
    CHECK((nearest_on_segment(a, b, point.position) - point.position).norm() <= 1e-12 * size);
    CHECK(std::abs(rib.plane.signed_distance(point.position)) <= 1e-12 * size);
    if (k > 0) {
      CHECK(point.u > rib.points[k - 1].u);  // no coincident consecutive points
      CHECK(point.position != rib.points[k - 1].position);
      // u is arc length.
      CHECK(std::abs(point.u - rib.points[k - 1].u -
                     (point.position - rib.points[k - 1].position).norm()) <= 1e-12 * size);
      // The segment's face holds both of its end points.
      CHECK_NOTHROW(barycentric_in(mesh, rib.points[k - 1].where, rib.faces[k - 1]));
      CHECK_NOTHROW(barycentric_in(mesh, point.where, rib.faces[k - 1]));
    }
  }
  if (rib.closed) CHECK(rib.points.front().where == rib.points.back().where);
  // The origin is u = 0 and the nearest point of the rib to the station.
  CHECK(rib.u_min() <= 0);
  CHECK(rib.u_max() >= 0);
  CHECK((rib.position_at(0) - rib.origin).norm() <= 1e-12 * size);
  const double origin_distance = (rib.origin - rib.station).norm();
  for (std::size_t k = 0; k + 1 < rib.points.size(); ++k) {
    const Vec3 q =
        nearest_on_segment(rib.points[k].position, rib.points[k + 1].position, rib.station);
    CHECK(origin_distance <= (q - rib.station).norm() + 1e-12 * size);
  }
  // Surface points along the rib are where position_at says.
  for (int s = 0; s <= 16; ++s) {
    const double u = rib.u_min() + rib.length() * s / 16;
    const Vec3 p = rib.position_at(u);
    CHECK((position(mesh, surface_point_at(mesh, rib, u)) - p).norm() <= 1e-12 * size);
    // (On a closed rib u_min and u_max are the same point.)
    const double back = rib.nearest_u(p);
    const double miss = std::abs(back - u);
    CHECK(std::min(miss, rib.closed ? std::abs(miss - rib.length()) : miss) <= 1e-9 * size);
  }
}

double polyline_length(const Rib& rib) {
  double length = 0;
  for (std::size_t k = 0; k + 1 < rib.points.size(); ++k)
    length += (rib.points[k + 1].position - rib.points[k].position).norm();
  return length;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

TEST_CASE("ribs: a cylinder cut orthogonally to its axis gives closed ribs that are the n-gon") {
  const int n = 12;
  const double radius = 1;
  const Mesh mesh = make_cylinder(n, 16, radius, -2, 2);
  const Backbone axis = make_backbone({Vec3(0, 0, -1.1), Vec3(0, 0, 1.1)}, {});
  const Ribs ribs = cut(mesh, axis, {StationSpec::by_count(9), 4.0});
  REQUIRE(ribs.ribs.size() == 9);
  const double perimeter = 2 * n * radius * std::sin(std::numbers::pi / n);
  for (const Rib& rib : ribs.ribs) {
    check_rib_invariants(mesh, rib);
    CHECK(rib.closed);
    CHECK(rib.length() == Approx(perimeter).epsilon(1e-12));
    CHECK(polyline_length(rib) == Approx(perimeter).epsilon(1e-12));
    // Every point on the regular n-gon: in sector i, at distance R cos(pi/n) along the
    // sector's middle direction.
    for (const RibPoint& point : rib.points) {
      double angle = std::atan2(point.position[1], point.position[0]);
      if (angle < 0) angle += 2 * std::numbers::pi;
      const double sector = std::min(std::floor(angle / (2 * std::numbers::pi / n)), n - 1.0);
      const double middle = (sector + 0.5) * 2 * std::numbers::pi / n;
      const double apothem =
          point.position[0] * std::cos(middle) + point.position[1] * std::sin(middle);
      CHECK(std::abs(apothem - radius * std::cos(std::numbers::pi / n)) <= 1e-12);
    }
    // u grows along t x N: counter-clockwise about +z.
    const Vec3 around = OpenMesh::cross(Vec3(0, 0, 1), rib.origin);
    CHECK(OpenMesh::dot(rib.tangent_at(0), around) > 0);
    // The seam is opposite the origin.
    CHECK(rib.u_min() < -0.4 * perimeter);
    CHECK(rib.u_max() > 0.4 * perimeter);
    // Closed ribs wrap u.
    CHECK((rib.position_at(0.3 + perimeter) - rib.position_at(0.3)).norm() <= 1e-12);
    CHECK((rib.position_at(-0.3 - 2 * perimeter) - rib.position_at(-0.3)).norm() <= 1e-12);
  }
  CHECK(ribs.ribs[0].stats.seed == SeedSource::index);
  SECTION("the loop closes from either front; a loop longer than 2 reach is an open rib") {
    for (const double reach :
         {0.52 * perimeter, 0.55 * perimeter, 0.45 * perimeter, 0.3 * perimeter}) {
      for (const Rib& rib : cut(mesh, axis, {StationSpec::by_count(9), reach}).ribs) {
        check_rib_invariants(mesh, rib, reach);
        CHECK(rib.closed == (perimeter <= 2 * reach));
        if (rib.closed) {
          CHECK(rib.length() == Approx(perimeter).epsilon(1e-12));
          continue;
        }
        CHECK(rib.start == RibEnd::reach);
        CHECK(rib.end == RibEnd::reach);
        CHECK(rib.u_min() <= -reach);
        CHECK(rib.u_max() >= reach);
        CHECK(rib.points[1].u > -reach);
        CHECK(rib.points[rib.points.size() - 2].u < reach);
      }
    }
  }
}

TEST_CASE(
    "ribs: a plane through a ring of vertices gives exactly the ring (0 counts as "
    "positive)") {
  const int n = 10;
  const Mesh mesh = make_cylinder(n, 8, 1.5, -1, 1, 3);  // random diagonals
  // Ring j = 6 lies at z = -1 + 2 * 6 / 8 = 0.5 exactly.
  const Plane plane = make_plane(Vec3(0, 0, 0.5), Vec3(0, 0, 1));
  // The sign rule: every face has 0 or 2 crossed edges, never 1 or 3.
  std::size_t crossed_faces = 0;
  for (const FaceHandle face : mesh.faces()) {
    int crossed = 0;
    for (const EdgeHandle edge : mesh.fe_range(face)) crossed += is_crossed(mesh, plane, edge);
    CHECK((crossed == 0 || crossed == 2));
    crossed_faces += crossed == 2;
  }
  CHECK(crossed_faces == 2 * n);  // the strip below the ring: the ring itself counts positive
  const Rib rib = trace_rib(mesh, {plane, Vec3(0, 0, 0.5), Vec3(0, 0, 0), FaceHandle(0), 10});
  check_rib_invariants(mesh, rib);
  CHECK(rib.closed);
  REQUIRE(rib.points.size() == static_cast<std::size_t>(n) + 1);
  // The rib points are the ring's vertices, exactly, in order around the axis.
  for (const RibPoint& point : rib.points) {
    CHECK(point.position[2] == 0.5);
    CHECK(std::abs(std::hypot(point.position[0], point.position[1]) - 1.5) <= 1e-15);
    CHECK((point.where.t == 0 || point.where.t == 1));
  }
  CHECK(rib.length() == Approx(2 * n * 1.5 * std::sin(std::numbers::pi / n)).epsilon(1e-13));
}

TEST_CASE(
    "ribs: a plane through vertices of a flat grid crosses each face twice, no duplicate "
    "points") {
  Mesh mesh;
  add_flat_grid(mesh, 8, 6, 0, 2, 0, 1.5, 0);                        // vertices at x = k / 4
  const Plane plane = make_plane(Vec3(1.0, 0.3, 0), Vec3(1, 0, 0));  // x = 1: a column of vertices
  for (const FaceHandle face : mesh.faces()) {
    int crossed = 0;
    for (const EdgeHandle edge : mesh.fe_range(face)) crossed += is_crossed(mesh, plane, edge);
    CHECK((crossed == 0 || crossed == 2));
  }
  const Rib rib = trace_rib(mesh, {plane, Vec3(1.0, 0.3, 0.2), Vec3(0, 1, 0), FaceHandle(0), 5});
  check_rib_invariants(mesh, rib);
  CHECK_FALSE(rib.closed);
  CHECK(rib.start == RibEnd::boundary);
  CHECK(rib.end == RibEnd::boundary);
  REQUIRE(rib.points.size() == 7);  // the column's vertices, each once
  for (std::size_t k = 0; k < rib.points.size(); ++k) {
    CHECK(rib.points[k].position == Vec3(1.0, 1.5 * static_cast<double>(k) / 6, 0));
    CHECK(rib.points[k].u == Approx(1.5 * static_cast<double>(k) / 6 - 0.3).margin(1e-15));
  }
  CHECK(rib.origin == Vec3(1.0, 0.3, 0));
  // A tilted plane through a vertex diagonal: still two crossings per crossed face.
  const Plane diagonal = make_plane(Vec3(1.0, 0.5, 0), Vec3(1, -1, 0.3));
  for (const FaceHandle face : mesh.faces()) {
    int crossed = 0;
    for (const EdgeHandle edge : mesh.fe_range(face)) crossed += is_crossed(mesh, diagonal, edge);
    CHECK((crossed == 0 || crossed == 2));
  }
  check_rib_invariants(
      mesh, trace_rib(mesh, {diagonal, Vec3(1.0, 0.5, 0), Vec3(0, 0, 0), FaceHandle(5), 5}));
}

TEST_CASE("ribs: a crease cut orthogonally gives an open rib of two straight legs") {
  const Mesh mesh = make_crease(40, 20, -1, 1, 1, 90);
  const Backbone backbone = make_backbone({Vec3(-0.8, 0, 0.05), Vec3(0.8, 0, 0.05)}, {});
  const double reach = 0.5;
  const Ribs ribs = cut(mesh, backbone, {StationSpec::by_count(17), reach});
  REQUIRE(ribs.ribs.size() == 17);
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    const Rib& rib = ribs.ribs[i];
    const Station& station = ribs.stations[i];
    check_rib_invariants(mesh, rib);
    CHECK_FALSE(rib.closed);
    CHECK(rib.start == RibEnd::reach);
    CHECK(rib.end == RibEnd::reach);
    // u = 0 on the crease, the rib point nearest the station.
    CHECK((rib.origin - Vec3(station.position[0], 0, 0)).norm() <= 1e-12);
    // Reach respected: the first crossing past the reach ends the rib.
    CHECK(rib.u_min() <= -reach);
    CHECK(rib.points[1].u > -reach);
    CHECK(rib.u_max() >= reach);
    CHECK(rib.points[rib.points.size() - 2].u < reach);
    // Two straight legs: u < 0 on y > 0 (t x N with t = +x points towards -y on both faces),
    // each leg on its line z = -|y| in the plane x = station.x.
    for (const RibPoint& point : rib.points) {
      if (point.u < -1e-12) CHECK(point.position[1] > 0);
      if (point.u > 1e-12) CHECK(point.position[1] < 0);
      CHECK(std::abs(point.position[2] + std::abs(point.position[1])) <= 1e-15);
      CHECK(std::abs(point.position[0] - station.position[0]) <= 1e-15);
      CHECK(std::abs(std::abs(point.u) - std::sqrt(2.0) * std::abs(point.position[1])) <= 1e-12);
    }
  }
  SECTION("a reach beyond the mesh stops at its boundary") {
    const Ribs wide = cut(mesh, backbone, {StationSpec::by_count(5), 10});
    for (const Rib& rib : wide.ribs) {
      check_rib_invariants(mesh, rib);
      CHECK(rib.start == RibEnd::boundary);
      CHECK(rib.end == RibEnd::boundary);
      CHECK(rib.length() == Approx(2 * std::sqrt(2.0)).epsilon(1e-12));
    }
  }
}

TEST_CASE("ribs: negative u lies on the same side of the backbone on every rib") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Mesh mesh = make_crease(30, 15, -1, 1, 1, 120, seed);
    // A backbone that wanders across the crease and changes height.
    const Backbone backbone =
        make_backbone({Vec3(-0.8, 0.15, 0.1), Vec3(0, -0.1, 0.02), Vec3(0.8, 0.1, 0.2)}, {});
    const Ribs ribs = cut(mesh, backbone, {StationSpec::by_count(25), 0.6});
    for (const Rib& rib : ribs.ribs) {
      check_rib_invariants(mesh, rib, 0.6);
      const Vec3 side = OpenMesh::cross(rib.plane.normal, Vec3(0, 0, 1));  // about -y
      CHECK(OpenMesh::dot(rib.position_at(rib.u_min()) - rib.origin, side) < 0);
      CHECK(OpenMesh::dot(rib.position_at(rib.u_max()) - rib.origin, side) > 0);
    }
  }
}

TEST_CASE("ribs: rib helpers (position, tangent, nearest u, range)") {
  const Mesh mesh = make_crease(20, 10, -1, 1, 1, 90);
  const Rib rib = trace_rib(mesh, {make_plane(Vec3(0.01, 0, 0), Vec3(1, 0, 0)), Vec3(0.01, 0, 0.1),
                                   Vec3(0, 0, 0), FaceHandle(0), 0.5});
  CHECK(rib.contains(0.4));
  CHECK_FALSE(rib.contains(rib.u_max() + 0.1));
  CHECK_THROWS_AS(rib.position_at(rib.u_max() + 0.1), ArgumentError);
  CHECK(
      (rib.position_at(0.25) - Vec3(0.01, -0.25 / std::sqrt(2.0), -0.25 / std::sqrt(2.0))).norm() <=
      1e-15);
  CHECK((rib.tangent_at(0.25) - Vec3(0, -1, -1) / std::sqrt(2.0)).norm() <= 1e-15);
  CHECK((rib.tangent_at(-0.25) - Vec3(0, -1, 1) / std::sqrt(2.0)).norm() <= 1e-15);
  CHECK(rib.nearest_u(Vec3(0.5, -0.3, 0.0)) == Approx(0.15 * std::sqrt(2.0)).epsilon(1e-12));
  CHECK(rib.segment_at(rib.u_max()) == rib.faces.size() - 1);
  CHECK(rib.segment_at(rib.u_min()) == 0);
  CHECK(rib.points[rib.segment_at(0.2)].u <= 0.2);
  CHECK(rib.points[rib.segment_at(0.2) + 1].u > 0.2);
  CHECK(rib.origin_normal.norm() == Approx(1));
}

TEST_CASE("ribs: the seed walk from the previous rib carries a 200-station cut") {
  const Mesh mesh = make_crease(200, 40, -2, 2, 1, 100, 7);  // random sampling, 16000 faces
  const Backbone backbone = make_backbone(
      {Vec3(-1.9, 0.05, 0.1), Vec3(-0.5, -0.03, 0.05), Vec3(0.7, 0.06, 0.1), Vec3(1.9, 0, 0.05)},
      {});
  const Ribs ribs = cut(mesh, backbone, {StationSpec::by_count(200), 0.7});
  REQUIRE(ribs.ribs.size() == 200);
  CHECK(ribs.ribs[0].stats.seed == SeedSource::index);
  std::size_t walk_steps = 0, ring_faces = 0;
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    const Rib& rib = ribs.ribs[i];
    if (i > 0) CHECK(rib.stats.seed == SeedSource::previous_rib);
    walk_steps += rib.stats.walk_steps;
    ring_faces += rib.stats.ring_faces;
    // The origin is the crest (the backbone stays inside the crest's normal cone).
    CHECK(std::abs(rib.origin[1]) <= 1e-9);
  }
  INFO("walk steps " << walk_steps << ", ring faces " << ring_faces);
  // Local work: a few faces per rib, nowhere near the mesh's 16000.
  CHECK(walk_steps < 200 * 4);
  CHECK(ring_faces < 200 * 60);
  // The same cut seeded by a pick (no index at all) gives the same ribs.
  CutOptions picked{StationSpec::by_count(200), 0.7, ribs.ribs[0].origin_face()};
  const Ribs again = cut(mesh, backbone, picked);
  CHECK(again.ribs[0].stats.seed == SeedSource::hint);
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    REQUIRE(again.ribs[i].points.size() == ribs.ribs[i].points.size());
    for (std::size_t k = 0; k < ribs.ribs[i].points.size(); ++k)
      CHECK(again.ribs[i].points[k].where == ribs.ribs[i].points[k].where);
  }
}

TEST_CASE("ribs: the cost of a rib does not depend on the mesh size") {
  // The same crease at the same spacing, once 2 wide and once 20 wide (100x the faces).
  const Mesh small = make_crease(40, 20, -1, 1, 1, 90);
  const Mesh large = make_crease(400, 200, -10, 10, 10, 90);
  const Backbone backbone = make_backbone({Vec3(-0.7, 0.02, 0.05), Vec3(0.7, -0.03, 0.05)}, {});
  const FaceLocator small_index(small), large_index(large);
  const Ribs a = cut(small, small_index, backbone, {StationSpec::by_count(30), 0.5});
  const Ribs b = cut(large, large_index, backbone, {StationSpec::by_count(30), 0.5});
  for (std::size_t i = 0; i < a.ribs.size(); ++i) {
    CHECK(a.ribs[i].stats.traced_faces == b.ribs[i].stats.traced_faces);
    CHECK(a.ribs[i].stats.walk_steps == b.ribs[i].stats.walk_steps);
    CHECK(a.ribs[i].stats.ring_faces == b.ribs[i].stats.ring_faces);
    CHECK(a.ribs[i].points.size() == b.ribs[i].points.size());
    CHECK(a.ribs[i].length() == Approx(b.ribs[i].length()).epsilon(1e-9));
  }
}

TEST_CASE("ribs: where the plane meets several sheets, the rib is on the nearest") {
  Mesh mesh;
  add_flat_grid(mesh, 20, 10, -1, 1, -0.5, 0.5, 0);
  add_flat_grid(mesh, 20, 10, -1, 1, -0.5, 0.5, 1);
  for (const double height : {0.8, 0.3}) {
    const Backbone backbone = make_backbone({Vec3(-0.8, 0, height), Vec3(0.8, 0, height)}, {});
    const Ribs ribs = cut(mesh, backbone, {StationSpec::by_count(12), 0.4});
    const double expected = height > 0.5 ? 1 : 0;
    for (const Rib& rib : ribs.ribs) {
      check_rib_invariants(mesh, rib);
      for (const RibPoint& point : rib.points) CHECK(point.position[2] == expected);
    }
  }
}

TEST_CASE("ribs: a backbone far from the surface is an error naming the station") {
  const Mesh mesh = make_crease(40, 20, -1, 1, 1, 90);
  const Backbone high = make_backbone({Vec3(-0.8, 0, 3), Vec3(0.8, 0, 3)}, {});
  CHECK_THROWS_WITH(
      cut(mesh, high, {StationSpec::by_count(10), 0.8}),
      "station 0 (t = 0, at (-0.8, 0, 3)): the cutting plane meets no surface within reach 0.8 "
      "of the station (the plane meets the surface 3 from the station at the nearest, at (-0.8, "
      "0, 0)); the backbone may be too far from the surface: move it closer or increase reach");
  CHECK_THROWS_AS(cut(mesh, high, {StationSpec::by_count(10), 0.8}), GeometryError);
  // A backbone that runs off the end of the mesh fails at the first station past it.
  const Backbone off = make_backbone({Vec3(0, 0, 0.05), Vec3(2, 0, 0.05)}, {});
  CHECK_THROWS_WITH(cut(mesh, off, {StationSpec::by_count(11), 0.8}),
                    "station 6 (t = 0.6, at (1.2, 0, 0.05)): the cutting plane meets no surface "
                    "within reach 0.8 of the station (the plane does not meet the mesh at all); "
                    "the station is beyond the end of the mesh: keep the backbone on the surface "
                    "(move its end picks onto the mesh); a larger reach cannot help");
}

TEST_CASE("ribs: invalid arguments") {
  const Mesh mesh = make_crease(10, 5, -1, 1, 1, 90);
  const Backbone backbone = make_backbone({Vec3(-0.8, 0, 0.05), Vec3(0.8, 0, 0.05)}, {});
  CHECK_THROWS_WITH(cut(Mesh(), backbone, {StationSpec::by_count(10), 0.8}),
                    "cut: the mesh has no faces; ribs need a surface to cut");
  CHECK_THROWS_AS(cut(mesh, backbone, {StationSpec::by_count(10), 0}), ArgumentError);
  CHECK_THROWS_AS(cut(mesh, backbone, {StationSpec::by_count(10), -1}), ArgumentError);
  CHECK_THROWS_AS(cut(mesh, backbone, {StationSpec::by_count(1), 0.8}), ArgumentError);
  CHECK_THROWS_AS(cut(mesh, backbone, {StationSpec::by_count(5), 0.8, FaceHandle(100000)}),
                  ArgumentError);
  const Plane plane = make_plane(Vec3(0, 0, 0), Vec3(1, 0, 0));
  CHECK_THROWS_AS(trace_rib(mesh, {plane, Vec3(0, 0, 0), Vec3(0, 0, 0), FaceHandle(), 1}),
                  ArgumentError);
  CHECK_THROWS_AS(make_plane(Vec3(0, 0, 0), Vec3(0, 0, 0)), ArgumentError);
  // Far from the seed and with no index: an error, not a global search.
  CHECK_THROWS_AS(trace_rib(mesh, {plane, Vec3(0, 0, 5), Vec3(0, 0, 0), FaceHandle(0), 1}),
                  GeometryError);
}

TEST_CASE("ribs: property: rib points lie on the mesh and on the plane (random sampling)") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SECTION("seed " + std::to_string(seed)) {
      RandomEngine engine(seed * 977);
      // Jittered cylinder, backbone near the axis with a tilt: closed and open ribs.
      const Mesh cylinder = make_cylinder(24, 30, 1, -2, 2, seed);
      const Vec3 a(uniform(engine, -0.2, 0.2), uniform(engine, -0.2, 0.2), -1.5);
      const Vec3 b(uniform(engine, -0.2, 0.2), uniform(engine, -0.2, 0.2), 1.5);
      for (const double reach : {1.5, 5.0}) {
        const Ribs ribs =
            cut(cylinder, make_backbone({a, b}, {}), {StationSpec::by_count(15), reach});
        for (const Rib& rib : ribs.ribs) {
          check_rib_invariants(cylinder, rib, reach);
          CHECK(rib.closed == (reach > 3));
        }
      }
      // Jittered crease with tilted planes (untangle-like re-cuts).
      const Mesh crease_mesh = make_crease(30, 15, -1, 1, 1, uniform(engine, 40, 160), seed);
      const FaceLocator index(crease_mesh);
      for (int k = 0; k < 10; ++k) {
        const Vec3 station(uniform(engine, -0.7, 0.7), uniform(engine, -0.2, 0.2), 0.05);
        const Vec3 normal(1, uniform(engine, -0.5, 0.5), uniform(engine, -0.5, 0.5));
        const Rib rib = trace_rib(crease_mesh, {make_plane(station, normal), station, Vec3(0, 0, 0),
                                                FaceHandle(), 0.6, &index});
        check_rib_invariants(crease_mesh, rib, 0.6);
      }
    }
  }
}

TEST_CASE(
    "ribs: property: generated shapes (geom/shapes/shapes.h), random and decimated sampling") {
  for (const Sampling sampling : {Sampling::random, Sampling::decimated}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SECTION(std::string(sampling_name(sampling)) + " seed " + std::to_string(seed)) {
        const Shape cylinder_shape = cylinder({1, 4, 0}, {6000, sampling, seed});
        const Backbone axis = make_backbone({Vec3(0.05, 0, -1.5), Vec3(-0.05, 0.02, 1.5)}, {});
        for (const Rib& rib : cut(cylinder_shape.mesh, axis, {StationSpec::by_count(40), 4}).ribs) {
          check_rib_invariants(cylinder_shape.mesh, rib, 4);
          CHECK(rib.closed);
          // The rib lies on the exact cylinder within the chord error of the sampling.
          for (const RibPoint& point : rib.points)
            CHECK(std::hypot(point.position[0], point.position[1]) <= 1 + 1e-12);
        }
        const Shape crease_shape = crease({90, 2, false}, {6000, sampling, seed});
        const Backbone ridge = make_backbone({Vec3(-0.8, 0.05, 0.1), Vec3(0.8, -0.05, 0.1)}, {});
        for (const Rib& rib : cut(crease_shape.mesh, ridge, {StationSpec::by_count(40), 0.6}).ribs)
          check_rib_invariants(crease_shape.mesh, rib, 0.6);
      }
    }
  }
}

TEST_CASE("ribs: the face locator and the face scan find the same nearest crossing") {
  const Mesh mesh = make_cylinder(40, 30, 1, -2, 2, 9);
  const FaceLocator index(mesh);
  RandomEngine engine(4);
  int hits = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec3 point(uniform(engine, -2, 2), uniform(engine, -2, 2), uniform(engine, -3, 3));
    const Plane plane = make_plane(
        point, Vec3(uniform(engine, -1, 1), uniform(engine, -1, 1), uniform(engine, -1, 1)));
    const double limit = k % 2 == 0 ? std::numeric_limits<double>::infinity() : 0.5;
    const auto tree = index.nearest_crossing(mesh, plane, point, limit);
    const auto scan = nearest_crossing_scan(mesh, plane, point, limit);
    REQUIRE(tree.has_value() == scan.has_value());
    if (!tree) continue;
    ++hits;
    CHECK(tree->face == scan->face);
    CHECK(tree->distance == scan->distance);
    CHECK(tree->distance <= limit);
  }
  CHECK(hits > 100);
  CHECK_THROWS_AS(
      index.nearest_crossing(Mesh(), make_plane(Vec3(0, 0, 0), Vec3(1, 0, 0)), Vec3(0, 0, 0)),
      ArgumentError);
}

TEST_CASE("ribs: a later rib whose local search fails falls back to the global search") {
  // Sheet A (z = 0) ends at x = 0.3; sheet B (z = 0.2) starts at x = 0: the ribs move from A to B.
  Mesh mesh;
  add_flat_grid(mesh, 26, 10, -1, 0.3, -0.5, 0.5, 0);
  add_flat_grid(mesh, 26, 10, 0, 1.3, -0.5, 0.5, 0.2);
  const Backbone backbone = make_backbone({Vec3(-0.9, 0, 0.05), Vec3(1.2, 0, 0.05)}, {});
  const Ribs ribs = cut(mesh, backbone, {StationSpec::by_count(22), 0.4});
  std::size_t jumps = 0;
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    const Rib& rib = ribs.ribs[i];
    check_rib_invariants(mesh, rib);
    const double x = ribs.stations[i].position[0];
    // Nearest sheet: A while it exists (0.05 below), then B.
    CHECK(rib.origin[2] == (x < 0.3 + 1e-9 ? 0.0 : 0.2));  // x = 0.3: A's last column
    if (i > 0 && rib.stats.seed == SeedSource::index) ++jumps;
  }
  CHECK(ribs.ribs[0].stats.seed == SeedSource::index);
  CHECK(jumps == 1);
}

TEST_CASE("ribs: planes within rounding of a ring of vertices, far from the origin") {
  // An aligned cylinder moved to (1000, 1000, 1000) and cut at the height of each ring of
  // vertices, exactly and 1e-13 (about an ulp) above and below. The ring's vertices then lie
  // within rounding of the plane: the crossings of the edges around one vertex coincide in
  // position without being the vertex (t = 1.1e-12 on a 0.1 edge). They are merged as the
  // vertex itself; surface_point_at used to throw "barycentric_in: face ... does not contain
  // the surface point" on these ribs.
  // (Both reproduced the failure: aligned at 5000 faces, decimated at 20000.)
  for (const auto& [sampling, faces] : {std::pair{Sampling::aligned, std::size_t{5000}},
                                        std::pair{Sampling::decimated, std::size_t{20000}}}) {
    Shape shape = cylinder({1, 4, 0}, {faces, sampling, 1});
    Mesh& mesh = shape.mesh;
    const Vec3 shift(1000, 1000, 1000);
    for (const VertexHandle v : mesh.vertices()) mesh.set_point(v, mesh.point(v) + shift);
    std::vector<double> rings;
    for (const VertexHandle v : mesh.vertices()) rings.push_back(mesh.point(v)[2]);
    std::sort(rings.begin(), rings.end());
    rings.erase(std::unique(rings.begin(), rings.end()), rings.end());
    std::size_t ribs = 0;
    for (const double ring : rings) {
      if (std::abs(ring - 1000) > 1.9) continue;  // not at the open ends
      for (const double dz : {0.0, 1e-13, -1e-13}) {
        const Vec3 station(1001, 1000, ring + dz);
        FaceHandle seed;
        for (const FaceHandle f : mesh.faces())
          if (std::abs(face_centroid(mesh, f)[2] - ring) < 0.2 &&
              face_centroid(mesh, f)[0] > 1000.9) {
            seed = f;
            break;
          }
        const Rib rib =
            trace_rib(mesh, {make_plane(station, Vec3(0, 0, 1)), station, Vec3(0, 0, 0), seed, 4});
        ++ribs;
        CHECK(rib.closed);
        for (std::size_t k = 0; k + 1 < rib.points.size(); ++k) {
          const double u0 = rib.points[k].u, u1 = rib.points[k + 1].u;
          for (const double u : {u0, 0.5 * (u0 + u1), u1}) {
            SurfacePoint where;
            REQUIRE_NOTHROW(where = surface_point_at(mesh, rib, u));
            CHECK((position(mesh, where) - rib.position_at(u)).norm() <= 1e-9);
          }
        }
      }
    }
    CHECK(ribs > 50);
  }
}

TEST_CASE("ribs: a u off a rib point by rounding is that rib point") {
  // The middle column of a grid between offsets c - w and c + w is (c - w) / 2 + (c + w) / 2,
  // which can miss c by an ulp: the sample must still be the rib point's own edge point (a face
  // point a few ulps beside it lies on the edge without being on it; the stitch cut a zero-area
  // sliver there).
  const Mesh mesh = make_cylinder(24, 8, 1.5, -1, 1, 3);
  const Rib rib = trace_rib(mesh, {make_plane(Vec3(1.5, 0, 0.1), Vec3(0, 0.2, 1)),
                                   Vec3(1.5, 0, 0.1), Vec3(0, 0, 0), FaceHandle(0), 5});
  for (std::size_t k = 1; k + 1 < rib.points.size(); ++k) {
    const double u = rib.points[k].u;
    for (const double v : {std::nextafter(u, -1e9), std::nextafter(u, 1e9)}) {
      CHECK(surface_point_at(mesh, rib, v) == rib.points[k].where);
      CHECK(rib.position_at(v) == rib.points[k].position);
    }
  }
}
