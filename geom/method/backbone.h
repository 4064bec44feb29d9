#pragma once
// The backbone and its stations (paper, section 4: "we first construct a backbone curve T0 that is
// approximately aligned along the feature"; "the backbone is sampled either uniformly or with a
// curvature-dependent step width"; DESIGN.md, "Backbone").
//
// A backbone is a C2 cubic spline through the picked points (interpolate) or near them
// (approximate: Reinsch's smoothing spline), parameterised by chord length and then
// reparameterised by arc length s in [0, length()]. It need not lie on the surface.
// End conditions are natural (zero second derivative at both ends), see geom/method/spline.h.
// A closed backbone (BackboneOptions::closed) is the periodic spline instead: C2 all round, the
// last point joined to the first by the same kind of arc, s taken modulo length().
//
// Arc length is integrated per spline interval by adaptive 16-point Gauss-Legendre quadrature and
// inverted by safeguarded Newton iteration; s -> position is accurate to about 1e-15 relative
// (the tests pin 1e-12).
//
// A Backbone is an immutable value (a few vectors): cheap to share, safe to copy.

#include <cstddef>
#include <variant>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/surface_point.h"
#include "geom/method/spline.h"

namespace fishbone::geom {

enum class BackboneFit { interpolate, approximate };

struct BackboneOptions {
  BackboneFit fit = BackboneFit::interpolate;
  // approximate only: the weight of the bending penalty, dimensionless (>= 0; 0 = interpolate).
  // The spline minimises  sum_i |p_i - f(x_i)|^2 + smoothing * h^3 * integral |f''|^2 dx  over
  // the chord parameter x, with h the mean chord between consecutive points, so the same weight
  // gives the same shape at any scale and any point spacing. On noisy points along a line
  // (tests/test_backbone.cpp): 0.01 moves the curve by about a tenth of the noise, 1 halves the
  // scatter about the true line, and the curve tends to the least-squares line as the weight
  // grows (1e9: within 1e-6).
  double smoothing = 0;
  // A closed loop (a rim): the periodic spline through (or near) the points, C2 where it joins
  // itself; arc length is taken modulo length() and stations do not repeat the first one. At
  // least 3 points; a last point repeating the first (a user closing the list by hand) is
  // dropped. A periodic curve without bending has no extent, so a large smoothing shrinks a
  // closed loop towards its points' centroid (n points on a circle of radius R: about
  // R / (1 + smoothing (2 pi / n)^4)) where an open one tends to a line.
  bool closed = false;
};

class Backbone {
 public:
  // Arc length of the whole curve (> 0).
  double length() const { return length_; }
  // Whether the curve is a closed loop (BackboneOptions::closed).
  bool closed() const { return options_.closed; }
  // s mapped onto the curve: clamped to [0, length()] when open; modulo length() into
  // [0, length()) when closed.
  double wrap(double s) const;
  // Point, unit tangent and curvature at arc length s (wrapped as above).
  Vec3 position(double s) const;
  Vec3 tangent(double s) const;
  double curvature(double s) const;

  // The chord parameter of the underlying spline at arc length s, and back.
  double parameter(double s) const;
  double arc_length(double parameter) const;

  // The points the backbone was made from (interpolated or approximated) and the arc length of
  // the curve at the parameter of point i (position(point_arc_length(i)) is point i within
  // rounding when interpolating).
  const std::vector<Vec3>& points() const { return points_; }
  double point_arc_length(std::size_t i) const { return arc_length(spline_.knot(i)); }
  const CubicSpline3& spline() const { return spline_; }
  const BackboneOptions& options() const { return options_; }

 private:
  friend Backbone make_backbone(const std::vector<Vec3>& points, const BackboneOptions& options);
  Backbone(std::vector<Vec3> points, BackboneOptions options, CubicSpline3 spline);

  std::vector<Vec3> points_;
  BackboneOptions options_;
  CubicSpline3 spline_;
  // Arc-length table: breaks_ are chord parameters (every knot among them), cumulative_[k] the
  // arc length at breaks_[k]; between two breaks the quadrature has converged.
  std::vector<double> breaks_;
  std::vector<double> cumulative_;
  double length_ = 0;
};

// The backbone through (or near) `points`. At least 2 points; 2 points give the straight segment
// (closed: at least 3 distinct points, the last one joined to the first).
// Throws GeometryError when two consecutive points coincide (naming them: "through[3] coincides
// with through[2] at (x, y, z)"), or when smoothing collapses the curve to a point;
// ArgumentError for fewer than 2 points, non-finite coordinates, a negative or non-finite
// smoothing, or smoothing != 0 with fit = interpolate; GeometryError for a closed backbone with
// fewer than 3 points ("a closed backbone needs at least 3 points ...") or whose closing chord
// (last point to first) is more than twice the longest other chord ("the picks do not go round
// the loop ...": they cover part of it, and the curve would cut across the gap).
Backbone make_backbone(const std::vector<Vec3>& points, const BackboneOptions& options);

// A picked point: a free position, or a point of the mesh (vertex, edge point or face point with
// barycentric coordinates; see geom/mesh/surface_point.h).
using Pick = std::variant<Vec3, SurfacePoint>;

// The positions of the picks on `mesh`. Throws GeometryError naming the pick ("through[2]: vertex
// 12345 is not a vertex of the mesh (it has 1000 vertices)") for a handle outside the mesh or
// barycentric coordinates / edge parameter out of range.
std::vector<Vec3> resolve_picks(const Mesh& mesh, const std::vector<Pick>& picks);

// ---------------------------------------------------------------------------------------------
// Stations: where ribs are cut. Each station's cutting plane passes through `position` with
// normal `tangent`.

struct Station {
  double t = 0;  // normalised arc length s / length(), in [0, 1]
  double s = 0;  // arc length along the backbone
  Vec3 position{0, 0, 0};
  Vec3 tangent{0, 0, 0};  // unit backbone tangent = the cutting plane's normal
};

struct StationSpec {
  enum class Mode { count, step, adaptive };
  Mode mode = Mode::count;
  // count: n >= 2 stations uniform in arc length, both ends included (closed: n >= 3, no end).
  std::size_t count = 2;
  // step: h > 0. The backbone is split into n = ceil(length / h) equal intervals (a length within
  // 1e-9 relative of a multiple of h does not add an interval), stations at both ends: the
  // actual spacing is length / n <= h, as close to h as an equal split allows.
  double step = 0;
  // adaptive: the tangent turns by at most `angle_degrees` (> 0) between consecutive stations,
  // with spacing between min_step and max_step (0 = derived: length / 1000 and length / 10).
  // min_step wins over the angle where the backbone bends too sharply for both.
  double angle_degrees = 0;
  double min_step = 0;
  double max_step = 0;

  static StationSpec by_count(std::size_t n);
  static StationSpec by_step(double h);
  static StationSpec adaptive(double angle_degrees, double min_step = 0, double max_step = 0);
};

// Stations along `backbone`, ordered by s, the first at s = 0 and the last at s = length().
// On a closed backbone the station at s = length() would repeat the first, so it is left out:
// count n gives n stations at s = length() * k / n (n >= 3), step and adaptive split the loop
// into the same intervals as an open curve of the same length and put one station at the start
// of each (at least 3), so the spacing between the last station and the first is that of the
// others.
// Adaptive placement equalises the integral of the density
//   rho(s) = clamp(curvature(s) / angle, 1 / max_step, 1 / min_step)
// over the intervals, so each interval turns by <= angle (radians) while no step exceeds
// max_step. Throws ArgumentError for count < 2 (< 3 closed), step <= 0, angle <= 0,
// non-finite values, or min_step > max_step.
std::vector<Station> place_stations(const Backbone& backbone, const StationSpec& spec);

}  // namespace fishbone::geom
