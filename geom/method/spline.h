#pragma once
// Natural cubic splines in 3D over a strictly increasing knot sequence: the interpolating spline
// and the penalised smoothing spline of Reinsch (1967), which the backbone is built from
// (paper, section 4: "The backbone curve is then generated automatically by smoothly interpolating
// or approximating these points"; DESIGN.md, "Backbone").
//
// Closed curves use the periodic spline instead (periodic_smoothing_spline below).
//
// End conditions are natural (second derivative zero at both ends). That is the condition the
// minimiser of the smoothing functional satisfies for every weight, so the smoothing spline with
// weight 0 *is* the interpolating spline (one code path), and the weight varies it continuously.

#include <cstddef>
#include <vector>

#include "geom/mesh/mesh.h"

namespace fishbone::geom {

// A C2 piecewise cubic curve x -> R^3 on [knots.front(), knots.back()], one cubic per knot
// interval, stored as power-basis coefficients about the interval's left knot.
class CubicSpline3 {
 public:
  // The natural spline with `values` at `knots` and `second_derivatives` there (the end ones must
  // be zero for a natural spline; any values give a C2 spline). Preconditions: at least 2 knots,
  // strictly increasing, sizes equal. Throws ArgumentError otherwise.
  CubicSpline3(std::vector<double> knots, std::vector<Vec3> values,
               const std::vector<Vec3>& second_derivatives);

  std::size_t knot_count() const { return knots_.size(); }
  double knot(std::size_t i) const { return knots_[i]; }
  double start() const { return knots_.front(); }
  double end() const { return knots_.back(); }
  // The spline's value at knot i (exact: the stored coefficient).
  const Vec3& value_at_knot(std::size_t i) const { return values_[i]; }

  // Index of the interval [knot(i), knot(i+1)] holding x (x clamped to the domain); a knot
  // belongs to the interval that starts there, the last knot to the last interval.
  std::size_t interval_of(double x) const;

  // Value and derivatives at x (clamped to the domain). position(knot(i)) == value_at_knot(i)
  // exactly for every knot.
  Vec3 position(double x) const;
  Vec3 derivative(double x) const;
  Vec3 second_derivative(double x) const;
  Vec3 third_derivative(double x) const;

 private:
  std::vector<double> knots_;
  std::vector<Vec3> values_;          // a_i
  std::vector<Vec3> slope_;           // b_i
  std::vector<Vec3> half_curvature_;  // c_i = S''(x_i) / 2
  std::vector<Vec3> cubic_;           // d_i
};

// The natural cubic smoothing spline of Reinsch: per coordinate, the minimiser over C2 functions f
// of  sum_i |p_i - f(x_i)|^2 + lambda * integral |f''(x)|^2 dx.  lambda = 0 interpolates the
// points; lambda -> infinity tends to the least-squares straight line. Solved as
// (R + lambda Q^T Q) gamma = Q^T p, values = p - lambda Q gamma (Green & Silverman 1994, 2.3),
// with Eigen's sparse LDL^T (the matrix is pentadiagonal, symmetric positive definite).
// Preconditions: knots strictly increasing, at least 2, one point per knot, lambda >= 0 and
// finite. Throws ArgumentError otherwise.
CubicSpline3 natural_smoothing_spline(const std::vector<double>& knots,
                                      const std::vector<Vec3>& points, double lambda);

// The periodic cubic smoothing spline: the same functional over periodic C2 functions with
// period knots.back() - knots.front(), for a closed curve through (or near) n points. `knots`
// has n + 1 entries, strictly increasing: knot k is the parameter of point k (k < n) and the
// last knot closes the curve, back at point 0. Solved as the natural one with Q and R cyclic
// (every knot an unknown, R + lambda Q^T Q positive definite). lambda = 0 interpolates: the
// periodic C2 interpolating spline. The result has n + 1 knots, value_at_knot(n) ==
// value_at_knot(0) bit for bit, and its first and second derivatives agree at both ends (to
// rounding). Preconditions: at least 3 points, knots strictly increasing, knots.size() ==
// points.size() + 1, lambda >= 0 and finite. Throws std::invalid_argument otherwise.
CubicSpline3 periodic_smoothing_spline(const std::vector<double>& knots,
                                       const std::vector<Vec3>& points, double lambda);

}  // namespace fishbone::geom
