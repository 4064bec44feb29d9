// compare(mesh, reference): the ground-truth figures of docs/metrics.md ("Against a reference
// mesh"), on meshes whose answers are known exactly.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/io.h"
#include "geom/metrics/compare.h"

using namespace fishbone::geom;

namespace {

constexpr double degrees = 180.0 / std::numbers::pi;

// A strip extruded along x in [0, 1] from a polyline (y, z) in the profile plane: one quad (two
// triangles) per profile segment, oriented so that the normals point to +z on a profile running
// along +y.
Mesh extrusion(const std::vector<std::array<double, 2>>& profile, double shift = 0) {
  Mesh mesh;
  std::vector<VertexHandle> front, back;
  for (const auto& [y, z] : profile) {
    front.push_back(mesh.add_vertex(Vec3(0, y, z + shift)));
    back.push_back(mesh.add_vertex(Vec3(1, y, z + shift)));
  }
  for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
    mesh.add_face(front[k], back[k], back[k + 1]);
    mesh.add_face(front[k], back[k + 1], front[k + 1]);
  }
  return mesh;
}

// The unit square in z = 0 split into an n x n grid of quads, lifted to z = shift.
Mesh square(int n, double shift = 0) {
  std::vector<std::array<double, 2>> profile;
  for (int k = 0; k <= n; ++k) profile.push_back({static_cast<double>(k) / n, 0.0});
  return extrusion(profile, shift);
}

// The square with its centre lifted by h: four triangles (0,0)-(1,0)-centre etc.
Mesh tent(double h) {
  Mesh mesh;
  const VertexHandle a = mesh.add_vertex(Vec3(0, 0, 0)), b = mesh.add_vertex(Vec3(1, 0, 0)),
                     c = mesh.add_vertex(Vec3(1, 1, 0)), d = mesh.add_vertex(Vec3(0, 1, 0)),
                     m = mesh.add_vertex(Vec3(0.5, 0.5, h));
  mesh.add_face(a, b, m);
  mesh.add_face(b, c, m);
  mesh.add_face(c, d, m);
  mesh.add_face(d, a, m);
  return mesh;
}

// A regular arc of `segments` facets over `turn` radians of the unit circle, in the (y, z) plane.
std::vector<std::array<double, 2>> arc(int segments, double turn, double start = 0) {
  std::vector<std::array<double, 2>> profile;
  for (int k = 0; k <= segments; ++k) {
    const double a = start + turn * k / segments;
    profile.push_back({std::sin(a), std::cos(a)});
  }
  return profile;
}

CompareOptions smooth_normals(double smooth_angle = 20) {
  CompareOptions options;
  options.reference_normals = CompareOptions::ReferenceNormals::smooth;
  options.smooth_angle_degrees = smooth_angle;
  return options;
}

}  // namespace

TEST_CASE("compare: smooth reference normals of a faceted arc are its circle's, interpolated") {
  // The extruded arc against itself. Each strip's corners turn by a right angle in each strip,
  // so an inner profile vertex's normal is the bisector of its two strips: the circle's exact
  // normal there (the walk reaches every face of its fan); an end vertex has its strip's normal.
  // At a face's centroid the reference's normal is the mean of its three corner normals,
  // normalised: computed here from those analytic normals, face by face.
  const int n = 12;
  const double turn = std::numbers::pi / 2, step = turn / n;
  const Mesh mesh = extrusion(arc(n, turn));
  const auto radial = [](double a) { return Vec3(0, std::sin(a), std::cos(a)); };
  const auto vertex_normal = [&](int k) {
    if (k == 0) return radial(0.5 * step);
    if (k == n) return radial(turn - 0.5 * step);
    return radial(k * step);
  };
  double sum = 0, largest = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3 facet = radial((k + 0.5) * step);
    // The strip's two triangles: corners k, k, k + 1 and k, k + 1, k + 1 along the profile.
    for (const Vec3& m : {2.0 * vertex_normal(k) + vertex_normal(k + 1),
                          vertex_normal(k) + 2.0 * vertex_normal(k + 1)}) {
      const double angle =
          std::atan2(OpenMesh::cross(facet, m).norm(), OpenMesh::dot(facet, m)) * degrees;
      sum += angle;
      largest = std::max(largest, angle);
    }
  }
  const Comparison c = compare(mesh, mesh, smooth_normals());
  CHECK(c.reference_normals == CompareOptions::ReferenceNormals::smooth);
  CHECK(c.smooth_angle_degrees == 20);
  CHECK(c.whole.angle.mean == Approx(sum / (2 * n)).epsilon(1e-9));  // every face's area is equal
  CHECK(c.whole.angle.max == Approx(largest).epsilon(1e-9));
  CHECK(largest > 0.5);  // about a sixth of the 7.5-degree step
  // Against its facets the same mesh is exact.
  CHECK(compare(mesh, mesh).whole.angle.max == 0);
}

TEST_CASE("compare: against smooth reference normals a mesh on the exact circle is nearly exact") {
  // A four times finer sampling of the same circle over the coarse arc's inner strips (whose
  // corners all have the circle's normal; an end vertex of the arc has its strip's): against
  // the coarse facets the fine faces are off by 1/8 and 3/8 of a coarse step; against the
  // interpolated normals (a chord point's interpolated normal points from the centre through
  // it) only by the offset of the chord point from the face's centroid, far less.
  const int n = 8;
  const double turn = std::numbers::pi / 2, step = turn / n;
  const Mesh reference = extrusion(arc(n, turn));
  const Mesh fine = extrusion(arc(4 * (n - 2), turn - 2 * step, step));
  const Comparison faces = compare(fine, reference);
  const Comparison smooth = compare(fine, reference, smooth_normals());
  CHECK(faces.whole.angle.max == Approx(0.375 * step * degrees).epsilon(1e-6));
  CHECK(faces.whole.angle.mean == Approx(0.25 * step * degrees).epsilon(1e-6));
  CHECK(smooth.whole.angle.mean == Approx(step / 4 / 6 * degrees).epsilon(0.01));
  // The distances do not depend on the normals.
  CHECK(smooth.whole.distance.max == faces.whole.distance.max);
}

TEST_CASE("compare: smooth reference normals keep a crease sharp below the smooth angle") {
  // A 90-degree crease: each side's corners keep its own normal, so the crease against itself is
  // exact; with a smooth angle past 90 the corners on the crease average both sides.
  const Mesh crease = extrusion({{-1, 0}, {0, 0}, {0, -1}});
  CHECK(compare(crease, crease, smooth_normals()).whole.angle.max == 0);
  CHECK(compare(square(3), square(3), smooth_normals()).whole.angle.max == 0);
  CHECK(compare(crease, crease, smooth_normals(120)).whole.angle.max > 10);
}

TEST_CASE("compare: a mesh against itself is zero everywhere") {
  const Mesh fandisk = read_mesh(FISHBONE_DATA_DIR "/fandisk.off").mesh;
  const Comparison c = compare(fandisk, fandisk);
  CHECK(c.whole.faces == fandisk.n_faces());
  CHECK(c.whole.angle.max == 0);
  CHECK(c.whole.angle.within_fraction == 1);
  CHECK(c.whole.distance.relative_max < 1e-15);
  CHECK(c.sharp_edges == 699);  // data/README.md: 699 sharp edges
  CHECK(c.band.faces > 0);
  CHECK(c.band.faces == c.band.reference_faces);
  CHECK(c.band.angle.max == 0);
  CHECK(c.band_width == Approx(default_band_width * c.diagonal));
}

TEST_CASE("compare: a copy moved along the normal by h is h away, with no angular error") {
  for (const double h : {0.25, 1e-3}) {
    const Comparison c = compare(square(4, h), square(3));
    CHECK(c.whole.angle.max == 0);
    for (const SideDistance& side :
         {c.whole.distance.to_reference, c.whole.distance.from_reference}) {
      CHECK(side.mean == Approx(h).epsilon(1e-14));
      CHECK(side.rms == Approx(h).epsilon(1e-14));
      CHECK(side.max == Approx(h).epsilon(1e-14));
    }
    CHECK(c.whole.distance.relative_max == Approx(h / std::sqrt(2.0)).epsilon(1e-14));
    CHECK(c.sharp_edges == 0);
    CHECK(c.band.faces == 0);
  }
}

TEST_CASE("compare: a tent against its base plane tilts every face by atan(2h)") {
  for (const double h : {0.01, 0.1, 0.5}) {
    const Comparison c = compare(tent(h), square(2));
    const double expected = std::atan(2 * h) * degrees;
    CHECK(c.whole.angle.faces == 4);
    CHECK(c.whole.angle.mean == Approx(expected).epsilon(1e-12));
    CHECK(c.whole.angle.rms == Approx(expected).epsilon(1e-12));
    CHECK(c.whole.angle.max == Approx(expected).epsilon(1e-12));
    CHECK(c.whole.angle.within_fraction == (expected <= 1 ? 1.0 : 0.0));
    // The apex is the farthest point of the tent; the base's centre the farthest of the base.
    CHECK(c.whole.distance.to_reference.max == Approx(h).epsilon(1e-14));
  }
}

TEST_CASE("compare: a chamfered crease against the sharp one") {
  // Reference: the 90-degree crease z = 0 (y >= 0) and y = 0 (z >= 0), its edge the x axis.
  const Mesh crease = extrusion({{1, 0}, {0, 0}, {0, 1}});
  for (const double a : {0.1, 0.3}) {
    // The corner cut by a chamfer from (a, 0) to (0, a): its normal is at 45 degrees to both.
    const Mesh chamfer = extrusion({{1, 0}, {a, 0}, {0, a}, {0, 1}});
    CompareOptions options;
    options.band_width = 0.5;
    const Comparison c = compare(chamfer, crease, options);
    const double chamfer_area = a * std::sqrt(2.0), flat_area = 2 * (1 - a);
    CHECK(c.sharp_edges == 1);
    CHECK(c.whole.angle.faces == 6);
    CHECK(c.whole.angle.area == Approx(chamfer_area + flat_area).epsilon(1e-14));
    CHECK(c.whole.angle.mean ==
          Approx(45 * chamfer_area / (chamfer_area + flat_area)).epsilon(1e-12));
    CHECK(c.whole.angle.max == Approx(45).epsilon(1e-12));
    CHECK(c.whole.angle.within_fraction == Approx(4.0 / 6.0));
    // The crease's corner is a / sqrt(2) from the chamfer: the farthest point either way; the
    // chamfer's farthest point (its middle line, a / 2 away) is not a sample: the farthest
    // samples are a third of the way across it (barycentric (1/3, 1/3, 1/3) and (2/3, 1/6, 1/6)).
    CHECK(c.whole.distance.from_reference.max == Approx(a / std::sqrt(2.0)).epsilon(1e-12));
    CHECK(c.whole.distance.max == Approx(a / std::sqrt(2.0)).epsilon(1e-12));
    CHECK(c.whole.distance.to_reference.max == Approx(a / 3).epsilon(1e-12));
    // The band (centroids within 0.5 of the edge): the chamfer's faces and the flat faces whose
    // centroids are near enough.
    CHECK(c.band.faces >= 2);
    CHECK(c.band.angle.max == Approx(45).epsilon(1e-12));
    CHECK(c.band.angle.mean > c.whole.angle.mean);

    // Only the sharp edges along a polyline: one far away selects none, so the band is empty.
    options.near = {Vec3(0, 5, 5), Vec3(1, 5, 5)};
    const Comparison none = compare(chamfer, crease, options);
    CHECK(none.sharp_edges == 0);
    CHECK(none.band.faces == 0);
    CHECK(none.band.angle.faces == 0);
    CHECK(none.whole.angle.mean == c.whole.angle.mean);
    // One along the edge selects it; past its end it selects nothing.
    options.near = {Vec3(-0.1, 0.01, 0), Vec3(1.1, 0.01, 0)};
    CHECK(compare(chamfer, crease, options).sharp_edges == 1);
    options.near = {Vec3(0.5, 0, 0), Vec3(1, 0, 0)};
    CHECK(compare(chamfer, crease, options).sharp_edges == 0);
  }
}

TEST_CASE("compare: a closed near polyline (a rim) has no ends") {
  // anchor_dense's lug face meets its hole in a 36-gon of radius 0.0975 about the axis
  // (1, 0, 1) / sqrt 2 through (0.23484, 0, 0.28687): 36 sharp edges.
  const Mesh anchor = read_mesh(FISHBONE_DATA_DIR "/anchor_dense.off").mesh;
  const Vec3 centre(0.2348351666666667, 0, 0.2868721111111112);
  const Vec3 across(0, 1, 0), along(-std::sqrt(0.5), 0, std::sqrt(0.5));
  CompareOptions options;
  options.band_width = 0.02;
  for (int k = 0; k <= 72; ++k) {
    const double a = 5.0 * (k % 72) / degrees;
    options.near.push_back(centre + 0.0975 * (std::cos(a) * across + std::sin(a) * along));
  }
  CHECK(compare(anchor, anchor, options).sharp_edges == 36);
  // Open (the last point left out), the loop's edges lie behind its first point (past the plane
  // through it across the first segment) or beyond its last: none counts.
  options.near.pop_back();
  CHECK(compare(anchor, anchor, options).sharp_edges == 0);
  // Half the loop, open: the edges between its ends (18 of 36, less those across an end).
  options.near.resize(37);
  const int half = compare(anchor, anchor, options).sharp_edges;
  CHECK(half >= 16);
  CHECK(half <= 18);
}

TEST_CASE("compare: the aliased fandisk against its clean original, band worse than whole") {
  const Mesh remeshed = read_mesh(FISHBONE_DATA_DIR "/fandisk_remeshed.off").mesh;
  const Mesh clean = read_mesh(FISHBONE_DATA_DIR "/fandisk.off").mesh;
  const Comparison c = compare(remeshed, clean);
  CHECK(c.sharp_edges == 699);
  // Every remeshed vertex lies on the original (data/README.md): the distance is small.
  CHECK(c.whole.distance.relative_max < 0.01);
  CHECK(c.whole.angle.mean > 1);
  CHECK(c.band.angle.mean > 4 * c.whole.angle.mean);
  CHECK(c.band.angle.within_fraction < 0.7);
  CHECK(c.whole.angle.within_fraction > c.band.angle.within_fraction);
  // Deterministic: the same bits again.
  const Comparison again = compare(remeshed, clean);
  CHECK(again.band.angle.mean == c.band.angle.mean);
  CHECK(again.whole.distance.mean == c.whole.distance.mean);
}

TEST_CASE("compare: errors") {
  const Mesh empty;
  const Mesh plane = square(2);
  CHECK_THROWS_AS(compare(plane, empty), GeometryError);
  CHECK_THROWS_AS(compare(empty, plane), GeometryError);
  CompareOptions options;
  options.band_width = -1;
  CHECK_THROWS_AS(compare(plane, plane, options), ArgumentError);
  options = {};
  options.near = {Vec3(0, 0, 0)};
  CHECK_THROWS_AS(compare(plane, plane, options), ArgumentError);
  options = {};
  options.face_subdivision = 0;
  CHECK_THROWS_AS(compare(plane, plane, options), ArgumentError);
  options = smooth_normals(180);
  CHECK_THROWS_AS(compare(plane, plane, options), ArgumentError);
  options = smooth_normals(-1);
  CHECK_THROWS_AS(compare(plane, plane, options), ArgumentError);
  CHECK(reference_normals_named("smooth") == CompareOptions::ReferenceNormals::smooth);
  CHECK(reference_normals_named("faces") == CompareOptions::ReferenceNormals::faces);
  CHECK(!reference_normals_named("vertex"));
}
