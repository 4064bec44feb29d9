#include "geom/profile/reshape.h"

#include <fmt/format.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/number_format.h"
#include "geom/method/grid_folds.h"
#include "geom/method/rib_range.h"
#include "geom/method/surface_fit.h"
#include "geom/profile/profile_internal.h"

namespace fishbone::geom {

namespace {

// ---------------------------------------------------------------------------------------------
// Inputs

void check_sources(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                   const ReshapeOptions& options) {
  if (grid.ring)
    throw GeometryError(
        "reshape: the grid is a ring grid (whole closed ribs): a profile needs a rib segment with "
        "outer parts on both sides; resample an open grid between two trajectories");
  check_grid_sources(mesh, ribs, grid, "reshape", options.mesh_identity);
}

// Rib i of the grid as seen from the columns: u0 at column 0, u1 at column m - 1.
struct RowSpan {
  double u0 = 0;
  double u1 = 0;
  double fraction(double u) const { return (u - u0) / (u1 - u0); }
};

RowSpan row_span(const Grid& grid, std::size_t i) {
  return RowSpan{grid.at(i, 0).u, grid.at(i, grid.sample_count - 1).u};
}

void check_inner(const Grid& grid, std::size_t i, double u, const char* name) {
  const RowSpan row = row_span(grid, i);
  const double f = row.fraction(u);
  if (f > 0 && f < 1) return;
  throw GeometryError(fmt::format(
      "reshape: trajectory {} lies outside the grid on rib {} (u = {:.6g}; the grid covers u in "
      "[{:.6g}, {:.6g}] there): a and b must be inner trajectories, strictly between the grid's "
      "boundary columns",
      name, i, u, std::min(row.u0, row.u1), std::max(row.u0, row.u1)));
}

// The outer parts must still be on the source: an earlier reshape's edit there has no rib to
// fit tangents to or to resample.
void check_outer_on_source(const Grid& grid, std::size_t i, double a, double b) {
  const RowSpan row = row_span(grid, i);
  for (std::size_t j = 0; j < grid.sample_count; ++j) {
    const GridSample& sample = grid.at(i, j);
    const double f = row.fraction(sample.u);
    if (is_on_source(sample) || (f > row.fraction(a) && f < row.fraction(b))) continue;
    throw GeometryError(fmt::format(
        "reshape: rib {}: sample {} lies outside trajectories a and b but was edited by an "
        "earlier reshape (it is not on the source mesh): the outer parts must lie on the source; "
        "reshape the original grid, or choose inner trajectories that contain the earlier edit",
        i, j));
  }
}

void check_trajectories(const Grid& grid, std::span<const double> a, std::span<const double> b) {
  check_trajectory_values(a, grid.rib_count, "a", "reshape");
  check_trajectory_values(b, grid.rib_count, "b", "reshape");
  for (std::size_t i = 0; i < grid.rib_count; ++i) {
    check_inner(grid, i, a[i], "a");
    check_inner(grid, i, b[i], "b");
    const RowSpan row = row_span(grid, i);
    if (!(row.fraction(a[i]) < row.fraction(b[i])))
      throw GeometryError(fmt::format(
          "reshape: trajectories a and b cross or coincide on rib {} (a at u = {:.6g}, b at u = "
          "{:.6g}; the grid's columns run from u = {:.6g} to {:.6g}): a must lie between the "
          "grid's first column and b on every rib",
          i, a[i], b[i], row.u0, row.u1));
    check_outer_on_source(grid, i, a[i], b[i]);
  }
}

// ---------------------------------------------------------------------------------------------
// Tangents

// The rib polyline from u_from to u_to (in that order), both ends included.
std::vector<Vec3> rib_polyline(const Rib& rib, double u_from, double u_to) {
  std::vector<Vec3> points{rib.position_at(u_from)};
  for (const RibStep& step : rib_points_between(rib, u_from, u_to))
    points.push_back(rib.points[step.point].position);
  points.push_back(rib.position_at(u_to));
  return points;
}

// Direction of the least-squares line through a polyline taken as a continuous curve (every
// segment weighted by its length, so the fit does not depend on how densely the mesh cuts the
// rib), oriented from the polyline's first point towards its last. On a straight rib piece the
// fit is the line itself to rounding; on a noisy faceted rib it averages the facets out.
// Returns a zero vector for a polyline without length.
Vec2 fitted_direction(const std::vector<Vec2>& points) {
  double total = 0;
  Vec2 centroid(0, 0);
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const double length = (points[k + 1] - points[k]).norm();
    total += length;
    centroid += (0.5 * length) * (points[k] + points[k + 1]);
  }
  if (!(total > 0)) return Vec2(0, 0);
  centroid /= total;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const double length = (points[k + 1] - points[k]).norm();
    const Vec2 p = points[k] - centroid, q = points[k + 1] - centroid;
    // Integrals over the segment of x^2, xy, y^2 with x = p + s (q - p), s in [0, 1].
    sxx += length * (p[0] * p[0] + p[0] * q[0] + q[0] * q[0]) / 3;
    syy += length * (p[1] * p[1] + p[1] * q[1] + q[1] * q[1]) / 3;
    sxy += length * (2 * p[0] * p[1] + p[0] * q[1] + q[0] * p[1] + 2 * q[0] * q[1]) / 6;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  Vec2 direction(std::cos(angle), std::sin(angle));
  if (OpenMesh::dot(direction, points.back() - points.front()) < 0) direction = -direction;
  return direction;
}

// A side's tangent at the trajectory and the rib's signed curvature there (+ counter-clockwise
// along the rib's direction of travel, towards P1 before it and away from P2 after it).
struct SideFit {
  Vec2 tangent{1, 0};
  double curvature = 0;
};

// Visits 3-point Gauss-Legendre points of every segment of the polyline with their weights (the
// segment's length x the node's weight): exact for the degree-4 integrands of the normal
// equations below.
template <typename Visit>
void gauss_points(const std::vector<Vec2>& points, Visit&& visit) {
  constexpr std::array<double, 3> nodes{0.11270166537925831, 0.5, 0.88729833462074169};
  constexpr std::array<double, 3> weights{5.0 / 18, 8.0 / 18, 5.0 / 18};
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const double length = (points[k + 1] - points[k]).norm();
    for (std::size_t g = 0; g < 3; ++g)
      visit(points[k] + nodes[g] * (points[k + 1] - points[k]), length * weights[g]);
  }
}

// The polyline's samples (its Gauss points, arc-length weighted) in the frame of the fitted
// line: x along `direction` from `at`, scaled by the polyline's extent so the normal equations
// stay well conditioned, y across; and the normal equations of the least-squares parabola
// y = c0 + c1 x + c2 x^2 through them. An extent of 0: no extent along `direction`, nothing else
// filled.
struct ParabolaSystem {
  double extent = 0;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  std::vector<std::array<double, 3>> samples;  // x, y, weight
};

ParabolaSystem parabola_system(const std::vector<Vec2>& points, const Vec2& at,
                               const Vec2& direction) {
  ParabolaSystem system;
  const Vec2 across(-direction[1], direction[0]);
  for (const Vec2& p : points)
    system.extent = std::max(system.extent, std::abs(OpenMesh::dot(p - at, direction)));
  if (!(system.extent > 0)) return system;
  gauss_points(points, [&](const Vec2& point, double weight) {
    const Vec2 p = point - at;
    const double x = OpenMesh::dot(p, direction) / system.extent, y = OpenMesh::dot(p, across);
    const Eigen::Vector3d basis(1, x, x * x);
    system.normal += weight * (basis * basis.transpose());
    system.right += (weight * y) * basis;
    system.samples.push_back({x, y, weight});
  });
  return system;
}

// The least-squares parabola y = c0 + c1 x + c2 x^2 through the polyline (continuous, arc-length
// weighted), in the frame of the fitted line: x along `direction` from `at`, y across; its
// tangent and curvature at x = 0. Exact on a straight piece (c2 = 0) and on a circle up to
// O((kappa L)^2), where the line's direction is off by about kappa L / 2 (it is the chord's, not
// the end tangent's).
SideFit parabola_fit(const std::vector<Vec2>& points, const Vec2& at, const Vec2& direction) {
  const ParabolaSystem system = parabola_system(points, at, direction);
  if (!(system.extent > 0)) return SideFit{direction, 0};
  const Eigen::Vector3d c = system.normal.ldlt().solve(system.right);
  if (!c.allFinite()) return SideFit{direction, 0};
  const double slope = c[1] / system.extent, second = 2 * c[2] / (system.extent * system.extent);
  const Vec2 across(-direction[1], direction[0]);
  return SideFit{(direction + slope * across).normalized(),
                 second / std::pow(1 + slope * slope, 1.5)};
}

// The 95% quantile of F(1, d) = t(d)^2 at 97.5%: a table up to 10 degrees of freedom, beyond it
// the Cornish-Fisher expansion of t about the normal's 1.959964 (within 1e-3 of the table there).
double f_quantile_95(double d) {
  constexpr std::array<double, 10> t{12.706, 4.303, 3.182, 2.776, 2.571,
                                     2.447,  2.365, 2.306, 2.262, 2.228};
  if (d < 10.5) {
    const double q = t[static_cast<std::size_t>(std::clamp(std::lround(d), 1L, 10L)) - 1];
    return q * q;
  }
  const double z = 1.959964, z3 = z * z * z, z5 = z3 * z * z;
  const double q = z + (z3 + z) / (4 * d) + (5 * z5 + 16 * z3 + 3 * z) / (96 * d * d);
  return q * q;
}

// Whether the parabola's quadratic term is significant: the F-test of the parabola against the
// line y = c0 + c1 x (both least squares in the same frame, continuous, arc-length weighted),
//   F = (RSS_line - RSS_parabola) / (RSS_parabola / (n - 3)),
// n the polyline's points (the rib's crossings of the mesh's edges), against the F(1, n - 3)
// quantile at 95%. The crossings are not independent (two or three per mesh spacing interpolate
// the same vertices), so the test overstates F on noise: on a noisy flat it keeps the parabola on
// many ribs, its rms error about 0.7 of the parabola's, twice the line's (docs/reshape.md). A
// curved side, which the parabola fits nearly exactly, keeps it. Continuous residual integrals
// stand for the sums over the points (their common scale, length / n, cancels in the ratio). A
// parabola that fits exactly where the line does not (a faceted circle up to its facets) is
// significant; with no degree of freedom left (n <= 3: two rib segments) the test is taken with one
// (F > 161).
bool quadratic_significant(const std::vector<Vec2>& points, const Vec2& at, const Vec2& direction) {
  const ParabolaSystem system = parabola_system(points, at, direction);
  if (!(system.extent > 0)) return false;
  const Eigen::Vector3d c = system.normal.ldlt().solve(system.right);
  const Eigen::Vector2d l =
      system.normal.topLeftCorner<2, 2>().ldlt().solve(system.right.head<2>());
  if (!c.allFinite() || !l.allFinite()) return false;
  double rss_line = 0, rss_parabola = 0;
  for (const auto& [x, y, weight] : system.samples) {
    const double line = y - (l[0] + l[1] * x), parabola = y - (c[0] + c[1] * x + c[2] * x * x);
    rss_line += weight * line * line;
    rss_parabola += weight * parabola * parabola;
  }
  if (!(rss_line > 0)) return false;  // the line is exact: nothing left to explain
  const double n = static_cast<double>(points.size());
  const double explained = std::max(0.0, rss_line - rss_parabola);
  const double freedom = std::max(1.0, n - 3);
  return explained * freedom > f_quantile_95(freedom) * rss_parabola;
}

// The least-squares circle through the polyline (continuous, arc-length weighted; Kasa's
// algebraic fit x^2 + y^2 + D x + E y + F = 0 in the frame of the fitted line, scaled by the
// polyline's extent): its tangent and signed curvature at the circle's point nearest `at`.
// Exact on a circular outer part (the parabola is not: O((kappa L)^2)); a side of sharp(sides =
// "curved") is fitted so. Nothing where the fit is degenerate or its radius beyond 1e6 extents
// (a straight outer part: the parabola's figures stand).
std::optional<SideFit> circle_fit(const std::vector<Vec2>& points, const Vec2& at,
                                  const Vec2& direction) {
  const Vec2 across(-direction[1], direction[0]);
  double extent = 0;
  for (const Vec2& p : points) extent = std::max(extent, (p - at).norm());
  if (!(extent > 0)) return std::nullopt;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  gauss_points(points, [&](const Vec2& point, double weight) {
    const Vec2 p = point - at;
    const double x = OpenMesh::dot(p, direction) / extent, y = OpenMesh::dot(p, across) / extent;
    const Eigen::Vector3d basis(x, y, 1);
    normal += weight * (basis * basis.transpose());
    right -= (weight * (x * x + y * y)) * basis;
  });
  const Eigen::Vector3d c = normal.ldlt().solve(right);
  if (!c.allFinite()) return std::nullopt;
  const Vec2 centre(-0.5 * c[0], -0.5 * c[1]);
  const double squared = centre.sqrnorm() - c[2];
  if (!(squared > 0) || !(squared < 1e12) || !(centre.norm() > 0)) return std::nullopt;
  const double radius = std::sqrt(squared);
  const Vec2 out = -centre / centre.norm();  // from the centre towards `at`
  Vec2 tangent(-out[1], out[0]);
  if (tangent[0] < 0) tangent = -tangent;
  // Travelling along the tangent, the centre lies to the left: counter-clockwise, + curvature.
  const double sense = tangent[0] * (-out[1]) - tangent[1] * (-out[0]) > 0 ? 1.0 : -1.0;
  return SideFit{(tangent[0] * direction + tangent[1] * across).normalized(),
                 sense / (radius * extent)};
}

// Where the outer parts of a rib are read: the rib on the faces, or for a grid on a smooth fit
// (resample(..., surface = "smooth")) the fit's curve along the rib, the one its samples lie on.
struct RibSource {
  const Mesh* mesh = nullptr;
  const Rib* rib = nullptr;
  std::optional<RibFitCurve> fit;

  Vec3 position(double u) const { return fit ? fit->position_at(u) : rib->position_at(u); }
  GridSample sample(double u) const {
    return GridSample{u, position(u), surface_point_at(*mesh, *rib, u)};
  }
  std::vector<Vec3> polyline(double u_from, double u_to) const {
    return fit ? fit->points(u_from, u_to, 4) : rib_polyline(*rib, u_from, u_to);
  }
  // The u of `intervals` samples at equal arc length after u_from (excluded) up to u_to
  // (included, exactly).
  std::vector<double> outer_u(double u_from, double u_to, std::size_t intervals) const {
    if (fit) return fit->equal_arc(u_from, u_to, intervals);
    std::vector<double> u;
    for (std::size_t k = 1; k <= intervals; ++k) {
      const double s = static_cast<double>(k) / static_cast<double>(intervals);
      u.push_back(k == intervals ? u_to : (1.0 - s) * u_from + s * u_to);
    }
    return u;
  }
};

std::vector<RibSource> rib_sources(const Mesh& mesh, const Ribs& ribs, const Grid& grid) {
  std::vector<RibSource> sources(grid.rib_count);
  for (std::size_t i = 0; i < grid.rib_count; ++i) {
    sources[i].mesh = &mesh;
    sources[i].rib = &ribs.ribs[i];
    if (grid.surface != GridSurface::smooth) continue;
    const double a = grid.at(i, 0).u, b = grid.at(i, grid.sample_count - 1).u;
    sources[i].fit.emplace(mesh, ribs.ribs[i], grid.planes[i], std::min(a, b), std::max(a, b),
                           grid.fit.radius, grid.fit.options);
  }
  return sources;
}

SideFit outer_fit(const RibPlane& plane, const RibSource& source, double u_from, double u_to,
                  std::size_t i, const char* which, TangentFit fit, bool ends_at_trajectory,
                  bool curved) {
  std::vector<Vec2> points;
  for (const Vec3& p : source.polyline(u_from, u_to)) points.push_back(to_plane_point(plane, p));
  const Vec2 direction = fitted_direction(points);
  if (direction.sqrnorm() == 0)
    throw GeometryError(fmt::format(
        "reshape: rib {}: the outer part {} has no length (u from {:.6g} to {:.6g}): no tangent "
        "to fit there; move the inner trajectory away from the grid's boundary",
        i, which, u_from, u_to));
  const Vec2& at = ends_at_trajectory ? points.back() : points.front();
  SideFit side = parabola_fit(points, at, direction);
  if (curved) {
    // The circle where it agrees with the parabola: turning at most half a radian over the outer
    // part, its tangent within a quarter of that turn of the parabola's (on a circular part the
    // parabola's error is O((kappa L)^2)). On a short, noisy outer part (an aliased staircase's
    // end) the algebraic circle can be wild; the parabola stands there.
    double extent = 0;
    for (const Vec2& p : points) extent = std::max(extent, (p - at).norm());
    if (const std::optional<SideFit> circle = circle_fit(points, at, direction)) {
      const double turn = std::abs(circle->curvature) * extent;
      const double apart =
          std::atan2(std::abs(profile_detail::cross(circle->tangent, side.tangent)),
                     OpenMesh::dot(circle->tangent, side.tangent));
      if (turn <= 0.5 && apart <= 0.25 * std::max(turn, std::abs(side.curvature) * extent) + 1e-3)
        return *circle;
    }
  }
  if (fit == TangentFit::line ||
      (fit == TangentFit::automatic && !quadratic_significant(points, at, direction)))
    side.tangent = direction;
  return side;
}

// The start of the fitting window: `length` back from `u` towards `end`, at most to `end`.
double window_start(double u, double end, double length) {
  if (length <= 0 || length >= std::abs(u - end)) return end;
  return u + std::copysign(length, end - u);
}

// A side of a profile with curved sides is fitted by a circle (circle_fit), the others as the
// options say.
struct CurvedSides {
  bool first = false;
  bool last = false;
};

RibHermite rib_setup(const RibSource& source, const Grid& grid, std::size_t i, double a, double b,
                     const ReshapeOptions& options, CurvedSides curved) {
  const double tangent_length = options.tangent_length;
  const RowSpan row = row_span(grid, i);
  const Vec3 p1 = source.position(a), p2 = source.position(b);
  const Vec3 across = grid.at(i, grid.sample_count - 1).position - grid.at(i, 0).position;
  RibHermite setup;
  setup.plane = rib_plane_from_normal(p1, grid.planes[i].normal, across);
  setup.problem.start = to_plane_point(setup.plane, p1);
  setup.problem.end = to_plane_point(setup.plane, p2);
  const SideFit before =
      outer_fit(setup.plane, source, window_start(a, row.u0, tangent_length), a, i,
                "before trajectory a", options.tangent_fit, true, curved.first);
  const SideFit after = outer_fit(setup.plane, source, b, window_start(b, row.u1, tangent_length),
                                  i, "after trajectory b", options.tangent_fit, false, curved.last);
  setup.problem.start_direction = before.tangent;
  setup.problem.end_direction = after.tangent;
  setup.problem.start_curvature = before.curvature;
  setup.problem.end_curvature = after.curvature;
  return setup;
}

// ---------------------------------------------------------------------------------------------
// Profiles and their messages

std::string structure_text(const Profile& profile) {
  std::string text;
  for (const ElementSpec& element : profile.elements)
    text += (text.empty() ? "" : ", ") +
            std::string(element.kind == ElementKind::line ? "line" : "arc");
  return text;
}

void check_structures(std::span<const Profile> profiles, std::size_t ribs) {
  if (profiles.size() != ribs)
    throw ArgumentError(
        "profiles", fmt::format("reshape: {} profiles were given, one per rib is needed ({} ribs)",
                                profiles.size(), ribs));
  const Profile& first = profiles.front();
  for (std::size_t i = 1; i < profiles.size(); ++i) {
    const bool same =
        profiles[i].elements.size() == first.elements.size() &&
        std::equal(first.elements.begin(), first.elements.end(), profiles[i].elements.begin(),
                   [](const ElementSpec& x, const ElementSpec& y) { return x.kind == y.kind; });
    if (!same)
      throw ArgumentError(
          "profiles",
          fmt::format(
              "reshape: the profile on rib {} ({}) has another element structure than on rib 0 "
              "({}): "
              "the columns are allocated per element, so only the profile's numbers may vary along "
              "the feature",
              i, structure_text(profiles[i]), structure_text(first)));
  }
}

// The value of the profile's main parameter as profile_limit names it.
std::optional<double> main_value(const Profile& profile, const std::string& parameter) {
  const ElementKind kind = parameter == "width" ? ElementKind::line : ElementKind::arc;
  for (const ElementSpec& element : profile.elements) {
    const Parameter& p = kind == ElementKind::line ? element.length : element.radius;
    if (element.kind == kind && !p.is_free) return p.value;
  }
  return std::nullopt;
}

std::string rib_text(const Grid& grid, std::size_t i) {
  return fmt::format("rib {} (t = {:.4g})", i, grid.t[i]);
}

[[noreturn]] void explain_failure(const Grid& grid, std::span<const RibHermite> setups,
                                  std::span<const Profile> profiles, std::size_t i,
                                  const GeometryError& error) {
  std::optional<ProfileLimit> limit;
  try {
    limit = profile_limit(profiles[i], setups[i].problem);
  } catch (const GeometryError&) {
    limit.reset();  // no such profile solves this rib at all: the profile's message says why
  }
  const std::optional<double> value =
      limit ? main_value(profiles[i], limit->parameter) : std::nullopt;
  if (!limit || !value || !(*value > limit->largest))
    throw GeometryError(fmt::format("reshape: {}: {}", rib_text(grid, i), error.what()));
  const std::string head = fmt::format("{} {} {:.6g} does not fit on {}", profiles[i].name,
                                       limit->parameter, *value, rib_text(grid, i));
  const std::string with = limit->parameter == "r1" ? " (with each rib's r2 and angle)" : "";
  std::optional<ReshapeLimit> every;
  try {
    every = largest_fitting_value(setups, profiles);
  } catch (const GeometryError& other) {
    throw GeometryError(fmt::format("{}: the largest {} that fits this rib is {}; {}", head,
                                    limit->parameter, format_fitting(limit->largest),
                                    other.what()));
  }
  throw GeometryError(fmt::format("{}: the largest {} that fits on every rib is {}{}", head,
                                  limit->parameter, format_fitting(every->largest), with));
}

// A solved profile longer than this many times the chord between its end points has left the
// rib's neighbourhood: tangents that nearly miss each other put the corner of a sharp profile
// (or the arc of a fillet) far away. A corner between two planes keeps the ratio below 4 up to
// a turn of 150 degrees and below 25 up to 175; issue 10's spike (sharp() on fandisk_remeshed,
// tangents taken on a second edge) was 77 units long on a chord of 0.04.
constexpr double kLeavesNeighbourhood = 25;

void check_neighbourhood(const Grid& grid, const RibHermite& setup, const ProfileSolution& solution,
                         std::size_t i) {
  const double chord = (setup.problem.end - setup.problem.start).norm();
  const double length = profile_length(solution);
  if (!(length <= kLeavesNeighbourhood * chord))
    throw GeometryError(fmt::format(
        "reshape: {}: the {} profile leaves the rib's neighbourhood: it is {:.4g} long between "
        "trajectories {:.4g} apart ({:.3g} times as long); the rib's tangents outside the "
        "trajectories hardly meet, as where they are taken on another feature beside this one: "
        "make the grid narrower there or bring the inner trajectories nearer the crest",
        rib_text(grid, i), solution.profile_name, length, chord, length / chord));
}

std::vector<ProfileSolution> solve_all(const Grid& grid, std::span<const RibHermite> setups,
                                       std::span<const Profile> profiles) {
  std::vector<ProfileSolution> solutions;
  solutions.reserve(setups.size());
  for (std::size_t i = 0; i < setups.size(); ++i) {
    try {
      solutions.push_back(solve_profile(profiles[i], setups[i].problem));
    } catch (const GeometryError& error) {
      explain_failure(grid, setups, profiles, i, error);
    }
    check_neighbourhood(grid, setups[i], solutions.back(), i);
  }
  return solutions;
}

// ---------------------------------------------------------------------------------------------
// Columns

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Elements that need at least one interval: positive length on some rib (the rule of
// allocate_samples, so the message below can say how many samples would do).
std::size_t needed_intervals(std::span<const ProfileSolution> solutions) {
  std::size_t needed = 0;
  for (std::size_t e = 0; e < solutions.front().elements.size(); ++e) {
    bool has_length = false;
    for (const ProfileSolution& solution : solutions)
      has_length = has_length || solution.elements[e].length > 1e-12 * profile_length(solution);
    needed += has_length ? 1 : 0;
  }
  return needed;
}

struct Columns {
  std::size_t first = 0;  // j_a
  std::size_t last = 0;   // j_b
};

// j_a, j_b from the typical (median) fraction of a and b; each outer part keeps at least one
// interval; widened alternately (j_a down, then j_b up) until the profile's elements fit.
Columns choose_columns(const Grid& grid, std::span<const double> a, std::span<const double> b,
                       std::size_t needed, const std::string& profile_name) {
  const std::size_t m = grid.sample_count;
  if (m < needed + 3)
    throw GeometryError(fmt::format(
        "reshape: the {} profile needs at least {} sample intervals between trajectories a and b "
        "and each outer part at least 1, but the grid has {} samples per rib: resample with at "
        "least {} samples",
        profile_name, needed, m, needed + 3));
  std::vector<double> fa, fb;
  for (std::size_t i = 0; i < grid.rib_count; ++i) {
    fa.push_back(row_span(grid, i).fraction(a[i]));
    fb.push_back(row_span(grid, i).fraction(b[i]));
  }
  const double last = static_cast<double>(m - 1);
  const auto column = [&](double f) {
    return std::clamp(static_cast<std::size_t>(std::lround(std::clamp(f, 0.0, 1.0) * last)),
                      std::size_t{1}, m - 2);
  };
  Columns columns{column(median(fa)), column(median(fb))};
  columns.last = std::max(columns.last, columns.first);
  // m >= needed + 3, so whenever j_a is down at 1, j_b can still move up.
  for (bool low = true; columns.last - columns.first < needed; low = !low) {
    if ((low || columns.last == m - 2) && columns.first > 1)
      --columns.first;
    else
      ++columns.last;
  }
  return columns;
}

// ---------------------------------------------------------------------------------------------
// Samples

// The `where` of an edited sample: a vertex point with an invalid handle (is_valid() is false).
SurfacePoint off_source() {
  return SurfacePoint::at_vertex(VertexHandle());
}

double taper_weight(std::size_t i, std::size_t n, std::size_t taper) {
  const std::size_t d = std::min(i, n - 1 - i);
  if (taper == 0 || d >= taper) return 1;
  const double x = static_cast<double>(d) / static_cast<double>(taper);
  return x * x * (3 - 2 * x);
}

// `intervals` samples at equal arc length on the rib's source after u_from (excluded) up to u_to
// (included, exactly).
void append_outer(std::vector<GridSample>& row, const RibSource& source, double u_from, double u_to,
                  std::size_t intervals) {
  for (const double u : source.outer_u(u_from, u_to, intervals)) row.push_back(source.sample(u));
}

// The profile's interior samples (between P1 and P2, both excluded), at u = a + (b - a) * (arc
// length fraction along the sampled profile).
void append_profile(std::vector<GridSample>& row, double a, double b, const RibPlane& plane,
                    const std::vector<Vec2>& points) {
  std::vector<double> along{0};
  for (std::size_t k = 1; k < points.size(); ++k)
    along.push_back(along.back() + (points[k] - points[k - 1]).norm());
  for (std::size_t k = 1; k + 1 < points.size(); ++k)
    row.push_back(GridSample{a + (b - a) * (along[k] / along.back()),
                             to_space_point(plane, points[k]), off_source()});
}

// The rib's row as resampling gives it (column_u: a resampled grid's row is reproduced bit for
// bit; a grid on a smooth fit keeps its own row, which lies on the fit).
std::vector<GridSample> source_row(const Mesh& mesh, const Rib& rib, const Grid& grid,
                                   std::size_t i) {
  const std::size_t m = grid.sample_count;
  if (grid.surface == GridSurface::smooth)
    return std::vector<GridSample>(grid.samples.begin() + static_cast<std::ptrdiff_t>(i * m),
                                   grid.samples.begin() + static_cast<std::ptrdiff_t>((i + 1) * m));
  const double a = grid.at(i, 0).u, b = grid.at(i, m - 1).u;
  std::vector<GridSample> row{grid.at(i, 0)};
  for (std::size_t j = 1; j + 1 < m; ++j) {
    const double u = column_u(a, b, j, m);
    row.push_back(GridSample{u, rib.position_at(u), surface_point_at(mesh, rib, u)});
  }
  row.push_back(grid.at(i, m - 1));
  return row;
}

// The profile's row (weight 1): the outer parts on the rib, the profile between a and b.
std::vector<GridSample> profile_row(const RibSource& source, const Grid& grid, std::size_t i,
                                    double a, double b, const Columns& columns,
                                    const RibHermite& setup, const std::vector<Vec2>& points) {
  const std::size_t m = grid.sample_count;
  std::vector<GridSample> row{grid.at(i, 0)};
  append_outer(row, source, grid.at(i, 0).u, a, columns.first);
  append_profile(row, a, b, setup.plane, points);
  row.push_back(source.sample(b));
  append_outer(row, source, b, grid.at(i, m - 1).u, m - 1 - columns.last);
  row.back() = grid.at(i, m - 1);  // the boundary column, bit for bit
  return row;
}

// Rib i's row under weight w: the source row (w = 0), else the profile row with each profile
// sample q moved to o + w (q - o), o the rib's point at the sample's u (w = 1: the profile).
std::vector<GridSample> reshaped_row(const RibSource& source, const Grid& grid, std::size_t i,
                                     double a, double b, const Columns& columns,
                                     const RibHermite& setup, const std::vector<Vec2>& points,
                                     double w) {
  if (w == 0) return source_row(*source.mesh, *source.rib, grid, i);
  std::vector<GridSample> row = profile_row(source, grid, i, a, b, columns, setup, points);
  if (w == 1) return row;
  for (GridSample& sample : row) {
    if (is_on_source(sample)) continue;
    const Vec3 o = source.position(sample.u);
    sample.position = o + w * (sample.position - o);
  }
  return row;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

bool is_on_source(const GridSample& sample) {
  return !(sample.where.kind == SurfacePoint::Kind::vertex && !sample.where.vertex.is_valid());
}

Grid edited_part(const Grid& grid) {
  if (grid.ring)
    throw ArgumentError("grid",
                        "edited_part: a ring grid's columns wrap round its ribs; only the "
                        "grids reshape edits (between two trajectories) have an edited part");
  std::size_t first = grid.sample_count, last = 0;
  for (std::size_t i = 0; i < grid.rib_count; ++i)
    for (std::size_t j = 0; j < grid.sample_count; ++j)
      if (!is_on_source(grid.at(i, j))) {
        first = std::min(first, j);
        last = std::max(last, j);
      }
  if (first > last || first == 0 || last + 1 >= grid.sample_count) return grid;
  const std::size_t from = first - 1, to = last + 1;
  Grid part = grid;
  part.sample_count = to - from + 1;
  part.samples.clear();
  const bool reasons = grid.fit.reasons.size() == grid.samples.size();
  part.fit.reasons.clear();
  for (std::size_t i = 0; i < grid.rib_count; ++i)
    for (std::size_t j = from; j <= to; ++j) {
      part.samples.push_back(grid.at(i, j));
      if (reasons) part.fit.reasons.push_back(grid.fit.reasons[grid.index(i, j)]);
    }
  return part;
}

std::string format_fitting(double value) {
  if (!(value > 0) || !std::isfinite(value)) return format_number(value);
  const auto fits = [&](double shown) {
    return shown <= value * (1 + 1e-13) && shown >= value * (1 - 1e-4);
  };
  for (int digits = 1; digits <= 17; ++digits) {
    // The nearest decimal with this many digits, or the one below it when that rounds up.
    double shown = parse_number(fmt::format("{:.{}g}", value, digits)).value_or(value);
    if (shown > value * (1 + 1e-13)) {
      const double step = std::pow(10.0, std::floor(std::log10(shown)) - digits + 1);
      shown = parse_number(fmt::format("{:.{}g}", shown - step, digits)).value_or(value);
    }
    if (fits(shown)) return format_number(shown);
  }
  return format_number(value);
}

namespace {

std::vector<RibHermite> setups_of(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                                  std::span<const double> a, std::span<const double> b,
                                  const ReshapeOptions& options, std::vector<RibSource>& sources,
                                  CurvedSides curved = {}) {
  if (!(options.tangent_length >= 0) || !std::isfinite(options.tangent_length))
    throw ArgumentError(
        "tangent_length",
        fmt::format("reshape: tangent_length must be >= 0 (0 = the whole outer part), got {:.6g}",
                    options.tangent_length));
  check_sources(mesh, ribs, grid, options);
  check_trajectories(grid, a, b);
  sources = rib_sources(mesh, ribs, grid);
  std::vector<RibHermite> setups;
  setups.reserve(grid.rib_count);
  for (std::size_t i = 0; i < grid.rib_count; ++i)
    setups.push_back(rib_setup(sources[i], grid, i, a[i], b[i], options, curved));
  return setups;
}

}  // namespace

std::vector<RibHermite> reshape_setups(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                                       std::span<const double> a, std::span<const double> b,
                                       const ReshapeOptions& options) {
  std::vector<RibSource> sources;
  return setups_of(mesh, ribs, grid, a, b, options, sources);
}

std::optional<ReshapeLimit> largest_fitting_value(std::span<const RibHermite> setups,
                                                  std::span<const Profile> profiles) {
  if (profiles.size() != setups.size())
    throw ArgumentError(
        "profiles", fmt::format("reshape: {} profiles were given, one per rib is needed ({} ribs)",
                                profiles.size(), setups.size()));
  std::optional<ReshapeLimit> result;
  for (std::size_t i = 0; i < setups.size(); ++i) {
    std::optional<ProfileLimit> limit;
    try {
      limit = profile_limit(profiles[i], setups[i].problem);
    } catch (const GeometryError& error) {
      throw GeometryError(
          fmt::format("rib {} admits no {} at all: {}", i, profiles[i].name, error.what()));
    }
    if (!limit) return std::nullopt;
    if (!result || limit->largest < result->largest)
      result = ReshapeLimit{limit->parameter, limit->largest, i};
  }
  return result;
}

// A rib whose edited samples lie farther from the surface they replace than those of the ribs
// within kBesideRibs of it by more than kBeyondAliasing x the mesh's edge length there has not
// followed its own crease: a staircase's phase moves a rebuilt corner's distance from the source
// by well under an edge from rib to rib (at most 0.58 edges over the tests' aliased creases,
// blends and the examples), a blend's depth alike on neighbouring ribs, while a tangent read on
// another feature beside the rib (fandisk's crease 20 at its corner with crease 12, which stops
// short of it: rib 1's tangent on 12's staircase) put its corner 1.34 edges farther out.
constexpr double kBeyondAliasing = 1.0;
constexpr std::size_t kBesideRibs = 2;

// The mean length of the edges of the faces rib crosses between u_from and u_to.
double edge_length_along(const Mesh& mesh, const Rib& rib, double u_from, double u_to) {
  const std::size_t s0 = rib.segment_at(std::min(u_from, u_to));
  const std::size_t s1 = rib.segment_at(std::max(u_from, u_to));
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t s = s0; s <= s1 && s < rib.faces.size(); ++s)
    for (const HalfedgeHandle h : mesh.fh_range(rib.faces[s])) {
      sum += mesh.calc_edge_length(h);
      ++count;
    }
  return count == 0 ? 0 : sum / static_cast<double>(count);
}

double distance_to_polyline(const Vec3& p, const std::vector<Vec3>& polyline) {
  double d = polyline.empty() ? 0 : (p - polyline.front()).norm();
  for (std::size_t k = 0; k + 1 < polyline.size(); ++k) {
    const Vec3 e = polyline[k + 1] - polyline[k];
    const double l2 = e.sqrnorm();
    const double t = l2 > 0 ? std::clamp(OpenMesh::dot(p - polyline[k], e) / l2, 0.0, 1.0) : 0.0;
    d = std::min(d, (p - (polyline[k] + t * e)).norm());
  }
  return d;
}

// Throws where a reshaped row's edited samples lie farther from the rib's source than those of the
// ribs beside it by more than the source's aliasing can explain (kBeyondAliasing), naming the rib.
void check_beyond_aliasing(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                           const ReshapeResult& result, std::span<const double> a,
                           std::span<const double> b, std::span<const RibSource> sources) {
  if (grid.surface == GridSurface::smooth) return;
  const std::size_t m = grid.sample_count, n = grid.rib_count;
  std::vector<double> off(n, 0), edge(n, 0);
  std::vector<Vec3> where(n, Vec3(0, 0, 0));
  for (std::size_t i = 0; i < n; ++i) {
    edge[i] = edge_length_along(mesh, ribs.ribs[i], a[i], b[i]);
    const std::vector<Vec3> source = sources[i].polyline(grid.at(i, 0).u, grid.at(i, m - 1).u);
    for (std::size_t j = 0; j < m; ++j) {
      const GridSample& sample = result.grid.samples[i * m + j];
      if (is_on_source(sample)) continue;
      const double d = distance_to_polyline(sample.position, source);
      if (d > off[i]) {
        off[i] = d;
        where[i] = sample.position;
      }
    }
  }
  if (n < 3) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(edge[i] > 0)) continue;
    double beside = 0;
    for (std::size_t d = 1; d <= kBesideRibs; ++d) {
      if (grid.loop || i >= d) beside = std::max(beside, off[(i + n - d) % n]);
      if (grid.loop || i + d < n) beside = std::max(beside, off[(i + d) % n]);
    }
    const double excess = (off[i] - beside) / edge[i];
    if (!(excess > kBeyondAliasing)) continue;
    const RibHermite& setup = result.setups[i];
    const double turn =
        std::atan2(std::abs(profile_detail::cross(setup.problem.start_direction,
                                                  setup.problem.end_direction)),
                   OpenMesh::dot(setup.problem.start_direction, setup.problem.end_direction)) *
        180 / std::numbers::pi;
    throw GeometryError(fmt::format(
        "reshape: {}: the profile puts a point at ({:.4g}, {:.4g}, {:.4g}) {:.3g} from the surface "
        "it replaces, {:.3g} times the mesh's edge length farther than the ribs beside it do "
        "(more than {:g}; its tangents turn {:.1f} degrees): a tangent outside the trajectories "
        "is read on another feature beside this one, as at a corner where the other feature is "
        "not repaired; make the grid narrower there, or stop the backbone short of the corner",
        rib_text(grid, i), where[i][0], where[i][1], where[i][2], off[i], excess, kBeyondAliasing,
        turn));
  }
}

ReshapeResult reshape(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                      std::span<const double> a, std::span<const double> b,
                      std::span<const Profile> profiles, const ReshapeOptions& options) {
  check_structures(profiles, grid.rib_count);
  ReshapeResult result;
  std::vector<RibSource> sources;
  const CurvedSides curved{profiles.front().first_side == SideShape::curved,
                           profiles.front().last_side == SideShape::curved};
  result.setups = setups_of(mesh, ribs, grid, a, b, options, sources, curved);
  result.solutions = solve_all(grid, result.setups, profiles);
  const Columns columns =
      choose_columns(grid, a, b, needed_intervals(result.solutions), profiles.front().name);
  result.first_column = columns.first;
  result.last_column = columns.last;
  result.allocation =
      allocate_samples(result.solutions, static_cast<int>(columns.last - columns.first + 1));
  for (const int column : element_columns(result.allocation))
    result.element_columns.push_back(columns.first + static_cast<std::size_t>(column));

  result.grid = grid;
  result.grid.samples.clear();
  for (std::size_t i = 0; i < grid.rib_count; ++i) {
    // A loop grid (round a closed backbone) has no ends to fade in at.
    const double w = grid.loop ? 1.0 : taper_weight(i, grid.rib_count, options.taper);
    result.weights.push_back(w);
    const std::vector<Vec2> points = sample_profile(result.solutions[i], result.allocation);
    const std::vector<GridSample> row =
        reshaped_row(sources[i], grid, i, a[i], b[i], columns, result.setups[i], points, w);
    result.grid.samples.insert(result.grid.samples.end(), row.begin(), row.end());
  }
  for (const GridSample& sample : result.grid.samples)
    result.on_source.push_back(is_on_source(sample));
  check_beyond_aliasing(mesh, ribs, grid, result, a, b, sources);
  check_folds(mesh, ribs, result.grid, "reshape");
  return result;
}

ReshapeResult reshape(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                      std::span<const double> a, std::span<const double> b, const Profile& profile,
                      const ReshapeOptions& options) {
  const std::vector<Profile> profiles(grid.rib_count, profile);
  return reshape(mesh, ribs, grid, a, b, profiles, options);
}

}  // namespace fishbone::geom
