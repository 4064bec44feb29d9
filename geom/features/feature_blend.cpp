// Blend samples: a rolling-ball blend is a band where the normals turn in one direction only
// (cylindrical), bounded on both sides by flatter surface. Around each such vertex the band is
// walked across to the flats on both sides; a circle fitted to the walk's curved vertices, seen
// along the band's axis, gives the radius, and the blend's middle is the circle's point halfway
// (in normal direction) between the two flats.

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "geom/features/feature_internal.h"
#include "geom/features/features.h"

namespace fishbone::geom::feature_detail {

namespace {

constexpr double degree = M_PI / 180;

struct Curvature {
  bool curved = false;  // cylindrical, curvature above the limit
  Vec3 axis{0, 0, 0};   // the direction along which the normals do not turn
};

Vec3 vertex_normal(const Mesh& mesh, const FaceTable& table, VertexHandle v) {
  Vec3 sum{0, 0, 0};
  for (const auto face : mesh.vf_range(v))
    sum += table.area[static_cast<std::size_t>(face.idx())] *
           table.normal[static_cast<std::size_t>(face.idx())];
  return sum.norm() > 0 ? sum.normalized() : sum;
}

// The normal covariance of the band: normals spread over +-phi in one plane give a middle
// eigenvalue of about phi^2 / 3; the band spans about +-radius along the surface.
Curvature band_curvature(const FaceTable& table, const std::vector<int>& faces, double radius,
                         double max_radius) {
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double total = 0;
  for (int f : faces) {
    const Vec3& n = table.normal[static_cast<std::size_t>(f)];
    const Eigen::Vector3d e(n[0], n[1], n[2]);
    covariance += table.area[static_cast<std::size_t>(f)] * e * e.transpose();
    total += table.area[static_cast<std::size_t>(f)];
  }
  Curvature result;
  if (total == 0) return result;
  covariance /= total;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d lambda = solver.eigenvalues();  // ascending
  const double spread = std::sqrt(3 * std::max(lambda[1], 0.0));
  const double curvature = spread / radius;
  result.curved = curvature * max_radius > 1 && lambda[0] < 0.2 * lambda[1];
  const Eigen::Vector3d axis = solver.eigenvectors().col(0);
  result.axis = Vec3(axis[0], axis[1], axis[2]);
  return result;
}

struct Walk {
  std::vector<VertexHandle> path;  // from the start to the first flat vertex (excluded)
  VertexHandle flat;
  bool reached = false;
};

// Walks across the band, in the direction `across` kept perpendicular to the axis, until a
// vertex that is not curved; fails past `limit` along the surface.
Walk walk_across(const Mesh& mesh, const FaceTable& table, const std::vector<Curvature>& curvature,
                 VertexHandle start, const Vec3& axis, Vec3 across, double limit) {
  Walk walk;
  VertexHandle v = start;
  double travelled = 0;
  walk.path.push_back(v);
  for (int step = 0; step < 4096 && travelled <= limit; ++step) {
    Vec3 direction = cross(vertex_normal(mesh, table, v), axis);
    if (direction.norm() == 0) return walk;
    direction.normalize();
    if (dot(direction, across) < 0) direction = -direction;
    across = direction;
    VertexHandle best;
    double best_progress = 0.3;
    for (const auto w : mesh.vv_range(v)) {
      const Vec3 offset = mesh.point(w) - mesh.point(v);
      const double length = offset.norm();
      if (length == 0) continue;
      const double progress = dot(offset, direction) / length;
      if (progress > best_progress) {
        best_progress = progress;
        best = w;
      }
    }
    if (!best.is_valid()) return walk;
    travelled += (mesh.point(best) - mesh.point(v)).norm();
    if (!curvature[static_cast<std::size_t>(best.idx())].curved) {
      walk.flat = best;
      walk.reached = true;
      return walk;
    }
    v = best;
    walk.path.push_back(v);
  }
  return walk;
}

struct Circle {
  Eigen::Vector2d center;
  double radius = 0;
  double residual = 0;
};

// Least-squares circle (Kasa's algebraic fit), trimmed of points far from it twice.
std::optional<Circle> fit_circle(std::vector<Eigen::Vector2d> points) {
  Circle circle;
  for (int round = 0; round < 3; ++round) {
    if (points.size() < 4) return std::nullopt;
    Eigen::MatrixXd a(static_cast<Eigen::Index>(points.size()), 3);
    Eigen::VectorXd b(static_cast<Eigen::Index>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      a(row, 0) = points[i].x();
      a(row, 1) = points[i].y();
      a(row, 2) = 1;
      b(row) = points[i].squaredNorm();
    }
    const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
    circle.center = Eigen::Vector2d(0.5 * x[0], 0.5 * x[1]);
    const double squared = x[2] + circle.center.squaredNorm();
    if (!(squared > 0)) return std::nullopt;
    circle.radius = std::sqrt(squared);
    double squares = 0;
    for (const auto& p : points) squares += std::pow((p - circle.center).norm() - circle.radius, 2);
    circle.residual = std::sqrt(squares / static_cast<double>(points.size()));
    const double keep = std::max(2.5 * circle.residual, 1e-9 * circle.radius);
    std::vector<Eigen::Vector2d> kept;
    for (const auto& p : points)
      if (std::abs((p - circle.center).norm() - circle.radius) <= keep) kept.push_back(p);
    if (kept.size() == points.size()) break;
    points = std::move(kept);
  }
  return circle;
}

}  // namespace

std::vector<Sample> blend_samples(const Mesh& mesh, const FaceTable& table,
                                  const std::vector<Sample>& creases, double radius,
                                  double max_radius, const FeatureOptions& options) {
  FaceGatherer gather(mesh, table);
  std::vector<Curvature> curvature(mesh.n_vertices());
  // A vertex whose fan is flat to within half the turn a blend of max_radius makes across one
  // edge is no blend vertex: the band is measured only where the fan turns (most of a part is
  // flat, and this is the cost of the blend pass).
  const double edge_turn = 0.5 * mean_edge_length(mesh) / max_radius;
  const double flat = std::cos(edge_turn);
  for (const auto v : mesh.vertices()) {
    bool turns = false;
    Vec3 first{0, 0, 0};
    for (const auto face : mesh.vf_range(v)) {
      const Vec3& n = table.normal[static_cast<std::size_t>(face.idx())];
      if (first.norm() == 0) first = n;
      if (dot(first, n) < flat) {
        turns = true;
        break;
      }
    }
    if (turns)
      curvature[static_cast<std::size_t>(v.idx())] =
          band_curvature(table, gather.around(v, radius), radius, max_radius);
  }
  // No blend sample where a crease was found: the band of a crease looks curved too.
  std::vector<char> near_crease(mesh.n_vertices(), 0);
  for (const Sample& s : creases)
    for (int f : gather.around(mesh.vertex_handle(s.vertex), radius))
      for (const auto v : mesh.fv_range(mesh.face_handle(f)))
        near_crease[static_cast<std::size_t>(v.idx())] = 1;

  std::vector<Sample> samples;
  const double limit = M_PI * max_radius;
  // The vertices a walk crossed give the same cross-section: one walk serves them all.
  std::vector<char> walked(mesh.n_vertices(), 0);
  for (const auto v : mesh.vertices()) {
    const auto i = static_cast<std::size_t>(v.idx());
    if (!curvature[i].curved || near_crease[i] || walked[i] ||
        !inside(options.region, mesh.point(v)))
      continue;
    const Vec3 axis = curvature[i].axis;
    const Vec3 across = cross(vertex_normal(mesh, table, v), axis);
    if (across.norm() == 0) continue;
    const Walk one = walk_across(mesh, table, curvature, v, axis, across.normalized(), limit);
    const Walk two = walk_across(mesh, table, curvature, v, axis, -across.normalized(), limit);
    if (!one.reached || !two.reached) continue;
    for (const Walk* walk : {&one, &two})
      for (const auto crossed : walk->path) walked[static_cast<std::size_t>(crossed.idx())] = 1;
    const Vec3 normal_one = vertex_normal(mesh, table, one.flat);
    const Vec3 normal_two = vertex_normal(mesh, table, two.flat);
    const double angle = std::acos(std::clamp(dot(normal_one, normal_two), -1.0, 1.0)) / degree;
    if (angle < options.min_angle || angle > options.max_angle) continue;
    // The cross-section: the walk's curved vertices seen along the axis.
    Vec3 u = cross(axis, Vec3(1, 0, 0));
    if (u.norm() < 0.5) u = cross(axis, Vec3(0, 1, 0));
    u.normalize();
    const Vec3 w = cross(axis, u);
    const Vec3 origin = mesh.point(v);
    std::vector<Eigen::Vector2d> section;
    for (const Walk* walk : {&one, &two})
      for (std::size_t k = walk == &one ? 0 : 1; k < walk->path.size(); ++k) {
        const Vec3 d = mesh.point(walk->path[k]) - origin;
        section.emplace_back(dot(d, u), dot(d, w));
      }
    const std::optional<Circle> circle = fit_circle(section);
    if (!circle || circle->radius > max_radius) continue;
    const Vec3 center = origin + circle->center.x() * u + circle->center.y() * w;
    Vec3 middle = normal_one + normal_two;
    middle -= dot(middle, axis) * axis;
    if (middle.norm() == 0) continue;
    middle.normalize();
    const bool convex = dot(center - origin, vertex_normal(mesh, table, v)) < 0;
    Sample sample;
    sample.kind = FeatureKind::blend;
    sample.point = center + (convex ? 1.0 : -1.0) * circle->radius * middle;
    sample.direction = axis;
    sample.angle = angle;
    sample.convex = convex;
    sample.radius = circle->radius;
    sample.residual = circle->residual;
    sample.normal = {normal_one, normal_two};
    for (int side = 0; side < 2; ++side) {
      const Vec3 toward = mesh.point(side == 0 ? one.flat : two.flat) - sample.point;
      sample.side[static_cast<std::size_t>(side)] =
          (toward - dot(toward, axis) * axis).normalized();
    }
    sample.distance = (sample.point - origin).norm();
    sample.vertex = v.idx();
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace fishbone::geom::feature_detail
