// Closed-form profiles built around the corner X where the two tangent lines meet (DESIGN.md,
// "Construction notes: Fillet"; paper section 5, Figure 9). Each element is built from points
// derived from X and the tangents directly, not by chaining the previous element, so that the
// lines are exactly the tangent lines (a line sample is P1 + s d1) and the corner of a sharp
// profile is X itself.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "geom/mesh/errors.h"
#include "geom/profile/profile_internal.h"

namespace fishbone::geom::profile_detail {

namespace {

bool finite(const Vec2& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]);
}
bool unit(const Vec2& v) {
  return std::abs(v.norm() - 1.0) <= 1e-9;
}

// Parallel tangents: |sin a| below this. On a flat rib P2 is on the first line to this relative
// offset.
constexpr double parallel_tolerance = 1e-12;

Corner flat_or_parallel(const HermiteProblem& problem, std::string_view name) {
  const Vec2& d1 = problem.start_direction;
  Vec2 chord = problem.end - problem.start;
  double distance = chord.norm();
  if (dot(d1, problem.end_direction) < 0) {
    throw GeometryError(fmt::format(
        "{}: the tangents at the two trajectories point in opposite directions (the rib turns "
        "back by 180 degrees), so their lines do not meet ahead and no {} solves this Hermite "
        "problem",
        name, name));
  }
  double offset = cross(d1, chord);
  if (std::abs(offset) > parallel_tolerance * distance) {
    throw GeometryError(fmt::format(
        "{}: the tangents at the two trajectories are parallel and the second trajectory is {} "
        "off the first tangent line: no {} solves this Hermite problem (a profile with two "
        "opposite turns, an S-curve, might)",
        name, number(std::abs(offset)), name));
  }
  if (dot(d1, chord) <= 0) {
    throw GeometryError(fmt::format(
        "{}: the rib is flat but the second trajectory lies behind the first along the tangent",
        name));
  }
  Corner corner;
  corner.point = problem.start + 0.5 * chord;
  corner.before = 0.5 * distance;
  corner.after = 0.5 * distance;
  corner.flat = true;
  return corner;
}

}  // namespace

HermiteProblem checked_problem(const HermiteProblem& problem) {
  if (!finite(problem.start) || !finite(problem.end) || !finite(problem.start_direction) ||
      !finite(problem.end_direction)) {
    throw ArgumentError("problem", "Hermite problem: the end points and tangents must be finite");
  }
  if (!unit(problem.start_direction) || !unit(problem.end_direction)) {
    throw ArgumentError("problem", "Hermite problem: the tangent directions must be unit vectors");
  }
  if (problem.start == problem.end) {
    throw ArgumentError("problem", "Hermite problem: the two end points coincide");
  }
  if (!std::isfinite(problem.start_curvature) || !std::isfinite(problem.end_curvature)) {
    throw ArgumentError("problem", "Hermite problem: the sides' curvatures must be finite");
  }
  HermiteProblem result = problem;
  result.start_direction /= problem.start_direction.norm();
  result.end_direction /= problem.end_direction.norm();
  return result;
}

double corner_sense(const HermiteProblem& problem) {
  double sine = cross(problem.start_direction, problem.end_direction);
  if (std::abs(sine) <= parallel_tolerance) return 1.0;
  return corner_turn(problem) < 0 ? -1.0 : 1.0;
}

Corner find_corner(const HermiteProblem& problem, std::string_view name) {
  const Vec2& d1 = problem.start_direction;
  const Vec2& d2 = problem.end_direction;
  double sine = cross(d1, d2);
  if (std::abs(sine) <= parallel_tolerance) return flat_or_parallel(problem, name);
  Vec2 chord = problem.end - problem.start;
  // P1 + s d1 = P2 - t d2, i.e. s d1 + t d2 = P2 - P1: cross with d2 and with d1.
  double s = cross(chord, d2) / sine;
  double t = cross(d1, chord) / sine;
  if (!(s > 0) || !(t > 0)) {
    throw GeometryError(fmt::format(
        "{}: the tangents at the two trajectories do not meet ahead of them (their lines cross "
        "{} along the first tangent and {} before the second; both must be positive): choose "
        "inner trajectories on either side of the feature's bend",
        name, number(s), number(t)));
  }
  Corner corner;
  corner.point = problem.start + s * d1;
  corner.before = s;
  corner.after = t;
  corner.turn = corner_turn(problem);
  corner.sense = corner_sense(problem);
  // Half-angle formulas, each in the range where it does not cancel.
  double cosine = dot(d1, d2);
  double abs_sine = std::abs(sine);
  corner.tan_half = cosine >= 0 ? abs_sine / (1 + cosine) : (1 - cosine) / abs_sine;
  corner.cos_half = std::sqrt(0.5 * (1 + cosine));
  return corner;
}

namespace {

SolvedElement line(const Vec2& start, const Vec2& direction, double length) {
  SolvedElement element;
  element.kind = ElementKind::line;
  element.start = start;
  element.direction = direction;
  element.length = length;
  return element;
}

SolvedElement arc(const Vec2& start, const Vec2& direction, double radius, double turn,
                  const Vec2& centre) {
  SolvedElement element;
  element.kind = ElementKind::arc;
  element.start = start;
  element.direction = direction;
  element.radius = radius;
  element.turn = turn;
  element.length = radius * std::abs(turn);
  element.centre = radius > 0 && turn != 0 ? centre : start;
  return element;
}

// The two tangent points at distance `tangent` from X, and the lines P1 T1, T2 P2. A line
// shorter than fit_slack of the room (a tangent distance at the limit, up to rounding) gets
// length 0 and its tangent point is the end point itself.
struct TangentPoints {
  Vec2 first{0, 0};
  Vec2 second{0, 0};
  SolvedElement first_line;
  SolvedElement second_line;
};

TangentPoints tangent_points(const HermiteProblem& problem, const Corner& corner, double tangent) {
  TangentPoints points;
  double slack = fit_slack * corner.nearer();
  double before = corner.before - tangent;
  double after = corner.after - tangent;
  if (before <= slack) before = 0;
  if (after <= slack) after = 0;
  points.first = before > 0 ? corner.point - tangent * problem.start_direction : problem.start;
  points.second = after > 0 ? corner.point + tangent * problem.end_direction : problem.end;
  points.first_line = line(problem.start, problem.start_direction, std::max(0.0, before));
  points.second_line = line(points.second, problem.end_direction, std::max(0.0, after));
  return points;
}

bool fits(double tangent, const Corner& corner) {
  return tangent <= corner.nearer() * (1 + fit_slack);
}

ProfileSolution solution(std::string_view name, const HermiteProblem& problem,
                         std::vector<SolvedElement> elements) {
  ProfileSolution result;
  result.profile_name = std::string(name);
  result.problem = problem;
  result.elements = std::move(elements);
  result.method = SolveMethod::closed_form;
  return result;
}

std::string corner_description(const Corner& corner) {
  if (corner.flat) return "the rib is flat here";
  return fmt::format(
      "the corner turns {} degrees and lies {} from the first trajectory and {} "
      "from the second",
      number(radians_to_degrees(std::abs(corner.turn))), number(corner.before),
      number(corner.after));
}

double largest_radius(const Corner& corner) {
  if (corner.tan_half == 0) return std::numeric_limits<double>::infinity();
  return corner.nearer() / corner.tan_half;
}

double largest_width(const Corner& corner) {
  return 2 * corner.nearer() * corner.cos_half;
}

// Side arcs turn (|a| - angle) / 2 each. An angle above |a| by no more than rounding is |a|.
double side_turn(const Corner& corner, double angle, std::string_view name) {
  double turn = std::abs(corner.turn);
  if (angle > turn + 1e-12) {
    throw GeometryError(fmt::format(
        "{}: the opening angle {} degrees exceeds the turning angle of the corner, {} degrees on "
        "this rib: the middle arc cannot turn more than the whole profile (use an angle <= the "
        "corner's turn)",
        name, number(radians_to_degrees(angle)), number(radians_to_degrees(turn))));
  }
  return std::max(0.0, 0.5 * (turn - angle));
}

// The largest r1 (or r2) with the other radius's share of the tangent distance `other` fixed;
// negative when the other radius alone is too large.
double largest_scale(double room, double other, double coefficient) {
  if (coefficient <= 0) return std::numeric_limits<double>::infinity();
  return (room - other) / coefficient;
}

std::string largest_text(double value) {
  return value < 0 ? std::string("none") : number(value);
}

// max_three_arc_r1 / _r2: the largest `which` radius given the other one.
double largest_three_arc_radius(const HermiteProblem& problem, double other_radius,
                                double angle_degrees, bool first) {
  Corner corner = find_corner(checked_problem(problem), "three_arc");
  double angle = degrees_to_radians(angle_degrees);
  side_turn(corner, angle, "three_arc");
  ThreeArcCoefficients k = three_arc_coefficients(std::abs(corner.turn), angle);
  double other = other_radius * (first ? k.middle : k.side);
  double largest = largest_scale(corner.nearer(), other, first ? k.side : k.middle);
  if (largest < 0) {
    throw GeometryError(fmt::format(
        "three_arc: no {} fits this rib with {} = {} ({}): that radius alone needs {} along each "
        "tangent",
        first ? "r1" : "r2", first ? "r2" : "r1", number(other_radius), corner_description(corner),
        number(other)));
  }
  return largest;
}

}  // namespace

ThreeArcCoefficients three_arc_coefficients(double corner_turn_abs, double angle) {
  // In the frame of T1 (x along d1, y towards the inner side), the three arcs end at
  // D = r1 (sin g + sin a - sin(g+b), 1 - cos g + cos(g+b) - cos a)
  //   + r2 (sin(g+b) - sin g, cos g - cos(g+b)),   b = angle, g = (a - b) / 2.
  // By symmetry T1 + e d1 = X = T2 - e d2, so D = e (1 + cos a, sin a) and e = D_y / sin a;
  // half-angle identities turn that into a form without 0/0 at a = 0:
  // e = [2 r1 sin(g/2) cos((a-g)/2) + r2 sin(b/2)] / cos(a/2).
  double a = corner_turn_abs;
  double g = std::max(0.0, 0.5 * (a - angle));
  double half = std::cos(0.5 * a);
  return ThreeArcCoefficients{2 * std::sin(0.5 * g) * std::cos(0.5 * (a - g)) / half,
                              std::sin(0.5 * angle) / half};
}

ProfileSolution solve_fillet(const HermiteProblem& problem, double radius, std::string_view name) {
  Corner corner = find_corner(problem, name);
  double tangent = radius * corner.tan_half;
  if (!fits(tangent, corner)) {
    throw GeometryError(fmt::format(
        "{}: radius {} does not fit this rib: the largest radius that fits is {} ({}; the arc "
        "needs {} along each tangent)",
        name, number(radius), number(largest_radius(corner)), corner_description(corner),
        number(tangent)));
  }
  TangentPoints points = tangent_points(problem, corner, tangent);
  Vec2 centre = points.first + (corner.sense * radius) * perp(problem.start_direction);
  return solution(
      name, problem,
      {points.first_line, arc(points.first, problem.start_direction, radius, corner.turn, centre),
       points.second_line});
}

ProfileSolution solve_chamfer(const HermiteProblem& problem, double width, std::string_view name) {
  Corner corner = find_corner(problem, name);
  // X and the cut's end points form an isosceles triangle with angle pi - |a| at X.
  double half = 0.5 * corner.turn;
  double tangent = width / (2 * corner.cos_half);
  if (!fits(tangent, corner)) {
    throw GeometryError(fmt::format(
        "{}: width {} does not fit this rib: the largest width that fits is {} ({})", name,
        number(width), number(largest_width(corner)), corner_description(corner)));
  }
  TangentPoints points = tangent_points(problem, corner, tangent);
  Vec2 cut = rotate(problem.start_direction, half);
  return solution(name, problem,
                  {points.first_line, arc(points.first, problem.start_direction, 0, half, {}),
                   line(points.first, cut, (points.second - points.first).norm()),
                   arc(points.second, cut, 0, half, {}), points.second_line});
}

ProfileSolution solve_three_arc(const HermiteProblem& problem, double r1, double r2,
                                double angle_degrees, std::string_view name) {
  Corner corner = find_corner(problem, name);
  double angle = degrees_to_radians(angle_degrees);
  double side = side_turn(corner, angle, name);
  angle = std::min(angle, std::abs(corner.turn));
  ThreeArcCoefficients k = three_arc_coefficients(std::abs(corner.turn), angle);
  double tangent = r1 * k.side + r2 * k.middle;
  if (!fits(tangent, corner)) {
    throw GeometryError(fmt::format(
        "{}: r1 = {}, r2 = {}, angle = {} degrees does not fit this rib ({}; the profile needs "
        "{} along each tangent): the largest r1 that fits with this r2 is {}, the largest r2 "
        "that fits with this r1 is {}",
        name, number(r1), number(r2), number(angle_degrees), corner_description(corner),
        number(tangent), largest_text(largest_scale(corner.nearer(), r2 * k.middle, k.side)),
        largest_text(largest_scale(corner.nearer(), r1 * k.side, k.middle))));
  }
  TangentPoints points = tangent_points(problem, corner, tangent);
  double sense = corner.sense;
  const Vec2& d1 = problem.start_direction;
  const Vec2& d2 = problem.end_direction;
  // The first side arc from T1, the last one back from T2; the middle arc joins them.
  Vec2 first_centre = points.first + (sense * r1) * perp(d1);
  Vec2 first_joint = first_centre + rotate(points.first - first_centre, sense * side);
  Vec2 first_joint_direction = rotate(d1, sense * side);
  Vec2 middle_centre = first_joint + (sense * r2) * perp(first_joint_direction);
  Vec2 last_centre = points.second + (sense * r1) * perp(d2);
  Vec2 last_joint = last_centre + rotate(points.second - last_centre, -sense * side);
  Vec2 last_joint_direction = rotate(d2, -sense * side);
  return solution(
      name, problem,
      {points.first_line, arc(points.first, d1, r1, sense * side, first_centre),
       arc(first_joint, first_joint_direction, r2, sense * angle, middle_centre),
       arc(last_joint, last_joint_direction, r1, sense * side, last_centre), points.second_line});
}

// ---------------------------------------------------------------------------------------------
// sharp() with curved sides.

namespace {

// A side's curve: from `from` along the unit `direction`, turning with signed curvature k
// (+ counter-clockwise); a line where k = 0 (then exactly from + s direction).
struct SideCurve {
  Vec2 from{0, 0};
  Vec2 direction{1, 0};
  double k = 0;
  Vec2 point(double s) const {
    if (k == 0) return from + s * direction;
    // The chord: the direction turned by half the arc's turn, length 2 sin(k s / 2) / k.
    const double half = 0.5 * k * s;
    const double sinc = std::abs(half) < 1e-8 ? 1 - half * half / 6 : std::sin(half) / half;
    return from + (s * sinc) * rotate(direction, half);
  }
  Vec2 tangent(double s) const { return k == 0 ? direction : rotate(direction, k * s); }
};

// The side's element from `start` (direction `direction`) over arc length s: a line where k = 0,
// else the arc of radius 1 / |k| turning k s.
SolvedElement side_element(const Vec2& start, const Vec2& direction, double k, double s) {
  if (k == 0) return line(start, direction, s);
  return arc(start, direction, 1 / std::abs(k), k * s, start + (1 / k) * perp(direction));
}

}  // namespace

ProfileSolution solve_curved_sharp(const HermiteProblem& problem, double k1, double k2,
                                   std::string_view name) {
  const Vec2 chord = problem.end - problem.start;
  const double distance = chord.norm();
  // A curvature that bends the side by less than 1e-9 of the trajectories' distance over it is
  // a straight side (its arc's centre would lie too far away to sample it accurately).
  if (std::abs(k1) * distance <= 1e-9) k1 = 0;
  if (std::abs(k2) * distance <= 1e-9) k2 = 0;
  if (k1 == 0 && k2 == 0) return solve_fillet(problem, 0, name);
  const Corner corner = find_corner(problem, name);
  // The first side from P1 forwards, the second from P2 backwards (its curvature reversed).
  const SideCurve first{problem.start, problem.start_direction, k1};
  const SideCurve second{problem.end, -problem.end_direction, -k2};
  double s = corner.before, t = corner.after;
  double error = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Vec2 f = first.point(s) - second.point(t);
    error = f.norm();
    if (error <= 1e-14 * distance) break;
    // f(s + ds, t + dt) = f + ds T1 - dt T2 = 0.
    const Vec2 a = first.tangent(s), b = -second.tangent(t);
    const double det = cross(a, b);
    if (std::abs(det) <= 1e-12) break;
    double ds = -cross(f, b) / det, dt = -cross(a, f) / det;
    const double step = std::hypot(ds, dt);
    if (step > distance) {
      ds *= distance / step;
      dt *= distance / step;
    }
    s += ds;
    t += dt;
  }
  const double quarter = 0.5 * pi;
  if (!(error <= 1e-12 * distance) || !(s > 0) || !(t > 0) || std::abs(k1 * s) > quarter ||
      std::abs(k2 * t) > quarter) {
    throw GeometryError(fmt::format(
        "{}: the two sides' curves (radius {} from the first trajectory, {} from the second) do "
        "not meet near the corner of their tangent lines on this rib (the tangent lines meet {} "
        "and {} from the trajectories): the sides curve away from each other; use straight "
        "sides here",
        name, k1 == 0 ? std::string("infinite") : number(1 / std::abs(k1)),
        k2 == 0 ? std::string("infinite") : number(1 / std::abs(k2)), number(corner.before),
        number(corner.after)));
  }
  const Vec2 x = first.point(s);
  const Vec2 arriving = first.tangent(s);
  const Vec2 leaving = rotate(problem.end_direction, -k2 * t);
  const double turn = std::atan2(cross(arriving, leaving), dot(arriving, leaving));
  return solution(name, problem,
                  {side_element(problem.start, problem.start_direction, k1, s),
                   arc(x, arriving, 0, turn, {}), side_element(x, leaving, k2, t)});
}

}  // namespace fishbone::geom::profile_detail

namespace fishbone::geom {

using namespace profile_detail;

double max_fillet_radius(const HermiteProblem& problem) {
  return largest_radius(find_corner(checked_problem(problem), "fillet"));
}

double max_chamfer_width(const HermiteProblem& problem) {
  return largest_width(find_corner(checked_problem(problem), "chamfer"));
}

double max_three_arc_r1(const HermiteProblem& problem, double r2, double angle_degrees) {
  return largest_three_arc_radius(problem, r2, angle_degrees, true);
}

double max_three_arc_r2(const HermiteProblem& problem, double r1, double angle_degrees) {
  return largest_three_arc_radius(problem, r1, angle_degrees, false);
}

}  // namespace fishbone::geom
