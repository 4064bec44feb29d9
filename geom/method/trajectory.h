#pragma once
// Trajectories: curves running along the feature, across the ribs, stored as one rib coordinate
// u per rib (paper, section 4: "Additional trajectories can be defined by marching from rib to rib
// according to some selection criterion"; DESIGN.md, "Trajectories", "Construction notes:
// Criteria"). docs/method-trajectories.md has the decisions and the measured figures.
//
// A criterion is the rule that marches a trajectory from rib to rib. Each one is a pure function
// of (mesh, ribs, its parameters):
//  - offset(d, from = t): u_i = t.u_i + d (t absent: the backbone's u = 0, so u_i = d): constant
//    arc-length distance along every rib (the paper's "same geodesic distance to an already
//    existing trajectory").
//  - orthogonal(seed = p): from the seed rib, step to the next rib in the direction
//    g = N x r orthogonal to the current rib (N surface normal, r rib tangent) up to the next
//    rib's plane, then take that rib's nearest point; marched both ways to both ends (the paper's
//    "principal direction property of trajectories"); round a loop of ribs (Ribs::loop) half the
//    ribs each way, the two marches meeting opposite the seed rib.
//  - crest(): the middle of the bend on each rib: where the signed turning of the rib,
//    accumulated inside a search window around the previous rib's crest, reaches half of its
//    total (the paper's "local curvature maximum to trace a sharp feature line"; univariate
//    feature detection within each rib).
//  - through([points]): the interpolating spline through the points, met with each rib's plane,
//    projected onto the rib (the paper's "interpolate a given set of points by a smooth curve");
//    round a loop of ribs the closed (periodic) spline, so at least 3 points.
// Round a loop every criterion gives one u per rib with nothing special at the join: offset and
// crest work rib by rib (crest's window follows the previous rib's crest round to the last).
//
// Every criterion that cannot continue throws GeometryError naming the rib and saying why and
// what would work; arguments out of range throw ArgumentError.
//
// Closed ribs: u values are stored as computed (not wrapped), so u differences stay arc lengths;
// Rib::position_at and friends wrap.

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/surface_point.h"
#include "geom/method/ribs.h"

namespace fishbone::geom {

// One rib coordinate per rib: u[i] lies on ribs.ribs[i] (Rib::contains(u[i])). A plain value.
struct Trajectory {
  std::vector<double> u;
  // What made it, for messages: "offset(0.5)", "offset(0.5, from = crest())", "orthogonal",
  // "crest()", "through(3 points)".
  std::string criterion;
  // Other features beside it (crest(); offsets of a crest copy them): per rib, the u of the
  // nearest end of the nearest other bend below u[i] and above it (-inf / +inf where the rib
  // holds none), a bend that turns by at least a quarter of the crest's own. Empty: unknown.
  std::vector<double> neighbour_below;
  std::vector<double> neighbour_above;
  // offset(): the ribs on which the offset was stopped before such a feature (ascending).
  std::vector<std::size_t> clamped;
};

// The 3D point of the trajectory on rib i (Rib::position_at). Throws ArgumentError when
// the trajectory has another rib count than `ribs` or i is out of range; ArgumentError
// (Rib::normalize) when u[i] is not on the rib.
Vec3 trajectory_point(const Ribs& ribs, const Trajectory& trajectory, std::size_t i);
// All of them, in rib order.
std::vector<Vec3> trajectory_points(const Ribs& ribs, const Trajectory& trajectory);
// The surface point of the trajectory on rib i (surface_point_at); `mesh` is the mesh the ribs
// were cut from.
SurfacePoint trajectory_surface_point(const Mesh& mesh, const Ribs& ribs,
                                      const Trajectory& trajectory, std::size_t i);

// ---------------------------------------------------------------------------------------------
// Criteria: parameters as plain values, one function each, and one dispatch.

struct Offset {
  double distance = 0;             // d, signed rib arc length
  std::optional<Trajectory> from;  // absent: the backbone's u = 0
};

// Seed of an orthogonal trajectory given on a rib: rib index and u on it.
struct RibSeed {
  std::size_t rib = 0;
  double u = 0;
};

struct Orthogonal {
  // A 3D point (projected onto the nearest rib point of the nearest rib; ties: the lower rib
  // index, the smaller u) or a rib and u.
  std::variant<Vec3, RibSeed> seed = Vec3(0, 0, 0);
};

struct Crest {
  // Half-width of the search window in rib arc length; 0 = default_crest_window x ribs.reach.
  double window = 0;
  // A window whose turning adds up to less than this (degrees, absolute value) holds no bend.
  double min_turning_degrees = 1;
  // Half-width of the ramp over which each corner's turning is spread (rib arc length, >= 0;
  // 0 = a step at the corner). Absent: default_crest_spread x the mean distance between the
  // rib's corners inside the window. The spread averages out the facet noise of a faceted rib (the
  // alternating turns of a randomly triangulated blend) and keeps a lone corner exact.
  std::optional<double> spread;
};
inline constexpr double default_crest_window = 0.5;
inline constexpr double default_crest_spread = 4.0;

struct Through {
  std::vector<Vec3> points;  // at least 2; the interpolating spline of geom/method/backbone.h
};

using Criterion = std::variant<Offset, Orthogonal, Crest, Through>;

// offset: u_i = from.u_i + d. Where `from` records another feature beside it on a rib
// (Trajectory::neighbour_below / _above, as a crest does) and |d| exceeds half of 0.75 of the
// distance to the nearer one (on either side: -d and +d stay symmetric about the crest, so a
// grid between them keeps its middle column on it), the offset stops before it: u_i = from.u_i +
// soft_clamp(d), unchanged up to that half and bending off smoothly towards the 0.75 it never
// reaches (monotone in d, so the offsets of a grid and a reshape keep their order); those ribs are
// listed in Trajectory::clamped. Where 0.75 of the distance is less than a quarter of |d|,
// GeometryError names the rib and the feature. Throws GeometryError for the first open rib that
// does not contain u_i ("offset(1): rib 0 does not reach u = 1 (its u range is [-0.8, 0.8], ending
// at the reach); offsets in [-0.8, 0.8] fit on every rib: use a smaller |d| or a larger reach"; at
// a mesh boundary without the advice of a larger reach); ArgumentError for a non-finite d or a
// `from` with another rib count.
Trajectory offset_trajectory(const Ribs& ribs, const Offset& offset);

// orthogonal: see above. The surface normal at a rib point is the normal of the face of the
// segment holding u (Rib::segment_at). Throws GeometryError naming the rib where the step
// cannot continue: the direction runs parallel to the next plane, the step meets the next plane
// farther than the reach from that rib, or beyond the end of an open rib;
// ArgumentError for a RibSeed outside the ribs (or u not on its rib), a non-finite seed.
Trajectory orthogonal_trajectory(const Mesh& mesh, const Ribs& ribs, const Orthogonal& orthogonal);

// crest: on rib i, the window is [c - w, c + w] clipped to an open rib (wrapping on a closed
// one, w <= perimeter / 2), c = 0 on the first rib and the previous rib's crest u after (u = 0
// is each rib's point nearest its station, so the previous crest's u is a good centre). The
// corners of the rib polyline inside the window carry their signed turning angles theta_k
// (about the rib plane's normal; coincident rib points count once). The accumulated turning
// G(u) spreads each theta_k uniformly over [u_k - spread, u_k + spread] (spread 0: a step at
// u_k); the crest is the midpoint of the first and the last u where G reaches half of the total
// T = sum theta_k. A corner alone (a crease that is a line of mesh edges, flat rounding noise
// aside) gives G = T / 2 exactly at the corner for any spread: the crest is the crease point.
// Throws GeometryError when |T| < min_turning ("crest: rib 12: no bend within the search window
// u in [-0.4, 0.4]; the backbone is not near a feature there (...)"); ArgumentError for
// a negative or non-finite window, min_turning or spread.
// Several features in one window (a CAD edge with another edge a narrow face away): the whole
// rib's corners are split into bends at planar stretches (corners turning by less than
// 0.01 x min_turning) that touch a sharp corner (>= 60 degrees) or are longer than twice the
// default spread, and at flat gaps (consecutive significant corners, turning by at least 1% of
// the window's net turning, more than three mean corner spacings apart, with both sides turning
// by 60 degrees or more, or the groups on either side turning the opposite ways by 15 degrees or
// more: an aliased edge beside another one, a concave step beside a convex edge); each bend is
// clipped to the window, and the crest is that of the bend nearest the centre turning by at
// least min_turning (ties: the one turning more). Where nothing separates (blends, scans, an
// aliased crease alone) the bend is the whole window, as above. The other bends of the rib that
// turn by a quarter of the crest's within a gap's length, beyond a gap's length from it, are
// recorded as Trajectory::neighbour_below / _above. Within the bend, an isolated sharp corner
// (>= 60 degrees, its neighbours within the spread turning by less than a quarter of it, each
// and in sum) is the crest itself: a sharp edge beside a faceted curved face (a cone meeting a
// plate) would otherwise pull the half-turning point off the edge.
// When `partial` is given and a rib fails, it receives the crests found before that rib (its
// size is the failing rib's index) before the error is thrown on.
Trajectory crest_trajectory(const Ribs& ribs, const Crest& crest, Trajectory* partial = nullptr);

// through: see above. On rib i, the root of f(s) = plane_i.signed_distance(curve(s)) nearest
// the station (roots bracketed on a fine sampling of the curve, refined by bisection), projected
// with Rib::nearest_u. Throws GeometryError when the curve does not meet a rib's plane, or meets
// it farther than the reach from the rib (naming the rib); ArgumentError for fewer than
// 2 points; make_backbone's errors for coincident consecutive points.
Trajectory through_trajectory(const Ribs& ribs, const Through& through);

// The checks of a criterion's own parameters that its function above makes first (crest: a
// negative or non-finite window, min_turning or spread; through: fewer than 2 points), for a
// caller that builds the criterion before there are ribs to use it on. Throw ArgumentError.
void check_criterion(const Crest& crest);
void check_criterion(const Through& through);

// What a caller warns of when an offset was stopped before another feature
// (Trajectory::clamped not empty): "offset(0.05, from = crest()): stopped before another feature
// beside it on 7 ribs (19-25), which makes the grid narrower there".
std::string clamped_message(const Trajectory& trajectory);

// The dispatch: the criterion's function above (`mesh` is used by orthogonal only).
Trajectory trajectory(const Mesh& mesh, const Ribs& ribs, const Criterion& criterion);

}  // namespace fishbone::geom
