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
    case FitFallback::crease:
      return "crease not located";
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
    // The normal equations (10 x 10): the condition number of the weighted system is the square
    // root of theirs, from their eigenvalues; solved by LDL^T, 2.4x cheaper than an SVD of the
    // points x 10 system. Their rounding error grows with the square of the condition (the SVD's
    // with the condition); the cylinder figures are unchanged to the digits printed.
    const Eigen::MatrixXd wa = w.asDiagonal() * a;
    const Eigen::Matrix<double, coefficients, coefficients> normal = wa.transpose() * wa;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, coefficients, coefficients>> eigen(
        normal, Eigen::EigenvaluesOnly);
    const auto& lambda = eigen.eigenvalues();  // increasing
    if (!(lambda[0] > 0) ||
        lambda[coefficients - 1] > options.max_condition * options.max_condition * lambda[0]) {
      result.fallback = FitFallback::ill_conditioned;
      result.points = weighted;
      return result;
    }
    c = normal.ldlt().solve(wa.transpose() * (w.asDiagonal() * z));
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
using Piece = FitPiece;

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

// The pieces of a run of knots u (increasing) with no crease located between them.
std::vector<Piece> smooth_run(const Mesh& mesh, const Rib& rib, const Plane& plane,
                              const std::vector<double>& u, double radius,
                              const SurfaceFitOptions& options) {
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

// A crease on the rib, located on the rib itself: where the rib turns by more than the crease
// threshold within the support radius. On an aliased crease the triangles straddling it cut the
// corner, so the crease point is not a rib point: it is the meeting point of the two sides'
// lines, each the fitted tangent line at an anchor 1.5 radii from the turn along the rib (whose
// support lies on its own side only).
struct Corner {
  double from = 0, to = 0;  // the turn's extent: [centre - 1.5 R, centre + 1.5 R]
  bool located = false;
  Vec3 point{0, 0, 0};                   // the crease point, on the rib plane
  Vec3 before{0, 0, 0}, after{0, 0, 0};  // unit directions of the sides' lines, growing u
  double u = 0;                          // u of the knot nearest the crease point
};

// The hermite piece from q0 (tangent t0) to q1 (tangent t1), tangents of unit length.
Piece hermite(double u0, double u1, const Vec3& q0, const Vec3& t0, const Vec3& q1,
              const Vec3& t1) {
  Piece piece;
  piece.u0 = u0;
  piece.u1 = u1;
  piece.q0 = q0;
  piece.q1 = q1;
  const double c = (q1 - q0).norm();
  const double theta = std::atan2(OpenMesh::cross(t0, t1).norm(), OpenMesh::dot(t0, t1));
  const double q = std::cos(theta / 4);
  piece.m0 = c / (q * q) * t0;
  piece.m1 = c / (q * q) * t1;
  piece.length = piece.arc(1);
  return piece;
}

std::vector<Corner> corners(const Mesh& mesh, const Rib& rib, const Plane& plane,
                            const std::vector<double>& u, double radius,
                            const SurfaceFitOptions& options) {
  const double crease = options.crease_degrees * std::numbers::pi / 180;
  const std::size_t n = u.size();
  std::vector<Vec3> p(n);
  for (std::size_t k = 0; k < n; ++k) p[k] = rib.position_at(u[k]);
  // The signed turn at every inner knot, about the plane's normal.
  std::vector<double> turn(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const Vec3 e0 = p[k] - p[k - 1], e1 = p[k + 1] - p[k];
    if (e0.sqrnorm() == 0 || e1.sqrnorm() == 0) continue;
    turn[k] =
        std::atan2(OpenMesh::dot(OpenMesh::cross(e0, e1), plane.normal), OpenMesh::dot(e0, e1));
  }
  // The turn within half the radius of every knot (along the rib): a smooth surface turns the
  // rib by about the radius over its curvature radius there, a crease by its normal jump.
  std::vector<double> window(n, 0.0);
  for (std::size_t k = 0, lo = 0, hi = 0; k < n; ++k) {
    while (u[lo] < u[k] - 0.5 * radius) ++lo;
    while (hi < n && u[hi] <= u[k] + 0.5 * radius) ++hi;
    for (std::size_t j = lo; j < hi; ++j) window[k] += turn[j];
  }
  std::vector<Corner> list;
  for (std::size_t k = 0; k < n;) {
    if (!(std::abs(window[k]) > crease)) {
      ++k;
      continue;
    }
    // The run of knots turning so (gaps shorter than the radius joined), its centre the knot
    // of the largest turn.
    std::size_t centre = k, last = k;
    for (; k < n && u[k] < u[last] + radius; ++k)
      if (std::abs(window[k]) > crease && window[k] * window[centre] > 0) {
        last = k;
        if (std::abs(window[k]) > std::abs(window[centre])) centre = k;
      }
    k = last + 1;
    Corner corner;
    corner.from = u[centre] - 1.5 * radius;
    corner.to = u[centre] + 1.5 * radius;
    if (!list.empty() && corner.from < list.back().to) {  // two turns too close to separate
      list.back().located = false;
      list.back().to = corner.to;
      continue;
    }
    corner.u = u[centre];
    if (rib.closed || (rib.contains(corner.from) && rib.contains(corner.to))) {
      const auto anchor = [&](double at) {
        const Vec3 q = rib.position_at(at);
        return fit_end(mesh, rib.faces[rib.segment_at(at)], q, rib.tangent_at(at), plane, radius,
                       options);
      };
      const End a = anchor(corner.from), b = anchor(corner.to);
      if (a.fit.fallback == FitFallback::none && b.fit.fallback == FitFallback::none) {
        // a.q + s a.t = b.q + r b.t, least squares in the plane.
        const Vec3 d = b.fit.position - a.fit.position;
        const double tt = OpenMesh::dot(a.tangent, b.tangent);
        const double det = 1 - tt * tt;
        const double angle = std::acos(std::clamp(tt, -1.0, 1.0));
        if (angle > 0.5 * crease && det > 0) {
          const double da = OpenMesh::dot(d, a.tangent), db = OpenMesh::dot(d, b.tangent);
          const double s = (da - tt * db) / det, r = (tt * da - db) / det;
          // The crease point ahead of the first anchor and behind the second, near the turn.
          if (s > 0 && r < 0 && s < 3 * radius && -r < 3 * radius) {
            Vec3 c = 0.5 * (a.fit.position + s * a.tangent + b.fit.position + r * b.tangent);
            c -= plane.signed_distance(c) * plane.normal;
            corner.point = c;
            corner.before = a.tangent;
            corner.after = b.tangent;
            corner.located = true;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t j = 0; j < n; ++j)
              if (u[j] > corner.from && u[j] < corner.to && (p[j] - c).norm() < best) {
                best = (p[j] - c).norm();
                corner.u = u[j];
              }
          }
        }
      }
    }
    list.push_back(corner);
  }
  return list;
}

// The pieces of rib i's fit from lo to hi: smooth runs of knots, and at every crease located on
// the rib two pieces meeting at the crease point, each from the last knot of its side outside
// the radius of the crease point (whose support does not reach across) along its side's line.
// Where a crease cannot be located (an anchor's fit is poor, the sides' lines do not meet near
// the turn) its stretch of the rib stays on the faces (FitFallback::crease).
std::vector<Piece> pieces(const Mesh& mesh, const Rib& rib, const Plane& plane, double lo,
                          double hi, double radius, const SurfaceFitOptions& options) {
  const std::vector<double> u = knots(rib, lo, hi);
  const std::vector<Corner> found = corners(mesh, rib, plane, u, radius, options);
  std::vector<Piece> list;
  std::size_t k = 0;                                        // the next knot to place
  const auto run = [&](std::size_t from, std::size_t to) {  // knots from..to (inclusive)
    if (to <= from) return;
    const std::vector<double> part(u.begin() + static_cast<std::ptrdiff_t>(from),
                                   u.begin() + static_cast<std::ptrdiff_t>(to) + 1);
    const std::vector<Piece> more = smooth_run(mesh, rib, plane, part, radius, options);
    list.insert(list.end(), more.begin(), more.end());
  };
  const auto faces = [&](std::size_t from, std::size_t to, FitFallback why) {
    for (std::size_t j = from; j < to; ++j) {
      Piece piece;
      piece.u0 = u[j];
      piece.u1 = u[j + 1];
      piece.q0 = rib.position_at(u[j]);
      piece.q1 = rib.position_at(u[j + 1]);
      piece.m0 = piece.m1 = piece.q1 - piece.q0;
      piece.fallback = why;
      piece.length = piece.arc(1);
      list.push_back(piece);
    }
  };
  for (const Corner& corner : found) {
    if (!corner.located) {
      // The knots of the turn's stretch stay on the faces.
      std::size_t first = k, last = k;
      while (first + 1 < u.size() && u[first + 1] <= corner.from) ++first;
      last = first;
      while (last + 1 < u.size() && u[last] < corner.to) ++last;
      run(k, first);
      faces(first, last, FitFallback::crease);
      k = last;
      continue;
    }
    // The last knot before the crease point outside its radius, the first after it.
    std::size_t a = k, b = u.size() - 1;
    for (std::size_t j = k; j < u.size() && u[j] < corner.u; ++j)
      if ((rib.position_at(u[j]) - corner.point).norm() >= radius) a = j;
    for (std::size_t j = u.size(); j-- > k && u[j] > corner.u;)
      if ((rib.position_at(u[j]) - corner.point).norm() >= radius) b = j;
    run(k, a);
    // The start of the piece before the crease: the run's end as fitted (no gap), or the knot
    // on its side's line (a grid end near the crease, or a fallback before it).
    const Vec3 pa = rib.position_at(u[a]), pb = rib.position_at(u[b]);
    Vec3 qa = corner.point + OpenMesh::dot(pa - corner.point, corner.before) * corner.before;
    Vec3 ta = corner.before;
    if (!list.empty() && list.back().fallback == FitFallback::none && list.back().u1 == u[a] &&
        list.back().m1.norm() > 0) {
      qa = list.back().q1;
      ta = list.back().m1.normalized();
    } else if ((pa - corner.point).norm() >= radius) {
      const End e =
          fit_end(mesh, rib.faces[rib.segment_at(u[a])], pa, corner.before, plane, radius, options);
      if (e.fit.fallback == FitFallback::none) {
        qa = e.fit.position;
        ta = e.tangent;
      }
    }
    Vec3 qb = corner.point + OpenMesh::dot(pb - corner.point, corner.after) * corner.after;
    Vec3 tb = corner.after;
    if ((pb - corner.point).norm() >= radius) {
      const FaceHandle face =
          rib.faces[rib.segment_at(b + 1 < u.size() ? 0.5 * (u[b] + u[b + 1]) : u[b])];
      const End e = fit_end(mesh, face, pb, corner.after, plane, radius, options);
      if (e.fit.fallback == FitFallback::none) {
        qb = e.fit.position;
        tb = e.tangent;
      }
    }
    const double uc = std::clamp(corner.u, u[a], u[b]);
    list.push_back(hermite(u[a], uc, qa, ta, corner.point, corner.before));
    list.push_back(hermite(uc, u[b], corner.point, corner.after, qb, tb));
    k = b;
  }
  run(k, u.size() - 1);
  if (!found.empty() && list.size() > 1)
    for (std::size_t j = 1; j < list.size(); ++j)  // the run after a crease starts at its end
      if (list[j - 1].fallback == FitFallback::none && list[j].fallback == FitFallback::none &&
          list[j].u0 == list[j - 1].u1 && list[j].q0 != list[j - 1].q1) {
        list[j].q0 = list[j - 1].q1;
        list[j].length = list[j].arc(1);
      }
  return list;
}

}  // namespace

Vec3 FitPiece::at(double t) const {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * q0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * q1 +
         (t3 - t2) * m1;
}

Vec3 FitPiece::derivative(double t) const {
  const double t2 = t * t;
  return (6 * t2 - 6 * t) * q0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * q1 +
         (3 * t2 - 2 * t) * m1;
}

// Arc length over [0, t]: 5-point Gauss-Legendre (exact enough: the speed is smooth).
double FitPiece::arc(double t) const {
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
double FitPiece::parameter(double s) const {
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

RibFitCurve::RibFitCurve(const Mesh& mesh, const Rib& rib, const Plane& plane, double lo, double hi,
                         double radius, const SurfaceFitOptions& options)
    : rib_(&rib), plane_(plane), pieces_(pieces(mesh, rib, plane, lo, hi, radius, options)) {}

std::size_t RibFitCurve::piece_of(double u) const {
  std::size_t k = 0;
  while (k + 1 < pieces_.size() && pieces_[k].u1 <= u) ++k;
  return k;
}

Vec3 RibFitCurve::position_at(double u) const {
  const FitPiece& piece = pieces_[piece_of(u)];
  const double span = piece.u1 - piece.u0;
  const double t = span > 0 ? std::clamp((u - piece.u0) / span, 0.0, 1.0) : 0.0;
  Vec3 q = piece.fallback == FitFallback::none ? piece.at(t) : rib_->position_at(u);
  q -= plane_.signed_distance(q) * plane_.normal;
  return q;
}

double RibFitCurve::arc_to(double u) const {
  const std::size_t k = piece_of(u);
  double before = 0;
  for (std::size_t j = 0; j < k; ++j) before += pieces_[j].length;
  const FitPiece& piece = pieces_[k];
  const double span = piece.u1 - piece.u0;
  const double t = span > 0 ? std::clamp((u - piece.u0) / span, 0.0, 1.0) : 0.0;
  return before + piece.arc(t);
}

std::vector<Vec3> RibFitCurve::points(double u_from, double u_to, std::size_t per_piece) const {
  const double lo = std::min(u_from, u_to), hi = std::max(u_from, u_to);
  std::vector<double> u{lo};
  for (const FitPiece& piece : pieces_)
    for (std::size_t k = 0; k < std::max<std::size_t>(per_piece, 1); ++k) {
      const double v = piece.u0 + (piece.u1 - piece.u0) * static_cast<double>(k) /
                                      static_cast<double>(std::max<std::size_t>(per_piece, 1));
      if (v > lo && v < hi) u.push_back(v);
    }
  u.push_back(hi);
  if (u_from > u_to) std::reverse(u.begin(), u.end());
  std::vector<Vec3> result;
  for (const double v : u) result.push_back(position_at(v));
  return result;
}

std::vector<double> RibFitCurve::equal_arc(double u_from, double u_to,
                                           std::size_t intervals) const {
  const double s0 = arc_to(u_from), s1 = arc_to(u_to);
  std::vector<double> result;
  for (std::size_t k = 1; k <= intervals; ++k) {
    if (k == intervals) {
      result.push_back(u_to);
      break;
    }
    const double target = s0 + (s1 - s0) * static_cast<double>(k) / static_cast<double>(intervals);
    std::size_t j = 0;
    double before = 0;
    while (j + 1 < pieces_.size() && before + pieces_[j].length < target)
      before += pieces_[j++].length;
    const FitPiece& piece = pieces_[j];
    result.push_back(piece.u0 + piece.parameter(target - before) * (piece.u1 - piece.u0));
  }
  return result;
}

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
