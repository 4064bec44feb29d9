// Corner points rebuilt from the sharpened sides (features.h, feature_corners and
// sharpen_corners; docs/corners.md, "Rebuilding the corner point").

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "geom/features/feature_corner_patch.h"
#include "geom/features/feature_internal.h"
#include "geom/features/features.h"

namespace fishbone::geom {

namespace {

using feature_detail::cross;
using feature_detail::dot;

constexpr double pi = std::numbers::pi;

double degrees(double d) {
  return d * pi / 180;
}

// The unit direction in which the polyline `p` (from index `from`, stepping by `step`) leaves
// `corner`: the mean of the directions to its points between `near` and `far` from the corner
// (the first point beyond `near` when none lies in between); zero when there is none.
Vec3 leaving(const std::vector<Vec3>& p, std::ptrdiff_t from, std::ptrdiff_t step,
             const Vec3& corner, double near, double far) {
  Vec3 sum(0, 0, 0), first(0, 0, 0);
  for (std::ptrdiff_t k = from; k >= 0 && k < static_cast<std::ptrdiff_t>(p.size()); k += step) {
    const Vec3 d = p[static_cast<std::size_t>(k)] - corner;
    const double r = d.norm();
    if (r < near) continue;
    if (first == Vec3(0, 0, 0)) first = d / r;
    if (r > far) break;
    sum += d / r;
  }
  if (sum == Vec3(0, 0, 0)) sum = first;
  const double length = sum.norm();
  return length > 0 ? sum / length : sum;
}

std::string point_text(const Vec3& p) {
  return fmt::format("({:.4g}, {:.4g}, {:.4g})", p[0], p[1], p[2]);
}

// Angle of `x` counter-clockwise about the unit `normal` from the unit `from` (both
// perpendicular to it), in [0, 2 pi).
double ccw_angle(const Vec3& normal, const Vec3& from, const Vec3& x) {
  double a = std::atan2(dot(normal, cross(from, x)), dot(from, x));
  if (a < 0) a += 2 * pi;
  return a;
}

struct Plane {
  Vec3 normal{0, 0, 0};
  double offset = 0;  // normal . x = offset on the plane
  double distance(const Vec3& x) const { return dot(normal, x) - offset; }
};

struct Near {
  Vec3 centroid, normal;
  double area;
};

struct Fit {
  Plane plane;
  double total = 0;   // area of the faces
  double kept = 0;    // of them within 8 degrees of the plane's normal
  double spread = 0;  // RMS distance of those faces' centroids from the plane
  bool planar = false;
};

// A plane fitted to faces: the mean normal, the faces more than 8 degrees off it left out (three
// rounds), the offset their mean; planar when the faces kept hold 60% of the area and lie within
// `tolerance` of it (RMS).
Fit fit(const std::vector<const Near*>& faces, double tolerance) {
  Fit result;
  Vec3 normal(0, 0, 0);
  for (const Near* face : faces) {
    normal += face->area * face->normal;
    result.total += face->area;
  }
  const double cosine = std::cos(degrees(8));
  for (int round = 0; round < 3 && normal.norm() > 0; ++round) {
    const Vec3 mean = normal.normalized();
    normal = Vec3(0, 0, 0);
    for (const Near* face : faces)
      if (dot(face->normal, mean) >= cosine) normal += face->area * face->normal;
  }
  if (!(normal.norm() > 0)) return result;
  normal.normalize();
  double offset = 0;
  for (const Near* face : faces)
    if (dot(face->normal, normal) >= cosine) {
      offset += face->area * dot(normal, face->centroid);
      result.kept += face->area;
    }
  offset /= result.kept;
  for (const Near* face : faces)
    if (dot(face->normal, normal) >= cosine)
      result.spread += face->area * std::pow(dot(normal, face->centroid) - offset, 2);
  result.spread = std::sqrt(result.spread / result.kept);
  result.plane = {normal, offset};
  result.planar = result.kept >= 0.6 * result.total && result.spread <= tolerance;
  return result;
}

// The area-weighted mean angle (degrees) between the faces whose centroid lies within 1.5
// `radius` of `corner` and the nearest of `planes`.
double off_planes(const Mesh& mesh, const Vec3& corner, const std::vector<Plane>& planes,
                  double radius) {
  double sum = 0, area = 0;
  for (const FaceHandle f : mesh.faces()) {
    if ((face_centroid(mesh, f) - corner).norm() > 1.5 * radius) continue;
    const Vec3 n = face_normal(mesh, f);
    double best = pi;
    for (const Plane& plane : planes)
      best = std::min(best, std::atan2(cross(n, plane.normal).norm(), dot(n, plane.normal)));
    const double a = mesh.calc_face_area(f);
    sum += a * best;
    area += a;
  }
  return area > 0 ? sum / area * 180 / pi : 0;
}

// Step 4's ways: the vertices within the radius moved to their nearest points on the model or
// along the axis, or the faces around them re-triangulated on the model.
enum class Way { nearest, along_axis, patch };

// A curved sector (docs/corners.md, "Curved sectors"): the quadric height field over the plane of
// the faces' mean normal, fitted to their centroids (area weights; three rounds leaving out the
// faces more than three RMS off it), and its tangent plane above the corner.
struct Curved {
  Plane plane;           // the tangent plane above the corner
  double curvature = 0;  // the largest normal curvature of the quadric (its Hessian's)
  double kept = 0;       // area of the faces kept
  double total = 0;
  double spread = 0;  // RMS distance of the faces kept from the quadric
  bool fitted = false;
  // The height field: h(u, v) = c . (1, u, v, u^2, u v, v^2) above the plane through `origin`
  // with normal `up`, u and v along e1 and e2, all in units of `scale`.
  Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Zero();
  Vec3 origin{0, 0, 0}, up{0, 0, 0}, e1{0, 0, 0}, e2{0, 0, 0};
  double scale = 1;
  // How far the quadric lies above x along `up` (0 at the tangent plane's touching point).
  double above(const Vec3& x) const {
    const Vec3 d = (x - origin) / scale;
    const double u = dot(d, e1), v = dot(d, e2);
    Eigen::Matrix<double, 6, 1> phi;
    phi << 1, u, v, u * u, u * v, v * v;
    return scale * (phi.dot(c) - dot(d, up));
  }
};

Curved curved_fit(const std::vector<const Near*>& faces, const Vec3& corner, double radius) {
  Curved result;
  Vec3 normal(0, 0, 0);
  for (const Near* face : faces) {
    normal += face->area * face->normal;
    result.total += face->area;
  }
  if (faces.size() < 12 || !(normal.norm() > 0)) return result;
  normal.normalize();
  const Vec3 seed = std::abs(normal[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 e1 = cross(normal, seed).normalized();
  const Vec3 e2 = cross(normal, e1);
  // Coordinates in units of the radius (a well-conditioned fit).
  const auto terms = [&](const Vec3& x) {
    const Vec3 d = (x - corner) / radius;
    const double u = dot(d, e1), v = dot(d, e2);
    Eigen::Matrix<double, 6, 1> phi;
    phi << 1, u, v, u * u, u * v, v * v;
    return std::pair{phi, dot(d, normal)};
  };
  std::vector<char> use(faces.size(), 1);
  Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Zero();
  double limit = std::numeric_limits<double>::infinity();
  for (int round = 0; round < 4; ++round) {
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
    std::size_t count = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const auto [phi, h] = terms(faces[i]->centroid);
      if (round > 0) use[i] = std::abs(phi.dot(c) - h) <= limit;
      if (!use[i]) continue;
      m += faces[i]->area * phi * phi.transpose();
      rhs += faces[i]->area * h * phi;
      ++count;
    }
    if (count < 12) return result;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> solver(m);
    if (!(solver.eigenvalues()[0] > 1e-12 * solver.eigenvalues()[5])) return result;
    c = m.ldlt().solve(rhs);
    double squares = 0, kept = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      if (!use[i]) continue;
      const auto [phi, h] = terms(faces[i]->centroid);
      squares += faces[i]->area * std::pow(phi.dot(c) - h, 2);
      kept += faces[i]->area;
    }
    result.kept = kept;
    result.spread = radius * std::sqrt(squares / kept);
    limit = 3 * std::sqrt(squares / kept) + 1e-12;
  }
  Eigen::Matrix2d hessian;
  hessian << 2 * c[3], c[4], c[4], 2 * c[5];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> curvatures(hessian);
  result.curvature =
      std::max(std::abs(curvatures.eigenvalues()[0]), std::abs(curvatures.eigenvalues()[1])) /
      radius;
  const Vec3 above = corner + radius * c[0] * normal;
  const Vec3 tangent = (normal - c[1] * e1 - c[2] * e2).normalized();
  result.plane = {tangent, dot(tangent, above)};
  result.fitted = true;
  result.c = c;
  result.origin = corner;
  result.up = normal;
  result.e1 = e1;
  result.e2 = e2;
  result.scale = radius;
  return result;
}

// Why a rebuild failed, where a smaller radius may help (docs/corners.md, "A smaller radius"): a
// curved sector turning by more than 8 degrees within the radius (its curvature), a move that
// would fold or flatten a face, or a detail within the radius (the distance to it).
struct Retry {
  double curvature = 0;
  bool folds = false;
  double detail = 0;
  bool strict = false;  // (given) refuse such a sector also where its faces' plane would do
};

// One corner on `mesh` (changed in place, also when it fails: the caller passes a copy), rebuilt
// the given way.
CornerRebuild rebuild(Mesh& mesh, const CornerSpec& spec, const std::vector<CornerSpec>& all,
                      Way way, Retry& retry) {
  const bool along_axis = way == Way::along_axis;
  CornerRebuild result;
  result.point = spec.point;
  const double radius = spec.radius;
  const Vec3 p0 = spec.point;
  const auto fail = [&](std::string why) {
    result.why = std::move(why);
    return result;
  };
  if (spec.rays.size() < 2) return fail(fmt::format("{} crease meets there", spec.rays.size()));
  if (!(radius > 0)) return fail("no room around it");
  const double tolerance = 0.05 * radius;  // RMS distance of a planar side's faces
  // Faces around the corner: the axis (their mean normal) and the ones the sectors are fitted to.
  Vec3 axis(0, 0, 0);
  std::vector<Near> ring;
  for (const FaceHandle f : mesh.faces()) {
    const Vec3 c = face_centroid(mesh, f);
    const double r = (c - p0).norm();
    if (r > 2 * radius) continue;
    const Vec3 n = face_normal(mesh, f);
    const double area = mesh.calc_face_area(f);
    axis += area * n;
    if (r < radius) continue;
    bool nearest = true;
    for (const CornerSpec& other : all)
      if (other.point != spec.point && (c - other.point).norm() < r) nearest = false;
    if (nearest) ring.push_back({c, n, area});
  }
  if (!(axis.norm() > 0)) return fail("no faces around it");
  axis.normalize();
  const Vec3 seed = std::abs(axis[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 e1 = cross(axis, seed).normalized();
  const Vec3 e2 = cross(axis, e1);
  const auto around = [&](const Vec3& x) {
    double a = std::atan2(dot(e2, x), dot(e1, x));
    if (a < 0) a += 2 * pi;
    return a;
  };
  // The rays in order about the axis, and the sectors' widths between them.
  std::vector<std::pair<double, Vec3>> rays;
  for (const Vec3& ray : spec.rays) rays.emplace_back(around(ray), ray);
  std::vector<double> width;
  const auto order = [&] {
    std::sort(rays.begin(), rays.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    const std::size_t n = rays.size();
    width.assign(n, 0);
    for (std::size_t s = 0; s < n; ++s)
      width[s] =
          s + 1 < n ? rays[s + 1].first - rays[s].first : rays[0].first + 2 * pi - rays[s].first;
  };
  order();
  // The ring faces of sector s between the fractions `from` and `to` of its width, leaving a
  // margin next to its creases.
  const auto sector = [&](std::size_t s, double from, double to) {
    const double margin = std::min(0.25 * width[s], degrees(15));
    std::vector<const Near*> faces;
    for (const Near& face : ring) {
      double rel = around(face.centroid - p0) - rays[s].first;
      if (rel < 0) rel += 2 * pi;
      if (rel > std::max(margin, from * width[s]) &&
          rel < std::min(width[s] - margin, to * width[s]))
        faces.push_back(&face);
    }
    return faces;
  };
  // A crease the features do not hold (one below their smallest angle, or not found): a sector
  // whose halves next to its two creases fit planes more than 12 degrees apart gets a crease
  // along their intersection, where it lies inside the sector.
  for (std::size_t s = 0, n = rays.size(); s < n; ++s) {
    const Fit first = fit(sector(s, 0, 0.5), tolerance), second = fit(sector(s, 0.5, 1), tolerance);
    if (!first.planar || !second.planar ||
        dot(first.plane.normal, second.plane.normal) > std::cos(degrees(12)))
      continue;
    Vec3 hidden = cross(first.plane.normal, second.plane.normal).normalized();
    for (int sign = 0; sign < 2; ++sign, hidden = -hidden) {
      double rel = around(hidden) - rays[s].first;
      if (rel < 0) rel += 2 * pi;
      if (rel > 0.25 * width[s] && rel < 0.75 * width[s]) {
        rays.emplace_back(around(hidden), hidden);
        break;
      }
    }
  }
  order();
  const std::size_t k = rays.size();
  if (k < 3) return fail(fmt::format("only two creases meet there"));
  for (std::size_t s = 0; s < k; ++s)
    if (width[s] < degrees(10))
      return fail("two of its creases leave it less than 10 degrees apart about its normal");
  // Each sector's plane: its tangent plane at the corner where it is curved (docs/corners.md,
  // "Curved sectors"): a quadric fitted to its faces lies more than 0.02 r off that tangent
  // plane within r (the tolerance of the planes' meeting, below: the plane of its faces, fitted
  // between r and 2 r, would miss the corner by more), lies nearer them than half the plane's
  // RMS distance (the curvature is the faces', not their noise's), holds them as a plane would
  // (60% of them within 0.05 r, RMS) and turns by at most 8 degrees within r (the cone of a
  // planar sector's own faces); otherwise the plane of its faces, where they are planar. The
  // crease lines are then the tangents, at the corner, of the curves where the sides meet.
  std::vector<Plane> planes(k);
  std::vector<double> bend(k, 0);  // a curved sector's curvature (its tangent plane's sag)
  std::vector<std::optional<Curved>> quadric(k);  // a curved sector's surface
  for (std::size_t s = 0; s < k; ++s) {
    const std::vector<const Near*> faces = sector(s, 0, 1);
    const Fit plane = fit(faces, tolerance);
    if (!(plane.total > 0))
      return fail(fmt::format("no faces between its creases {} and {}", s, (s + 1) % k));
    const Curved curved = curved_fit(faces, p0, radius);
    const double turning = curved.curvature * radius;  // k r
    const double most = std::tan(degrees(8));
    const bool curved_enough =
        curved.fitted && turning > 0.04 && (!plane.planar || curved.spread < 0.5 * plane.spread);
    const bool held =
        curved.kept >= 0.6 * curved.total && curved.spread <= tolerance && turning <= most;
    if (!(curved_enough && held)) {
      // Turning by more than 8 degrees within r, the plane of its faces would miss the corner by
      // about k r^2 too: refused at this radius (a smaller one may hold it, sharpen_corners).
      if (curved_enough && turning > most) {
        retry.curvature = std::max(retry.curvature, curved.curvature);
        if (plane.planar && retry.strict)
          return fail(fmt::format(
              "the surface between its creases {} and {} is curved (its faces {:.3g} off one "
              "quadric, {:.3g} off one plane) more than its radius allows (its curvature {:.3g} "
              "x its radius {:.3g}, at most tan(8 degrees))",
              s, (s + 1) % k, curved.spread, plane.spread, turning, radius));
      }
      if (curved_enough && !plane.planar)
        return fail(fmt::format(
            "the surface between its creases {} and {} is not planar ({:.0f}% of it within 8 "
            "degrees of one normal, its faces {:.3g} off one plane), nor curved little enough "
            "(its curvature {:.3g} x its radius {:.3g}, at most tan(8 degrees); its faces {:.3g} "
            "off one quadric)",
            s, (s + 1) % k, 100 * plane.kept / plane.total, plane.spread, turning, radius,
            curved.spread));
      if (!plane.planar)
        return fail(fmt::format(
            "the surface between its creases {} and {} is not planar ({:.0f}% of it within 8 "
            "degrees of one normal, its faces {:.3g} off one plane)",
            s, (s + 1) % k, 100 * plane.kept / plane.total, plane.spread));
    }
    // The curved sector's tangent plane above the corner, or the plane of the sector's faces.
    const Plane& chosen = curved_enough && held ? curved.plane : plane.plane;
    if (dot(chosen.normal, axis) < 0.05)
      return fail(fmt::format(
          "the surface between its creases {} and {} faces away from the corner's normal", s,
          (s + 1) % k));
    planes[s] = chosen;
    if (curved_enough && held) {
      bend[s] = curved.curvature;
      quadric[s] = curved;
    }
  }
  // The corner point: the point nearest to every plane (least squares; the normals must span
  // space).
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Plane& plane : planes) {
    const Eigen::Vector3d n(plane.normal[0], plane.normal[1], plane.normal[2]);
    a += n * n.transpose();
    b += plane.offset * n;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(a);
  if (!(solver.eigenvalues()[0] > 0.05 * solver.eigenvalues()[2]))
    return fail("its sides' planes do not meet in one point (two of them nearly parallel)");
  const Eigen::Vector3d x = a.ldlt().solve(b);
  const Vec3 corner(x[0], x[1], x[2]);
  if ((corner - p0).norm() > 0.5 * radius)
    return fail(
        fmt::format("its sides' planes meet at {}, {:.3g} from it (more than half the "
                    "radius {:.3g})",
                    point_text(corner), (corner - p0).norm(), radius));
  for (std::size_t s = 0; s < k; ++s)
    if (std::abs(planes[s].distance(corner)) > 0.02 * radius)
      return fail(fmt::format("its sides' planes do not meet in one point ({:.3g} apart)",
                              std::abs(planes[s].distance(corner))));
  // The crease lines: ray s between sectors s - 1 and s.
  std::vector<Vec3> line(k), base(k);
  for (std::size_t s = 0; s < k; ++s) {
    const Plane& p = planes[(s + k - 1) % k];
    const Plane& q = planes[s];
    Vec3 l = cross(p.normal, q.normal);
    if (l.norm() < std::sin(degrees(10)))
      return fail(fmt::format("its sides on either side of crease {} are nearly parallel", s));
    l.normalize();
    if (dot(l, rays[s].second) < 0) l = -l;
    if (dot(l, rays[s].second) < std::cos(degrees(20)))
      return fail(
          fmt::format("crease {} leaves it {:.1f} degrees off the line where its sides meet", s,
                      std::acos(std::clamp(dot(l, rays[s].second), -1.0, 1.0)) * 180 / pi));
    // The point on both planes nearest the corner: corner + alpha n_p + beta n_q.
    const double c = dot(p.normal, q.normal);
    const double rp = -p.distance(corner), rq = -q.distance(corner);
    const double det = 1 - c * c;
    const double alpha = (rp - c * rq) / det, beta = (rq - c * rp) / det;
    line[s] = l;
    base[s] = corner + alpha * p.normal + beta * q.normal;
  }
  // Each sector's wedge: from line s counter-clockwise about its normal to line s + 1.
  std::vector<double> wedge(k);
  std::vector<Vec3> origin(k);
  for (std::size_t s = 0; s < k; ++s) {
    wedge[s] = ccw_angle(planes[s].normal, line[s], line[(s + 1) % k]);
    origin[s] = corner - planes[s].distance(corner) * planes[s].normal;
    if (std::abs(wedge[s] - width[s]) > degrees(60))
      return fail(
          fmt::format("the surface between its creases {} and {} turns the other way "
                      "about its sides' normal",
                      s, (s + 1) % k));
  }
  // The vertices within the radius of the corner point, reached from the one nearest to it
  // (never a surface across a thin wall).
  VertexHandle nearest;
  double best = radius;
  for (const VertexHandle v : mesh.vertices()) {
    const double r = (mesh.point(v) - corner).norm();
    if (r < best) {
      best = r;
      nearest = v;
    }
  }
  if (!nearest.is_valid()) return fail("no vertex within its radius");
  std::vector<VertexHandle> ball{nearest};
  std::vector<char> seen(mesh.n_vertices(), 0);
  seen[static_cast<std::size_t>(nearest.idx())] = 1;
  for (std::size_t i = 0; i < ball.size(); ++i)
    for (const VertexHandle w : mesh.vv_range(ball[i])) {
      auto& mark = seen[static_cast<std::size_t>(w.idx())];
      if (mark || (mesh.point(w) - corner).norm() >= radius) continue;
      mark = 1;
      ball.push_back(w);
    }
  std::sort(ball.begin(), ball.end(),
            [](VertexHandle u, VertexHandle w) { return u.idx() < w.idx(); });
  if (k > 30) return fail(fmt::format("{} creases meet there (at most 30)", k));
  const std::uint32_t all_sectors = (std::uint32_t{1} << k) - 1;
  // The nearest point of the model to p: on a sector's plane inside its wedge, on a crease line
  // (its two sectors) or the corner point (all of them).
  struct OnModel {
    Vec3 point;
    double distance = 0;
    std::uint32_t sectors = 0;
  };
  const auto on_model = [&](const Vec3& p) {
    OnModel found{corner, (p - corner).norm(), all_sectors};
    for (std::size_t s = 0; s < k; ++s) {
      const double t = dot(line[s], p - base[s]);
      if (t <= 0) continue;
      const Vec3 q = base[s] + t * line[s];
      if ((p - q).norm() < found.distance)
        found = {q, (p - q).norm(),
                 (std::uint32_t{1} << s) | (std::uint32_t{1} << ((s + k - 1) % k))};
    }
    for (std::size_t s = 0; s < k; ++s) {
      const double h = planes[s].distance(p);
      if (std::abs(h) >= found.distance) continue;
      const Vec3 q = p - h * planes[s].normal;
      if (ccw_angle(planes[s].normal, line[s], q - origin[s]) <= wedge[s])
        found = {q, std::abs(h), std::uint32_t{1} << s};
    }
    return found;
  };
  // What the rebuild may erase is its creases' own rounding and noise (docs/corners.md, "A
  // detail near a corner"): a vertex within the radius farther from the model than the tolerance
  // of its sides' fit (0.05 r; on a curved sector plus its tangent plane's sag, k d^2 / 2 at the
  // distance d from the corner), and farther from every crease line than an aliased crease's
  // staircase or the creases' rounding reaches (below), is a detail of the surface, a bump or a
  // step the features did not record: the corner is refused at this radius and tried again
  // inside the nearest such vertex (sharpen_corners).
  {
    double length = 0;
    std::size_t edges = 0;
    for (const VertexHandle v : ball)
      for (const VertexHandle w : mesh.vv_range(v)) {
        length += (mesh.point(w) - mesh.point(v)).norm();
        ++edges;
      }
    const double spacing = edges > 0 ? length / static_cast<double>(edges) : 0;
    // How far the creases' rounding reaches from their lines: its radius, estimated from the gap
    // between the corner point and the mesh (the nearest vertex; rho (sqrt 3 - 1) where three
    // square edges are rounded by rho), half as much again; at least two edge lengths (an
    // aliased crease's staircase).
    const double rounding = best / (std::sqrt(3.0) - 1);
    const double margin = std::max(2 * spacing, 1.5 * rounding);
    const auto from_lines = [&](const Vec3& p) {
      double d = (p - corner).norm();
      for (std::size_t s = 0; s < k; ++s) {
        const double t = dot(line[s], p - base[s]);
        if (t > 0) d = std::min(d, (p - (base[s] + t * line[s])).norm());
      }
      return d;
    };
    double nearest_detail = std::numeric_limits<double>::infinity();
    Vec3 where;
    double off = 0, allowed = 0;
    for (const VertexHandle v : ball) {
      const Vec3 p = mesh.point(v);
      const OnModel to = on_model(p);
      const double d = (p - corner).norm();
      double sag = 0;
      for (std::size_t s = 0; s < k; ++s)
        if ((to.sectors >> s) & 1u) sag = std::max(sag, 0.5 * bend[s] * d * d);
      if (to.distance > tolerance + sag && from_lines(p) > margin && d < nearest_detail) {
        nearest_detail = d;
        where = p;
        off = to.distance;
        allowed = tolerance + sag;
      }
    }
    if (std::isfinite(nearest_detail)) {
      retry.detail = nearest_detail;
      return fail(fmt::format(
          "a vertex within its radius, at {}, lies {:.3g} off its sides' planes (more than the "
          "{:.3g} their fit allows) and farther from its creases than their rounding reaches "
          "({:.3g}): a detail of the surface there, which the rebuild would erase",
          point_text(where), off, allowed, margin));
    }
  }
  // Where a sector is curved, the points the rebuild put on its tangent plane are lifted onto
  // its quadric (docs/corners.md, "Lifted onto the quadric"): a point on the sector by the
  // quadric's height above it, one on a crease line beside it across the line, within both sides'
  // surfaces (the quadrics', or the plane of a planar side), the corner point not at all; so the
  // faces follow the side's turn within r, where the tangent plane departs from it by about k d at
  // the distance d, and meet the faces beyond r without a step. Not where it would fold a face.
  const std::size_t vertices_before = mesh.n_vertices();
  const auto lift = [&](Mesh& m, std::size_t first_new) {
    if (std::none_of(quadric.begin(), quadric.end(), [](const auto& q) { return q.has_value(); }))
      return;
    const auto height = [&](std::size_t s, const Vec3& p) {
      return quadric[s] ? quadric[s]->above(p) * dot(quadric[s]->up, planes[s].normal) : 0.0;
    };
    // Where a point lies on the model: on a crease line (its two sectors) before a plane, none
    // for the corner point and for a point off the model (a vertex the move kept).
    const double on = 1e-9 * radius;
    const auto sectors_at = [&](const Vec3& p) {
      if ((p - corner).norm() <= on) return std::uint32_t{0};
      for (std::size_t s = 0; s < k; ++s) {
        const double t = dot(line[s], p - base[s]);
        if (t > 0 && (p - (base[s] + t * line[s])).norm() <= on)
          return (std::uint32_t{1} << s) | (std::uint32_t{1} << ((s + k - 1) % k));
      }
      for (std::size_t s = 0; s < k; ++s)
        if (std::abs(planes[s].distance(p)) <= on &&
            ccw_angle(planes[s].normal, line[s], p - origin[s]) <= wedge[s] + 1e-9)
          return std::uint32_t{1} << s;
      return std::uint32_t{0};
    };
    std::vector<std::pair<VertexHandle, Vec3>> moved;
    for (const VertexHandle v : m.vertices()) {
      const Vec3 p = m.point(v);
      // The rebuild's points: within the radius, and the ones it added (the re-triangulation
      // places crease-line and sector points out to its boundary loop, beyond the radius).
      if ((p - corner).norm() >= radius && static_cast<std::size_t>(v.idx()) < first_new) continue;
      const std::uint32_t sectors = sectors_at(p);
      if (sectors == 0) continue;
      Vec3 q = p;
      if (std::popcount(sectors) == 1) {
        const auto s = static_cast<std::size_t>(std::countr_zero(sectors));
        if (!quadric[s]) continue;
        q = p + quadric[s]->above(p) * quadric[s]->up;
      } else {
        const auto sa = static_cast<std::size_t>(std::countr_zero(sectors));
        const auto sb = static_cast<std::size_t>(31 - std::countl_zero(sectors));
        const double ha = height(sa, p), hb = height(sb, p);
        if (ha == 0 && hb == 0) continue;
        const Vec3& na = planes[sa].normal;
        const Vec3& nb = planes[sb].normal;
        const double c = dot(na, nb), det = 1 - c * c;
        q = p + ((ha - c * hb) / det) * na + ((hb - c * ha) / det) * nb;
      }
      moved.emplace_back(v, q);
    }
    std::vector<FaceHandle> faces;
    for (const auto& [v, q] : moved)
      for (const FaceHandle f : m.vf_range(v)) faces.push_back(f);
    std::sort(faces.begin(), faces.end(),
              [](FaceHandle u, FaceHandle w) { return u.idx() < w.idx(); });
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    // A face turned against its normal on the planar model, or made a sliver (less than the
    // rebuild's 1e-6 r^2), undoes the whole lift.
    const auto area_of = [&](FaceHandle f) { return m.calc_face_area(f); };
    const double sliver = 1e-6 * radius * radius;
    std::vector<Vec3> before, old;
    std::vector<double> area;
    for (const FaceHandle f : faces) {
      before.push_back(face_normal(m, f));
      area.push_back(area_of(f));
    }
    for (auto& [v, q] : moved) {
      old.push_back(m.point(v));
      m.set_point(v, q);
    }
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const Vec3 n = face_normal(m, faces[i]);
      if (n != Vec3(0, 0, 0) && dot(n, before[i]) > 0 &&
          (area_of(faces[i]) >= sliver || area[i] < sliver))
        continue;
      for (std::size_t j = 0; j < moved.size(); ++j) m.set_point(moved[j].first, old[j]);
      return;
    }
  };
  if (way == Way::patch) {
    feature_detail::CornerModel model{corner, axis, radius, {}, {}, line, base};
    for (const Plane& plane : planes) {
      model.normal.push_back(plane.normal);
      model.offset.push_back(plane.offset);
    }
    const feature_detail::CornerPatch patch = feature_detail::patch_corner(mesh, model, ball);
    if (!patch.why.empty()) return fail(patch.why);
    result.point = corner;
    result.rebuilt = true;
    result.patched = true;
    result.moved = patch.added;
    result.off_planes = off_planes(mesh, corner, planes, radius);
    lift(mesh, mesh.n_vertices() - patch.added);
    return result;
  }
  // Old face normals, to refuse a fold.
  std::vector<FaceHandle> touched;
  for (const VertexHandle v : ball)
    for (const FaceHandle f : mesh.vf_range(v)) touched.push_back(f);
  std::sort(touched.begin(), touched.end(),
            [](FaceHandle u, FaceHandle w) { return u.idx() < w.idx(); });
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  std::vector<Vec3> before;
  for (const FaceHandle f : touched) before.push_back(face_normal(mesh, f));
  std::vector<Vec3> old;
  for (const VertexHandle v : ball) old.push_back(mesh.point(v));
  // Each vertex's sectors (a bit per sector: one for a sector's wedge, two for a crease line,
  // all for the corner point).
  std::vector<std::uint32_t> label(ball.size(), all_sectors);
  for (std::size_t j = 0; j < ball.size(); ++j) {
    const VertexHandle v = ball[j];
    const Vec3 p = mesh.point(v);
    // Along the axis onto the sector whose wedge it meets (nearest along it when several do).
    double along = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < k; ++s) {
      const double t = -planes[s].distance(p) / dot(planes[s].normal, axis);
      const Vec3 q = p + t * axis;
      if (std::abs(t) < std::abs(along) &&
          ccw_angle(planes[s].normal, line[s], q - origin[s]) <= wedge[s]) {
        along = t;
        label[j] = std::uint32_t{1} << s;
      }
    }
    if (along_axis && std::isfinite(along)) {
      mesh.set_point(v, v == nearest ? corner : p + along * axis);
      if (v == nearest) label[j] = all_sectors;
      continue;
    }
    // Between the wedges (a rounding gap at a line): its nearest point on the model.
    const OnModel to = on_model(p);
    label[j] = v == nearest ? all_sectors : to.sectors;
    mesh.set_point(v, v == nearest ? corner : to.point);
  }
  // A face the move would fold or flatten keeps its vertices where they were, until no face
  // folds; the corner point's own vertex stays on it while another vertex of the face can go back.
  std::vector<std::ptrdiff_t> slot(mesh.n_vertices(), -1);
  for (std::size_t j = 0; j < ball.size(); ++j)
    slot[static_cast<std::size_t>(ball[j].idx())] = static_cast<std::ptrdiff_t>(j);
  std::vector<char> kept(ball.size(), 0);
  const auto movable = [&](VertexHandle v) {
    const std::ptrdiff_t j = slot[static_cast<std::size_t>(v.idx())];
    return j >= 0 && !kept[static_cast<std::size_t>(j)];
  };
  std::size_t moved = ball.size();
  for (bool again = true; again;) {
    again = false;
    for (std::size_t i = 0; i < touched.size(); ++i) {
      const Vec3 n = face_normal(mesh, touched[i]);
      if (n != Vec3(0, 0, 0) && dot(n, before[i]) > 0) continue;
      bool others = false;
      for (const VertexHandle v : mesh.fv_range(touched[i]))
        if (v != nearest && movable(v)) others = true;
      for (const VertexHandle v : mesh.fv_range(touched[i])) {
        if (!movable(v) || (v == nearest && others)) continue;
        const auto j = static_cast<std::size_t>(slot[static_cast<std::size_t>(v.idx())]);
        kept[j] = 1;
        --moved;
        mesh.set_point(v, old[j]);
        again = true;
      }
    }
  }
  if (!movable(nearest)) {
    for (std::size_t j = 0; j < ball.size(); ++j) mesh.set_point(ball[j], old[j]);
    retry.folds = true;
    return fail("putting its vertex nearest to the corner point onto it would fold a face");
  }
  // The edges between two sectors that no crease line holds are split where they cross the
  // line between those sectors, so that every face lies in one sector's plane (new vertices on
  // a line belong to both its sectors).
  std::vector<std::uint32_t> sectors_of(mesh.n_vertices(), 0);
  for (std::size_t j = 0; j < ball.size(); ++j)
    if (!kept[j]) sectors_of[static_cast<std::size_t>(ball[j].idx())] = label[j];
  // The faces' normals before the splits, for the faces reaching out of the radius.
  std::vector<Vec3> unsplit;
  unsplit.reserve(mesh.n_faces());
  for (const FaceHandle f : mesh.faces()) unsplit.push_back(face_normal(mesh, f));
  const double shortest = 1e-3 * radius;
  // After a move to the nearest points, an end within a quarter of the edge's length of the
  // crossing moves onto it instead of a split.
  const double snap = along_axis ? 0 : 0.25;
  std::size_t splits = 0;
  for (bool again = true; again;) {
    again = false;
    for (const EdgeHandle e : mesh.edges()) {
      const HalfedgeHandle h = mesh.halfedge_handle(e, 0);
      const VertexHandle u = mesh.from_vertex_handle(h), w = mesh.to_vertex_handle(h);
      const std::uint32_t su = sectors_of[static_cast<std::size_t>(u.idx())];
      const std::uint32_t sw = sectors_of[static_cast<std::size_t>(w.idx())];
      if (su == 0 || sw == 0 || (su & sw) != 0) continue;
      // The first crease line between a sector of u and a sector of w.
      std::size_t crease = k;
      for (std::size_t t = 0; t < k && crease == k; ++t) {
        const std::uint32_t before_line = std::uint32_t{1} << ((t + k - 1) % k);
        const std::uint32_t after_line = std::uint32_t{1} << t;
        if (((su & before_line) && (sw & after_line)) || ((su & after_line) && (sw & before_line)))
          crease = t;
      }
      if (crease == k) continue;
      // Where the edge crosses that line: seen along the axis (the corner's surface as a graph
      // over the plane orthogonal to it) after a move along it; unfolded about the line into
      // one plane after a move to the nearest points.
      const Vec3 from = mesh.point(u), to = mesh.point(w);
      const Vec3 l = line[crease], o = base[crease];
      double along_line = 0;
      if (along_axis) {
        const auto flat = [&](const Vec3& point) {
          const Vec3 r = point - o;
          return std::array<double, 2>{dot(r, e1), dot(r, e2)};
        };
        const std::array<double, 2> pu = flat(from), pw = flat(to);
        const std::array<double, 2> pl = {dot(l, e1), dot(l, e2)};
        // pu + mu (pw - pu) = lambda pl
        const double ex = pw[0] - pu[0], ey = pw[1] - pu[1];
        const double det = ex * (-pl[1]) - ey * (-pl[0]);
        if (!(std::abs(det) > 1e-300)) continue;
        const double mu = ((-pu[0]) * (-pl[1]) - (-pu[1]) * (-pl[0])) / det;
        along_line = (ex * (-pu[1]) - ey * (-pu[0])) / det;
        if (!(mu > 0 && mu < 1)) continue;
      } else {
        const double tu = dot(from - o, l), tw = dot(to - o, l);
        const double du = (from - o - tu * l).norm(), dw = (to - o - tw * l).norm();
        if (!(du + dw > 0)) continue;
        along_line = tu + (tw - tu) * du / (du + dw);
      }
      if (!(along_line > 0)) continue;
      const Vec3 q = o + along_line * l;
      if ((q - corner).norm() < shortest) continue;
      if (++splits > 8 * ball.size())
        return fail("splitting its faces along its crease lines does not end");
      const std::uint32_t on_line =
          (std::uint32_t{1} << crease) | (std::uint32_t{1} << ((crease + k - 1) % k));
      const double length = (to - from).norm();
      if ((q - from).norm() < snap * length || (q - to).norm() < snap * length) {
        const VertexHandle end = (q - from).norm() <= (q - to).norm() ? u : w;
        mesh.set_point(end, q);
        sectors_of[static_cast<std::size_t>(end.idx())] = on_line;
        again = true;
        continue;
      }
      const VertexHandle added = mesh.split(e, q);
      sectors_of.resize(mesh.n_vertices(), 0);
      sectors_of[static_cast<std::size_t>(added.idx())] = on_line;
      again = true;
    }
  }
  // A face of less than a millionth of the ball's square is a sliver: flattened.
  const double sliver_area = 1e-6 * radius * radius;
  const auto twice_area = [&](FaceHandle f) {
    auto v = mesh.cfv_begin(f);
    const Vec3 first = mesh.point(*v++), second = mesh.point(*v++), third = mesh.point(*v);
    return OpenMesh::cross(second - first, third - first).norm();
  };
  // No face within the radius may fold or flatten: each one's normal against its sector's plane.
  // A face reaching out of it (checked against its normal before the move, above, but perhaps
  // split along a crease line since) faces the way it did before the splits, a new one the way of
  // one of its inner vertices' planes at least: fandisk's corner at (0.460, 0.181, 0.149), where
  // crease 6 stops short, had a split turn a face of the staircase beyond over (131 degrees off
  // fandisk.off).
  for (const FaceHandle f : mesh.faces()) {
    std::uint32_t common = all_sectors, any = 0;
    bool inside = true;
    for (const VertexHandle v : mesh.fv_range(f)) {
      const std::uint32_t sv = sectors_of[static_cast<std::size_t>(v.idx())];
      if (sv == 0) inside = false;
      common &= sv;
      any |= sv;
    }
    if (any == 0) continue;
    if (!inside) {
      const Vec3 n = face_normal(mesh, f);
      const auto index = static_cast<std::size_t>(f.idx());
      bool facing = n == Vec3(0, 0, 0);
      if (index < unsplit.size() && unsplit[index] != Vec3(0, 0, 0))
        facing = facing || dot(n, unsplit[index]) > 0;
      else
        for (std::size_t s = 0; s < k; ++s)
          if ((any >> s) & 1u) facing = facing || dot(n, planes[s].normal) > 0;
      if (!facing) {
        retry.folds = true;
        return fail(
            "splitting its faces along its crease lines would fold a face beyond its "
            "radius");
      }
      continue;
    }
    const Vec3 n = face_normal(mesh, f);
    if (n == Vec3(0, 0, 0) || twice_area(f) < 2 * sliver_area) {
      retry.folds = true;
      return fail("putting its vertices onto its sides' planes would flatten a face");
    }
    // A face in one sector faces the way of its plane; one on a crease line (two sectors in
    // common) the way of one of its two planes at least; one across sectors (no crease line
    // split it) the way of one of theirs.
    const std::uint32_t facing_sectors = common != 0 ? common : any;
    bool facing = false;
    for (std::size_t s = 0; s < k; ++s)
      if ((facing_sectors >> s) & 1u) facing = facing || dot(n, planes[s].normal) > 0;
    if (!facing) {
      retry.folds = true;
      return fail("putting its vertices onto its sides' planes would fold a face");
    }
  }
  result.point = corner;
  result.rebuilt = true;
  result.moved = moved;
  result.kept = ball.size() - moved;
  result.off_planes = off_planes(mesh, corner, planes, radius);
  lift(mesh, vertices_before);
  return result;
}

}  // namespace

std::vector<CornerSpec> feature_corners(const std::vector<Feature>& features, double scale) {
  std::vector<CornerSpec> corners;
  std::vector<bool> blended;
  const auto same = [](const Vec3& a, const Vec3& b) {
    return (a - b).norm() <= 1e-9 * (1 + a.norm());
  };
  for (std::size_t i = 0; i < features.size(); ++i) {
    const Feature& f = features[i];
    if (f.closed) continue;
    for (const bool at_start : {true, false}) {
      const FeatureEnd& end = at_start ? f.start : f.end;
      if (!end.corner) continue;
      const bool known = std::any_of(corners.begin(), corners.end(),
                                     [&](const CornerSpec& c) { return same(c.point, end.point); });
      if (known) continue;
      CornerSpec corner;
      corner.point = end.point;
      corner.radius = 0;
      bool blend = false;
      // Every feature at the corner: this one, those it meets, and any other ending here.
      std::vector<std::size_t> at;
      for (std::size_t j = 0; j < features.size(); ++j) {
        const Feature& g = features[j];
        const bool ends = !g.closed && ((g.start.corner && same(g.start.point, end.point)) ||
                                        (g.end.corner && same(g.end.point, end.point)));
        const bool met =
            std::find(end.meets.begin(), end.meets.end(), static_cast<int>(j)) != end.meets.end();
        if (j == i || ends || met) at.push_back(j);
      }
      for (const std::size_t j : at) {
        const Feature& g = features[j];
        if (g.kind != FeatureKind::crease) blend = true;
        corner.radius = std::max(corner.radius, scale * g.width);
      }
      const double r = corner.radius;
      for (const std::size_t j : at) {
        const Feature& g = features[j];
        const auto n = static_cast<std::ptrdiff_t>(g.points.size());
        if (n < 2) continue;
        const bool from_start = !g.closed && g.start.corner && same(g.start.point, end.point);
        const bool from_end = !g.closed && g.end.corner && same(g.end.point, end.point);
        if (from_start) corner.rays.push_back(leaving(g.points, 0, 1, end.point, r, 3 * r));
        if (from_end) corner.rays.push_back(leaving(g.points, n - 1, -1, end.point, r, 3 * r));
        if (!from_start && !from_end) {  // running on through the corner: a T
          std::ptrdiff_t closest = 0;
          for (std::ptrdiff_t m = 1; m < n; ++m)
            if ((g.points[static_cast<std::size_t>(m)] - end.point).norm() <
                (g.points[static_cast<std::size_t>(closest)] - end.point).norm())
              closest = m;
          for (const std::ptrdiff_t step : {std::ptrdiff_t{1}, std::ptrdiff_t{-1}}) {
            const Vec3 ray = leaving(g.points, closest, step, end.point, r, 3 * r);
            if (ray != Vec3(0, 0, 0)) corner.rays.push_back(ray);
          }
        }
      }
      std::erase(corner.rays, Vec3(0, 0, 0));
      corners.push_back(std::move(corner));
      blended.push_back(blend);
    }
  }
  // At most 0.4 x the distance to the nearest other corner; corners with a blend left out.
  std::vector<CornerSpec> kept;
  for (std::size_t c = 0; c < corners.size(); ++c) {
    if (blended[c]) continue;
    CornerSpec corner = corners[c];
    for (std::size_t d = 0; d < corners.size(); ++d)
      if (d != c)
        corner.radius = std::min(corner.radius, 0.4 * (corners[d].point - corner.point).norm());
    kept.push_back(std::move(corner));
  }
  return kept;
}

SharpenedCorners sharpen_corners(const Mesh& mesh, const std::vector<CornerSpec>& corners) {
  SharpenedCorners result{mesh, {}};
  for (const CornerSpec& corner : corners) {
    // One try at a radius: moving the vertices to the nearest points first; along the axis where
    // that keeps vertices off the planes (a vertex is kept where moving it would fold a face) or
    // fails, and keeps fewer. A corner left as it was leaves no trace.
    const auto attempt = [&](const CornerSpec& spec, Retry& retry) {
      Mesh nearest = result.mesh;
      CornerRebuild first = rebuild(nearest, spec, corners, Way::nearest, retry);
      Mesh along = result.mesh;
      CornerRebuild second;
      if (!(first.rebuilt && first.kept == 0))
        second = rebuild(along, spec, corners, Way::along_axis, retry);
      const Mesh* mesh_moved = nullptr;
      CornerRebuild* moved = nullptr;
      if (first.rebuilt && (first.kept == 0 || !second.rebuilt || second.kept >= first.kept)) {
        mesh_moved = &nearest;
        moved = &first;
      } else if (second.rebuilt) {
        mesh_moved = &along;
        moved = &second;
      }
      // Re-triangulating the faces around it; kept where the vertices could not be moved, or
      // where its faces near the corner lie nearer the model's planes.
      Mesh patched = result.mesh;
      CornerRebuild third = rebuild(patched, spec, corners, Way::patch, retry);
      if (third.rebuilt && (moved == nullptr || third.off_planes < moved->off_planes))
        return std::pair{std::move(patched), std::move(third)};
      if (moved != nullptr) return std::pair{*mesh_moved, std::move(*moved)};
      if (third.why != first.why) first.why += "; " + third.why;
      return std::pair{Mesh(), std::move(first)};
    };
    // A smaller radius where the rebuild failed for a curved sector turning too much within it
    // (r such that k r <= 0.9 tan 8 degrees), a fold (0.7 r) or a detail (0.9 of the distance to
    // it, so that the ball leaves it out), down to two edge lengths around
    // the corner; never next to a hole in the mesh, which no corner model mends (docs/corners.md,
    // "A smaller radius").
    double sum = 0;
    std::size_t count = 0;
    bool border = false;
    for (const EdgeHandle e : result.mesh.edges()) {
      const Vec3 a =
          result.mesh.point(result.mesh.from_vertex_handle(result.mesh.halfedge_handle(e, 0)));
      const Vec3 b =
          result.mesh.point(result.mesh.to_vertex_handle(result.mesh.halfedge_handle(e, 0)));
      if ((a - corner.point).norm() > 2 * corner.radius) continue;
      border = border || result.mesh.is_boundary(e);
      sum += (b - a).norm();
      ++count;
    }
    const double least = count > 0 ? 2 * sum / static_cast<double>(count) : corner.radius;
    CornerSpec spec = corner;
    Retry retry;
    auto [rebuilt, done] = attempt(spec, retry);
    const std::string first_why = done.why;
    // A curved sector turning too much, rebuilt from its faces' plane (below the corner by about
    // k r^2) or refused: tried again at the smaller radius, where it must be its tangent plane;
    // the rebuild at r is kept where no smaller one holds.
    const bool strict = retry.curvature > 0;
    bool retried = false;
    while ((!done.rebuilt || (strict && !retried)) && !border && spec.radius > least) {
      double smaller = spec.radius;
      if (retry.curvature > 0)
        smaller = std::min(smaller, 0.9 * std::tan(degrees(8)) / retry.curvature);
      if (retry.folds) smaller = std::min(smaller, 0.7 * spec.radius);
      if (retry.detail > 0) smaller = std::min(smaller, 0.9 * retry.detail);
      if (!(smaller < spec.radius)) break;
      spec.radius = std::max(smaller, least);
      retry = Retry{};
      retry.strict = strict;
      retried = true;
      auto [mesh_now, now] = attempt(spec, retry);
      if (now.rebuilt) {
        rebuilt = std::move(mesh_now);
        done = std::move(now);
        done.radius = spec.radius;
        break;
      }
      if (!done.rebuilt)
        done.why = fmt::format("{}; at the radius {:.3g}: {}", first_why, spec.radius, now.why);
    }
    if (done.radius == 0) done.radius = corner.radius;
    if (done.rebuilt) result.mesh = std::move(rebuilt);
    result.corners.push_back(std::move(done));
  }
  return result;
}

}  // namespace fishbone::geom
