#include "geom/method/surface_fit.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_set>

#include "geom/mesh/errors.h"
#include "geom/method/grid.h"
#include "geom/method/ribs.h"

namespace fishbone::geom {

namespace {

constexpr std::size_t coefficients = 10;  // 1, x, y, x^2, xy, y^2, x^3, x^2 y, x y^2, y^3

// The cubic's basis at (x, y).
Eigen::Matrix<double, 1, coefficients> basis(double x, double y) {
  Eigen::Matrix<double, 1, coefficients> row;
  row << 1, x, y, x * x, x * y, y * y, x * x * x, x * x * y, x * y * y, y * y * y;
  return row;
}

double evaluate(const Eigen::Matrix<double, coefficients, 1>& c, double x, double y) {
  return basis(x, y) * c;
}

// df/dx, df/dy of the cubic at (x, y).
std::array<double, 2> gradient(const Eigen::Matrix<double, coefficients, 1>& c, double x,
                               double y) {
  return {c[1] + 2 * c[3] * x + c[4] * y + 3 * c[6] * x * x + 2 * c[7] * x * y + c[8] * y * y,
          c[2] + c[4] * x + 2 * c[5] * y + c[7] * x * x + 2 * c[8] * x * y + 3 * c[9] * y * y};
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b));
}

double face_area(const Mesh& mesh, FaceHandle face) {
  const auto corners = face_corners(mesh, face);
  const Vec3 a = mesh.point(corners[0]), b = mesh.point(corners[1]), c = mesh.point(corners[2]);
  return 0.5 * OpenMesh::cross(b - a, c - a).norm();
}

double distance_to_face(const Mesh& mesh, FaceHandle face, const Vec3& p) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const VertexHandle v : mesh.fv_range(face))
    nearest = std::min(nearest, (mesh.point(v) - p).norm());
  return nearest;
}

// The one-sided support: faces grown from `start` across smooth edges (DESIGN.md's normal jump
// below the crease threshold), with normals near the start face's, reaching within the radius.
// Breadth first, neighbours in the order of the face's halfedges: deterministic.
std::vector<FaceHandle> gather_support(const Mesh& mesh, FaceHandle start, const Vec3& p,
                                       double radius, const SurfaceFitOptions& options) {
  const double crease = options.crease_degrees * std::numbers::pi / 180;
  const double spread = options.spread_degrees * std::numbers::pi / 180;
  const Vec3 reference = face_normal(mesh, start);
  std::vector<FaceHandle> support{start};
  std::unordered_set<int> taken{start.idx()};
  for (std::size_t k = 0; k < support.size(); ++k) {
    const FaceHandle face = support[k];
    const Vec3 normal = face_normal(mesh, face);
    for (const HalfedgeHandle h : mesh.fh_range(face)) {
      const FaceHandle next = mesh.opposite_face_handle(h);
      if (!next.is_valid() || taken.count(next.idx()) != 0) continue;
      const Vec3 other = face_normal(mesh, next);
      if (other.sqrnorm() == 0) continue;                   // degenerate
      if (angle_between(normal, other) > crease) continue;  // a feature edge: not across it
      if (angle_between(reference, other) > spread) continue;
      if (distance_to_face(mesh, next, p) > radius) continue;
      taken.insert(next.idx());
      support.push_back(next);
    }
  }
  return support;
}

}  // namespace

GridSurface parse_grid_surface(std::string_view name) {
  if (name == "faces") return GridSurface::faces;
  if (name == "smooth") return GridSurface::smooth;
  throw ArgumentError("surface", fmt::format("unknown surface '{}': expected \"faces\" (samples on "
                                             "the input's faces) or \"smooth\" (on a local smooth "
                                             "fit of the surface)",
                                             name));
}

std::string_view grid_surface_name(GridSurface surface) {
  return surface == GridSurface::smooth ? "smooth" : "faces";
}

std::string_view fit_fallback_name(FitFallback reason) {
  switch (reason) {
    case FitFallback::none:
      return "none";
    case FitFallback::too_few_points:
      return "too few points";
    case FitFallback::ill_conditioned:
      return "ill-conditioned";
    case FitFallback::residual:
      return "residual";
    case FitFallback::no_intersection:
      return "no meeting point";
  }
  return "none";
}

FitResult fit_point(const Mesh& mesh, FaceHandle face, const Vec3& p, const Plane& plane,
                    double radius, const SurfaceFitOptions& options, bool retry) {
  FitResult result;
  result.position = p;
  const std::vector<FaceHandle> support = gather_support(mesh, face, p, radius, options);

  // The frame: normal n0 from the support's area-weighted normals, x along the rib (the plane's
  // normal x n0), y = n0 x x (along the feature).
  Vec3 n0(0, 0, 0);
  for (const FaceHandle f : support) n0 += face_area(mesh, f) * face_normal(mesh, f);
  Vec3 ex = OpenMesh::cross(plane.normal, n0);
  if (n0.norm() == 0 || ex.norm() <= 1e-9 * n0.norm()) {
    result.fallback = FitFallback::ill_conditioned;  // the surface is tangent to the plane
    return result;
  }
  n0.normalize();
  ex.normalize();
  const Vec3 ey = OpenMesh::cross(n0, ex);

  // The points: the support's vertices within the radius whose faces all lie within the spread
  // of the sample's face (a vertex of a triangle straddling a crease, on the far side, has faces
  // of the far side), in increasing handle order.
  std::vector<int> ids;
  for (const FaceHandle f : support)
    for (const VertexHandle v : mesh.fv_range(f))
      if ((mesh.point(v) - p).norm() < radius) ids.push_back(v.idx());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  const double spread = options.spread_degrees * std::numbers::pi / 180;
  const Vec3 reference = face_normal(mesh, face);
  std::erase_if(ids, [&](int id) {
    for (const FaceHandle f : mesh.vf_range(VertexHandle(id))) {
      const Vec3 normal = face_normal(mesh, f);
      if (normal.sqrnorm() > 0 && angle_between(reference, normal) > spread) return true;
    }
    return false;
  });
  const auto count = static_cast<Eigen::Index>(ids.size());
  if (ids.size() < options.min_points) {
    // A sliver whose normal is far from its neighbours' (on a curved surface a thin triangle
    // can tilt a lot) gathers almost nothing: start again from the neighbour across its longest
    // edge, once.
    if (retry) {
      HalfedgeHandle longest;
      double length = -1;
      for (const HalfedgeHandle h : mesh.fh_range(face))
        if (mesh.calc_edge_length(h) > length && mesh.opposite_face_handle(h).is_valid()) {
          length = mesh.calc_edge_length(h);
          longest = h;
        }
      if (longest.is_valid())
        return fit_point(mesh, mesh.opposite_face_handle(longest), p, plane, radius, options,
                         false);
    }
    result.fallback = FitFallback::too_few_points;
    result.points = ids.size();
    return result;
  }
  Eigen::MatrixXd a(count, coefficients);
  Eigen::VectorXd z(count), spatial(count), robust = Eigen::VectorXd::Ones(count);
  for (Eigen::Index k = 0; k < count; ++k) {
    const Vec3 d = (mesh.point(VertexHandle(ids[static_cast<std::size_t>(k)])) - p) / radius;
    const double x = OpenMesh::dot(d, ex), y = OpenMesh::dot(d, ey);
    a.row(k) = basis(x, y);
    z[k] = OpenMesh::dot(d, n0);
    const double s = 1 - d.sqrnorm();
    spatial[k] = s * s;
  }

  Eigen::Matrix<double, coefficients, 1> c;
  Eigen::VectorXd residual(count);
  double rms = 0;
  std::size_t weighted = 0;
  for (std::size_t pass = 0; pass <= options.iterations; ++pass) {
    const Eigen::VectorXd w = (spatial.array() * robust.array()).sqrt();
    weighted = 0;
    for (Eigen::Index k = 0; k < count; ++k)
      if (w[k] > 0) ++weighted;
    if (weighted < options.min_points) {
      result.fallback = FitFallback::too_few_points;
      result.points = weighted;
      return result;
    }
    const Eigen::MatrixXd wa = w.asDiagonal() * a;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(wa, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const auto& sigma = svd.singularValues();
    if (!(sigma[coefficients - 1] > 0) ||
        sigma[0] > options.max_condition * sigma[coefficients - 1]) {
      result.fallback = FitFallback::ill_conditioned;
      result.points = weighted;
      return result;
    }
    c = svd.solve(w.asDiagonal() * z);
    residual = z - a * c;
    // Robust rms of this pass's weights.
    double sum = 0, total = 0;
    for (Eigen::Index k = 0; k < count; ++k) {
      const double weight = spatial[k] * robust[k];
      sum += weight * residual[k] * residual[k];
      total += weight;
    }
    rms = std::sqrt(sum / total);
    if (pass == options.iterations) break;
    // Tukey's biweight with the residuals' median absolute value as scale.
    std::vector<double> magnitude;
    for (Eigen::Index k = 0; k < count; ++k)
      if (spatial[k] > 0) magnitude.push_back(std::abs(residual[k]));
    std::nth_element(magnitude.begin(), magnitude.begin() + magnitude.size() / 2, magnitude.end());
    const double scale = std::max(1.4826 * magnitude[magnitude.size() / 2], options.noise_floor);
    const double cut = 4.685 * scale;
    for (Eigen::Index k = 0; k < count; ++k) {
      const double r = residual[k] / cut;
      robust[k] = std::abs(r) < 1 ? (1 - r * r) * (1 - r * r) : 0.0;
    }
  }
  result.points = weighted;
  result.residual = rms;
  double peak = 0;  // the largest residual of a point that keeps weight
  for (Eigen::Index k = 0; k < count; ++k)
    if (spatial[k] * robust[k] > 0) peak = std::max(peak, std::abs(residual[k]));
  if (rms > options.max_residual || peak > options.max_peak) {
    result.fallback = FitFallback::residual;
    return result;
  }

  // The line p + s d in the rib's plane, d the fitted normal's component in it; in the frame
  // (scaled by the radius) it is s (dx, dy, dz). Newton on g(s) = s dz - f(s dx, s dy).
  const auto g0 = gradient(c, 0, 0);
  Vec3 normal = n0 - g0[0] * ex - g0[1] * ey;
  Vec3 d = normal - OpenMesh::dot(normal, plane.normal) * plane.normal;
  if (d.norm() <= 1e-9 * normal.norm()) {
    result.fallback = FitFallback::no_intersection;
    return result;
  }
  d.normalize();
  const double dx = OpenMesh::dot(d, ex), dy = OpenMesh::dot(d, ey), dz = OpenMesh::dot(d, n0);
  double s = 0;
  bool converged = false;
  for (int step = 0; step < 30; ++step) {
    const double value = s * dz - evaluate(c, s * dx, s * dy);
    const auto g = gradient(c, s * dx, s * dy);
    const double slope = dz - g[0] * dx - g[1] * dy;
    if (!(std::abs(slope) > 1e-3)) break;
    const double next = s - value / slope;
    if (!std::isfinite(next) || std::abs(next) > options.max_move) break;
    const bool done = std::abs(next - s) <= 1e-15 * (1 + std::abs(next));
    s = next;
    if (done) {
      converged = true;
      break;
    }
  }
  if (!converged && !(std::abs(s * dz - evaluate(c, s * dx, s * dy)) <= 1e-14)) {
    result.fallback = FitFallback::no_intersection;
    return result;
  }
  Vec3 q = p + (s * radius) * d;
  q -= plane.signed_distance(q) * plane.normal;  // exactly on the plane (to rounding)
  result.position = q;
  {
    const auto g = gradient(c, s * dx, s * dy);
    result.normal = (n0 - g[0] * ex - g[1] * ey).normalized();
  }
  return result;
}

std::size_t GridFitRecord::fallback_count() const {
  std::size_t total = 0;
  for (const std::size_t n : fallbacks) total += n;
  return total;
}

std::vector<std::size_t> GridFitRecord::fallback_ribs() const {
  std::vector<std::size_t> ribs;
  for (std::size_t i = 0; i < fallbacks.size(); ++i)
    if (fallbacks[i] > 0) ribs.push_back(i);
  return ribs;
}

namespace {

// The fit's piece of rib i between two consecutive knots (rib points or the grid's ends): a
// cubic Hermite curve in the rib plane from Q0 to Q1 with the fitted tangents, of tangent length
// c / cos^2(theta / 4) (c the chord, theta the angle between the tangents: exact for a circular
// arc), or the straight face segment where either end falls back.
struct Piece {
  double u0 = 0, u1 = 0;
  Vec3 q0{0, 0, 0}, q1{0, 0, 0}, m0{0, 0, 0}, m1{0, 0, 0};  // end points, end derivatives
  FitFallback fallback = FitFallback::none;
  double length = 0;

  Vec3 at(double t) const {
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * q0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * q1 +
           (t3 - t2) * m1;
  }
  Vec3 derivative(double t) const {
    const double t2 = t * t;
    return (6 * t2 - 6 * t) * q0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * q1 +
           (3 * t2 - 2 * t) * m1;
  }
  // Arc length over [0, t]: 5-point Gauss-Legendre (exact enough: the speed is smooth).
  double arc(double t) const {
    static constexpr std::array<double, 5> x = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                                0.5384693101056831, 0.9061798459386640};
    static constexpr std::array<double, 5> w = {0.2369268850561891, 0.4786286704993665,
                                                0.5688888888888889, 0.4786286704993665,
                                                0.2369268850561891};
    double sum = 0;
    for (std::size_t k = 0; k < 5; ++k) sum += w[k] * derivative(0.5 * t * (x[k] + 1)).norm();
    return 0.5 * t * sum;
  }
  // The t in [0, 1] at arc length `s` from q0 (Newton, safeguarded by bisection).
  double parameter(double s) const {
    if (length <= 0 || s <= 0) return 0;
    if (s >= length) return 1;
    double lo = 0, hi = 1, t = s / length;
    for (int step = 0; step < 60; ++step) {
      const double error = arc(t) - s;
      if (error > 0)
        hi = t;
      else
        lo = t;
      if (std::abs(error) <= 1e-15 * length) break;
      const double speed = derivative(t).norm();
      double next = speed > 0 ? t - error / speed : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (hi - lo <= 1e-16) break;
      t = next;
    }
    return t;
  }
};

// The u values of rib i from lo to hi (lo < hi; a closed rib's u wrap): lo, every rib point
// strictly between, hi.
std::vector<double> knots(const Rib& rib, double lo, double hi) {
  std::vector<double> u{lo};
  const std::size_t count = rib.closed ? rib.points.size() - 1 : rib.points.size();
  const double perimeter = rib.length();
  for (std::size_t k = 0; k < count; ++k) {
    double v = rib.points[k].u;
    if (rib.closed) v += perimeter * std::ceil((lo - v) / perimeter);
    for (; v < hi; v += perimeter) {
      if (v > lo) u.push_back(v);
      if (!rib.closed) break;
    }
  }
  std::sort(u.begin() + 1, u.end());
  u.push_back(hi);
  return u;
}

// The fitted point and its tangent in the plane (along growing u), or the reason it failed.
struct End {
  FitResult fit;
  Vec3 tangent{0, 0, 0};
};

End fit_end(const Mesh& mesh, FaceHandle face, const Vec3& p, const Vec3& chord, const Plane& plane,
            double radius, const SurfaceFitOptions& options) {
  End end{fit_point(mesh, face, p, plane, radius, options), {}};
  if (end.fit.fallback != FitFallback::none) return end;
  Vec3 t = OpenMesh::cross(end.fit.normal, plane.normal);
  t -= OpenMesh::dot(t, plane.normal) * plane.normal;
  if (t.norm() == 0) {
    end.fit.fallback = FitFallback::no_intersection;
    return end;
  }
  t.normalize();
  if (OpenMesh::dot(t, chord) < 0) t = -t;
  end.tangent = t;
  return end;
}

std::vector<Piece> pieces(const Mesh& mesh, const Rib& rib, const Plane& plane, double lo,
                          double hi, double radius, const SurfaceFitOptions& options) {
  const std::vector<double> u = knots(rib, lo, hi);
  const double crease = options.crease_degrees * std::numbers::pi / 180;
  std::vector<Piece> list;
  // A knot between two pieces whose faces meet smoothly is fitted once, for both: the pieces
  // then join exactly (their arc lengths add up without a gap); across a sharper edge each
  // piece fits its end from its own side.
  End shared;
  FaceHandle shared_face;
  for (std::size_t k = 0; k + 1 < u.size(); ++k) {
    Piece piece;
    piece.u0 = u[k];
    piece.u1 = u[k + 1];
    const Vec3 p0 = rib.position_at(piece.u0), p1 = rib.position_at(piece.u1);
    piece.q0 = p0;
    piece.q1 = p1;
    piece.m0 = piece.m1 = p1 - p0;  // the face segment
    const double chord = (p1 - p0).norm();
    if (chord > 0) {
      const FaceHandle face = rib.faces[rib.segment_at(0.5 * (piece.u0 + piece.u1))];
      // Faces that meet smoothly share the previous end as it is (one fit per point).
      const bool smooth_join =
          shared_face.is_valid() &&
          angle_between(face_normal(mesh, shared_face), face_normal(mesh, face)) <= crease;
      End a = smooth_join ? shared : fit_end(mesh, face, p0, p1 - p0, plane, radius, options);
      if (!smooth_join && shared_face.is_valid() && a.fit.fallback == FitFallback::none) {
        // The previous piece's end: its point always (the pieces join without a gap), and its
        // tangent unless the two differ by more than a crease (then each side keeps its own).
        a.fit.position = shared.fit.position;
        if (angle_between(a.tangent, shared.tangent) <= crease) a.tangent = shared.tangent;
      }
      const End b = a.fit.fallback == FitFallback::none
                        ? fit_end(mesh, face, p1, p1 - p0, plane, radius, options)
                        : End{FitResult{p1, {}, a.fit.fallback, 0, 0}, {}};
      shared = b;
      shared_face = b.fit.fallback == FitFallback::none ? face : FaceHandle();
      piece.fallback = a.fit.fallback != FitFallback::none ? a.fit.fallback : b.fit.fallback;
      if (piece.fallback == FitFallback::none) {
        piece.q0 = a.fit.position;
        piece.q1 = b.fit.position;
        const double c = (piece.q1 - piece.q0).norm();
        const double theta = std::atan2(OpenMesh::cross(a.tangent, b.tangent).norm(),
                                        OpenMesh::dot(a.tangent, b.tangent));
        const double q = std::cos(theta / 4);
        const double magnitude = c / (q * q);
        piece.m0 = magnitude * a.tangent;
        piece.m1 = magnitude * b.tangent;
      }
    }
    if (chord <= 0) shared_face = FaceHandle();
    piece.length = piece.arc(1);
    list.push_back(piece);
  }
  return list;
}

}  // namespace

void place_on_fit(const Mesh& mesh, const Ribs& ribs, Grid& grid,
                  const SurfaceFitOptions& options) {
  const std::size_t n = grid.rib_count, m = grid.sample_count;
  const std::size_t columns = grid.ring ? m - 1 : m;
  // The radius: `support` x the mean edge length of the samples' faces (one radius for the whole
  // grid, so that the fit's own error does not vary from rib to rib with the local density).
  double edges = 0;
  std::size_t edge_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Rib& rib = ribs.ribs[i];
    for (std::size_t j = 0; j < columns; ++j) {
      const auto corners = face_corners(mesh, rib.faces[rib.segment_at(grid.at(i, j).u)]);
      for (std::size_t k = 0; k < 3; ++k)
        edges += (mesh.point(corners[k]) - mesh.point(corners[(k + 1) % 3])).norm();
      edge_count += 3;
    }
  }
  GridFitRecord record;
  record.options = options;
  record.radius = options.support * edges / static_cast<double>(edge_count);
  record.fallbacks.assign(n, 0);
  record.reasons.assign(grid.samples.size(), FitFallback::none);
  for (std::size_t i = 0; i < n; ++i) {
    const Rib& rib = ribs.ribs[i];
    const double a = grid.at(i, 0).u, b = grid.at(i, m - 1).u;
    const double lo = std::min(a, b), hi = std::max(a, b);
    const std::vector<Piece> list =
        pieces(mesh, rib, grid.planes[i], lo, hi, record.radius, options);
    double total = 0;
    for (const Piece& piece : list) total += piece.length;
    // Column j at arc fraction j / (m - 1) of the fit's curve from a to b (equal arc length on
    // the smooth curve, as the faces' grid is on the rib polyline).
    std::size_t k = 0;
    double before = 0;  // arc length up to piece k
    for (std::size_t j = 0; j < columns; ++j) {
      const std::size_t from_lo = a <= b ? j : m - 1 - j;
      const double target = total * static_cast<double>(from_lo) / static_cast<double>(m - 1);
      if (from_lo == 0) {
        k = 0;
        before = 0;
      } else {
        while (k + 1 < list.size() && before + list[k].length < target) before += list[k++].length;
      }
      if (from_lo + 1 == m) {  // exactly the far end
        while (k + 1 < list.size()) before += list[k++].length;
      }
      const Piece& piece = list[k];
      const double t = from_lo == 0       ? 0.0
                       : from_lo + 1 == m ? 1.0
                                          : piece.parameter(target - before);
      GridSample& sample = grid.samples[grid.index(i, j)];
      const double u = j == 0 ? a : j + 1 == m ? b : piece.u0 + t * (piece.u1 - piece.u0);
      sample.u = u;
      sample.where = surface_point_at(mesh, rib, u);
      Vec3 q = piece.fallback == FitFallback::none ? piece.at(t) : rib.position_at(u);
      q -= grid.planes[i].signed_distance(q) * grid.planes[i].normal;  // on the plane exactly
      sample.position = q;
      record.reasons[grid.index(i, j)] = piece.fallback;
      if (piece.fallback == FitFallback::none) {
        ++record.fitted;
      } else {
        ++record.fallbacks[i];
        ++record.why[static_cast<std::size_t>(piece.fallback)];
      }
      // Walk back for the next column on a decreasing grid (a > b).
      if (a > b) {
        k = 0;
        before = 0;
      }
    }
    if (grid.ring) {
      GridSample& wrap = grid.samples[grid.index(i, m - 1)];
      wrap.position = grid.at(i, 0).position;
      record.reasons[grid.index(i, m - 1)] = record.reasons[grid.index(i, 0)];
    }
  }
  grid.surface = GridSurface::smooth;
  grid.fit = std::move(record);
}

std::string fit_fallback_warning(const GridFitRecord& record, std::size_t samples) {
  const std::size_t total = record.fallback_count();
  if (total == 0) return {};
  std::string why;
  for (std::size_t k = 1; k < fit_fallback_kinds; ++k)
    if (record.why[k] > 0)
      why += fmt::format("{}{} {}", why.empty() ? "" : ", ", record.why[k],
                         fit_fallback_name(static_cast<FitFallback>(k)));
  const std::vector<std::size_t> ribs = record.fallback_ribs();
  std::string list;
  constexpr std::size_t shown = 12;
  for (std::size_t k = 0; k < ribs.size() && k < shown; ++k)
    list += fmt::format("{}{}", k == 0 ? "" : ", ", ribs[k]);
  if (ribs.size() > shown) list += fmt::format(" and {} more", ribs.size() - shown);
  return fmt::format(
      "resample: surface = \"smooth\": {} of {} samples stay on the faces where the fit is poor "
      "({}) on rib{} {}",
      total, samples, why, ribs.size() == 1 ? "" : "s", list);
}

}  // namespace fishbone::geom
