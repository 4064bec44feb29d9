#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "geom/mesh/errors.h"
#include "geom/profile/profile.h"

using namespace fishbone::geom;

namespace {

constexpr double pi = 3.14159265358979323846;

double radians(double degrees) {
  return degrees * pi / 180.0;
}
Vec2 unit_at(double degrees) {
  return Vec2(std::cos(radians(degrees)), std::sin(radians(degrees)));
}
double cross2(const Vec2& a, const Vec2& b) {
  return a[0] * b[1] - a[1] * b[0];
}
double dot(const Vec2& a, const Vec2& b) {
  return a[0] * b[0] + a[1] * b[1];
}

// Own uniform distribution on mt19937_64 (the standard ones differ between libraries).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double low, double high) {
    double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return low + (high - low) * unit;
  }

 private:
  std::mt19937_64 engine_;
};

// A corner at X turning by `turn_degrees` (sign = sense), the trajectories `before` ahead of X on
// the first tangent and `after` behind it on the second; the first tangent at `heading_degrees`.
HermiteProblem corner(const Vec2& x, double heading_degrees, double turn_degrees, double before,
                      double after) {
  Vec2 d1 = unit_at(heading_degrees);
  Vec2 d2 = unit_at(heading_degrees + turn_degrees);
  return HermiteProblem{x - before * d1, d1, x + after * d2, d2};
}

HermiteProblem random_corner(Random& random, double sense) {
  Vec2 x(random.uniform(-3, 3), random.uniform(-3, 3));
  return corner(x, random.uniform(0, 360), sense * random.uniform(15, 165), random.uniform(0.5, 2),
                random.uniform(0.5, 2));
}

// The largest gap between consecutive elements (positions) and their tangents, including the
// profile's own ends against the Hermite conditions.
struct Continuity {
  double position = 0;
  double direction = 0;
};
Continuity continuity(const ProfileSolution& solution) {
  Continuity gap;
  const HermiteProblem& p = solution.problem;
  auto note = [&](const Vec2& a, const Vec2& b, const Vec2& da, const Vec2& db) {
    gap.position = std::max(gap.position, (a - b).norm());
    gap.direction = std::max(gap.direction, (da - db).norm());
  };
  const auto& e = solution.elements;
  note(e.front().start, p.start, e.front().direction, p.start_direction);
  for (std::size_t i = 0; i + 1 < e.size(); ++i) {
    note(element_point(e[i], 1), e[i + 1].start, element_direction(e[i], 1), e[i + 1].direction);
  }
  note(element_point(e.back(), 1), p.end, element_direction(e.back(), 1), p.end_direction);
  return gap;
}

// Element-wise distance between two solutions of the same structure.
double solution_distance(const ProfileSolution& a, const ProfileSolution& b) {
  REQUIRE(a.elements.size() == b.elements.size());
  double d = 0;
  for (std::size_t i = 0; i < a.elements.size(); ++i) {
    const SolvedElement& x = a.elements[i];
    const SolvedElement& y = b.elements[i];
    CHECK(x.kind == y.kind);
    d = std::max({d, (x.start - y.start).norm(), (x.direction - y.direction).norm(),
                  std::abs(x.length - y.length), std::abs(x.radius - y.radius),
                  std::abs(x.turn - y.turn)});
    for (double f : {0.25, 0.5, 0.75, 1.0}) {
      d = std::max(d, (element_point(x, f) - element_point(y, f)).norm());
    }
  }
  return d;
}

std::vector<ProfileSolution> one(const ProfileSolution& solution) {
  return {solution};
}

}  // namespace

// ---------------------------------------------------------------------------------------------

TEST_CASE("profile: fillet of a 90-degree corner has exact tangent points and arc") {
  // Lines y = 0 and x = 2 meet at X = (2, 0); radius 1 touches them at (1, 0) and (2, 1).
  HermiteProblem problem{Vec2(0, 0), Vec2(1, 0), Vec2(2, 2), Vec2(0, 1)};
  ProfileSolution solution = solve_profile(fillet(1.0), problem);
  REQUIRE(solution.elements.size() == 3);
  CHECK(solution.method == SolveMethod::closed_form);
  const SolvedElement& arc = solution.elements[1];
  CHECK(solution.elements[0].length == 1.0);
  CHECK(arc.start == Vec2(1, 0));
  CHECK(arc.centre == Vec2(1, 1));
  CHECK(arc.radius == 1.0);
  CHECK(arc.turn == Approx(pi / 2).epsilon(1e-15));
  CHECK(solution.elements[2].start == Vec2(2, 1));
  CHECK(solution.elements[2].length == 1.0);
  CHECK(max_fillet_radius(problem) == Approx(2.0).epsilon(1e-15));

  SampleAllocation allocation = allocate_samples(one(solution), 31);
  std::vector<Vec2> samples = sample_profile(solution, allocation);
  REQUIRE(samples.size() == 31);
  std::vector<int> columns = element_columns(allocation);
  double worst_arc = 0;
  for (int j = 0; j < 31; ++j) {
    const Vec2& s = samples[static_cast<std::size_t>(j)];
    if (j <= columns[1]) {
      CHECK(s[1] == 0.0);  // exactly on the first tangent line
      CHECK(s[0] <= 1.0);
    } else if (j < columns[2]) {
      worst_arc = std::max(worst_arc, std::abs((s - Vec2(1, 1)).norm() - 1.0));
    } else {
      CHECK(s[0] == 2.0);  // exactly on the second tangent line
      CHECK(s[1] >= 1.0);
    }
  }
  CHECK(worst_arc <= 1e-12);
  CHECK(samples[static_cast<std::size_t>(columns[1])] == Vec2(1, 0));
  CHECK(samples[static_cast<std::size_t>(columns[2])] == Vec2(2, 1));
  CHECK(samples.front() == problem.start);
  CHECK(samples.back() == problem.end);
}

TEST_CASE("profile: r = 0 and sharp() put a sample exactly on the corner X") {
  HermiteProblem square{Vec2(0, 0), Vec2(1, 0), Vec2(2, 2), Vec2(0, 1)};
  for (const Profile& profile : {fillet(0.0), sharp()}) {
    ProfileSolution solution = solve_profile(profile, square);
    std::vector<Vec2> samples = sample_profile(solution, allocate_samples(one(solution), 9));
    REQUIRE(samples.size() == 9);
    CHECK(samples[4] == Vec2(2, 0));
    CHECK(solution.elements[1].length == 0.0);
  }
  // A 60-degree corner at X = (1.3, 0): the first tangent is the x axis, so X's y is exactly 0.
  Vec2 d2 = unit_at(60);
  HermiteProblem problem{Vec2(0, 0), Vec2(1, 0), Vec2(1.3, 0) + 1.7 * d2, d2};
  ProfileSolution solution = solve_profile(sharp(), problem);
  SampleAllocation allocation = allocate_samples(one(solution), 16);
  std::vector<Vec2> samples = sample_profile(solution, allocation);
  REQUIRE(allocation.intervals[1] == 0);
  const Vec2& on_corner = samples[static_cast<std::size_t>(allocation.intervals[0])];
  CHECK(on_corner == solution.elements[1].start);
  CHECK(on_corner == solution.elements[2].start);
  CHECK(on_corner[1] == 0.0);
  CHECK(std::abs(on_corner[0] - 1.3) <= 1e-15);
}

TEST_CASE("profile: convex and concave fillets put the arc centre on the inner side") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Random random(seed);
    double sense = seed % 2 == 0 ? 1.0 : -1.0;
    HermiteProblem problem = random_corner(random, sense);
    double r = 0.8 * max_fillet_radius(problem) * random.uniform(0.1, 1.0);
    ProfileSolution solution = solve_profile(fillet(r), problem);
    const SolvedElement& arc = solution.elements[1];
    const Vec2& d1 = problem.start_direction;
    const Vec2& d2 = problem.end_direction;
    Vec2 t2 = solution.elements[2].start;
    // At distance r from both tangent lines, on the side the profile turns to.
    CHECK(std::abs(cross2(d1, arc.centre - arc.start) - sense * r) <= 1e-12);
    CHECK(std::abs(cross2(d2, arc.centre - t2) - sense * r) <= 1e-12);
    CHECK(arc.turn * sense > 0);
    Continuity gap = continuity(solution);
    CHECK(gap.position <= 1e-12);
    CHECK(gap.direction <= 1e-12);
  }
  // Mirror images: the concave solution is the convex one reflected.
  Random random(99);
  HermiteProblem convex = random_corner(random, 1);
  auto mirror = [](const Vec2& v) { return Vec2(v[0], -v[1]); };
  HermiteProblem concave{mirror(convex.start), mirror(convex.start_direction), mirror(convex.end),
                         mirror(convex.end_direction)};
  ProfileSolution a = solve_profile(fillet(0.3), convex);
  ProfileSolution b = solve_profile(fillet(0.3), concave);
  SampleAllocation allocation = allocate_samples(std::vector<ProfileSolution>{a, b}, 25);
  std::vector<Vec2> sa = sample_profile(a, allocation);
  std::vector<Vec2> sb = sample_profile(b, allocation);
  double worst = 0;
  for (std::size_t j = 0; j < sa.size(); ++j)
    worst = std::max(worst, (mirror(sa[j]) - sb[j]).norm());
  CHECK(worst <= 1e-14);
}

TEST_CASE("profile: a flat (collinear) rib gives a straight segment") {
  Vec2 d = unit_at(30);
  HermiteProblem problem{Vec2(0.5, -1), d, Vec2(0.5, -1) + 3.0 * d, d};
  CHECK(max_fillet_radius(problem) == std::numeric_limits<double>::infinity());
  for (const Profile& profile : {fillet(0.5), sharp(), chamfer(0.4), three_arc(0.2, 0.3, 0)}) {
    ProfileSolution solution = solve_profile(profile, problem);
    CHECK(profile_length(solution) == Approx(3.0).epsilon(1e-14));
    CHECK(continuity(solution).direction == 0.0);
    std::vector<Vec2> samples = sample_profile(solution, allocate_samples(one(solution), 13));
    REQUIRE(samples.size() == 13);
    for (std::size_t j = 0; j < samples.size(); ++j) {
      CHECK(std::abs(cross2(d, samples[j] - problem.start)) <= 1e-15);
      if (j > 0) CHECK(dot(d, samples[j] - samples[j - 1]) > 0);
    }
    // The zero-length middle elements sit at the middle of the segment; with no cut to keep,
    // the samples are evenly spaced.
    if (solution.elements.size() == 3 || solution.elements[2].length == 0) {
      for (std::size_t j = 0; j < samples.size(); ++j) {
        CHECK((samples[j] - problem.start).norm() ==
              Approx(0.25 * static_cast<double>(j)).margin(1e-14));
      }
    }
  }
}

TEST_CASE("profile: parallel tangents off one line and opposite tangents are errors") {
  HermiteProblem offset{Vec2(0, 0), Vec2(1, 0), Vec2(3, 0.5), Vec2(1, 0)};
  CHECK_THROWS_AS(solve_profile(fillet(0.2), offset), GeometryError);
  CHECK_THROWS_WITH(solve_profile(fillet(0.2), offset), Catch::Contains("parallel") &&
                                                            Catch::Contains("0.5 off") &&
                                                            Catch::Contains("no fillet solves"));
  CHECK_THROWS_WITH(max_fillet_radius(offset), Catch::Contains("parallel"));
  HermiteProblem u_turn{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0)};
  CHECK_THROWS_WITH(solve_profile(fillet(0.2), u_turn), Catch::Contains("opposite directions"));
}

TEST_CASE("profile: tangents that do not meet ahead of the trajectories are an error") {
  // The lines y = 0 and x = -1 meet at (-1, 0), behind P1.
  HermiteProblem behind{Vec2(0, 0), Vec2(1, 0), Vec2(-1, 2), Vec2(0, 1)};
  CHECK_THROWS_AS(solve_profile(sharp(), behind), GeometryError);
  CHECK_THROWS_WITH(solve_profile(fillet(0.1), behind),
                    Catch::Contains("do not meet ahead of them") && Catch::Contains("-1 along"));
  CHECK_THROWS_WITH(solve_profile(three_arc(0.1, 0.1, 10), behind),
                    Catch::Contains("do not meet ahead"));
}

TEST_CASE("profile: the largest fillet radius fits and 1% more does not") {
  std::vector<HermiteProblem> ribs;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    Random random(seed * 7);
    ribs.push_back(random_corner(random, seed % 3 == 0 ? -1.0 : 1.0));
  }
  double every = std::numeric_limits<double>::infinity();
  for (const HermiteProblem& rib : ribs) {
    double largest = max_fillet_radius(rib);
    every = std::min(every, largest);
    ProfileSolution at_max = solve_profile(fillet(largest), rib);
    double shorter = std::min(at_max.elements[0].length, at_max.elements[2].length);
    CHECK(shorter == 0.0);
    CHECK(continuity(at_max).position <= 1e-12);
    CHECK_THROWS_WITH(
        solve_profile(fillet(1.01 * largest), rib),
        Catch::Contains("largest radius that fits is " + fmt::format("{:.6g}", largest)));
    // The general solver agrees on the limit.
    CHECK_NOTHROW(solve_profile_newton(fillet(largest), rib));
    CHECK_THROWS_WITH(solve_profile_newton(fillet(1.01 * largest), rib),
                      Catch::Contains("would need length"));
  }
  for (const HermiteProblem& rib : ribs) CHECK_NOTHROW(solve_profile(fillet(every), rib));
  // The same limit through a profile value, whatever built it.
  Profile spelled = make_profile({line_element(), arc_element(0.1), line_element()});
  std::optional<ProfileLimit> limit = profile_limit(spelled, ribs[0]);
  REQUIRE(limit.has_value());
  CHECK(limit->parameter == "radius");
  CHECK(limit->largest == max_fillet_radius(ribs[0]));
  CHECK(profile_limit(chamfer(0.1), ribs[0])->largest == max_chamfer_width(ribs[0]));
  CHECK(profile_limit(three_arc(0.1, 0.1, 20), ribs[0])->parameter == "r1");
  Parameter side = Parameter::free("side");
  Profile uneven =
      make_profile({line_element(), arc_element(Parameter::fixed(0.1), side), line_element(0.1),
                    arc_element(Parameter::fixed(0.2), side), line_element()});
  CHECK_FALSE(profile_limit(uneven, ribs[0]).has_value());
}

TEST_CASE("profile: three_arc is C1 at every joint with the requested radii and opening angle") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Random random(seed + 100);
    double sense = seed % 2 == 0 ? 1.0 : -1.0;
    HermiteProblem problem = random_corner(random, sense);
    double turn = std::abs(corner_turn(problem));
    double angle = random.uniform(0.05, 0.95) * turn * 180 / pi;
    double r2 = 0.5 * max_three_arc_r2(problem, 0, angle) * random.uniform(0.1, 1.0);
    double r1 = 0.9 * max_three_arc_r1(problem, r2, angle) * random.uniform(0.2, 1.0);
    ProfileSolution solution = solve_profile(three_arc(r1, r2, angle), problem);
    CHECK(solution.method == SolveMethod::closed_form);
    REQUIRE(solution.elements.size() == 5);
    const auto& e = solution.elements;
    CHECK(e[1].radius == r1);
    CHECK(e[2].radius == r2);
    CHECK(e[3].radius == r1);
    CHECK(std::abs(std::abs(e[2].turn) - radians(angle)) <= 1e-15);
    CHECK(std::abs(e[1].turn - e[3].turn) == 0.0);
    CHECK(std::abs(e[1].turn + e[2].turn + e[3].turn - corner_turn(problem)) <= 1e-14);
    CHECK(e[2].turn * sense > 0);
    Continuity gap = continuity(solution);
    CHECK(gap.position <= 1e-12);
    CHECK(gap.direction <= 1e-12);
    // Symmetric about the bisector: both tangent points at the same distance from X.
    double first = e[0].length;
    double second = e[4].length;
    double before = (e[1].start - problem.start).norm();
    CHECK(std::abs(first - before) <= 1e-12);
    // Distances from X along each tangent: |X - P1| - first == |X - P2| - second.
    double s = cross2(problem.end - problem.start, problem.end_direction) /
               cross2(problem.start_direction, problem.end_direction);
    double t = cross2(problem.start_direction, problem.end - problem.start) /
               cross2(problem.start_direction, problem.end_direction);
    CHECK(std::abs((s - first) - (t - second)) <= 1e-12);
    // Samples on every arc at its radius from its centre.
    std::vector<Vec2> samples = sample_profile(solution, allocate_samples(one(solution), 41));
    std::vector<int> columns = element_columns(allocate_samples(one(solution), 41));
    for (int k = 1; k <= 3; ++k) {
      const SolvedElement& arc = e[static_cast<std::size_t>(k)];
      for (int j = columns[static_cast<std::size_t>(k)];
           j <= columns[static_cast<std::size_t>(k) + 1]; ++j) {
        CHECK(std::abs((samples[static_cast<std::size_t>(j)] - arc.centre).norm() - arc.radius) <=
              1e-12);
      }
    }
  }
}

TEST_CASE("profile: three_arc degenerates to one arc of r2 at angle = turn and a fillet at 0") {
  HermiteProblem problem = corner(Vec2(0.3, 0.2), 20, 90, 1.5, 1.2);
  ProfileSolution single = solve_profile(three_arc(0.4, 0.6, 90), problem);
  ProfileSolution fillet_r2 = solve_profile(fillet(0.6), problem);
  CHECK(single.elements[1].length == 0.0);
  CHECK(single.elements[3].length == 0.0);
  CHECK((single.elements[2].start - fillet_r2.elements[1].start).norm() <= 1e-14);
  CHECK((single.elements[2].centre - fillet_r2.elements[1].centre).norm() <= 1e-14);
  CHECK((single.elements[4].start - fillet_r2.elements[2].start).norm() <= 1e-14);
  CHECK(std::abs(single.elements[2].turn - fillet_r2.elements[1].turn) <= 1e-15);

  ProfileSolution zero = solve_profile(three_arc(0.4, 0.6, 0), problem);
  ProfileSolution fillet_r1 = solve_profile(fillet(0.4), problem);
  CHECK(zero.elements[2].length == 0.0);
  CHECK((zero.elements[1].start - fillet_r1.elements[1].start).norm() <= 1e-14);
  CHECK((zero.elements[1].centre - fillet_r1.elements[1].centre).norm() <= 1e-14);
  CHECK((zero.elements[3].centre - fillet_r1.elements[1].centre).norm() <= 1e-14);
  CHECK((zero.elements[4].start - fillet_r1.elements[2].start).norm() <= 1e-14);
}

TEST_CASE("profile: three_arc errors name the largest radius or the angle limit") {
  HermiteProblem problem = corner(Vec2(0, 0), 0, 90, 1.0, 1.0);
  CHECK_THROWS_WITH(solve_profile(three_arc(0.1, 0.1, 100), problem),
                    Catch::Contains("exceeds the turning angle of the corner, 90 degrees"));
  double r1 = max_three_arc_r1(problem, 0.5, 30);
  double r2 = max_three_arc_r2(problem, 0.5, 30);
  CHECK_NOTHROW(solve_profile(three_arc(r1, 0.5, 30), problem));
  CHECK_NOTHROW(solve_profile(three_arc(0.5, r2, 30), problem));
  CHECK_THROWS_WITH(
      solve_profile(three_arc(1.01 * r1, 0.5, 30), problem),
      Catch::Contains("the largest r1 that fits with this r2 is " + fmt::format("{:.6g}", r1)));
  CHECK_THROWS_WITH(
      solve_profile(three_arc(0.5, 1.01 * r2, 30), problem),
      Catch::Contains("the largest r2 that fits with this r1 is " + fmt::format("{:.6g}", r2)));
  CHECK_THROWS_AS(max_three_arc_r1(problem, 100, 30), GeometryError);
  CHECK_THROWS_AS(three_arc(-1, 0.5, 30), ArgumentError);
  CHECK_THROWS_AS(three_arc(1, 0.5, 180), ArgumentError);
}

TEST_CASE("profile: chamfer cuts the corner with the requested width, symmetric about X") {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Random random(seed + 300);
    HermiteProblem problem = random_corner(random, seed % 2 == 0 ? 1.0 : -1.0);
    double w = 0.9 * max_chamfer_width(problem) * random.uniform(0.1, 1.0);
    ProfileSolution solution = solve_profile(chamfer(w), problem);
    const auto& e = solution.elements;
    REQUIRE(e.size() == 5);
    CHECK(std::abs(e[2].length - w) <= 1e-14);
    CHECK(std::abs((e[3].start - e[2].start).norm() - w) <= 1e-14);
    CHECK(e[1].length == 0.0);
    CHECK(e[3].length == 0.0);
    CHECK(std::abs(e[1].turn - 0.5 * corner_turn(problem)) <= 1e-15);
    double s = cross2(problem.end - problem.start, problem.end_direction) /
               cross2(problem.start_direction, problem.end_direction);
    double t = cross2(problem.start_direction, problem.end - problem.start) /
               cross2(problem.start_direction, problem.end_direction);
    CHECK(std::abs((s - e[0].length) - (t - e[4].length)) <= 1e-12);
    CHECK(continuity(solution).position <= 1e-12);
    double largest = max_chamfer_width(problem);
    CHECK_NOTHROW(solve_profile(chamfer(largest), problem));
    CHECK_THROWS_WITH(solve_profile(chamfer(1.01 * largest), problem),
                      Catch::Contains("largest width that fits is"));
  }
}

TEST_CASE("profile: the general solver reproduces the closed forms") {
  double worst = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Random random(seed + 500);
    HermiteProblem problem = random_corner(random, seed % 2 == 0 ? 1.0 : -1.0);
    double turn_degrees = std::abs(corner_turn(problem)) * 180 / pi;
    std::vector<Profile> profiles{
        fillet(0.7 * max_fillet_radius(problem)), sharp(),
        chamfer(0.6 * max_chamfer_width(problem)),
        three_arc(0.5 * max_three_arc_r1(problem, 0.1, 0.4 * turn_degrees), 0.1,
                  0.4 * turn_degrees),
        three_arc(0.1, 0.3 * max_three_arc_r2(problem, 0.1, 0.7 * turn_degrees),
                  0.7 * turn_degrees)};
    for (const Profile& profile : profiles) {
      ProfileSolution closed = solve_profile(profile, problem);
      ProfileSolution general = solve_profile_newton(profile, problem);
      CHECK(closed.method == SolveMethod::closed_form);
      CHECK(general.method == SolveMethod::newton);
      double d = solution_distance(closed, general);
      CHECK(d <= 1e-10);
      worst = std::max(worst, d);
    }
  }
  INFO("largest difference closed form vs Newton: " << worst);
  CHECK(worst <= 1e-10);
  // A fillet spelled out element by element takes the same fast path.
  HermiteProblem problem = corner(Vec2(0, 0), 10, 70, 1, 1);
  Profile spelled = make_profile({line_element(), arc_element(0.3), line_element()}, "my fillet");
  ProfileSolution solution = solve_profile(spelled, problem);
  CHECK(solution.method == SolveMethod::closed_form);
  CHECK(solution_distance(solution, solve_profile(fillet(0.3), problem)) == 0.0);
}

namespace {

// Lays out line / arc values from P1 along d1 (the test's own forward model).
HermiteProblem lay_out(const Vec2& start, double heading_degrees,
                       const std::vector<std::pair<double, double>>& elements) {
  // pair: (length, 0) for a line, (radius, signed turn in degrees) for an arc (radius > 0).
  Vec2 point = start;
  double heading = radians(heading_degrees);
  for (auto [a, b] : elements) {
    if (b == 0) {
      point += a * Vec2(std::cos(heading), std::sin(heading));
      continue;
    }
    double side = b > 0 ? 1.0 : -1.0;
    Vec2 centre = point + side * a * Vec2(-std::sin(heading), std::cos(heading));
    heading += radians(b);
    point = centre - side * a * Vec2(-std::sin(heading), std::cos(heading));
  }
  return HermiteProblem{start, unit_at(heading_degrees), point,
                        Vec2(std::cos(heading), std::sin(heading))};
}

}  // namespace

TEST_CASE("profile: Newton solves profiles without a closed form") {
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    Random random(seed + 900);
    // Two arcs with free turns joined by a free line, fixed lines at both ends.
    double l0 = random.uniform(0.2, 1), l3 = random.uniform(0.2, 1), lm = random.uniform(0.3, 1.5);
    double r1 = random.uniform(0.2, 1), r2 = random.uniform(0.2, 1);
    double t1 = random.uniform(15, 70), t2 = random.uniform(15, 70);
    double heading = random.uniform(0, 360);
    HermiteProblem problem = lay_out(Vec2(random.uniform(-1, 1), random.uniform(-1, 1)), heading,
                                     {{l0, 0}, {r1, t1}, {lm, 0}, {r2, t2}, {l3, 0}});
    Profile profile = make_profile(
        {line_element(l0), arc_element(r1), line_element(), arc_element(r2), line_element(l3)},
        "two arcs");
    ProfileSolution solution = solve_profile(profile, problem);
    CHECK(solution.method == SolveMethod::newton);
    CHECK(solution.iterations >= 1);
    CHECK(solution.iterations <= 12);
    CHECK(std::abs(solution.elements[1].turn - radians(t1)) <= 1e-10);
    CHECK(std::abs(solution.elements[2].length - lm) <= 1e-10);
    CHECK(std::abs(solution.elements[3].turn - radians(t2)) <= 1e-10);
    Continuity gap = continuity(solution);
    CHECK(gap.position <= 1e-12);
    CHECK(gap.direction <= 1e-12);

    // A free radius: line(free), arc(free radius, 30 degrees), arc(fixed radius, free), line(l3).
    double l = random.uniform(0.2, 1), r = random.uniform(0.2, 1), t = random.uniform(10, 80);
    HermiteProblem second = lay_out(Vec2(0, 0), heading, {{l, 0}, {r, 30}, {0.3, t}, {0.4, 0}});
    Profile free_radius =
        make_profile({line_element(), arc_element(Parameter::free(), Parameter::fixed(30)),
                      arc_element(0.3), line_element(0.4)},
                     "free radius");
    ProfileSolution s2 = solve_profile(free_radius, second);
    CHECK(std::abs(s2.elements[0].length - l) <= 1e-10);
    CHECK(std::abs(s2.elements[1].radius - r) <= 1e-10);
    CHECK(std::abs(s2.elements[2].turn - radians(t)) <= 1e-10);
    CHECK(continuity(s2).position <= 1e-12);
  }
}

TEST_CASE("profile: malformed specs and failed solves give clear errors") {
  CHECK_THROWS_WITH(make_profile({line_element(), arc_element(0.3, 45), line_element()}),
                    Catch::Contains("exactly 3 free parameters") && Catch::Contains("has 2"));
  CHECK_THROWS_WITH(make_profile({line_element(Parameter::free("x")),
                                  arc_element(Parameter::fixed(1), Parameter::free("x")),
                                  line_element(), line_element()}),
                    Catch::Contains("element 2 (arc)") && Catch::Contains("link 'x'"));
  CHECK_THROWS_WITH(make_profile({line_element(), arc_element(-0.5), line_element()}),
                    Catch::Contains("radius must be >= 0"));
  CHECK_THROWS_WITH(make_profile({line_element(), line_element(), line_element()}),
                    Catch::Contains("needs a free turn angle"));
  CHECK_THROWS_AS(fillet(-1), ArgumentError);
  CHECK_THROWS_AS(chamfer(std::nan("")), ArgumentError);
  HermiteProblem bent{Vec2(0, 0), Vec2(1, 0), Vec2(1.3, 1), Vec2(0, 1)};
  HermiteProblem not_unit{Vec2(0, 0), Vec2(2, 0), Vec2(1, 1), Vec2(0, 1)};
  CHECK_THROWS_AS(solve_profile(fillet(0.1), not_unit), ArgumentError);
  // No convergence allowed: the solver says so.
  Profile two_arcs = make_profile(
      {line_element(0.2), arc_element(0.3), line_element(), arc_element(0.3), line_element(0.2)});
  NewtonOptions none;
  none.max_iterations = 0;
  CHECK_THROWS_WITH(solve_profile_newton(two_arcs, bent, none),
                    Catch::Contains("did not converge on this rib after 0 Newton iterations"));
}

TEST_CASE("profile: sample allocation is the same per element on ribs with different turns") {
  std::vector<ProfileSolution> ribs;
  for (int i = 0; i < 9; ++i) {
    double turn = 40 + 10 * i;
    double before = 1.0 + 0.05 * i;
    HermiteProblem problem = corner(Vec2(i, 0), 0, turn, before, 1.2 - 0.03 * i);
    ribs.push_back(solve_profile(fillet(0.4), problem));
  }
  const int samples = 23;
  SampleAllocation allocation = allocate_samples(ribs, samples);
  REQUIRE(allocation.intervals.size() == 3);
  CHECK(allocation.total_samples() == samples);
  std::vector<double> typical = typical_element_lengths(ribs);
  double sum = typical[0] + typical[1] + typical[2];
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(allocation.intervals[k] >= 1);
    CHECK(std::abs(allocation.intervals[k] - (samples - 1) * typical[k] / sum) < 1.0);
  }
  std::vector<int> columns = element_columns(allocation);
  for (const ProfileSolution& rib : ribs) {
    std::vector<Vec2> points = sample_profile(rib, allocation);
    REQUIRE(points.size() == static_cast<std::size_t>(samples));
    for (std::size_t k = 0; k < 3; ++k) {
      // Element boundaries on the same columns on every rib, exactly.
      CHECK(points[static_cast<std::size_t>(columns[k])] == rib.elements[k].start);
      // Equal arc length within the element: equal chords.
      double step = rib.elements[k].length / allocation.intervals[k];
      double chord =
          rib.elements[k].kind == ElementKind::line
              ? step
              : 2 * rib.elements[k].radius * std::sin(0.5 * step / rib.elements[k].radius);
      for (int j = columns[k]; j < columns[k + 1]; ++j) {
        double d =
            (points[static_cast<std::size_t>(j) + 1] - points[static_cast<std::size_t>(j)]).norm();
        CHECK(std::abs(d - chord) <= 1e-12);
      }
    }
  }
}

TEST_CASE("profile: allocation rules for corners, zero-length and too few samples") {
  // Median of 1, 2, 10 is 2; of 1, 2, 3, 10 it is 2.5.
  std::vector<ProfileSolution> ribs;
  for (double before : {1.0, 2.0, 10.0}) {
    ribs.push_back(solve_profile(sharp(), corner(Vec2(0, 0), 0, 90, before, 1.0)));
  }
  CHECK(typical_element_lengths(ribs)[0] == 2.0);
  ribs.push_back(solve_profile(sharp(), corner(Vec2(0, 0), 0, 90, 3.0, 1.0)));
  CHECK(typical_element_lengths(ribs)[0] == 2.5);
  SampleAllocation allocation = allocate_samples(ribs, 8);
  CHECK(allocation.intervals == std::vector<int>{5, 0, 2});
  CHECK_THROWS_WITH(allocate_samples(ribs, 2), Catch::Contains("use at least 3 samples"));
  CHECK_THROWS_AS(allocate_samples(std::vector<ProfileSolution>{}, 5), ArgumentError);
  CHECK(allocate_samples_for_lengths(std::vector<double>{1, 0, 1}, 5).intervals ==
        std::vector<int>{2, 0, 2});
  CHECK(allocate_samples_for_lengths(std::vector<double>{10, 0.01, 10}, 6).intervals ==
        std::vector<int>{2, 1, 2});
  // A fillet at its largest radius on one rib: that rib's short line has length 0, but the line
  // has length on the others, so it keeps its intervals and the rib repeats its point there.
  HermiteProblem tight = corner(Vec2(0, 0), 0, 90, 0.5, 2.0);
  HermiteProblem roomy = corner(Vec2(0, 0), 0, 90, 2.0, 2.0);
  double r = max_fillet_radius(tight);
  std::vector<ProfileSolution> pair{solve_profile(fillet(r), tight),
                                    solve_profile(fillet(r), roomy)};
  SampleAllocation both = allocate_samples(pair, 12);
  CHECK(both.intervals[0] >= 1);
  std::vector<Vec2> points = sample_profile(pair[0], both);
  CHECK(points.size() == 12);
  CHECK(points[0] == points[static_cast<std::size_t>(both.intervals[0])]);
  // Another element count than the allocation's is refused.
  CHECK_THROWS_AS(sample_profile(solve_profile(chamfer(0.1), roomy), both), ArgumentError);
}

TEST_CASE("profile: 3D <-> 2D rib plane mapping round trips") {
  double worst_point = 0;
  double worst_direction = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    Random random(seed + 2000);
    Vec3 origin(random.uniform(-10, 10), random.uniform(-10, 10), random.uniform(-10, 10));
    Vec3 normal(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    Vec3 hint(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    RibPlane plane = rib_plane_from_normal(origin, normal, hint);
    CHECK_NOTHROW(rib_plane(plane.origin, plane.axis_u, plane.axis_v));
    for (int k = 0; k < 20; ++k) {
      Vec2 p(random.uniform(-5, 5), random.uniform(-5, 5));
      Vec3 space = to_space_point(plane, p);
      Vec2 back = to_plane_point(plane, space);
      double size = origin.norm() + p.norm();
      worst_point = std::max(worst_point, (back - p).norm() / size);
      Vec3 again = to_space_point(plane, back);
      worst_point = std::max(worst_point, (again - space).norm() / size);
      Vec2 d = unit_at(random.uniform(0, 360));
      Vec2 d_back = to_plane_direction(plane, to_space_direction(plane, d));
      worst_direction = std::max(worst_direction, (d_back - d).norm());
    }
  }
  INFO("worst relative point error " << worst_point << ", direction " << worst_direction);
  CHECK(worst_point <= 1e-15);
  CHECK(worst_direction <= 1e-15);

  // A Hermite problem from 3D data: tangents with an out-of-plane part are projected.
  RibPlane plane = rib_plane(Vec3(1, 2, 3), Vec3(0, 1, 0), Vec3(0, 0, 1));
  HermiteProblem problem =
      hermite_problem(plane, Vec3(1, 2, 3), Vec3(5, 1, 0), Vec3(4, 4, 5), Vec3(-3, 0, 2));
  CHECK(problem.start == Vec2(0, 0));
  CHECK(problem.start_direction == Vec2(1, 0));
  CHECK(problem.end == Vec2(2, 2));
  CHECK(problem.end_direction == Vec2(0, 1));
  std::vector<Vec2> points =
      sample_profile(solve_profile(fillet(1), problem), SampleAllocation{{2, 2, 2}});
  std::vector<Vec3> rib = to_space_points(plane, points);
  CHECK(rib.front() == Vec3(1, 2, 3));
  CHECK(rib.back() == Vec3(1, 4, 5));
  CHECK_THROWS_AS(
      hermite_problem(plane, Vec3(1, 2, 3), Vec3(1, 0, 0), Vec3(4, 4, 5), Vec3(0, 0, 1)),
      GeometryError);
  CHECK_THROWS_AS(rib_plane(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)), ArgumentError);
}
