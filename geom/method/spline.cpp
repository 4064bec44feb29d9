#include "geom/method/spline.h"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geom/mesh/errors.h"

namespace fishbone::geom {

namespace {

void check_knots(const std::vector<double>& knots, std::size_t values) {
  if (knots.size() < 2) throw ArgumentError("knots", "cubic spline: needs at least 2 knots");
  if (values != knots.size())
    throw ArgumentError("values", "cubic spline: needs one value per knot");
  for (std::size_t i = 0; i + 1 < knots.size(); ++i)
    if (!(knots[i] < knots[i + 1]))
      throw ArgumentError("knots", "cubic spline: knots must increase strictly (knot " +
                                       std::to_string(i + 1) + ")");
}

using Sparse = Eigen::SparseMatrix<double>;

// Reinsch's system (R + lambda Q^T Q) gamma = Q^T p for the second derivatives gamma, and the
// fitted values p - lambda Q gamma (p itself when interpolating), one column per coordinate.
struct Reinsch {
  Eigen::MatrixXd fitted, gamma;
};

Reinsch solve_reinsch(const Sparse& q, const Sparse& r, const std::vector<Vec3>& points,
                      double lambda, const char* what) {
  Eigen::MatrixXd y(static_cast<int>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int c = 0; c < 3; ++c) y(static_cast<int>(i), c) = points[i][c];
  const Sparse system = Sparse(r + lambda * Sparse(q.transpose() * q));
  Eigen::SimplicialLDLT<Sparse> solver(system);
  if (solver.info() != Eigen::Success)
    throw ArgumentError("knots", std::string(what) + ": the knot spacing is degenerate");
  const Eigen::MatrixXd rhs = q.transpose() * y;
  Reinsch result;
  result.gamma = solver.solve(rhs);
  result.fitted = lambda == 0 ? y : Eigen::MatrixXd(y - lambda * (q * result.gamma));
  return result;
}

Vec3 row_of(const Eigen::MatrixXd& m, std::size_t i) {
  const int row = static_cast<int>(i);
  return Vec3(m(row, 0), m(row, 1), m(row, 2));
}

}  // namespace

CubicSpline3::CubicSpline3(std::vector<double> knots, std::vector<Vec3> values,
                           const std::vector<Vec3>& second_derivatives)
    : knots_(std::move(knots)), values_(std::move(values)) {
  check_knots(knots_, values_.size());
  if (second_derivatives.size() != knots_.size())
    throw ArgumentError("second_derivatives", "cubic spline: needs one second derivative per knot");
  const std::size_t intervals = knots_.size() - 1;
  slope_.resize(intervals);
  half_curvature_.resize(intervals);
  cubic_.resize(intervals);
  for (std::size_t i = 0; i < intervals; ++i) {
    const double h = knots_[i + 1] - knots_[i];
    const Vec3& m0 = second_derivatives[i];
    const Vec3& m1 = second_derivatives[i + 1];
    slope_[i] = (values_[i + 1] - values_[i]) / h - h * (2.0 * m0 + m1) / 6.0;
    half_curvature_[i] = 0.5 * m0;
    cubic_[i] = (m1 - m0) / (6.0 * h);
  }
}

std::size_t CubicSpline3::interval_of(double x) const {
  // upper_bound finds the first knot > x; the interval starts one before it.
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), x);
  const std::ptrdiff_t index = (it - knots_.begin()) - 1;
  const std::ptrdiff_t last = static_cast<std::ptrdiff_t>(knots_.size()) - 2;
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(index, 0, last));
}

Vec3 CubicSpline3::position(double x) const {
  if (x >= knots_.back()) return values_.back();
  if (x <= knots_.front()) return values_.front();
  const std::size_t i = interval_of(x);
  const double dx = x - knots_[i];
  return values_[i] + dx * (slope_[i] + dx * (half_curvature_[i] + dx * cubic_[i]));
}

Vec3 CubicSpline3::derivative(double x) const {
  x = std::clamp(x, knots_.front(), knots_.back());
  const std::size_t i = interval_of(x);
  const double dx = x - knots_[i];
  return slope_[i] + dx * (2.0 * half_curvature_[i] + dx * 3.0 * cubic_[i]);
}

Vec3 CubicSpline3::second_derivative(double x) const {
  x = std::clamp(x, knots_.front(), knots_.back());
  const std::size_t i = interval_of(x);
  const double dx = x - knots_[i];
  return 2.0 * half_curvature_[i] + 6.0 * dx * cubic_[i];
}

Vec3 CubicSpline3::third_derivative(double x) const {
  return 6.0 * cubic_[interval_of(x)];
}

CubicSpline3 natural_smoothing_spline(const std::vector<double>& knots,
                                      const std::vector<Vec3>& points, double lambda) {
  check_knots(knots, points.size());
  if (!(lambda >= 0) || !std::isfinite(lambda))
    throw ArgumentError("weight", "smoothing spline: the weight must be finite and >= 0");
  const std::size_t n = knots.size();
  std::vector<Vec3> second(n, Vec3(0, 0, 0));
  if (n == 2) return CubicSpline3(knots, points, second);  // a straight segment: nothing to smooth

  // Unknowns gamma_j = S''(x_j) at the interior knots j = 1 .. n-2 (column j-1 of Q and R).
  const int interior = static_cast<int>(n - 2);
  std::vector<double> h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) h[i] = knots[i + 1] - knots[i];

  Sparse q(static_cast<int>(n), interior);  // n x (n-2), three entries per column
  Sparse r(interior, interior);             // tridiagonal
  std::vector<Eigen::Triplet<double>> q_entries, r_entries;
  for (int j = 0; j < interior; ++j) {
    const double h0 = h[static_cast<std::size_t>(j)];
    const double h1 = h[static_cast<std::size_t>(j) + 1];
    q_entries.emplace_back(j, j, 1.0 / h0);
    q_entries.emplace_back(j + 1, j, -1.0 / h0 - 1.0 / h1);
    q_entries.emplace_back(j + 2, j, 1.0 / h1);
    r_entries.emplace_back(j, j, (h0 + h1) / 3.0);
    if (j + 1 < interior) {
      r_entries.emplace_back(j, j + 1, h1 / 6.0);
      r_entries.emplace_back(j + 1, j, h1 / 6.0);
    }
  }
  q.setFromTriplets(q_entries.begin(), q_entries.end());
  r.setFromTriplets(r_entries.begin(), r_entries.end());

  const Reinsch solved = solve_reinsch(q, r, points, lambda, "smoothing spline");
  std::vector<Vec3> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = row_of(solved.fitted, i);
  for (std::size_t j = 0; j + 2 < n; ++j) second[j + 1] = row_of(solved.gamma, j);
  return CubicSpline3(knots, std::move(values), second);
}

CubicSpline3 periodic_smoothing_spline(const std::vector<double>& knots,
                                       const std::vector<Vec3>& points, double lambda) {
  const std::size_t n = points.size();
  if (n < 3) throw ArgumentError("points", "periodic spline: needs at least 3 points");
  if (knots.size() != n + 1)
    throw ArgumentError("knots", "periodic spline: needs one knot per point and a closing knot");
  std::vector<Vec3> closed_values(points);
  closed_values.push_back(points.front());
  check_knots(knots, closed_values.size());
  if (!(lambda >= 0) || !std::isfinite(lambda))
    throw ArgumentError("smoothing", "smoothing spline: the weight must be finite and >= 0");

  // Unknowns gamma_j = S''(x_j) at every knot j = 0 .. n-1 (knot n is knot 0 again); interval j
  // runs from knot j to knot j + 1 and has length h_j, interval n - 1 closes the curve.
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = knots[i + 1] - knots[i];
  const int size = static_cast<int>(n);
  const auto cyclic = [size](std::size_t j, int step) {
    return (static_cast<int>(j) + size + step) % size;
  };
  Sparse q(size, size), r(size, size);
  std::vector<Eigen::Triplet<double>> q_entries, r_entries;
  for (std::size_t j = 0; j < n; ++j) {
    const double h0 = h[(j + n - 1) % n];  // the interval ending at knot j
    const double h1 = h[j];                // the interval starting there
    const int column = static_cast<int>(j);
    q_entries.emplace_back(cyclic(j, -1), column, 1.0 / h0);
    q_entries.emplace_back(column, column, -1.0 / h0 - 1.0 / h1);
    q_entries.emplace_back(cyclic(j, 1), column, 1.0 / h1);
    r_entries.emplace_back(column, column, (h0 + h1) / 3.0);
    r_entries.emplace_back(column, cyclic(j, 1), h1 / 6.0);
    r_entries.emplace_back(cyclic(j, 1), column, h1 / 6.0);
  }
  q.setFromTriplets(q_entries.begin(), q_entries.end());
  r.setFromTriplets(r_entries.begin(), r_entries.end());

  const Reinsch solved = solve_reinsch(q, r, points, lambda, "periodic spline");
  std::vector<Vec3> values(n + 1), second(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    values[i] = row_of(solved.fitted, i);
    second[i] = row_of(solved.gamma, i);
  }
  values[n] = values[0];
  second[n] = second[0];
  return CubicSpline3(knots, std::move(values), second);
}

}  // namespace fishbone::geom
