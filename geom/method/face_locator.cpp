#include "geom/method/face_locator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geom/mesh/errors.h"

namespace fishbone::geom {

namespace {

constexpr int kLeafSize = 8;

double box_distance2(const Vec3& min, const Vec3& max, const Vec3& p) {
  double sum = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double below = min[axis] - p[axis];
    const double above = p[axis] - max[axis];
    const double gap = std::max({below, above, 0.0});
    sum += gap * gap;
  }
  return sum;
}

// Whether the box may hold a vertex on each side of the plane. Conservative by a small slack, so
// that rounding in the box test never hides a face the exact per-vertex test finds crossed.
bool box_straddles(const Vec3& min, const Vec3& max, const Plane& plane) {
  const Vec3 center = 0.5 * (min + max);
  const Vec3 half = 0.5 * (max - min);
  const double at_center = plane.signed_distance(center);
  const double radius = std::abs(plane.normal[0]) * half[0] + std::abs(plane.normal[1]) * half[1] +
                        std::abs(plane.normal[2]) * half[2];
  const double slack = 1e-12 * ((center - plane.point).norm() + half.norm());
  return at_center + radius >= -slack && at_center - radius <= slack;
}

}  // namespace

std::optional<FaceHit> nearest_crossing_scan(const Mesh& mesh, const Plane& plane,
                                             const Vec3& point, double max_distance) {
  std::optional<FaceHit> best;
  double best2 = max_distance * max_distance;
  for (const FaceHandle face : mesh.faces()) {
    // The three sign tests first: most faces are not crossed.
    const auto corners = face_corners(mesh, face);
    const bool first = plane.positive(mesh.point(corners[0]));
    if (plane.positive(mesh.point(corners[1])) == first &&
        plane.positive(mesh.point(corners[2])) == first)
      continue;
    const auto crossing = face_crossing(mesh, plane, face);
    if (!crossing) continue;
    const Vec3 nearest = nearest_on_segment(crossing->positions[0], crossing->positions[1], point);
    const double d2 = (nearest - point).sqrnorm();
    // Faces come in index order, so strict < keeps the lower index on ties.
    if (d2 < best2 || (d2 == best2 && !best)) {
      best2 = d2;
      best = FaceHit{face, nearest, std::sqrt(d2)};
    }
  }
  return best;
}

FaceLocator::FaceLocator(const Mesh& mesh) : face_count_(mesh.n_faces()) {
  std::vector<Vec3> centroids(mesh.n_faces(), Vec3(0, 0, 0));
  faces_.reserve(mesh.n_faces());
  for (const FaceHandle face : mesh.faces()) {
    centroids[static_cast<std::size_t>(face.idx())] = face_centroid(mesh, face);
    faces_.push_back(face);
  }
  if (faces_.empty()) return;
  nodes_.reserve(2 * (faces_.size() / kLeafSize + 1));
  nodes_.emplace_back();
  build(mesh, centroids, 0, 0, static_cast<int>(faces_.size()));
}

void FaceLocator::build(const Mesh& mesh, const std::vector<Vec3>& centroids, int at, int first,
                        int count) {
  const auto begin = faces_.begin() + first;
  const auto end = begin + count;
  if (count <= kLeafSize) {
    Vec3 min = mesh.point(*mesh.cfv_begin(*begin)), max = min;
    for (auto it = begin; it != end; ++it)
      for (const VertexHandle v : mesh.fv_range(*it)) {
        min.minimize(mesh.point(v));
        max.maximize(mesh.point(v));
      }
    nodes_[static_cast<std::size_t>(at)] = Node{min, max, first, count};
    return;
  }
  // Split at the median centroid along the widest axis of the centroids; ties broken by face
  // index, so the tree (and every query's tie-breaking walk) is the same on every run.
  Vec3 low = centroids[static_cast<std::size_t>(begin->idx())], high = low;
  for (auto it = begin; it != end; ++it) {
    low.minimize(centroids[static_cast<std::size_t>(it->idx())]);
    high.maximize(centroids[static_cast<std::size_t>(it->idx())]);
  }
  const Vec3 spread = high - low;
  const int axis =
      spread[0] >= spread[1] ? (spread[0] >= spread[2] ? 0 : 2) : (spread[1] >= spread[2] ? 1 : 2);
  const int half = count / 2;
  std::nth_element(begin, begin + half, end, [&](FaceHandle a, FaceHandle b) {
    const double ca = centroids[static_cast<std::size_t>(a.idx())][axis];
    const double cb = centroids[static_cast<std::size_t>(b.idx())][axis];
    return ca < cb || (ca == cb && a.idx() < b.idx());
  });
  // Both children are allocated before either is built; their boxes are known only afterwards
  // (bottom-up, so the build reads each vertex a bounded number of times).
  const int left = static_cast<int>(nodes_.size());
  const int right = left + 1;
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(mesh, centroids, left, first, half);
  build(mesh, centroids, right, first + half, count - half);
  Node node;
  node.min = nodes_[static_cast<std::size_t>(left)].min;
  node.max = nodes_[static_cast<std::size_t>(left)].max;
  node.min.minimize(nodes_[static_cast<std::size_t>(right)].min);
  node.max.maximize(nodes_[static_cast<std::size_t>(right)].max);
  node.first = left;
  node.count = -right;  // inner node: -(index of the right child)
  nodes_[static_cast<std::size_t>(at)] = node;
}

std::optional<FaceLocator::Hit> FaceLocator::nearest_crossing(const Mesh& mesh, const Plane& plane,
                                                              const Vec3& point,
                                                              double max_distance) const {
  if (mesh.n_faces() != face_count_)
    throw ArgumentError("mesh", "face locator: queried with another mesh than it was built from");
  std::optional<Hit> best;
  double best2 = max_distance * max_distance;
  if (nodes_.empty()) return best;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    if (box_distance2(node.min, node.max, point) > best2) continue;
    if (!box_straddles(node.min, node.max, plane)) continue;
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const FaceHandle face = faces_[static_cast<std::size_t>(k)];
        const auto crossing = face_crossing(mesh, plane, face);
        if (!crossing) continue;
        const Vec3 nearest =
            nearest_on_segment(crossing->positions[0], crossing->positions[1], point);
        const double d2 = (nearest - point).sqrnorm();
        if (d2 < best2 || (d2 == best2 && (!best || face.idx() < best->face.idx()))) {
          best2 = d2;
          best = Hit{face, nearest, std::sqrt(d2)};
        }
      }
      continue;
    }
    // Visit the nearer child first (pushed last) so the bound tightens early.
    const int left = node.first, right = -node.count;
    const Node& a = nodes_[static_cast<std::size_t>(left)];
    const Node& b = nodes_[static_cast<std::size_t>(right)];
    const bool left_nearer =
        box_distance2(a.min, a.max, point) <= box_distance2(b.min, b.max, point);
    stack.push_back(left_nearer ? right : left);
    stack.push_back(left_nearer ? left : right);
  }
  return best;
}

}  // namespace fishbone::geom
