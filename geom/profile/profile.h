#pragma once
// Hermite profiles for feature modeling (paper section 5 and Figure 9; DESIGN.md "Profiles" and
// "Construction notes: Fillet"). Every rib is planar, so an edit is 2D: between two inner
// trajectories the rib segment is replaced by a profile, a C1 chain of lines and circular arcs
// that solves the Hermite problem set by the rib just outside them (end points at the two
// trajectories, tangents of the rib there). The solved profile is resampled with the grid's own
// sample count so that the grid structure, and with it the alignment, survives.
//
// Use per rib:
//   RibPlane plane = rib_plane(origin, axis_u, axis_v);          // the rib's cutting plane
//   HermiteProblem problem = hermite_problem(plane, p1, d1, p2, d2);
//   ProfileSolution solution = solve_profile(fillet(r_at_this_rib), problem);
// then, once every rib is solved:
//   SampleAllocation allocation = allocate_samples(solutions, samples);
//   std::vector<Vec2> points = sample_profile(solution, allocation);   // per rib
//   std::vector<Vec3> rib_points = to_space_points(plane, points);
//
// Parameters that vary along the feature (a radius r(t), t in [0, 1] along the backbone) are the
// caller's business: evaluate them at each rib's station parameter and build that rib's Profile
// from the numbers. A Profile holds plain numbers only; solving takes no functions.
//
// Angles: the element specs and three_arc() take degrees (as the script language does); solved
// elements report radians. Turn angles in specs are relative to the corner: positive turns the
// way the corner turns (so one spec serves convex and concave ribs); solved turns are signed in
// the plane (+ counter-clockwise).
//
// Errors: ArgumentError for a malformed spec or problem (negative radius, not exactly
// three free parameters, non-unit directions, too few samples); GeometryError when the geometry
// of a rib does not admit the profile (the message says why and, for fillet, chamfer and
// three_arc, the largest value that fits that rib).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <OpenMesh/Core/Geometry/VectorT.hh>

#include "geom/mesh/mesh.h"

namespace fishbone::geom {

using Vec2 = OpenMesh::Vec2d;

// ---------------------------------------------------------------------------------------------
// The rib plane: 3D <-> 2D.

// A plane with an origin and two orthonormal in-plane axes; 2D coordinates (x, y) stand for the
// point origin + x axis_u + y axis_v.
struct RibPlane {
  Vec3 origin{0, 0, 0};
  Vec3 axis_u{1, 0, 0};
  Vec3 axis_v{0, 1, 0};
};

// Checks that the axes are unit and orthogonal (to 1e-9); throws ArgumentError if not.
RibPlane rib_plane(const Vec3& origin, const Vec3& axis_u, const Vec3& axis_v);
// The plane through `origin` with unit `normal` (e.g. a station's backbone tangent); axis_u is
// `in_plane_hint` made orthogonal to the normal and unit, axis_v = normal x axis_u. Throws
// ArgumentError if the normal is zero or the hint (nearly) parallel to it.
RibPlane rib_plane_from_normal(const Vec3& origin, const Vec3& normal, const Vec3& in_plane_hint);

// Orthogonal projection into plane coordinates (a point off the plane loses its normal offset).
Vec2 to_plane_point(const RibPlane& plane, const Vec3& point);
Vec2 to_plane_direction(const RibPlane& plane, const Vec3& direction);
Vec3 to_space_point(const RibPlane& plane, const Vec2& point);
Vec3 to_space_direction(const RibPlane& plane, const Vec2& direction);
std::vector<Vec3> to_space_points(const RibPlane& plane, std::span<const Vec2> points);

// ---------------------------------------------------------------------------------------------
// The Hermite problem.

// The curve leaves `start` (P1) going along the unit `start_direction` (d1) and arrives at `end`
// (P2) going along the unit `end_direction` (d2). On a rib: P1, P2 are the rib points on the two
// inner trajectories, d1 the rib's direction arriving at P1, d2 its direction leaving P2.
struct HermiteProblem {
  Vec2 start{0, 0};
  Vec2 start_direction{1, 0};
  Vec2 end{1, 0};
  Vec2 end_direction{1, 0};
  // The signed curvature (+ counter-clockwise, 1 / radius) of the rib just outside each
  // trajectory, along the rib: arriving at P1 and leaving P2 (reshape fits them with the
  // tangents). Only a profile with curved sides (Profile::first_side, last_side) reads them.
  double start_curvature = 0;
  double end_curvature = 0;
};

// Projects 3D end points and tangents into the rib plane and normalises the in-plane tangents.
// Throws GeometryError if a tangent is (almost) perpendicular to the plane.
HermiteProblem hermite_problem(const RibPlane& plane, const Vec3& start,
                               const Vec3& start_direction, const Vec3& end,
                               const Vec3& end_direction);

// Signed turning angle from d1 to d2 in radians, in (-pi, pi]: + turns left (counter-clockwise).
double corner_turn(const HermiteProblem& problem);

// ---------------------------------------------------------------------------------------------
// Profile specs: a sequence of elements whose parameters are numbers or free.

enum class ElementKind { line, arc };

// A fixed number, or free: solved per rib. Free parameters with the same non-empty `link` are one
// unknown (a symmetric profile ties its two side arcs this way); an empty link is its own unknown.
struct Parameter {
  bool is_free = false;
  double value = 0;  // when fixed
  std::string link;  // when free
  static Parameter fixed(double value);
  static Parameter free(std::string link = {});
};

// line: `length` (>= 0). arc: `radius` (>= 0; 0 makes a corner, the tangent turns on the spot)
// and `turn_degrees` (positive = the corner's sense). Parameters a kind does not use are ignored.
struct ElementSpec {
  ElementKind kind = ElementKind::line;
  Parameter length;
  Parameter radius;
  Parameter turn_degrees;
};

ElementSpec line_element();  // free length
ElementSpec line_element(double length);
ElementSpec line_element(Parameter length);
ElementSpec arc_element(double radius);  // free turn
ElementSpec arc_element(double radius, double turn_degrees);
ElementSpec arc_element(Parameter radius, Parameter turn_degrees);

// How a sharp profile extends a side of the rib from its trajectory to the corner: along the
// tangent line (straight, the paper's) or along the circle of the rib's own curvature there
// (curved: HermiteProblem::start_curvature / end_curvature), so that a corner between a plane
// and a cylinder is rebuilt on the cylinder.
enum class SideShape { straight, curved };

// A profile for one rib. The Hermite conditions are 3 equations (end point x, y and end
// direction), so a profile has exactly 3 unknowns, at least one of them a turn angle.
struct Profile {
  std::string name = "profile";  // used in messages
  std::vector<ElementSpec> elements;
  // The sides before the first element and after the last (see SideShape); curved only on the
  // structure of sharp() (with_sides).
  SideShape first_side = SideShape::straight;
  SideShape last_side = SideShape::straight;
};

// The check make_profile makes of an element's fixed parameters (a length or radius finite and
// >= 0, a turn angle finite), for a caller that writes elements before the profile is made:
// throws ArgumentError naming the parameter ("length", "radius", "turn").
void check_element(const ElementSpec& element);

// Validates the spec; throws ArgumentError naming the element and what is wrong
// (negative or non-finite fixed value, a link tying a length to an angle, not exactly 3
// unknowns, no free turn).
Profile make_profile(std::vector<ElementSpec> elements, std::string name = "profile");

// The generic profiles, all expressed as element specs (a script can build the same ones from a
// list of elements and gets the same results, through the same fast paths):
// line(free), arc(r, free turn), line(free). r >= 0.
Profile fillet(double radius);
// fillet(0): the two tangent lines meeting at their corner.
Profile sharp();
// The profile with the given side shapes. A curved side is allowed on sharp()'s structure only
// (free line, corner with a free turn, free line): the side's line becomes the arc of the rib's
// curvature there (a line where it is 0), and the corner is where the two sides' curves meet.
// Throws ArgumentError("sides", ...) for another structure.
Profile with_sides(Profile profile, SideShape first, SideShape last);
bool has_curved_side(const Profile& profile);
// line(free), corner(turn s), line(width), corner(turn s), line(free): the cut's end points are
// at equal distance from the corner, the cut has length `width` (>= 0).
Profile chamfer(double width);
// line(free), arc(r1, turn s), arc(r2, turn angle), arc(r1, turn s), line(free), symmetric about
// the corner's bisector (paper Figure 9 right). r1, r2 >= 0, 0 <= angle_degrees < 180.
Profile three_arc(double r1, double r2, double angle_degrees);

// ---------------------------------------------------------------------------------------------
// Solutions.

struct SolvedElement {
  ElementKind kind = ElementKind::line;
  Vec2 start{0, 0};
  Vec2 direction{1, 0};  // unit tangent at the start
  double length = 0;     // arc length: a line's length, radius * |turn| for an arc
  double radius = 0;     // arcs
  double turn = 0;       // arcs: signed turn in radians, + counter-clockwise
  Vec2 centre{0, 0};     // arcs with radius > 0 and turn != 0 (else equal to start)
};

// The point and unit tangent at `fraction` (in [0, 1]) of the element's arc length. A corner
// (arc of radius 0) stays at its start while its tangent turns.
Vec2 element_point(const SolvedElement& element, double fraction);
Vec2 element_direction(const SolvedElement& element, double fraction);

enum class SolveMethod { closed_form, newton };

struct ProfileSolution {
  std::string profile_name;
  HermiteProblem problem;
  std::vector<SolvedElement> elements;  // one per spec element, in order
  SolveMethod method = SolveMethod::closed_form;
  int iterations = 0;  // Newton iterations over all starts (0 for a closed form)
};

double profile_length(const ProfileSolution& solution);

// Solves the Hermite problem with the profile. fillet, sharp, chamfer and three_arc (recognised
// from their element structure, however they were built) use closed-form constructions around
// the corner X where the tangent lines meet; every other profile goes to solve_profile_newton.
// Throws GeometryError when the rib does not admit the profile: tangents that do not meet ahead
// of the trajectories, parallel tangents with the second trajectory off the first line (a flat,
// collinear rib is fine: a straight segment), a radius, width or angle too large (the message
// says the largest that fits this rib).
ProfileSolution solve_profile(const Profile& profile, const HermiteProblem& problem);

struct NewtonOptions {
  int max_iterations = 50;
  double tolerance = 1e-13;  // on |end point error| / |P2 - P1| and on |end direction error|
};

// The general solver for any valid profile: Newton's method on the 3x3 system (end point,
// end direction) from an initial guess that meets the end direction exactly (the remaining turn
// shared by the free turns) and the end point in the least-squares sense (lengths and radii enter
// linearly); steps are limited (45 degrees, |P2 - P1|) and backtracked. With two or more free
// turns, further deterministic starts reach other branches when the first root is invalid.
// Throws GeometryError if no start converges to a valid root (lengths and radii >= 0, no arc
// turning more than 360 degrees), with the first start's reason (naming the element and the
// value it would need, or the residual). See docs/profiles.md.
ProfileSolution solve_profile_newton(const Profile& profile, const HermiteProblem& problem,
                                     const NewtonOptions& options = {});

// The largest parameter that fits a rib, so a caller can name the offending rib and the largest
// value that fits every rib (the minimum over ribs). The maximum itself succeeds (the line on the
// nearer side then has length 0). +infinity when any value fits (a flat rib). Throw GeometryError
// where no such profile solves the problem at all (see solve_profile), and max_three_arc_r1/_r2
// when the other radius alone is too large (not even 0 fits) or the angle exceeds the corner's.
double max_fillet_radius(const HermiteProblem& problem);
double max_chamfer_width(const HermiteProblem& problem);
double max_three_arc_r1(const HermiteProblem& problem, double r2, double angle_degrees);
double max_three_arc_r2(const HermiteProblem& problem, double r1, double angle_degrees);

// The same for a profile value whatever built it: for the recognised closed forms, the largest
// value of its main parameter that fits this rib (fillet and sharp: "radius"; chamfer: "width";
// three_arc: "r1", with its r2 and angle). std::nullopt for a general profile. Throws like the
// max_ functions above.
struct ProfileLimit {
  std::string parameter;
  double largest = 0;
};
std::optional<ProfileLimit> profile_limit(const Profile& profile, const HermiteProblem& problem);

// ---------------------------------------------------------------------------------------------
// Resampling with alignment.

// Sample intervals per element, the same on every rib, so that element boundaries fall on grid
// columns (and become trajectories themselves). Sum of intervals = total samples - 1.
struct SampleAllocation {
  std::vector<int> intervals;
  int total_samples() const;
};

// Per element, the median of its length over the ribs (the mean of the two middle values for an
// even count). Throws ArgumentError for an empty span or differing element counts.
std::vector<double> typical_element_lengths(std::span<const ProfileSolution> per_rib);

// `total_samples` (>= 2, both end points included) split over the elements in proportion to their
// typical lengths (largest remainder rounding), with at least one interval for every element
// that has positive length (> 1e-12 of that rib's profile length) on some rib, and none for an
// element of zero length on every rib (a corner, a zero-turn arc): its point is still a sample,
// the boundary of its neighbours. Throws ArgumentError if there are fewer intervals than
// elements needing one.
SampleAllocation allocate_samples(std::span<const ProfileSolution> per_rib, int total_samples);
// The same rule from given typical lengths: elements with length > 0 get at least one interval.
SampleAllocation allocate_samples_for_lengths(std::span<const double> typical_lengths,
                                              int total_samples);

// The sample index at which each element starts, and total_samples - 1 at the end
// (elements + 1 values): the grid columns that carry the element boundaries.
std::vector<int> element_columns(const SampleAllocation& allocation);

// Samples the solution: per element, `intervals` steps of equal arc length from its start (the
// start itself exactly, so a sharp corner X is a sample), then the end point P2 exactly.
// An element of zero length with intervals > 0 repeats its point (coincident samples); an
// element with 0 intervals contributes no sample of its own. Throws ArgumentError if the
// allocation has another element count than the solution.
std::vector<Vec2> sample_profile(const ProfileSolution& solution,
                                 const SampleAllocation& allocation);

}  // namespace fishbone::geom
