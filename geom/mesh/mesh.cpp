#include "geom/mesh/mesh.h"

namespace fishbone::geom {

Bounds bounds(const Mesh& mesh) {
  Bounds box;
  bool first = true;
  for (auto vertex : mesh.vertices()) {
    const Vec3& p = mesh.point(vertex);
    if (first) {
      box.min = box.max = p;
      first = false;
      continue;
    }
    box.min.minimize(p);
    box.max.maximize(p);
  }
  return box;
}

Vec3 face_normal(const Mesh& mesh, FaceHandle face) {
  auto corner = mesh.cfv_iter(face);
  const Vec3 a = mesh.point(*corner);
  const Vec3 b = mesh.point(*++corner);
  const Vec3 c = mesh.point(*++corner);
  const Vec3 n = OpenMesh::cross(b - a, c - a);
  const double length = n.norm();
  return length > 0 ? Vec3(n / length) : Vec3(0, 0, 0);
}

Vec3 face_centroid(const Mesh& mesh, FaceHandle face) {
  Vec3 sum(0, 0, 0);
  for (auto vertex : mesh.fv_range(face)) sum += mesh.point(vertex);
  return sum / 3.0;
}

}  // namespace fishbone::geom
