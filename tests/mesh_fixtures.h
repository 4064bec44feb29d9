#pragma once
// Small meshes with exact answers that tests of every stage use: a flat square, a
// profile extruded along x and a cube.

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "geom/mesh/mesh.h"

namespace fishbone::test {

// The square [-half, half]^2 in z = 0, n x n quads each split along (i, j) - (i + 1, j + 1),
// normals +z.
inline geom::Mesh flat_square(int n, double half) {
  geom::Mesh mesh;
  std::vector<geom::VertexHandle> vertices;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      vertices.push_back(
          mesh.add_vertex(geom::Vec3(-half + 2 * half * i / n, -half + 2 * half * j / n, 0)));
  const auto at = [&](int i, int j) { return vertices[static_cast<std::size_t>(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return mesh;
}

// The cube [0, size]^3, each side split into two triangles, oriented outward (inward with
// `inverted`).
inline geom::Mesh cube(double size = 1, bool inverted = false) {
  geom::Mesh mesh;
  std::vector<geom::VertexHandle> v;
  for (int i = 0; i < 8; ++i)
    v.push_back(
        mesh.add_vertex(geom::Vec3(size * (i & 1), size * ((i >> 1) & 1), size * ((i >> 2) & 1))));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    if (inverted) {
      mesh.add_face(v[q[0]], v[q[2]], v[q[1]]);
      mesh.add_face(v[q[0]], v[q[3]], v[q[2]]);
    } else {
      mesh.add_face(v[q[0]], v[q[1]], v[q[2]]);
      mesh.add_face(v[q[0]], v[q[2]], v[q[3]]);
    }
  }
  return mesh;
}

// A profile in the (y, z) plane extruded along x over [-1, 1] (nx quads along), each quad split
// along the same diagonal: every profile node is a line of mesh edges, every strip between two
// nodes is planar, so a rib across it turns only at the node lines, by the profile's angles.
inline geom::Mesh extruded_profile(const std::vector<std::array<double, 2>>& profile, int nx) {
  geom::Mesh mesh;
  std::vector<geom::VertexHandle> vertices;
  const int n = static_cast<int>(profile.size());
  for (int i = 0; i <= nx; ++i)
    for (const auto& [y, z] : profile)
      vertices.push_back(mesh.add_vertex(geom::Vec3(-1 + 2.0 * i / nx, y, z)));
  const auto at = [&](int i, int k) { return vertices[static_cast<std::size_t>(i * n + k)]; };
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k + 1 < n; ++k) {
      mesh.add_face(at(i, k), at(i + 1, k), at(i + 1, k + 1));
      mesh.add_face(at(i, k), at(i + 1, k + 1), at(i, k + 1));
    }
  return mesh;
}

// The area-weighted mean angle (degrees) between the faces whose centroid c passes `within(c)`
// and the exact normal `exact(c)` there (up to sign), and the area of those faces.
struct AngleToExact {
  double mean = 0;
  double area = 0;
};
template <typename Within, typename Exact>
AngleToExact angle_to_exact(const geom::Mesh& mesh, Within within, Exact exact) {
  double weighted = 0, area = 0;
  for (auto face : mesh.faces()) {
    std::array<geom::Vec3, 3> p;
    std::size_t k = 0;
    for (auto v : mesh.fv_range(face))
      if (k < 3) p[k++] = mesh.point(v);
    const geom::Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
    if (!within(c)) continue;
    const geom::Vec3 n = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
    const double a = 0.5 * n.norm();
    if (a == 0) continue;
    const geom::Vec3 m = exact(c);
    const double angle = std::atan2(OpenMesh::cross(n, m).norm(), std::abs(OpenMesh::dot(n, m)));
    weighted += a * angle * 180 / std::numbers::pi;
    area += a;
  }
  return {area > 0 ? weighted / area : 0, area};
}

}  // namespace fishbone::test
