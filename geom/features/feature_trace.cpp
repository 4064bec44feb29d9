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
        // A loop whose march stopped a step or two short of its start (a hole's rim where the
        // samples thin out) closes: its two ends are that near, far along it.
        if (trace.points.size() > 8 &&
            (trace.points.back() - trace.points.front()).norm() <= 2 * step_)
          trace.closed = true;
        // A march that went round a loop more than once without passing close enough to its
        // start to close it (a hole's rim traced twice round) closes where it first runs over
        // its beginning: the loop is the points from its beginning to there.
        const std::vector<Vec3>& p = trace.points;
        for (std::size_t j = 8; j < p.size() && !trace.closed; ++j)
          for (std::size_t i = 0; i < 3 && i + 8 <= j; ++i)
            if ((p[j] - p[i]).norm() < step_) {
              trace.points = std::vector<Vec3>(p.begin() + static_cast<std::ptrdiff_t>(i),
                                               p.begin() + static_cast<std::ptrdiff_t>(j));
              trace.closed = true;
              break;
            }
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

// Whether a feature runs straight into its end: its last three segments turn by less than 15
// degrees each (a curved feature's tangent at its end says nothing of where it would go on;
// a hole's rim traced open would be joined across the flat to whatever its tangent meets).
bool straight_end(const Feature& feature, bool at_start) {
  const std::vector<Vec3>& p = feature.points;
  if (p.size() < 4) return true;
  const auto at = [&](std::size_t k) { return at_start ? p[k] : p[p.size() - 1 - k]; };
  for (std::size_t k = 0; k + 2 < 4; ++k) {
    const Vec3 a = at(k) - at(k + 1);
    const Vec3 b = at(k + 1) - at(k + 2);
    if (a.norm() == 0 || b.norm() == 0) continue;
    if (dot(a, b) < std::cos(15 * M_PI / 180) * a.norm() * b.norm()) return false;
  }
  return true;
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

namespace {

// Arc length along a polyline at each of its points.
std::vector<double> arc_lengths(const std::vector<Vec3>& points) {
  std::vector<double> s(points.size(), 0);
  for (std::size_t i = 1; i < points.size(); ++i)
    s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
  return s;
}

// Per member of the trace: the index of the trace point nearest to it.
std::vector<std::size_t> nearest_points(const Trace& trace, const std::vector<Sample>& samples) {
  // The trace points bucketed on a grid of cells as large as its longest segment: a member
  // whose nearest point found in the cells around its own lies within a cell has it exactly
  // (anything nearer would be in those cells); the others are searched over all points.
  const std::vector<Vec3>& p = trace.points;
  double cell = 0;
  for (std::size_t k = 1; k < p.size(); ++k) cell = std::max(cell, (p[k] - p[k - 1]).norm());
  const auto all_points = [&](const Vec3& q) {
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < p.size(); ++k) {
      const double d = (p[k] - q).sqrnorm();
      if (d < best_distance) {
        best_distance = d;
        best = k;
      }
    }
    return best;
  };
  std::vector<std::size_t> nearest;
  nearest.reserve(trace.members.size());
  if (!(cell > 0)) {
    for (int m : trace.members)
      nearest.push_back(all_points(samples[static_cast<std::size_t>(m)].point));
    return nearest;
  }
  using Key = std::array<long, 3>;
  const auto key = [&](const Vec3& q) {
    return Key{static_cast<long>(std::floor(q[0] / cell)),
               static_cast<long>(std::floor(q[1] / cell)),
               static_cast<long>(std::floor(q[2] / cell))};
  };
  std::map<Key, std::vector<std::size_t>> cells;
  for (std::size_t k = 0; k < p.size(); ++k) cells[key(p[k])].push_back(k);
  for (int m : trace.members) {
    const Vec3& q = samples[static_cast<std::size_t>(m)].point;
    const Key at = key(q);
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (long i = at[0] - 1; i <= at[0] + 1; ++i)
      for (long j = at[1] - 1; j <= at[1] + 1; ++j)
        for (long l = at[2] - 1; l <= at[2] + 1; ++l) {
          const auto it = cells.find({i, j, l});
          if (it == cells.end()) continue;
          for (std::size_t k : it->second) {
            const double d = (p[k] - q).sqrnorm();
            if (d < best_distance || (d == best_distance && k < best)) {
              best_distance = d;
              best = k;
            }
          }
        }
    nearest.push_back(best_distance <= cell * cell ? best : all_points(q));
  }
  return nearest;
}

// The trace cut at its point k (both pieces hold it); a member goes to the piece of its nearest
// trace point (the first at k).
std::pair<Trace, Trace> cut_trace(const Trace& trace, std::size_t k,
                                  const std::vector<Sample>& samples) {
  const std::vector<std::size_t> nearest = nearest_points(trace, samples);
  Trace first;
  Trace second;
  const auto at = static_cast<std::ptrdiff_t>(k);
  first.points.assign(trace.points.begin(), trace.points.begin() + at + 1);
  second.points.assign(trace.points.begin() + at, trace.points.end());
  for (std::size_t i = 0; i < trace.members.size(); ++i)
    (nearest[i] <= k ? first : second).members.push_back(trace.members[i]);
  return {std::move(first), std::move(second)};
}

double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

// The trace points where the angle changes by more than `min_change` degrees: the median angle
// of the samples within `window` before a point and after it differ that much; per stretch of
// such points, the one that splits the samples around it best into the two angles.
std::vector<std::size_t> angle_changes(const Trace& trace, const std::vector<Sample>& samples,
                                       double window, double min_piece, double min_change) {
  const std::vector<double> s = arc_lengths(trace.points);
  const std::vector<std::size_t> nearest = nearest_points(trace, samples);
  std::vector<std::pair<double, double>> along;  // (arc length, angle), sorted
  for (std::size_t i = 0; i < trace.members.size(); ++i)
    along.emplace_back(s[nearest[i]], samples[static_cast<std::size_t>(trace.members[i])].angle);
  std::sort(along.begin(), along.end());
  // The angles of the samples in [from, to) (closed_left) or (from, to].
  const auto angles_in = [&](double from, double to, bool closed_left) {
    const auto bound = [&](double t) {
      return closed_left ? std::lower_bound(along.begin(), along.end(), t,
                                            [](const auto& a, double v) { return a.first < v; })
                         : std::upper_bound(along.begin(), along.end(), t,
                                            [](double v, const auto& a) { return v < a.first; });
    };
    std::vector<double> angles;
    const auto last = bound(to);
    for (auto it = bound(from); it < last; ++it) angles.push_back(it->second);
    return angles;
  };
  std::vector<double> change(trace.points.size(), 0);
  for (std::size_t k = 0; k < trace.points.size(); ++k) {
    if (s[k] < min_piece || s.back() - s[k] < min_piece) continue;
    const std::vector<double> before = angles_in(s[k] - window, s[k], true);
    const std::vector<double> after = angles_in(s[k], s[k] + window, false);
    if (before.size() < 3 || after.size() < 3) continue;
    change[k] = std::abs(median_of(before) - median_of(after));
  }
  std::vector<std::size_t> cuts;
  for (std::size_t k = 0; k < change.size();) {
    if (change[k] <= min_change) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < change.size() && change[end] > min_change) ++end;
    // The cut: where the fewest samples around the stretch lie on the wrong side of it (a
    // sample belongs to the side whose angle, the median just beyond the stretch, is nearer).
    std::vector<double> low_side = angles_in(s[k] - window, s[k], true);
    std::vector<double> high_side = angles_in(s[end - 1], s[end - 1] + window, false);
    if (low_side.empty() || high_side.empty()) {
      k = end;
      continue;
    }
    const double low = median_of(low_side);
    const double high = median_of(high_side);
    const auto wrong = [&](std::size_t j) {
      int count = 0;
      for (const auto& [t, angle] : along) {
        if (t < s[k] - window || t > s[end - 1] + window) continue;
        const bool nearer_low = std::abs(angle - low) < std::abs(angle - high);
        if ((t <= s[j]) != nearer_low) ++count;
      }
      return count;
    };
    int fewest = std::numeric_limits<int>::max();
    std::size_t first = k;
    std::size_t last = k;
    for (std::size_t j = k; j < end; ++j) {
      const int count = wrong(j);
      if (count < fewest) {
        fewest = count;
        first = last = j;
      } else if (count == fewest) {
        last = j;
      }
    }
    const std::size_t cut = (first + last) / 2;
    if ((cuts.empty() || s[cut] - s[cuts.back()] >= min_piece) && s.back() - s[cut] >= min_piece)
      cuts.push_back(cut);
    k = end;
  }
  return cuts;
}

}  // namespace

std::vector<Link> split_at_angle_changes(std::vector<Trace>& traces,
                                         const std::vector<Sample>& samples, double radius,
                                         double min_piece, double min_change) {
  std::vector<Trace> pieces;
  std::vector<Link> links;
  for (Trace& trace : traces) {
    const std::vector<std::size_t> cuts =
        trace.closed ? std::vector<std::size_t>{}
                     : angle_changes(trace, samples, 2 * radius, min_piece, min_change);
    // From the last cut back, so that the earlier cut indices stay valid.
    std::vector<Trace> tail;
    Trace rest = std::move(trace);
    for (auto it = cuts.rbegin(); it != cuts.rend(); ++it) {
      auto [first, second] = cut_trace(rest, *it, samples);
      tail.push_back(std::move(second));
      rest = std::move(first);
    }
    pieces.push_back(std::move(rest));
    for (auto it = tail.rbegin(); it != tail.rend(); ++it) {
      const int previous = static_cast<int>(pieces.size()) - 1;
      links.push_back({{previous, false}, {previous + 1, true}});
      pieces.push_back(std::move(*it));
    }
  }
  traces = std::move(pieces);
  return links;
}

std::vector<Feature> join_corners(std::vector<Trace>& traces, std::vector<Link> links,
                                  const std::vector<Sample>& samples, double edge, double radius,
                                  double min_piece) {
  const double reach = 3 * radius;
  for (;;) {
    std::vector<Feature> features;
    for (const Trace& trace : traces) features.push_back(make_feature(trace, samples, edge));
    std::vector<End> ends;
    std::map<std::pair<int, bool>, std::size_t> end_index;
    for (std::size_t i = 0; i < features.size(); ++i) {
      if (features[i].closed || features[i].points.size() < 2) continue;
      for (const bool at_start : {true, false}) {
        end_index[{static_cast<int>(i), at_start}] = ends.size();
        ends.push_back(end_of(features[i], static_cast<int>(i), at_start));
      }
    }
    // Ends that are linked, or whose rays meet ahead of both within reach, meet: each such pair
    // with the point where they meet.
    struct Meeting {
      std::size_t a;
      std::size_t b;
      Vec3 point;
    };
    std::vector<Meeting> meetings;
    std::vector<char> linked(ends.size(), 0);
    for (const Link& link : links) {
      const auto a = end_index.find({link.a.trace, link.a.at_start});
      const auto b = end_index.find({link.b.trace, link.b.at_start});
      if (a == end_index.end() || b == end_index.end()) continue;
      meetings.push_back(
          {a->second, b->second, 0.5 * (ends[a->second].point + ends[b->second].point)});
      linked[a->second] = linked[b->second] = 1;
    }
    for (std::size_t i = 0; i < ends.size(); ++i)
      for (std::size_t j = i + 1; j < ends.size(); ++j) {
        const End& a = ends[i];
        const End& b = ends[j];
        if (a.feature == b.feature || (a.point - b.point).norm() > 2 * reach) continue;
        // Two ends facing each other on one line (a trace broken where the band is confused)
        // meet halfway.
        const Vec3 ahead = b.point - a.point;
        if (dot(a.outward, b.outward) < -0.95 && dot(ahead, a.outward) > 0 &&
            ahead.norm() <= reach &&
            (ahead - dot(ahead, a.outward) * a.outward).norm() <= 0.5 * radius) {
          meetings.push_back({i, j, 0.5 * (a.point + b.point)});
          continue;
        }
        const auto [s, gap] = closest_approach(a.point, a.outward, b.point, b.outward);
        const auto [t, gap_b] = closest_approach(b.point, b.outward, a.point, a.outward);
        if (gap > 0.5 * radius || s < -radius || s > reach || t < -radius || t > reach) continue;
        meetings.push_back({i, j, 0.5 * ((a.point + s * a.outward) + (b.point + t * b.outward))});
      }
    // Meetings within a band radius of each other are one corner; an end that meets others at
    // more than one corner (its line runs through two, such as a hole's corners in line with
    // an edge) belongs to the one nearest to it.
    std::vector<int> parent(meetings.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto find = [&](int i) {
      while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)];
      return i;
    };
    for (std::size_t i = 0; i < meetings.size(); ++i)
      for (std::size_t j = i + 1; j < meetings.size(); ++j)
        if ((meetings[i].point - meetings[j].point).norm() <= radius)
          parent[static_cast<std::size_t>(find(static_cast<int>(j)))] = find(static_cast<int>(i));
    std::vector<int> group(ends.size(), -1);
    std::vector<double> group_distance(ends.size(), std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < meetings.size(); ++k)
      for (const std::size_t e : {meetings[k].a, meetings[k].b}) {
        const double d = (meetings[k].point - ends[e].point).norm();
        if (d < group_distance[e]) {
          group_distance[e] = d;
          group[e] = find(static_cast<int>(k));
        }
      }
    std::map<int, std::vector<std::size_t>> clusters;
    for (std::size_t i = 0; i < ends.size(); ++i)
      if (group[i] >= 0) clusters[group[i]].push_back(i);
    // Each cluster's corner: the point nearest all their lines (the ends' mean where the lines
    // are parallel: a feature cut where its angle changes).
    std::vector<std::pair<std::vector<std::size_t>, Vec3>> corners;
    std::vector<char> joined(ends.size(), 0);
    const auto corner_of = [&](const std::vector<std::size_t>& members) -> std::optional<Vec3> {
      std::vector<std::pair<Vec3, Vec3>> lines;
      Vec3 mean{0, 0, 0};
      for (std::size_t m : members) {
        lines.emplace_back(ends[m].point, ends[m].outward);
        mean += ends[m].point / static_cast<double>(members.size());
      }
      std::optional<Vec3> corner = nearest_to_lines(lines);
      if (!corner) corner = mean;  // parallel lines: ends facing each other
      for (std::size_t m : members)
        if ((*corner - ends[m].point).norm() > reach) return std::nullopt;
      return corner;
    };
    for (const auto& [root, all_members] : clusters) {
      if (all_members.size() < 2) continue;
      std::vector<std::size_t> members = all_members;
      std::optional<Vec3> corner = corner_of(members);
      if (!corner) {
        // A cut feature's pieces meet even where the ends that joined them do not.
        members.clear();
        for (std::size_t m : all_members)
          if (linked[m]) members.push_back(m);
        if (members.size() < 2) continue;
        corner = corner_of(members);
        if (!corner) continue;
      }
      corners.emplace_back(members, *corner);
      for (std::size_t m : members) joined[m] = 1;
    }
    // Where a corner, or an end that is none, runs into the middle of another feature: a T.
    struct Hit {
      std::vector<std::size_t> ends;  // the ends meeting there
      int feature = -1;
      Vec3 point{0, 0, 0};
    };
    std::vector<Hit> hits;
    // The nearest feature (other than `exclude`) that end i's ray runs into within reach.
    const auto ray_hit = [&](std::size_t i, const std::vector<int>& exclude) {
      const End& e = ends[i];
      double best = reach;
      Hit hit{{i}, -1, {0, 0, 0}};
      for (std::size_t f = 0; f < features.size(); ++f) {
        if (std::find(exclude.begin(), exclude.end(), static_cast<int>(f)) != exclude.end())
          continue;
        const std::vector<Vec3>& p = features[f].points;
        for (std::size_t k = 1; k < p.size(); ++k) {
          const Vec3 along = p[k] - p[k - 1];
          const double length = along.norm();
          if (length == 0) continue;
          const auto [s, gap] = closest_approach(e.point, e.outward, p[k - 1], along / length);
          if (gap > 0.5 * radius || s < -radius || s > best) continue;
          const Vec3 point = e.point + s * e.outward;
          const double along_segment = dot(point - p[k - 1], along / length);
          if (along_segment < -0.5 * radius || along_segment > length + 0.5 * radius) continue;
          best = s;
          hit.feature = static_cast<int>(f);
          hit.point = point;
        }
      }
      return std::pair{hit, best};
    };
    for (std::size_t i = 0; i < ends.size(); ++i) {
      if (joined[i] ||
          !straight_end(features[static_cast<std::size_t>(ends[i].feature)], ends[i].at_start))
        continue;
      const Hit hit = ray_hit(i, {ends[i].feature}).first;
      if (hit.feature >= 0) hits.push_back(hit);
    }
    std::vector<Hit> corner_hits;
    for (const auto& [members, corner] : corners) {
      double best = 0.5 * radius;
      Hit hit{members, -1, corner};
      for (std::size_t f = 0; f < features.size(); ++f) {
        bool member = false;
        for (std::size_t m : members) member = member || ends[m].feature == static_cast<int>(f);
        if (member) continue;
        const std::vector<Vec3>& p = features[f].points;
        for (std::size_t k = 1; k < p.size(); ++k) {
          const Vec3 along = p[k] - p[k - 1];
          const double length = along.norm();
          if (length == 0) continue;
          const double t = std::clamp(dot(corner - p[k - 1], along) / (length * length), 0.0, 1.0);
          const double d = (corner - (p[k - 1] + t * along)).norm();
          if (d < best) {
            best = d;
            hit.feature = static_cast<int>(f);
          }
        }
      }
      // A corner just short of the feature it runs into (the creases ending on it join each
      // other first where the band cannot resolve them, within about a band radius of it):
      // where their rays meet it, at most 1.5 band radii on. Not where three or more creases end
      // (a T gives two ends at most, one each side: three ends are a corner of their own, such
      // as a box's, next to a narrow face's far edge).
      if (hit.feature < 0 && members.size() <= 2) {
        std::vector<int> exclude;
        for (std::size_t m : members) exclude.push_back(ends[m].feature);
        double nearest = 1.5 * radius;
        for (std::size_t m : members) {
          if (!straight_end(features[static_cast<std::size_t>(ends[m].feature)], ends[m].at_start))
            continue;
          const auto [ray, s] = ray_hit(m, exclude);
          if (ray.feature >= 0 && s < nearest) {
            nearest = s;
            hit.feature = ray.feature;
            hit.point = ray.point;
          }
        }
      }
      if (hit.feature >= 0) corner_hits.push_back(hit);
    }
    // The first T far enough from the hit feature's ends cuts it; then everything is redone.
    bool cut = false;
    for (const std::vector<Hit>* list : {&corner_hits, &hits}) {
      for (const Hit& hit : *list) {
        const auto f = static_cast<std::size_t>(hit.feature);
        if (traces[f].closed) continue;
        const std::vector<Vec3>& p = traces[f].points;
        std::size_t k = 0;
        for (std::size_t j = 1; j < p.size(); ++j)
          if ((p[j] - hit.point).norm() < (p[k] - hit.point).norm()) k = j;
        const std::vector<double> s = arc_lengths(p);
        if (s[k] < min_piece || s.back() - s[k] < min_piece) continue;
        auto [first, second] = cut_trace(traces[f], k, samples);
        const int added = static_cast<int>(traces.size());
        traces[f] = std::move(first);
        traces.push_back(std::move(second));
        const auto moved = [&](EndRef& ref) {
          if (ref.trace == hit.feature && !ref.at_start) ref.trace = added;
        };
        for (Link& link : links) {
          moved(link.a);
          moved(link.b);
        }
        links.push_back({{hit.feature, false}, {added, true}});
        for (std::size_t m : hit.ends) {
          EndRef ref{ends[m].feature, ends[m].at_start};
          moved(ref);
          links.push_back({ref, {added, true}});
        }
        cut = true;
        break;
      }
      if (cut) break;
    }
    if (cut) continue;
    for (const auto& [members, corner] : corners)
      for (std::size_t m : members) {
        std::vector<int> meets;
        for (std::size_t other : members)
          if (ends[other].feature != ends[m].feature) meets.push_back(ends[other].feature);
        std::sort(meets.begin(), meets.end());
        meets.erase(std::unique(meets.begin(), meets.end()), meets.end());
        extend_to(features[static_cast<std::size_t>(ends[m].feature)], ends[m].at_start, corner,
                  meets);
      }
    for (const Hit& hit : hits)
      extend_to(features[static_cast<std::size_t>(ends[hit.ends.front()].feature)],
                ends[hit.ends.front()].at_start, hit.point, {hit.feature});
    return features;
  }
}

std::vector<Trace> bridging_traces(const std::vector<Trace>& traces, const std::vector<Link>& links,
                                   const std::vector<Trace>& short_traces,
                                   const std::vector<Sample>& samples, double edge, double radius,
                                   double min_piece) {
  if (short_traces.empty()) return {};
  const double reach = 3 * radius;  // as join_corners
  std::vector<Trace> joined_traces = traces;
  std::vector<Vec3> ends;
  std::vector<int> owner;  // the feature of each end
  const std::vector<Feature> joined =
      join_corners(joined_traces, links, samples, edge, radius, min_piece);
  for (std::size_t f = 0; f < joined.size(); ++f) {
    if (joined[f].closed || joined[f].points.empty()) continue;
    for (const Vec3& point : {joined[f].start.point, joined[f].end.point}) {
      ends.push_back(point);
      owner.push_back(static_cast<int>(f));
    }
  }
  // The features ending at end i's point.
  const auto ending_at = [&](std::size_t i) {
    std::vector<int> at;
    for (std::size_t j = 0; j < ends.size(); ++j)
      if ((ends[j] - ends[i]).norm() <= 1e-9 * (1 + ends[i].norm())) at.push_back(owner[j]);
    return at;
  };
  // The nearest end of the features that the ray of `end` runs into (its index in `ends`).
  const auto runs_into = [&](const End& end) {
    std::ptrdiff_t best = -1;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ends.size(); ++i) {
      const Vec3 offset = ends[i] - end.point;
      const double s = dot(offset, end.outward);
      if (s < -radius || s > reach || (offset - s * end.outward).norm() > 0.5 * radius) continue;
      if (offset.norm() < nearest) {
        nearest = offset.norm();
        best = static_cast<std::ptrdiff_t>(i);
      }
    }
    return best;
  };
  std::vector<Trace> kept;
  for (const Trace& trace : short_traces) {
    if (trace.closed) continue;
    const Feature feature = make_feature(trace, samples, edge);
    if (feature.points.size() < 2 || feature.length < radius) continue;
    const std::ptrdiff_t a = runs_into(end_of(feature, 0, true));
    const std::ptrdiff_t b = runs_into(end_of(feature, 0, false));
    if (a < 0 || b < 0 ||
        (ends[static_cast<std::size_t>(a)] - ends[static_cast<std::size_t>(b)]).norm() <= radius)
      continue;
    // Not between two ends of one feature: a loop traced open (a hole's rim), which the short
    // trace would close, or a second crease alongside one found.
    const std::vector<int> at_a = ending_at(static_cast<std::size_t>(a));
    const std::vector<int> at_b = ending_at(static_cast<std::size_t>(b));
    if (std::any_of(at_a.begin(), at_a.end(),
                    [&](int f) { return std::find(at_b.begin(), at_b.end(), f) != at_b.end(); }))
      continue;
    kept.push_back(trace);
  }
  return kept;
}

void measure_room(std::vector<Feature>& features, const std::vector<Trace>& traces,
                  const std::vector<Sample>& samples, double radius) {
  const double cone = std::cos(45 * M_PI / 180);
  for (std::size_t i = 0; i < features.size(); ++i) {
    Feature& feature = features[i];
    const Trace& trace = traces[i];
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
