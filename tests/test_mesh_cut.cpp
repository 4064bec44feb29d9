// The cut (geom/stitch/mesh_cut.h) on its own: loops built in code on a flat mesh of unit
// squares, with exact answers (which faces go, which pieces stay, their area, the new vertices),
// two loops around an annulus, the snap, the layout of a cut that lists only its pieces, and
// every error in geometric terms.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/validate.h"
#include "geom/stitch/mesh_cut.h"
#include "tests/cut_fixtures.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using namespace fishbone::test;

namespace {

// Vertex (i, j) of flat_grid(10, 10), at (i, j, 0).
VertexHandle grid_vertex(int i, int j) {
  return VertexHandle(j * 11 + i);
}

CutPoint at_vertex(const Mesh& mesh, int i, int j, std::size_t piece = 0) {
  const VertexHandle v = grid_vertex(i, j);
  return CutPoint{SurfacePoint::at_vertex(v), mesh.point(v), piece};
}

// The point at fraction `s` from vertex a to vertex b along their edge.
CutPoint on_edge(const Mesh& mesh, VertexHandle a, VertexHandle b, double s,
                 std::size_t piece = 0) {
  const HalfedgeHandle h = mesh.find_halfedge(a, b);
  REQUIRE(h.is_valid());
  const EdgeHandle e = mesh.edge_handle(h);
  const double t = mesh.halfedge_handle(e, 0) == h ? s : 1 - s;
  const SurfacePoint where = SurfacePoint::on_edge(e, t);
  return CutPoint{where, position(mesh, where), piece};
}

// The counterclockwise square loop along grid lines with corners (lo, lo) and (hi, hi), or the
// same loop clockwise.
std::vector<CutPoint> square_loop(const Mesh& mesh, int lo, int hi, bool clockwise = false) {
  std::vector<CutPoint> loop;
  for (int i = lo; i < hi; ++i) loop.push_back(at_vertex(mesh, i, lo, 0));
  for (int j = lo; j < hi; ++j) loop.push_back(at_vertex(mesh, hi, j, 1));
  for (int i = hi; i > lo; --i) loop.push_back(at_vertex(mesh, i, hi, 2));
  for (int j = hi; j > lo; --j) loop.push_back(at_vertex(mesh, lo, j, 3));
  if (clockwise) std::reverse(loop.begin(), loop.end());
  return loop;
}

// The six neighbours of grid vertex (5, 5) counterclockwise, from (6, 5): the grid's diagonals
// run (i, j) - (i + 1, j + 1).
const std::array<std::array<int, 2>, 6> around{{{6, 5}, {6, 6}, {5, 6}, {4, 5}, {4, 4}, {5, 4}}};

// The hexagon through the midpoints of the six edges at vertex (5, 5).
std::vector<CutPoint> hexagon(const Mesh& mesh) {
  std::vector<CutPoint> loop;
  for (std::size_t k = 0; k < around.size(); ++k)
    loop.push_back(
        on_edge(mesh, grid_vertex(5, 5), grid_vertex(around[k][0], around[k][1]), 0.5, k));
  return loop;
}

std::vector<FaceHandle> faces_at(const Mesh& mesh, VertexHandle v) {
  std::vector<FaceHandle> faces;
  for (const FaceHandle f : mesh.vf_range(v)) faces.push_back(f);
  std::sort(faces.begin(), faces.end());
  return faces;
}

std::string argument_error_of(const auto& call) {
  try {
    call();
  } catch (const ArgumentError& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace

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
  for (std::size_t k = 0; k < loop.size(); ++k)
    CHECK(cut.loop_vertices[0][k] == loop[k].where.vertex.idx());
}

TEST_CASE("cut_region: a traced polygon through faces removes exactly its area, no T-junctions") {
  const Mesh mesh = flat_grid(10, 10);
  const std::vector<std::array<double, 2>> corners{
      {2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}, {4.1, 6.05}, {2.45, 7.3}};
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
  CHECK(built.report.boundary_loop_edges ==
        std::vector<int>{static_cast<int>(distinct.size()), 40});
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
  CHECK(crossing.find("the patch boundary is not simple: side 0 crosses side 2") !=
        std::string::npos);
  // Two points in no common face.
  std::vector<std::vector<CutPoint>> broken{
      traced_loop(mesh, {{2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}})};
  broken[0].erase(broken[0].begin() + 2);
  CHECK(geometry_error_of([&] {
          cut_region(mesh, broken, options);
        }).find("the patch boundary is broken between") != std::string::npos);
  // A hole in the region: the region reaches a boundary of the mesh.
  Mesh holed = flat_grid(10, 10);
  holed.delete_face(FaceHandle(2 * (5 * 10 + 5)), false);
  holed.garbage_collection();
  const std::vector<std::vector<CutPoint>> around{
      traced_loop(holed, {{2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}, {2.1, 7.2}})};
  CHECK(geometry_error_of([&] {
          cut_region(holed, around, options);
        }).find("the region inside the patch boundary reaches a boundary of the target mesh") !=
        std::string::npos);
  // A handle inside the region: not a disk.
  const Mesh handled =
      with_handle(mesh, FaceHandle(2 * (3 * 10 + 3)), FaceHandle(2 * (5 * 10 + 6) + 1));
  const std::vector<std::vector<CutPoint>> ring{
      traced_loop(handled, {{2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}, {2.1, 7.2}})};
  const std::string handle = geometry_error_of([&] { cut_region(handled, ring, options); });
  CHECK(handle.find(
            "the region inside the patch boundary is not a disk: its Euler characteristic is -1") !=
        std::string::npos);
}

TEST_CASE("cut_region: a loop along the edges of one square removes its two faces, no pieces") {
  const Mesh mesh = flat_grid(10, 10);
  const std::vector<std::vector<CutPoint>> loops{square_loop(mesh, 2, 3)};
  const RegionCut cut = cut_region(mesh, loops);
  // Square (2, 2) holds faces 2 (2 * 10 + 2) and 2 (2 * 10 + 2) + 1; no face is cut.
  CHECK(cut.removed_faces == std::vector<FaceHandle>{FaceHandle(44), FaceHandle(45)});
  CHECK(cut.replaced_faces == cut.removed_faces);
  CHECK(cut.cut_triangles.empty());
  CHECK(cut.outside.points.size() == 121);
  CHECK(cut.first_new_point == 121);
  CHECK(cut.outside.triangles.size() == 198);
  CHECK(area_of(cut.outside) == 99);
  CHECK(cut.loop_vertices ==
        std::vector<std::vector<int>>{{grid_vertex(2, 2).idx(), grid_vertex(3, 2).idx(),
                                       grid_vertex(3, 3).idx(), grid_vertex(2, 3).idx()}});
  // The untouched faces are listed in face order, as they are.
  CHECK(cut.outside.triangles[44] ==
        Triangle{grid_vertex(3, 2).idx(), grid_vertex(4, 2).idx(), grid_vertex(4, 3).idx()});
}

TEST_CASE("cut_region: a hexagon through edge midpoints cuts the six faces around a vertex") {
  const Mesh mesh = flat_grid(10, 10);
  const std::vector<std::vector<CutPoint>> loops{hexagon(mesh)};
  const RegionCut cut = cut_region(mesh, loops);
  const std::vector<FaceHandle> star = faces_at(mesh, grid_vertex(5, 5));
  REQUIRE(star.size() == 6);
  // Every face around the vertex loses the triangle at it and keeps a quad: two pieces each.
  CHECK(cut.removed_faces == star);
  CHECK(cut.replaced_faces == star);
  CHECK(cut.cut_triangles.size() == 12);
  CHECK(cut.outside.triangles.size() == 200 - 6 + 12);
  // Six new vertices at the midpoints, exactly; the region is a quarter of each face.
  REQUIRE(cut.outside.points.size() == 121 + 6);
  for (std::size_t k = 0; k < 6; ++k) {
    const Vec3 expected(0.5 * (5 + around[k][0]), 0.5 * (5 + around[k][1]), 0);
    CHECK(cut.outside.points[121 + k] == expected);
    CHECK(cut.loop_vertices[0][k] == static_cast<int>(121 + k));
  }
  CHECK(area_of(cut.outside) == 100 - 0.75);
  // Only the pieces use new vertices, and none uses the removed vertex (5, 5).
  for (std::size_t t = 0; t < cut.outside.triangles.size(); ++t) {
    const Triangle& tri = cut.outside.triangles[t];
    const bool uses_new = std::any_of(tri.begin(), tri.end(), [](int v) { return v >= 121; });
    CHECK(uses_new == std::binary_search(cut.cut_triangles.begin(), cut.cut_triangles.end(), t));
    CHECK(std::find(tri.begin(), tri.end(), grid_vertex(5, 5).idx()) == tri.end());
  }
  const BuiltMesh built = build_mesh(cut.outside);
  CHECK(built.report.faces_dropped == 0);
  CHECK(built.report.boundary_loop_edges == std::vector<int>{40, 6});

  // Without the untouched faces: the pieces alone, the new points alone, the same triangles.
  RegionCutOptions pieces;
  pieces.list_untouched = false;
  const RegionCut only = cut_region(mesh, loops, pieces);
  CHECK(only.first_new_point == 0);
  CHECK(only.outside.points ==
        std::vector<Vec3>(cut.outside.points.begin() + 121, cut.outside.points.end()));
  REQUIRE(only.outside.triangles.size() == 12);
  for (std::size_t k = 0; k < 12; ++k) {
    CHECK(only.cut_triangles[k] == k);
    CHECK(only.outside.triangles[k] == cut.outside.triangles[cut.cut_triangles[k]]);
  }
  CHECK(only.removed_faces == cut.removed_faces);
  CHECK(only.loop_vertices == cut.loop_vertices);
}

TEST_CASE("cut_region: an edge point within the snap of a vertex becomes the vertex") {
  const Mesh mesh = flat_grid(10, 10);
  std::vector<CutPoint> loop = hexagon(mesh);
  // The first midpoint moved to 1/2000 of its edge from the outer end (6, 5): snapped onto it.
  loop[0] = on_edge(mesh, grid_vertex(5, 5), grid_vertex(6, 5), 1 - 5e-4, 0);
  const std::vector<std::vector<CutPoint>> loops{loop};
  const RegionCut cut = cut_region(mesh, loops);
  CHECK(cut.snapped_points == 1);
  CHECK(cut.loop_vertices[0][0] == grid_vertex(6, 5).idx());
  CHECK(cut.outside.points.size() == 121 + 5);  // five new vertices
  // The region: the hexagon with one corner at (6, 5), exactly (shoelace: 1).
  CHECK(area_of(cut.outside) == 100 - 1);
  // With no snap the point stays where it is, a new vertex of its own.
  RegionCutOptions exact;
  exact.snap = 0;
  const RegionCut unsnapped = cut_region(mesh, loops, exact);
  CHECK(unsnapped.snapped_points == 0);
  CHECK(unsnapped.outside.points.size() == 121 + 6);
  CHECK(unsnapped.outside.points[121] == loop[0].position);
}

TEST_CASE("cut_region: two loops cut an annulus") {
  const Mesh mesh = flat_grid(10, 10);
  // The outer square counterclockwise, the inner one clockwise: the region lies left of both.
  const std::vector<std::vector<CutPoint>> loops{square_loop(mesh, 2, 8),
                                                 square_loop(mesh, 4, 6, true)};
  const RegionCut cut = cut_region(mesh, loops);
  CHECK(cut.removed_faces.size() == 2 * (36 - 4));
  CHECK(cut.outside.triangles.size() == 200 - 64);
  CHECK(area_of(cut.outside) == 100 - 32);
  CHECK(cut.loop_vertices.size() == 2);
  CHECK(cut.loop_vertices[1].size() == 8);
  // The faces inside the inner loop stay: square (4, 4) is faces 88 and 89.
  CHECK_FALSE(
      std::binary_search(cut.removed_faces.begin(), cut.removed_faces.end(), FaceHandle(88)));
  // One loop of the two alone is not an annulus's boundary: its region is the whole 6 x 6 disk.
  const std::vector<std::vector<CutPoint>> outer{square_loop(mesh, 2, 8)};
  CHECK(cut_region(mesh, outer).removed_faces.size() == 72);
}

TEST_CASE("cut_region: the orientation, the connection and the points are checked") {
  const Mesh mesh = flat_grid(10, 10);
  // Clockwise: the region left of the loop is everything outside it, up to the mesh's boundary.
  const std::vector<std::vector<CutPoint>> clockwise{square_loop(mesh, 2, 5, true)};
  CHECK(geometry_error_of([&] {
          cut_region(mesh, clockwise);
        }).find("the region inside the patch boundary reaches a boundary of the target mesh at") !=
        std::string::npos);
  // Two disks are not one region.
  const std::vector<std::vector<CutPoint>> two{square_loop(mesh, 1, 3), square_loop(mesh, 5, 7)};
  CHECK(geometry_error_of([&] {
          cut_region(mesh, two);
        }).find("the region inside the patch boundary is not connected") != std::string::npos);
  // A loop through one vertex twice (around two squares that share a corner) touches itself.
  std::vector<CutPoint> twice;
  const std::vector<std::array<int, 2>> bowtie{{2, 2}, {3, 2}, {3, 3}, {4, 3},
                                               {4, 4}, {3, 4}, {3, 3}, {2, 3}};
  for (std::size_t k = 0; k < bowtie.size(); ++k)
    twice.push_back(at_vertex(mesh, bowtie[k][0], bowtie[k][1], k));
  const std::vector<std::vector<CutPoint>> touching{twice};
  CHECK(geometry_error_of([&] { cut_region(mesh, touching); })
            .find("the patch boundary is not simple: piece 2 and piece 6 pass through the same "
                  "point (3, 3, 0) of the target") != std::string::npos);
  // A loop that snaps onto one vertex collapses.
  const std::vector<std::vector<CutPoint>> tiny{
      {on_edge(mesh, grid_vertex(5, 5), grid_vertex(6, 5), 1e-4),
       on_edge(mesh, grid_vertex(5, 5), grid_vertex(6, 6), 1e-4),
       on_edge(mesh, grid_vertex(5, 5), grid_vertex(5, 6), 1e-4)}};
  CHECK(geometry_error_of([&] {
          cut_region(mesh, tiny);
        }).find("the patch boundary collapses to 1 point of the mesh near") != std::string::npos);

  // Bad arguments.
  RegionCutOptions wide;
  wide.snap = 0.2;
  const std::vector<std::vector<CutPoint>> square{square_loop(mesh, 2, 3)};
  CHECK(argument_error_of([&] { cut_region(mesh, square, wide); }) ==
        "cut_region: snap must be in [0, 0.1], got 0.2");
  CHECK(argument_error_of([&] { cut_region(mesh, std::vector<std::vector<CutPoint>>{}); }) ==
        "cut_region: needs at least one loop");
  CHECK(argument_error_of([&] { cut_region(mesh, std::vector<std::vector<CutPoint>>{{}}); }) ==
        "cut_region: a loop has no points");
  std::vector<std::vector<CutPoint>> off = square;
  off[0][1].where = SurfacePoint::at_vertex(VertexHandle(500));
  CHECK(argument_error_of([&] { cut_region(mesh, off); }) ==
        "cut_region: a loop point is not a valid point of the mesh");
  std::vector<std::vector<CutPoint>> nan = square;
  nan[0][1].position[2] = std::numeric_limits<double>::quiet_NaN();
  CHECK(argument_error_of([&] { cut_region(mesh, nan); }) ==
        "cut_region: a loop point has a non-finite position");
}

TEST_CASE("snap_point: edge and face points move onto what they are within the snap of") {
  const Mesh mesh = flat_grid(10, 10);
  const VertexHandle a = grid_vertex(5, 5), b = grid_vertex(6, 5);
  const SurfacePoint near_a = on_edge(mesh, a, b, 5e-4).where;
  CHECK(snap_point(mesh, near_a, 1e-3).kind == SurfacePoint::Kind::vertex);
  CHECK(snap_point(mesh, near_a, 1e-3).vertex == a);
  CHECK(snap_point(mesh, near_a, 1e-4).kind == SurfacePoint::Kind::edge);
  const SurfacePoint middle = on_edge(mesh, a, b, 0.5).where;
  CHECK(snap_point(mesh, middle, 0.1).kind == SurfacePoint::Kind::edge);
  // A face point with one small weight goes onto the opposite edge, with two onto the vertex.
  const FaceHandle f = faces_at(mesh, a).front();
  const auto corners = face_corners(mesh, f);
  const SurfacePoint by_edge =
      snap_point(mesh, SurfacePoint::in_face(f, Vec3(5e-4, 0.5, 0.4995)), 1e-3);
  REQUIRE(by_edge.kind == SurfacePoint::Kind::edge);
  const HalfedgeHandle h = mesh.halfedge_handle(by_edge.edge, 0);
  const std::array<VertexHandle, 2> ends{mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)};
  CHECK(std::find(ends.begin(), ends.end(), corners[0]) == ends.end());
  const SurfacePoint by_vertex =
      snap_point(mesh, SurfacePoint::in_face(f, Vec3(5e-4, 5e-4, 0.999)), 1e-3);
  REQUIRE(by_vertex.kind == SurfacePoint::Kind::vertex);
  CHECK(by_vertex.vertex == corners[2]);
}
