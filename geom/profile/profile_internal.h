#pragma once
// Internals shared by the profile sources (geom/profile/profile*.cpp); not part of the geometry
// API.

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "geom/profile/profile.h"

namespace fishbone::geom::profile_detail {

inline constexpr double pi = 3.14159265358979323846;
inline double degrees_to_radians(double degrees) {
  return degrees * (pi / 180.0);
}
inline double radians_to_degrees(double radians) {
  return radians * (180.0 / pi);
}

inline double cross(const Vec2& a, const Vec2& b) {
  return a[0] * b[1] - a[1] * b[0];
}
inline double dot(const Vec2& a, const Vec2& b) {
  return a[0] * b[0] + a[1] * b[1];
}
// `v` turned by +90 degrees (counter-clockwise).
inline Vec2 perp(const Vec2& v) {
  return Vec2(-v[1], v[0]);
}
inline Vec2 rotate(const Vec2& v, double angle) {
  double c = std::cos(angle);
  double s = std::sin(angle);
  return Vec2(c * v[0] - s * v[1], s * v[0] + c * v[1]);
}

// Relative slack for "fits": a value within this of the largest that fits is accepted (so the
// reported maximum itself succeeds), and the length it leaves is clamped to 0.
inline constexpr double fit_slack = 1e-12;

// Throws ArgumentError unless the problem's values are finite, its directions unit (to
// 1e-9) and its end points distinct; returns the problem with the directions normalised exactly.
HermiteProblem checked_problem(const HermiteProblem& problem);

// Where the tangent lines meet. For a flat rib (d1 = d2, P2 on the first tangent line) the
// corner is put at the middle of P1 P2 with turn 0: every corner construction then degenerates to
// a straight segment with its zero-length elements in the middle.
struct Corner {
  Vec2 point{0, 0};   // X
  double before = 0;  // s: X = P1 + s d1, s = |X - P1|
  double after = 0;   // t: X = P2 - t d2, t = |X - P2|
  double turn = 0;    // signed turning angle in (-pi, pi), 0 on a flat rib
  double sense = 1;   // sign of the turn (+1 on a flat rib)
  // tan(|turn| / 2) and cos(|turn| / 2) from the tangents' dot and cross products, without the
  // rounding of trigonometric functions (a right angle gives exactly 1 and sqrt(1/2)).
  double tan_half = 0;
  double cos_half = 1;
  bool flat = false;
  double nearer() const { return before < after ? before : after; }
};
// Throws GeometryError naming `profile_name` when the tangents are opposite, parallel with P2 off
// the first line, or do not meet ahead of both trajectories.
Corner find_corner(const HermiteProblem& problem, std::string_view profile_name);

// The sense relative turns refer to: the sign of the corner's turn, +1 on a flat rib (parallel
// tangents to the same tolerance as find_corner).
double corner_sense(const HermiteProblem& problem);

// The unknowns of a profile: per element, the index of the unknown behind each parameter it uses
// (-1 where the parameter is fixed or unused by its kind).
enum class UnknownKind { scale, turn };  // scale: a length or a radius
struct UnknownLayout {
  std::vector<UnknownKind> kinds;         // one per unknown, in order of first appearance
  std::vector<int> length, radius, turn;  // per element
};
// Throws ArgumentError for an invalid profile (see make_profile).
UnknownLayout layout_unknowns(const Profile& profile);

// The closed forms (geom/profile/profile_closed_form.cpp). Each throws GeometryError when it does
// not fit.
ProfileSolution solve_fillet(const HermiteProblem& problem, double radius, std::string_view name);
// sharp() with curved sides: each side's curve (its arc of curvature k, a line where k = 0)
// followed from its trajectory to where the two meet (Newton on the two arc lengths from the
// tangent lines' corner). k1, k2: HermiteProblem's curvatures, 0 for a straight side.
ProfileSolution solve_curved_sharp(const HermiteProblem& problem, double k1, double k2,
                                   std::string_view name);
ProfileSolution solve_chamfer(const HermiteProblem& problem, double width, std::string_view name);
ProfileSolution solve_three_arc(const HermiteProblem& problem, double r1, double r2,
                                double angle_degrees, std::string_view name);

// Tangent distance |X - T1| = |X - T2| of a three-arc profile: e = r1 * side + r2 * middle.
struct ThreeArcCoefficients {
  double side = 0;
  double middle = 0;
};
ThreeArcCoefficients three_arc_coefficients(double corner_turn_abs, double angle);

// Numbers in messages.
std::string number(double value);

}  // namespace fishbone::geom::profile_detail
