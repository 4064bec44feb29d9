// sharpen_corners' re-triangulated corners (geom/features/feature_corner_patch.cpp;
// docs/corners.md, "Re-triangulating the corner"): a blend box's corner, convex and seen from
// inside (concave), turned about a random axis, in random (jittered) and decimated samplings over
// seeds.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "geom/features/features.h"
#include "geom/mesh/validate.h"
#include "geom/shapes/shapes.h"

using namespace fishbone::geom;

namespace {

// A rotation from a seed (a random unit quaternion), as its three columns.
std::array<Vec3, 3> rotation(std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal;
  double w = normal(random), x = normal(random), y = normal(random), z = normal(random);
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n, x /= n, y /= n, z /= n;
  return {Vec3(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)),
          Vec3(2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)),
          Vec3(2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y))};
}

Vec3 turn(const std::array<Vec3, 3>& r, const Vec3& p) {
  return p[0] * r[0] + p[1] * r[1] + p[2] * r[2];
}

struct Corner {
  Mesh mesh;
  std::array<Vec3, 3> axes;  // the box's axes, turned: its three planes' normals at the corner
  Vec3 point;                // the corner (1, 1, 1), turned
  ReferencePtr reference;    // the unturned exact surface
};

// The blend box's corner (1, 1, 1) (size 2, blend 0.05, 40k faces), turned by `rotation(seed)`,
// its faces' orientation reversed when `inward` (the same surface seen from inside: a concave
// corner).
Corner box_corner(Sampling sampling, std::uint64_t seed, bool inward) {
  const Shape shape = blend_box({{2, 2, 2}, 0.05}, {40000, sampling, seed});
  Corner corner{{}, rotation(seed), {}, shape.reference};
  corner.point = turn(corner.axes, Vec3(1, 1, 1));
  for (const VertexHandle v : shape.mesh.vertices())
    corner.mesh.add_vertex(turn(corner.axes, shape.mesh.point(v)));
  for (const FaceHandle f : shape.mesh.faces()) {
    std::vector<VertexHandle> c;
    for (const VertexHandle v : shape.mesh.fv_range(f)) c.push_back(v);
    if (inward) std::swap(c[0], c[2]);
    corner.mesh.add_face(c[0], c[1], c[2]);
  }
  return corner;
}

// Points and faces, bit for bit.
bool same_mesh(const Mesh& a, const Mesh& b) {
  if (a.n_vertices() != b.n_vertices() || a.n_faces() != b.n_faces()) return false;
  for (const VertexHandle v : a.vertices())
    if (a.point(v) != b.point(v)) return false;
  for (const FaceHandle f : a.faces()) {
    auto u = a.cfv_begin(f);
    auto w = b.cfv_begin(FaceHandle(f.idx()));
    for (int i = 0; i < 3; ++i, ++u, ++w)
      if (u->idx() != w->idx()) return false;
  }
  return true;
}

}  // namespace

TEST_CASE(
    "corner patch: a box corner, convex or concave, turned and jittered, is rebuilt exactly") {
  const double r = 0.2;
  for (const Sampling sampling : {Sampling::random, Sampling::decimated})
    for (std::uint64_t seed = 1; seed <= 4; ++seed)
      for (const bool inward : {false, true})
        for (const std::size_t creases : {std::size_t{3}, std::size_t{2}}) {
          INFO("sampling " << sampling_name(sampling) << " seed " << seed << " inward " << inward
                           << " creases " << creases);
          const Corner box = box_corner(sampling, seed, inward);
          CornerSpec spec{box.point, {-box.axes[0], -box.axes[1], -box.axes[2]}, r};
          spec.rays.resize(creases);
          const SharpenedCorners result = sharpen_corners(box.mesh, {spec});
          REQUIRE(result.corners.size() == 1);
          const CornerRebuild& done = result.corners[0];
          INFO(done.why);
          REQUIRE(done.rebuilt);
          // Concave, the vertices cannot all be moved without a fold: it is re-triangulated.
          if (inward) CHECK(done.patched);
          CHECK((done.point - box.point).norm() < 1e-9);
          const Mesh& out = result.mesh;
          // The corner point is a vertex; every vertex within r lies on one of the three planes,
          // inside the other two.
          double nearest = 1;
          std::size_t inside = 0;
          for (const VertexHandle v : out.vertices()) {
            const Vec3 d = out.point(v) - box.point;
            nearest = std::min(nearest, d.norm());
            if (d.norm() >= r) continue;
            ++inside;
            const std::array<double, 3> h = {OpenMesh::dot(d, box.axes[0]),
                                             OpenMesh::dot(d, box.axes[1]),
                                             OpenMesh::dot(d, box.axes[2])};
            CHECK(std::min({std::abs(h[0]), std::abs(h[1]), std::abs(h[2])}) < 1e-9);
            CHECK(std::max({h[0], h[1], h[2]}) < 1e-9);
          }
          CHECK(nearest < 1e-9);
          CHECK(inside > 20);
          // No face folded: each within 2 r faces the way of the exact surface at its centroid;
          // the faces within r lie on one plane (a re-triangulated corner: every one of them).
          double area = 0, off_planes = 0;
          std::size_t folded = 0;
          for (const FaceHandle f : out.faces()) {
            const Vec3 c = face_centroid(out, f);
            if ((c - box.point).norm() > 2 * r) continue;
            const Vec3 n = face_normal(out, f);
            const Vec3 back(OpenMesh::dot(c, box.axes[0]), OpenMesh::dot(c, box.axes[1]),
                            OpenMesh::dot(c, box.axes[2]));
            const Vec3 exact = turn(box.axes, box.reference->closest(back).normal);
            if (!(OpenMesh::dot(n, exact) * (inward ? -1 : 1) > 0)) ++folded;
            bool within = true;
            for (const VertexHandle v : out.fv_range(f))
              within = within && (out.point(v) - box.point).norm() < r;
            if (!within) continue;
            area += out.calc_face_area(f);
            const double along = std::max({std::abs(OpenMesh::dot(n, box.axes[0])),
                                           std::abs(OpenMesh::dot(n, box.axes[1])),
                                           std::abs(OpenMesh::dot(n, box.axes[2]))});
            if (along < 1 - 1e-9) off_planes += out.calc_face_area(f);
          }
          CHECK(folded == 0);
          CHECK(area > 0);
          if (done.patched)
            CHECK(off_planes == 0);
          else
            CHECK(off_planes < 0.02 * area);
          // Closed, manifold, genus 0; nothing at r or beyond moved.
          const ValidationReport report = validate(out);
          CHECK(report.closed);
          CHECK(report.manifold);
          CHECK(report.genus == 0);
          CHECK(report.degenerate_faces == 0);
          std::set<std::array<double, 3>> points;
          for (const VertexHandle v : out.vertices())
            points.insert({out.point(v)[0], out.point(v)[1], out.point(v)[2]});
          std::size_t lost = 0;
          for (const VertexHandle v : box.mesh.vertices()) {
            const Vec3 p = box.mesh.point(v);
            if ((p - box.point).norm() >= r && !points.count({p[0], p[1], p[2]})) ++lost;
          }
          CHECK(lost == 0);
          // The same input, the same bytes.
          CHECK(same_mesh(sharpen_corners(box.mesh, {spec}).mesh, out));
        }
}

TEST_CASE("corner patch: a corner whose faces are no disk is left as it was, saying why") {
  // The concave corner with a hole: the face nearest the corner left out. Moving its vertices
  // folds a face, and the faces within the radius reach the mesh's border: left bit for bit.
  const Corner box = box_corner(Sampling::random, 1, true);
  FaceHandle nearest;
  double best = 1;
  for (const FaceHandle f : box.mesh.faces()) {
    const double d = (face_centroid(box.mesh, f) - box.point).norm();
    if (d < best) {
      best = d;
      nearest = f;
    }
  }
  Mesh holed;
  for (const VertexHandle v : box.mesh.vertices()) holed.add_vertex(box.mesh.point(v));
  for (const FaceHandle f : box.mesh.faces()) {
    if (f == nearest) continue;
    std::vector<VertexHandle> c;
    for (const VertexHandle v : box.mesh.fv_range(f)) c.push_back(v);
    holed.add_face(c[0], c[1], c[2]);
  }
  const CornerSpec spec{box.point, {-box.axes[0], -box.axes[1], -box.axes[2]}, 0.2};
  const SharpenedCorners result = sharpen_corners(holed, {spec});
  REQUIRE(result.corners.size() == 1);
  INFO(result.corners[0].why);
  CHECK_FALSE(result.corners[0].rebuilt);
  CHECK(result.corners[0].why.find("re-triangulating it: the faces within its radius reach the "
                                   "mesh's border") != std::string::npos);
  CHECK(same_mesh(result.mesh, holed));
}
