// sharp() with curved sides (geom/profile/profile.h, with_sides; docs/profiles.md): each side is
// extended from its trajectory along the circle of the rib's curvature there instead of its
// tangent line. In 2D the corner is exactly where the two circles meet; on a mesh where a plane
// meets a cylinder along a straight line the rebuilt corner lies on that line and the rebuilt
// curved side on the cylinder to O(h^2) (the faces' chords), where straight tangents put them
// 0.02 off; with zero curvature
// (a planar rib) the result is plain sharp()'s, bit for bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/mesh.h"
#include "geom/method/backbone.h"
#include "geom/method/grid.h"
#include "geom/method/ribs.h"
#include "geom/method/trajectory.h"
#include "geom/profile/profile.h"
#include "geom/profile/reshape.h"
#include "geom/shapes/shapes.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;

namespace {

constexpr double pi = std::numbers::pi;

Profile curved_sharp() {
  return with_sides(sharp(), SideShape::curved, SideShape::curved);
}

double cross_2d(const Vec2& a, const Vec2& b) {
  return a[0] * b[1] - a[1] * b[0];
}

Vec2 on_circle(const Vec2& centre, double radius, double angle) {
  return centre + radius * Vec2(std::cos(angle), std::sin(angle));
}

// The plane x = 0 (y < 0) meeting the cylinder of radius r through the z axis, centre
// (0, -r): a convex 90 degree corner along the z axis. Cross-section: up the plane to the origin,
// then round the circle x^2 + (y + r)^2 = r^2 from its top, leaving the origin along +x. Quads of
// side about h, split into triangles; the corner line is a row of mesh edges.
Mesh plane_meets_cylinder(double r, double h, double reach, double length) {
  std::vector<Vec2> section;
  const int plane_steps = static_cast<int>(std::ceil(reach / h));
  for (int k = plane_steps; k >= 1; --k) section.emplace_back(0.0, -k * h);
  section.emplace_back(0.0, 0.0);
  const int arc_steps = static_cast<int>(std::ceil(reach / h));
  for (int k = 1; k <= arc_steps; ++k) {
    const double angle = pi / 2 - k * h / r;
    section.push_back(on_circle(Vec2(0, -r), r, angle));
  }
  const int rows = static_cast<int>(std::ceil(length / h));
  Mesh mesh;
  std::vector<std::vector<VertexHandle>> v(rows + 1);
  for (int j = 0; j <= rows; ++j)
    for (const Vec2& p : section)
      v[j].push_back(mesh.add_vertex(Vec3(p[0], p[1], -0.5 * length + length * j / rows)));
  for (int j = 0; j < rows; ++j)
    for (std::size_t i = 0; i + 1 < section.size(); ++i) {
      mesh.add_face(v[j][i], v[j][i + 1], v[j + 1][i + 1]);
      mesh.add_face(v[j][i], v[j + 1][i + 1], v[j + 1][i]);
    }
  return mesh;
}

struct Run {
  ReshapeResult result;
  double corner_off = 0;  // largest distance of a corner sample from the z axis
  double side_off = 0;    // largest distance of a profile sample from the plane or the cylinder
};

Run sharpen(const Mesh& mesh, double r, const Profile& profile, GridSurface surface) {
  // The backbone on the corner line: the ribs' u = 0 is the corner.
  const Ribs ribs = fishbone::test::cut_along(mesh, {{0, 0, -0.4}, {0, 0, 0}, {0, 0, 0.4}}, 9, 0.6);
  const auto shifted = [&](double d) { return std::vector<double>(ribs.ribs.size(), d); };
  GridOptions options{17};
  options.surface = surface;
  const Grid grid = make_grid(mesh, ribs, shifted(-0.4), shifted(0.4), options);
  Run run;
  run.result = reshape(mesh, ribs, grid, shifted(-0.2), shifted(0.2), profile);
  const Grid& g = run.result.grid;
  const std::size_t corner = run.result.element_columns[1];
  for (std::size_t i = 0; i < g.rib_count; ++i) {
    const Vec3 x = g.at(i, corner).position;
    run.corner_off = std::max(run.corner_off, std::hypot(x[0], x[1]));
    for (std::size_t j = run.result.first_column; j <= run.result.last_column; ++j) {
      const Vec3 p = g.at(i, j).position;
      const double off = p[0] <= 1e-9 ? std::abs(p[0]) : std::abs(std::hypot(p[0], p[1] + r) - r);
      run.side_off = std::max(run.side_off, off);
    }
  }
  return run;
}

}  // namespace

TEST_CASE("curved sides: in 2D the corner is where the two sides' circles meet") {
  // Two circles of radius 1 and 2 through P1 and P2, meeting at X: the problem is set up from
  // points and tangents on them, the solution must give X.
  for (const double turn_degrees : {40.0, 90.0, 135.0}) {
    const double turn = turn_degrees * pi / 180;
    const Vec2 x(0, 0);
    // First side: the circle of radius 1 through X arriving there along (1, 0), turning left.
    const Vec2 c1(0, 1);
    const double back = 0.3;  // arc length from P1 to X
    const Vec2 p1 = on_circle(c1, 1, -pi / 2 - back);
    const Vec2 d1(std::cos(-back), std::sin(-back));
    // Second side: leaves X along (cos turn, sin turn), radius 2 turning right.
    const Vec2 leave(std::cos(turn), std::sin(turn));
    const Vec2 c2 = x + 2.0 * Vec2(leave[1], -leave[0]);
    const double ahead = 0.4;
    const double start2 = std::atan2(x[1] - c2[1], x[0] - c2[0]);
    const Vec2 p2 = on_circle(c2, 2, start2 - ahead / 2);
    const Vec2 d2 = Vec2(std::cos(turn - ahead / 2), std::sin(turn - ahead / 2));
    HermiteProblem problem{p1, d1, p2, d2, 1.0, -0.5};
    const ProfileSolution solution = solve_profile(curved_sharp(), problem);
    REQUIRE(solution.elements.size() == 3);
    CHECK((solution.elements[1].start - x).norm() < 1e-12);
    CHECK(solution.elements[0].kind == ElementKind::arc);
    CHECK(solution.elements[0].radius == Approx(1).epsilon(1e-12));
    CHECK(solution.elements[0].length == Approx(back).epsilon(1e-10));
    CHECK(solution.elements[2].radius == Approx(2).epsilon(1e-12));
    CHECK(solution.elements[2].length == Approx(ahead).epsilon(1e-10));
    CHECK((element_point(solution.elements[2], 1) - p2).norm() < 1e-12);
    CHECK((element_direction(solution.elements[2], 1) - d2).norm() < 1e-12);
    // One side curved, the other straight: the corner is where the circle meets the line.
    HermiteProblem one = problem;
    one.end_curvature = 0;
    const ProfileSolution mixed =
        solve_profile(with_sides(sharp(), SideShape::curved, SideShape::straight), problem);
    const ProfileSolution same = solve_profile(curved_sharp(), one);
    CHECK((mixed.elements[1].start - same.elements[1].start).norm() == 0);
    CHECK(mixed.elements[2].kind == ElementKind::line);
    const Vec2 corner = mixed.elements[1].start;
    CHECK(std::abs((corner - c1).norm() - 1) < 1e-12);
    CHECK(std::abs(cross_2d(corner - p2, d2)) < 1e-12);
    CHECK((element_point(mixed.elements[2], 1) - p2).norm() < 1e-12);
  }
}

TEST_CASE("curved sides: zero curvature gives plain sharp() bit for bit") {
  HermiteProblem problem{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  const ProfileSolution plain = solve_profile(sharp(), problem);
  const ProfileSolution curved = solve_profile(curved_sharp(), problem);
  REQUIRE(curved.elements.size() == plain.elements.size());
  for (std::size_t k = 0; k < plain.elements.size(); ++k) {
    CHECK(curved.elements[k].kind == plain.elements[k].kind);
    CHECK(curved.elements[k].start == plain.elements[k].start);
    CHECK(curved.elements[k].length == plain.elements[k].length);
    CHECK(curved.elements[k].turn == plain.elements[k].turn);
  }
  // On a mesh: the crease of planes (every rib's sides straight, fitted curvature 0 up to
  // rounding): the same samples as sharp() to rounding.
  const Shape shape = crease(CreaseParams{100, 2, false}, ShapeOptions{8000});
  const Ribs ribs =
      fishbone::test::cut_along(shape.mesh, {{-0.8, 0, 0}, {0, 0, 0}, {0.8, 0, 0}}, 12, 0.8);
  const Trajectory crest = crest_trajectory(ribs, {});
  const auto shifted = [&](double d) {
    std::vector<double> u = crest.u;
    for (double& x : u) x += d;
    return u;
  };
  const Grid grid = make_grid(shape.mesh, ribs, shifted(-0.6), shifted(0.6), GridOptions{17});
  const ReshapeResult a = reshape(shape.mesh, ribs, grid, shifted(-0.3), shifted(0.3), sharp());
  const ReshapeResult b =
      reshape(shape.mesh, ribs, grid, shifted(-0.3), shifted(0.3), curved_sharp());
  double largest = 0;
  for (std::size_t k = 0; k < a.grid.samples.size(); ++k)
    largest = std::max(largest, (a.grid.samples[k].position - b.grid.samples[k].position).norm());
  CHECK(largest < 1e-12);
}

TEST_CASE("curved sides: a plane meeting a cylinder is rebuilt on the line and the cylinder") {
  const double r = 1;
  for (const double h : {0.02, 0.01}) {
    const Mesh mesh = plane_meets_cylinder(r, h, 0.7, 1.2);
    const Run straight = sharpen(mesh, r, sharp(), GridSurface::faces);
    const Run curved = sharpen(mesh, r, curved_sharp(), GridSurface::faces);
    INFO("h = " << h << ": straight corner " << straight.corner_off << ", side "
                << straight.side_off << "; curved corner " << curved.corner_off << ", side "
                << curved.side_off);
    // Straight tangents from 0.2 out on a circle of radius 1 meet about 0.02 off the line.
    CHECK(straight.corner_off > 0.005);
    CHECK(curved.corner_off < 0.02 * straight.corner_off);
    CHECK(curved.side_off < 0.02 * straight.side_off);
    // A curved side's tangent and curvature come from a circle fitted to the outer part, the
    // faces' chords of the cylinder: what is left falls as h^2 (measured 6.7e-7 and 1.7e-7 off
    // the line, 3.9e-7 and 9.7e-8 off the cylinder or plane).
    CHECK(curved.corner_off < 0.005 * h * h);
    CHECK(curved.side_off < 0.005 * h * h);
    const Run smooth = sharpen(mesh, r, curved_sharp(), GridSurface::smooth);
    INFO("smooth: corner " << smooth.corner_off << ", side " << smooth.side_off);
    CHECK(smooth.corner_off < 0.005 * h * h);
    CHECK(smooth.side_off < 0.005 * h * h);
  }
}

TEST_CASE("curved sides: only sharp()'s structure, sides that miss each other are an error") {
  CHECK_THROWS_AS(with_sides(fillet(0.1), SideShape::curved, SideShape::straight), ArgumentError);
  CHECK_NOTHROW(with_sides(fillet(0.1), SideShape::straight, SideShape::straight));
  // Both sides curving away from each other so strongly that their circles do not meet.
  HermiteProblem problem{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), -20, 20};
  CHECK_THROWS_AS(solve_profile(curved_sharp(), problem), GeometryError);
}
