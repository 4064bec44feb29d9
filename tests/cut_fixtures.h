#pragma once
// What the tests of the cut, the seam and the stitch share: a flat mesh with exact answers,
// loops traced on it, areas, and a handle added to a mesh.

#include <catch2/catch.hpp>

#include <array>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/surface_point.h"
#include "geom/mesh/validate.h"
#include "geom/stitch/mesh_cut.h"
#include "geom/stitch/surface_path.h"

namespace fishbone::test {

using namespace fishbone::geom;

// cols x rows unit squares in z = 0, each split along (i, j) - (i + 1, j + 1), normal +z.
inline Mesh flat_grid(int cols, int rows) {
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
inline SurfacePoint flat_point(const Mesh& mesh, double x, double y) {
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
inline std::vector<CutPoint> traced_loop(const Mesh& mesh,
                                         const std::vector<std::array<double, 2>>& corners) {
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

inline double area_of(const IndexedTriangles& soup) {
  double area = 0;
  for (const auto& t : soup.triangles) {
    const Vec3& a = soup.points[static_cast<std::size_t>(t[0])];
    const Vec3& b = soup.points[static_cast<std::size_t>(t[1])];
    const Vec3& c = soup.points[static_cast<std::size_t>(t[2])];
    area += 0.5 * OpenMesh::cross(b - a, c - a)[2];  // signed: a flipped piece would subtract
  }
  return area;
}

inline double polygon_area(const std::vector<std::array<double, 2>>& p) {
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
inline Mesh with_handle(const Mesh& mesh, FaceHandle f, FaceHandle g) {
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
  for (const std::array<int, 3>& t :
       {std::array<int, 3>{a, b, d}, {a, d, e}, {b, c, x}, {b, x, d}, {c, a, e}, {c, e, x}})
    soup.triangles.push_back(t);
  BuiltMesh built = build_mesh(soup);
  REQUIRE(built.report.faces_dropped == 0);
  REQUIRE(built.report.vertex_copies == 0);
  REQUIRE(built.report.degenerate_faces == 0);
  INFO("loops " << built.report.boundary_loops << " genus " << built.report.genus);
  REQUIRE(built.report.genus == validate(mesh).genus + 1);
  return std::move(built.mesh);
}

}  // namespace fishbone::test
