// Mitred corner ends of detected features (features.h, mitre_corners; docs/corners.md): each
// feature's line near a corner, fitted away from the corner's join, gives the mitre plane there
// and the points a backbone runs through to reach the corner along the feature's own line.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "geom/features/feature_internal.h"
#include "geom/features/features.h"

namespace fishbone::geom {

namespace {

using feature_detail::cross;
using feature_detail::dot;

// A feature's line next to one of its ends: the unit direction from the end into the feature.
struct EndLine {
  Vec3 direction{0, 0, 0};
  std::size_t dropped = 0;  // polyline points (counted from that end) nearer than `skip` to it
};

// Arc lengths of the polyline's points from one end.
std::vector<double> arc_from(const std::vector<Vec3>& points, bool from_start) {
  std::vector<double> arc(points.size(), 0);
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Vec3& a = points[from_start ? k - 1 : points.size() - k];
    const Vec3& b = points[from_start ? k : points.size() - 1 - k];
    arc[k] = arc[k - 1] + (b - a).norm();
  }
  return arc;
}

// The line fitted (principal axis) to the feature's points between `skip` and `skip + span` of
// arc length from the end (so neither the join to the corner nor the stretch where the corner
// disturbs the detection), within the middle third of the feature; nullopt for a polyline of
// fewer than three points.
std::optional<EndLine> end_line(const Feature& f, bool at_start, double skip, double span) {
  const std::vector<Vec3>& p = f.points;
  if (p.size() < 3) return std::nullopt;
  const std::vector<double> arc = arc_from(p, at_start);
  const double total = arc.back();
  const double from = std::min(skip, total / 3);
  const double to = std::min(from + span, 2 * total / 3);
  // The window's points, its ends interpolated along the polyline.
  const auto at_arc = [&](double s) {
    for (std::size_t k = 1; k < p.size(); ++k)
      if (arc[k] >= s) {
        const Vec3& a = p[at_start ? k - 1 : p.size() - k];
        const Vec3& b = p[at_start ? k : p.size() - 1 - k];
        const double t = arc[k] > arc[k - 1] ? (s - arc[k - 1]) / (arc[k] - arc[k - 1]) : 1;
        return a + t * (b - a);
      }
    return at_start ? p.back() : p.front();
  };
  std::vector<Vec3> window{at_arc(from)};
  EndLine line;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (arc[k] > from && arc[k] < to) window.push_back(p[at_start ? k : p.size() - 1 - k]);
    if (arc[k] < from) line.dropped = k + 1;
  }
  window.push_back(at_arc(to));
  Vec3 mean{0, 0, 0};
  for (const Vec3& q : window) mean += q;
  mean /= static_cast<double>(window.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& q : window) {
    const Eigen::Vector3d d(q[0] - mean[0], q[1] - mean[1], q[2] - mean[2]);
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d axis = solver.eigenvectors().col(2);
  Vec3 direction(axis[0], axis[1], axis[2]);
  const Vec3 end = at_start ? p.front() : p.back();
  if (dot(direction, mean - end) < 0) direction = -direction;
  line.direction = direction.normalized();
  return line;
}

bool ends_at(const Feature& f, const Vec3& corner, double tolerance, bool& at_start) {
  for (const bool start : {true, false}) {
    const FeatureEnd& end = start ? f.start : f.end;
    if (end.corner && (end.point - corner).norm() <= tolerance) {
      at_start = start;
      return true;
    }
  }
  return false;
}

}  // namespace

void mitre_corners(std::vector<Feature>& features) {
  // Cosine of the largest angle between a mitre plane's normal and the feature (cut refuses
  // planes past 80 degrees; past 70 the fan's planes cross near the backbone).
  const double steepest = std::cos(70 * std::numbers::pi / 180);
  std::vector<std::array<std::optional<EndLine>, 2>> lines(features.size());
  for (std::size_t i = 0; i < features.size(); ++i) {
    const Feature& f = features[i];
    for (const bool at_start : {true, false}) {
      const FeatureEnd& end = at_start ? f.start : f.end;
      if (f.closed || !end.corner) continue;
      lines[i][at_start ? 0 : 1] = end_line(f, at_start, 1.5 * f.width, 4 * f.width);
    }
  }
  for (std::size_t i = 0; i < features.size(); ++i) {
    Feature& f = features[i];
    f.to_corners = f.points;
    for (const bool at_start : {true, false}) {
      FeatureEnd& end = at_start ? f.start : f.end;
      end.mitre = Vec3(0, 0, 0);
      const std::optional<EndLine>& own = lines[i][at_start ? 0 : 1];
      if (!own) continue;
      // The features met here that end here too (at a T the other runs on through the corner,
      // and no plane through the corner separates the two: the end stays trimmed).
      std::vector<Vec3> others;
      bool all_end = true;
      for (int other : end.meets) {
        bool other_start = true;
        const auto o = static_cast<std::size_t>(other);
        if (other < 0 || o >= features.size() ||
            !ends_at(features[o], end.point, 1e-9 * (1 + end.point.norm()), other_start) ||
            !lines[o][other_start ? 0 : 1]) {
          all_end = false;
          break;
        }
        others.push_back(lines[o][other_start ? 0 : 1]->direction);
      }
      if (!all_end || others.empty() || others.size() > 2) continue;
      const Vec3 d = own->direction;
      Vec3 normal = others.size() == 1 ? d - others[0] : cross(d + others[0], d + others[1]);
      if (!(normal.norm() > 1e-9)) continue;
      normal.normalize();
      // Along the backbone's tangent there: into the feature at its start, out of it at its end.
      const double along = dot(normal, d);
      if (std::abs(along) < steepest) continue;
      normal *= (along > 0) == at_start ? 1.0 : -1.0;
      end.mitre = normal;
    }
    // The backbone's points: at a mitred end, a straight run to the corner replaces the stretch
    // nearer to it than the fitted window (the join and the points the corner disturbed, which
    // can turn off the feature's line).
    for (const bool at_start : {true, false}) {
      const FeatureEnd& end = at_start ? f.start : f.end;
      const std::optional<EndLine>& own = lines[i][at_start ? 0 : 1];
      if (end.mitre == Vec3(0, 0, 0) || !own) continue;
      std::vector<Vec3>& p = f.to_corners;
      const std::size_t drop = own->dropped;
      if (at_start) {
        p.erase(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(drop));
        std::reverse(p.begin(), p.end());
        p.push_back(end.point);
        std::reverse(p.begin(), p.end());
      } else {
        p.resize(p.size() - drop);
        p.push_back(end.point);
      }
    }
  }
}

}  // namespace fishbone::geom
