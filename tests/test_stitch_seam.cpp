// Mending the seam (geom/stitch/stitch_seam.h) on its own: a flat mesh of unit squares cut along
// a polygon whose sides cross the mesh's edges; with the crossings taken off the seam, the
// mesh outside and a patch on the polygon's corners alone close up exactly (no T-junction, no
// gap, the same area); a target vertex on the seam stays; the triangulator's two modes.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "geom/mesh/validate.h"
#include "geom/stitch/mesh_cut.h"
#include "geom/stitch/stitch_seam.h"
#include "geom/stitch/triangulate.h"
#include "tests/cut_fixtures.h"

using namespace fishbone::geom;
using namespace fishbone::test;

namespace {

// The polygon's loop cut out of flat_grid(10, 10), its steps (corner to corner, with the
// vertices between), and a patch on the corners alone (a fan from corner 0).
struct SeamCase {
  Mesh mesh = flat_grid(10, 10);
  std::vector<std::array<double, 2>> corners;
  RegionCut cut;
  std::vector<seam::SeamStep> steps;
  std::vector<Triangle> patch;
  std::vector<std::pair<int, int>> patch_edges;
};

SeamCase seam_case(std::vector<std::array<double, 2>> corners, bool list_untouched) {
  SeamCase c;
  c.corners = std::move(corners);
  const std::vector<std::vector<CutPoint>> loops{traced_loop(c.mesh, c.corners)};
  RegionCutOptions options;
  options.list_untouched = list_untouched;
  c.cut = cut_region(c.mesh, loops, options);
  const std::vector<CutPoint>& loop = loops[0];
  const std::vector<int>& ids = c.cut.loop_vertices[0];
  // Each side's first point is its corner (traced_loop names the points by their side).
  std::vector<std::size_t> starts;
  for (std::size_t k = 0; k < loop.size(); ++k)
    if (k == 0 || loop[k].piece != loop[k - 1].piece) starts.push_back(k);
  REQUIRE(starts.size() == c.corners.size());
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const std::size_t end = s + 1 < starts.size() ? starts[s + 1] : loop.size();
    seam::SeamStep step;
    step.from = ids[starts[s]];
    step.to = ids[s + 1 < starts.size() ? starts[s + 1] : 0];
    for (std::size_t k = starts[s] + 1; k < end; ++k)
      if (ids[k] != step.from && ids[k] != step.to &&
          (step.crossings.empty() || step.crossings.back() != ids[k]))
        step.crossings.push_back(ids[k]);
    c.steps.push_back(step);
  }
  for (std::size_t k = 1; k + 1 < c.steps.size(); ++k)
    c.patch.push_back({c.steps[0].from, c.steps[k].from, c.steps[k + 1].from});
  for (const Triangle& t : c.patch)
    for (std::size_t e = 0; e < 3; ++e) c.patch_edges.emplace_back(t[e], t[(e + 1) % 3]);
  return c;
}

double signed_area(const std::vector<Vec3>& points, std::size_t first_new, int n,
                   const std::vector<Triangle>& triangles, const Mesh& mesh) {
  const auto at = [&](int v) {
    return v < n ? mesh.point(VertexHandle(v))
                 : points[first_new + static_cast<std::size_t>(v - n)];
  };
  double area = 0;
  for (const Triangle& t : triangles)
    area += 0.5 * OpenMesh::cross(at(t[1]) - at(t[0]), at(t[2]) - at(t[0]))[2];
  return area;
}

}  // namespace

TEST_CASE("remove_crossings: on a flat mesh every crossing leaves the seam, the seam closes") {
  SeamCase c = seam_case({{2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}, {2.45, 7.3}}, true);
  std::size_t crossings = 0;
  for (const auto& step : c.steps) crossings += step.crossings.size();
  REQUIRE(crossings >= 12);  // the sides cross the squares' edges and diagonals
  const double area_before = area_of(c.cut.outside);
  const auto remaining = seam::remove_crossings(c.mesh, c.cut, c.steps, c.patch_edges);
  REQUIRE(remaining.size() == c.steps.size());
  for (const auto& left : remaining) CHECK(left.empty());
  // No triangle uses a crossing, and the pieces cover what they covered.
  for (const Triangle& t : c.cut.outside.triangles)
    for (const auto& step : c.steps)
      for (const int v : step.crossings) CHECK(std::find(t.begin(), t.end(), v) == t.end());
  CHECK(std::abs(area_of(c.cut.outside) - area_before) <= 1e-12);
  // The mesh outside and the patch on the four corners make the square again: one piece, its
  // boundary the square's (no crack along the seam), no edge used twice.
  IndexedTriangles whole = c.cut.outside;
  whole.triangles.insert(whole.triangles.end(), c.patch.begin(), c.patch.end());
  const BuiltMesh built = build_mesh(whole);
  CHECK(built.report.faces_dropped == 0);
  CHECK(built.report.vertex_copies == 0);
  CHECK(built.report.degenerate_faces == 0);
  CHECK(built.report.boundary_loop_edges == std::vector<int>{40});
  CHECK(built.report.components == 1);
  CHECK(std::abs(area_of(whole) - 100) <= 1e-12);
}

TEST_CASE("remove_crossings: the cut's pieces alone (the stitch's form) mend the same way") {
  SeamCase listed = seam_case({{2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}, {2.45, 7.3}}, true);
  SeamCase pieces = seam_case({{2.3, 2.2}, {7.6, 3.15}, {6.9, 7.7}, {2.45, 7.3}}, false);
  CHECK(pieces.cut.first_new_point == 0);
  CHECK(listed.cut.first_new_point == 121);
  const int n = static_cast<int>(listed.mesh.n_vertices());
  const double before =
      signed_area(pieces.cut.outside.points, 0, n, pieces.cut.outside.triangles, pieces.mesh);
  const auto a = seam::remove_crossings(listed.mesh, listed.cut, listed.steps, listed.patch_edges);
  const auto b = seam::remove_crossings(pieces.mesh, pieces.cut, pieces.steps, pieces.patch_edges);
  CHECK(a == b);
  const double after =
      signed_area(pieces.cut.outside.points, 0, n, pieces.cut.outside.triangles, pieces.mesh);
  CHECK(std::abs(after - before) <= 1e-12);
  // The pieces' list is the listed cut's without the untouched faces, in the same order.
  std::vector<Triangle> untouched;
  for (const FaceHandle f : listed.mesh.faces())
    if (!std::binary_search(listed.cut.replaced_faces.begin(), listed.cut.replaced_faces.end(),
                            f)) {
      const auto corners = face_corners(listed.mesh, f);
      untouched.push_back({corners[0].idx(), corners[1].idx(), corners[2].idx()});
    }
  std::sort(untouched.begin(), untouched.end());
  std::vector<Triangle> rest;
  for (const Triangle& t : listed.cut.outside.triangles)
    if (!std::binary_search(untouched.begin(), untouched.end(), t)) rest.push_back(t);
  CHECK(rest == pieces.cut.outside.triangles);
}

TEST_CASE("remove_crossings: a target vertex on the seam stays on it") {
  // The first side runs from (2.4, 2.2) to (6.4, 4.2) through the grid vertices (4, 3) and
  // (6, 4): the cut puts the path's points there onto the vertices, which are the mesh's own
  // and stay; the crossings between them leave.
  SeamCase c = seam_case({{2.4, 2.2}, {6.4, 4.2}, {5.3, 7.6}, {2.2, 6.7}}, true);
  const std::vector<int> vertices{3 * 11 + 4, 4 * 11 + 6};
  REQUIRE(c.steps[0].crossings.size() > 2);
  const auto remaining = seam::remove_crossings(c.mesh, c.cut, c.steps, c.patch_edges);
  CHECK(remaining[0] == vertices);
  for (std::size_t k = 1; k < remaining.size(); ++k) CHECK(remaining[k].empty());
  // The patch must be fanned at them: with the patch's triangle on side 0 split there, the
  // square closes again.
  IndexedTriangles whole = c.cut.outside;
  for (const Triangle& t : c.patch) {
    if (t[0] == c.steps[0].from && t[1] == c.steps[0].to) {
      whole.triangles.push_back({t[0], vertices[0], t[2]});
      whole.triangles.push_back({vertices[0], vertices[1], t[2]});
      whole.triangles.push_back({vertices[1], t[1], t[2]});
    } else {
      whole.triangles.push_back(t);
    }
  }
  const BuiltMesh built = build_mesh(whole);
  CHECK(built.report.faces_dropped == 0);
  CHECK(built.report.vertex_copies == 0);
  CHECK(built.report.boundary_loop_edges == std::vector<int>{40});
  CHECK(std::abs(area_of(whole) - 100) <= 1e-12);
}

TEST_CASE("ear_clip: best-shaped ears first, degenerate polygons as the options say") {
  const auto flat = [](std::vector<std::array<double, 2>> xy) {
    std::vector<PolygonPoint> points;
    for (const auto& p : xy) points.push_back(PolygonPoint{p[0], p[1], Vec3(p[0], p[1], 0)});
    return points;
  };
  // A square: every corner is as good an ear, the first one is taken.
  const auto square = flat({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  CHECK(*ear_clip({0, 1, 2, 3}, square) == std::vector<Triangle>{{3, 0, 1}, {1, 2, 3}});
  // A rectangle 2 x 1 with a point on its long side: that corner is no ear (it does not turn),
  // and the best-shaped ears are clipped first; no triangle is flat.
  const auto rectangle = flat({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}});
  const auto pieces = *ear_clip({0, 1, 2, 3, 4}, rectangle);
  CHECK(pieces == std::vector<Triangle>{{4, 0, 1}, {1, 2, 3}, {1, 3, 4}});
  for (const Triangle& t : pieces)
    CHECK(orient(rectangle[t[0]], rectangle[t[1]], rectangle[t[2]]) > 0);
  // An L: the reflex corner is never clipped, the area is kept.
  const auto ell = flat({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  double area = 0;
  const auto ell_pieces = *ear_clip({0, 1, 2, 3, 4, 5}, ell);
  for (const Triangle& t : ell_pieces) {
    CHECK(t[1] != 3);
    area += 0.5 * orient(ell[t[0]], ell[t[1]], ell[t[2]]);
  }
  CHECK(area == 3);
  // Collinear points: the cut clips anyway (its topology never fails), the seam gives up.
  const auto line = flat({{0, 0}, {1, 0}, {2, 0}, {3, 0}});
  CHECK(ear_clip({0, 1, 2, 3}, line)->size() == 2);
  EarClipOptions seam;
  seam.no_ear = NoEar::give_up;
  CHECK_FALSE(ear_clip({0, 1, 2, 3}, line, seam));
  CHECK_FALSE(ear_clip({0, 1, 2}, line, seam));  // the last triangle must turn left too
  // Diagonals that may not be made: the seam gives up, the cut still clips.
  seam.may_join = [](int, int) { return false; };
  CHECK_FALSE(ear_clip({0, 1, 2, 3}, square, seam));
  EarClipOptions cut;
  cut.may_join = seam.may_join;
  CHECK(ear_clip({0, 1, 2, 3}, square, cut)->size() == 2);
  seam.may_join = [](int a, int c) { return !(a == 3 && c == 1) && !(a == 1 && c == 3); };
  CHECK(*ear_clip({0, 1, 2, 3}, square, seam) == std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}});
  CHECK(shape_quality(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, std::sqrt(3.0) / 2, 0)) ==
        Approx(1).epsilon(1e-15));
  CHECK(shape_quality(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)) == 0);
}
