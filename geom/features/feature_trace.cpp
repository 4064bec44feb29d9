// From samples to features: the face table and band walk, tracing samples into ordered
// polylines, joining ends at corners, and the room beside each feature.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include <Eigen/Dense>

#include "geom/features/feature_internal.h"

namespace fishbone::geom::feature_detail {

FaceTable face_table(const Mesh& mesh) {
  FaceTable table;
  table.normal.resize(mesh.n_faces());
  table.area.resize(mesh.n_faces());
  table.centroid.resize(mesh.n_faces());
  for (const auto face : mesh.faces()) {
    const auto i = static_cast<std::size_t>(face.idx());
    auto corner = face.vertices().begin();
    const Vec3 a = mesh.point(*corner++);
    const Vec3 b = mesh.point(*corner++);
    const Vec3 c = mesh.point(*corner);
    const Vec3 n = cross(b - a, c - a);
    const double twice = n.norm();
    table.area[i] = 0.5 * twice;
    table.normal[i] = twice > 0 ? n / twice : Vec3(0, 0, 0);
    table.centroid[i] = (a + b + c) / 3.0;
  }
  return table;
}

FaceGatherer::FaceGatherer(const Mesh& mesh, const FaceTable& table)
    : mesh_(mesh), table_(table), stamp_(mesh.n_faces(), 0) {}

const std::vector<int>& FaceGatherer::around(VertexHandle vertex, double radius) {
  ++current_;
  faces_.clear();
  const Vec3 x = mesh_.point(vertex);
  for (const auto face : mesh_.vf_range(vertex)) {
    stamp_[static_cast<std::size_t>(face.idx())] = current_;
    faces_.push_back(face.idx());
  }
  const double limit = radius * radius;
  for (std::size_t next = 0; next < faces_.size(); ++next) {
    const auto face = mesh_.face_handle(faces_[next]);
    for (const auto neighbour : mesh_.ff_range(face)) {
      const auto j = static_cast<std::size_t>(neighbour.idx());
      if (stamp_[j] == current_) continue;
      stamp_[j] = current_;
      if ((table_.centroid[j] - x).sqrnorm() <= limit) faces_.push_back(neighbour.idx());
    }
  }
  return faces_;
}

namespace {

// Samples bucketed on a uniform grid of the step's size.
class SampleGrid {
 public:
  SampleGrid(const std::vector<Sample>& samples, double cell) : samples_(samples), cell_(cell) {
    for (std::size_t i = 0; i < samples.size(); ++i)
      cells_[key(samples[i].point)].push_back(static_cast<int>(i));
  }

  // Indices of the samples within `radius` of `p`, ascending.
  std::vector<int> near(const Vec3& p, double radius) const {
    std::vector<int> found;
    const Key low = key(p - Vec3(radius, radius, radius));
    const Key high = key(p + Vec3(radius, radius, radius));
    for (long i = low[0]; i <= high[0]; ++i)
      for (long j = low[1]; j <= high[1]; ++j)
        for (long k = low[2]; k <= high[2]; ++k) {
          const auto it = cells_.find({i, j, k});
          if (it == cells_.end()) continue;
          for (int s : it->second)
            if ((samples_[static_cast<std::size_t>(s)].point - p).norm() <= radius)
              found.push_back(s);
        }
    std::sort(found.begin(), found.end());
    return found;
  }

 private:
  using Key = std::array<long, 3>;
  Key key(const Vec3& p) const {
    return {static_cast<long>(std::floor(p[0] / cell_)),
            static_cast<long>(std::floor(p[1] / cell_)),
            static_cast<long>(std::floor(p[2] / cell_))};
  }
  const std::vector<Sample>& samples_;
  double cell_;
  std::map<Key, std::vector<int>> cells_;
};

const double agreement = std::cos(30 * M_PI / 180);

struct March {
  std::vector<Vec3> points;
  bool closed = false;
};

class Tracer {
 public:
  Tracer(const std::vector<Sample>& samples, double step)
      : samples_(samples), step_(step), grid_(samples, step), owner_(samples.size(), -1) {}

  std::vector<Trace> run() {
    std::vector<int> order(samples_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return samples_[static_cast<std::size_t>(a)].distance <
             samples_[static_cast<std::size_t>(b)].distance;
    });
    std::vector<Trace> traces;
    for (int seed : order) {
      if (owner_[static_cast<std::size_t>(seed)] != -1) continue;
      const int id = static_cast<int>(traces.size());
      const Sample& s = samples_[static_cast<std::size_t>(seed)];
      kind_ = s.kind;
      owner_[static_cast<std::size_t>(seed)] = id;
      claim(s.point, s.direction, id);
      March forward = march(s.point, s.direction, id);
      Trace trace;
      if (forward.closed) {
        trace.closed = true;
        trace.points.push_back(s.point);
        trace.points.insert(trace.points.end(), forward.points.begin(), forward.points.end());
        if (trace.points.size() > 3 &&
            (trace.points.back() - trace.points.front()).norm() < 0.5 * step_)
          trace.points.pop_back();
      } else {
        March backward = march(s.point, -s.direction, id);
        trace.points.assign(backward.points.rbegin(), backward.points.rend());
        trace.points.push_back(s.point);
        trace.points.insert(trace.points.end(), forward.points.begin(), forward.points.end());
      }
      for (std::size_t i = 0; i < owner_.size(); ++i)
        if (owner_[i] == id) trace.members.push_back(static_cast<int>(i));
      traces.push_back(std::move(trace));
    }
    // Traces too short to be a polyline keep their samples (so they are not seeds again) but are
    // not features.
    std::vector<Trace> kept;
    for (Trace& trace : traces)
      if (trace.points.size() >= 3) kept.push_back(std::move(trace));
    return kept;
  }

 private:
  bool usable(int i, const Vec3& direction, int id) const {
    const Sample& s = samples_[static_cast<std::size_t>(i)];
    const int owner = owner_[static_cast<std::size_t>(i)];
    return s.kind == kind_ && (owner == -1 || owner == id) &&
           std::abs(dot(s.direction, direction)) >= agreement;
  }

  void claim(const Vec3& p, const Vec3& direction, int id) {
    for (int i : grid_.near(p, 0.75 * step_))
      if (usable(i, direction, id)) owner_[static_cast<std::size_t>(i)] = id;
  }

  March march(Vec3 p, Vec3 direction, int id) {
    March result;
    const Vec3 start = p;
    double travelled = 0;
    const std::size_t limit = 2 * samples_.size() + 16;
    for (std::size_t iteration = 0; iteration < limit; ++iteration) {
      Vec3 sum{0, 0, 0};
      Vec3 along{0, 0, 0};
      int count = 0;
      for (int i : grid_.near(p + step_ * direction, step_)) {
        const Sample& s = samples_[static_cast<std::size_t>(i)];
        if (!usable(i, direction, id) || dot(s.point - p, direction) < 0.3 * step_) continue;
        sum += s.point;
        along += dot(s.direction, direction) >= 0 ? s.direction : -s.direction;
        ++count;
      }
      if (count == 0) break;
      const Vec3 next = sum / static_cast<double>(count);
      const double advance = dot(next - p, direction);
      if (advance < 0.1 * step_) break;
      direction = ((next - p).normalized() + along.normalized()).normalized();
      travelled += (next - p).norm();
      p = next;
      result.points.push_back(p);
      claim(p, direction, id);
      if (travelled > 4 * step_ && (p - start).norm() < 0.75 * step_) {
        result.closed = true;
        break;
      }
    }
    return result;
  }

  const std::vector<Sample>& samples_;
  double step_;
  SampleGrid grid_;
  std::vector<int> owner_;
  FeatureKind kind_ = FeatureKind::crease;
};

// The point nearest to every line (point, unit direction) in the least-squares sense.
std::optional<Vec3> nearest_to_lines(const std::vector<std::pair<Vec3, Vec3>>& lines) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& [point, direction] : lines) {
    const Eigen::Vector3d d(direction[0], direction[1], direction[2]);
    const Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - d * d.transpose();
    m += projector;
    rhs += projector * Eigen::Vector3d(point[0], point[1], point[2]);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = solver.eigenvalues();       // ascending
  if (!(lambda[0] > 1e-3 * lambda[2])) return std::nullopt;  // parallel lines
  const Eigen::Vector3d x = m.ldlt().solve(rhs);
  return Vec3(x[0], x[1], x[2]);
}

struct End {
  int feature;
  bool at_start;
  Vec3 point;
  Vec3 outward;
};

End end_of(const Feature& feature, int index, bool at_start) {
  const std::vector<Vec3>& p = feature.points;
  const Vec3 last = at_start ? p.front() : p.back();
  const Vec3 before = at_start ? p[std::min<std::size_t>(2, p.size() - 1)]
                               : p[p.size() - 1 - std::min<std::size_t>(2, p.size() - 1)];
  return {index, at_start, last, (last - before).normalized()};
}

// Parameter along ray (a, da) of its closest approach to line (b, db), and that distance.
std::pair<double, double> closest_approach(const Vec3& a, const Vec3& da, const Vec3& b,
                                           const Vec3& db) {
  const Vec3 w = a - b;
  const double c = dot(da, db);
  const double denominator = 1 - c * c;
  if (denominator < 1e-9)
    return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const double s = (c * dot(db, w) - dot(da, w)) / denominator;
  const double t = (dot(db, w) - c * dot(da, w)) / denominator;
  return {s, ((a + s * da) - (b + t * db)).norm()};
}

void extend_to(Feature& feature, bool at_start, const Vec3& corner, std::vector<int> meets) {
  FeatureEnd& end = at_start ? feature.start : feature.end;
  end.corner = true;
  end.point = corner;
  end.meets = std::move(meets);
  const Vec3 current = at_start ? feature.points.front() : feature.points.back();
  if ((corner - current).norm() > 1e-12) {
    // (reverse, append, reverse: GCC 12 warns of a null dereference in vector::insert at begin)
    if (at_start) std::reverse(feature.points.begin(), feature.points.end());
    feature.points.push_back(corner);
    if (at_start) std::reverse(feature.points.begin(), feature.points.end());
  }
  feature.length = 0;
  for (std::size_t i = 1; i < feature.points.size(); ++i)
    feature.length += (feature.points[i] - feature.points[i - 1]).norm();
}

}  // namespace

std::vector<Trace> trace_samples(const std::vector<Sample>& samples, double step) {
  if (samples.empty()) return {};
  return Tracer(samples, step).run();
}

void join_corners(std::vector<Feature>& features, double radius) {
  const double reach = 3 * radius;
  std::vector<End> ends;
  for (std::size_t i = 0; i < features.size(); ++i) {
    if (features[i].closed || features[i].points.size() < 2) continue;
    ends.push_back(end_of(features[i], static_cast<int>(i), true));
    ends.push_back(end_of(features[i], static_cast<int>(i), false));
  }
  // Ends whose rays meet ahead of both, within reach: union them into corners.
  std::vector<int> parent(ends.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)];
    return i;
  };
  for (std::size_t i = 0; i < ends.size(); ++i)
    for (std::size_t j = i + 1; j < ends.size(); ++j) {
      const End& a = ends[i];
      const End& b = ends[j];
      if (a.feature == b.feature || (a.point - b.point).norm() > 2 * reach) continue;
      const auto [s, gap] = closest_approach(a.point, a.outward, b.point, b.outward);
      const auto [t, gap_b] = closest_approach(b.point, b.outward, a.point, a.outward);
      if (gap > 0.5 * radius || s < -radius || s > reach || t < -radius || t > reach) continue;
      parent[static_cast<std::size_t>(find(static_cast<int>(j)))] = find(static_cast<int>(i));
    }
  std::map<int, std::vector<std::size_t>> clusters;
  for (std::size_t i = 0; i < ends.size(); ++i) clusters[find(static_cast<int>(i))].push_back(i);
  std::vector<char> joined(ends.size(), 0);
  for (const auto& [root, members] : clusters) {
    if (members.size() < 2) continue;
    std::vector<std::pair<Vec3, Vec3>> lines;
    for (std::size_t m : members) lines.emplace_back(ends[m].point, ends[m].outward);
    const std::optional<Vec3> corner = nearest_to_lines(lines);
    if (!corner) continue;
    bool near = true;
    for (std::size_t m : members) near = near && (*corner - ends[m].point).norm() <= reach;
    if (!near) continue;
    for (std::size_t m : members) {
      std::vector<int> meets;
      for (std::size_t other : members)
        if (ends[other].feature != ends[m].feature) meets.push_back(ends[other].feature);
      std::sort(meets.begin(), meets.end());
      meets.erase(std::unique(meets.begin(), meets.end()), meets.end());
      extend_to(features[static_cast<std::size_t>(ends[m].feature)], ends[m].at_start, *corner,
                meets);
      joined[m] = 1;
    }
  }
  // An end that runs into the middle of another feature: a T, the corner on that feature.
  for (std::size_t i = 0; i < ends.size(); ++i) {
    if (joined[i]) continue;
    const End& e = ends[i];
    double best = reach;
    int best_feature = -1;
    Vec3 best_point;
    for (std::size_t f = 0; f < features.size(); ++f) {
      if (static_cast<int>(f) == e.feature) continue;
      const std::vector<Vec3>& p = features[f].points;
      for (std::size_t k = 1; k < p.size(); ++k) {
        const Vec3 along = p[k] - p[k - 1];
        const double length = along.norm();
        if (length == 0) continue;
        const auto [s, gap] = closest_approach(e.point, e.outward, p[k - 1], along / length);
        if (gap > 0.5 * radius || s < -radius || s > best) continue;
        const Vec3 hit = e.point + s * e.outward;
        const double along_segment = dot(hit - p[k - 1], along / length);
        if (along_segment < -0.5 * radius || along_segment > length + 0.5 * radius) continue;
        best = s;
        best_feature = static_cast<int>(f);
        best_point = hit;
      }
    }
    if (best_feature >= 0)
      extend_to(features[static_cast<std::size_t>(e.feature)], e.at_start, best_point,
                {best_feature});
  }
}

void measure_room(std::vector<Feature>& features, const std::vector<const Trace*>& traces,
                  const std::vector<Sample>& samples, double radius) {
  const double cone = std::cos(45 * M_PI / 180);
  for (std::size_t i = 0; i < features.size(); ++i) {
    Feature& feature = features[i];
    const Trace& trace = *traces[i];
    double room[2] = {std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
    const auto near_corner = [&](const Vec3& q) {
      for (const FeatureEnd* end : {&feature.start, &feature.end})
        if (end->corner && (q - end->point).norm() < 3 * radius) return true;
      return false;
    };
    for (std::size_t k = 0; k < trace.points.size(); ++k) {
      const Vec3 p = trace.points[k];
      // Next to a corner the features meeting there are beside it by construction; a grid stops
      // short of the corner (docs/features.md, "Corners").
      if (near_corner(p)) continue;
      const Vec3 before = trace.points[k == 0 ? 0 : k - 1];
      const Vec3 after = trace.points[std::min(k + 1, trace.points.size() - 1)];
      if ((after - before).norm() == 0) continue;
      const Vec3 direction = (after - before).normalized();
      // The member sample nearest this point gives the two sides.
      const Sample* nearest = nullptr;
      double nearest_distance = std::numeric_limits<double>::infinity();
      for (int m : trace.members) {
        const double d = (samples[static_cast<std::size_t>(m)].point - p).norm();
        if (d < nearest_distance) {
          nearest_distance = d;
          nearest = &samples[static_cast<std::size_t>(m)];
        }
      }
      if (!nearest) continue;
      const Vec3 up = (nearest->normal[0] + nearest->normal[1]).normalized();
      const Vec3 left = cross(up, direction);
      const int left_side = dot(nearest->side[0], left) >= 0 ? 0 : 1;
      const Vec3 sides[2] = {nearest->side[left_side], nearest->side[1 - left_side]};
      for (std::size_t f = 0; f < features.size(); ++f) {
        if (f == i) continue;
        for (const Vec3& q : features[f].points) {
          if (near_corner(q)) continue;
          const Vec3 offset = q - p;
          const double distance = offset.norm();
          for (int side = 0; side < 2; ++side)
            if (dot(offset, sides[side]) >= cone * distance)
              room[side] = std::min(room[side], distance);
        }
      }
    }
    feature.room_left = room[0];
    feature.room_right = room[1];
  }
}

}  // namespace fishbone::geom::feature_detail
