#include <catch2/catch.hpp>

#include "geom/mesh/mesh.h"

using fishbone::geom::Mesh;
using fishbone::geom::Vec3;

TEST_CASE("mesh: face normal, centroid and bounds of one triangle") {
  Mesh mesh;
  auto a = mesh.add_vertex(Vec3(0, 0, 0));
  auto b = mesh.add_vertex(Vec3(2, 0, 0));
  auto c = mesh.add_vertex(Vec3(0, 2, 0));
  auto face = mesh.add_face(a, b, c);
  CHECK(fishbone::geom::face_normal(mesh, face) == Vec3(0, 0, 1));
  Vec3 centroid = fishbone::geom::face_centroid(mesh, face);
  CHECK(centroid[0] == Approx(2.0 / 3.0));
  CHECK(centroid[1] == Approx(2.0 / 3.0));
  auto box = fishbone::geom::bounds(mesh);
  CHECK(box.min == Vec3(0, 0, 0));
  CHECK(box.max == Vec3(2, 2, 0));
  CHECK(box.diagonal() == Approx(std::sqrt(8.0)));
}
