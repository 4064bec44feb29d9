#pragma once
// Internal to geom/metrics: how the figures read a face (from its lexicographically smallest
// corner), exact point-triangle distances and the bounding-volume hierarchy over triangles that
// the sampled Hausdorff distance (metrics.cpp) and the ground-truth comparison (compare.cpp)
// query. Not installed for other libraries: docs/metrics.md states what these mean.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "geom/mesh/mesh.h"

namespace fishbone::geom::metrics_detail {

inline bool is_zero(const Vec3& v) {
  return v[0] == 0 && v[1] == 0 && v[2] == 0;
}

// Unit angle between two vectors by atan2(|a x b|, a . b): accurate near 0 and pi, where acos of
// the dot product loses half the digits.
inline double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b));
}

inline bool lexicographically_less(const Vec3& a, const Vec3& b) {
  return a[0] < b[0] || (a[0] == b[0] && (a[1] < b[1] || (a[1] == b[1] && a[2] < b[2])));
}

// Rotates a face's corners (and what goes with each edge k, corner k -> k + 1) so that the
// lexicographically smallest point comes first. Every figure reads a face this way, so it does
// not depend on which corner the mesh lists first: a face gives the same bits in every mesh that
// holds it (see FaceNeighbourhood).
template <typename PerEdge>
inline void canonicalize(std::array<Vec3, 3>& corners, std::array<PerEdge, 3>& per_edge) {
  std::size_t first = 0;
  for (std::size_t k = 1; k < 3; ++k)
    if (lexicographically_less(corners[k], corners[first])) first = k;
  const auto shift = static_cast<std::ptrdiff_t>(first);
  std::rotate(corners.begin(), corners.begin() + shift, corners.end());
  std::rotate(per_edge.begin(), per_edge.begin() + shift, per_edge.end());
}

// A mesh face read canonically: corner k is the from-vertex of halfedge k, which runs from
// corner k to corner k + 1.
struct MeshFace {
  std::array<Vec3, 3> corners;
  std::array<HalfedgeHandle, 3> halfedges;
};

inline MeshFace mesh_face(const Mesh& mesh, FaceHandle face) {
  MeshFace f;
  HalfedgeHandle h = mesh.halfedge_handle(face);
  for (std::size_t k = 0; k < 3; ++k, h = mesh.next_halfedge_handle(h)) {
    f.corners[k] = mesh.point(mesh.from_vertex_handle(h));
    f.halfedges[k] = h;
  }
  canonicalize(f.corners, f.halfedges);
  return f;
}

inline std::array<Vec3, 3> corners(const Mesh& mesh, FaceHandle face) {
  return mesh_face(mesh, face).corners;
}

// Unit normal of canonical corners; zero for a degenerate face.
inline Vec3 unit_normal(const std::array<Vec3, 3>& p) {
  const Vec3 n = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
  const double length = n.norm();
  return length > 0 ? Vec3(n / length) : Vec3(0, 0, 0);
}

// ---- point-to-triangle distance and the bounding-volume hierarchy --------------------------

struct Triangle {
  Vec3 a, b, c;
};

struct Box {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  void extend(const Vec3& p) {
    min.minimize(p);
    max.maximize(p);
  }
  double squared_distance(const Vec3& p) const {
    double sum = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double gap = std::max(std::max(min[axis] - p[axis], p[axis] - max[axis]), 0.0);
      sum += gap * gap;
    }
    return sum;
  }
};

inline double squared_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.sqrnorm();
  const double t = length2 > 0 ? std::clamp(OpenMesh::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).sqrnorm();
}

// Exact squared distance from p to a triangle: the region classification of Ericson,
// "Real-Time Collision Detection" 5.1.5, with the face region measured along the normal
// (no closest point is formed there, so a point over the face keeps full precision).
// Zero-area triangles are the union of their edges.
inline double squared_triangle_distance(const Vec3& p, const Triangle& t) {
  const Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const Vec3 normal = OpenMesh::cross(ab, ac);
  const double normal2 = normal.sqrnorm();
  if (normal2 == 0)
    return std::min({squared_segment_distance(p, t.a, t.b), squared_segment_distance(p, t.b, t.c),
                     squared_segment_distance(p, t.c, t.a)});
  const double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return ap.sqrnorm();
  const Vec3 bp = p - t.b;
  const double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return bp.sqrnorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (ap - (d1 / (d1 - d3)) * ab).sqrnorm();
  const Vec3 cp = p - t.c;
  const double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return cp.sqrnorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (ap - (d2 / (d2 - d6)) * ac).sqrnorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (bp - ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (t.c - t.b)).sqrnorm();
  const double height = OpenMesh::dot(ap, normal);
  return height * height / normal2;
}

// A bounding-volume hierarchy over triangles: median split on the longest axis of the
// centroids, leaves of up to four triangles, stored depth first (left child = node + 1).
// Nearest-triangle queries prune by box distance and start from a hint (the previous
// query's triangle), which makes the spatially coherent sample sequences cheap.
// Triangle counts are limited to 2^32 (node and triangle indices are 32-bit).
class TriangleTree {
 public:
  explicit TriangleTree(std::vector<Triangle> triangles) : triangles_(std::move(triangles)) {
    if (triangles_.empty()) return;
    std::vector<std::uint32_t> order(triangles_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
    std::vector<Vec3> centroids(triangles_.size());
    for (std::size_t i = 0; i < triangles_.size(); ++i)
      centroids[i] = (triangles_[i].a + triangles_[i].b + triangles_[i].c) / 3.0;
    nodes_.reserve(2 * triangles_.size() / leaf_size + 2);
    leaf_of_.resize(triangles_.size());
    build(order, centroids, 0, static_cast<std::uint32_t>(order.size()), 0);
    std::vector<Triangle> reordered;
    reordered.reserve(triangles_.size());
    for (std::uint32_t index : order) reordered.push_back(triangles_[index]);
    triangles_ = std::move(reordered);
    source_ = std::move(order);
  }

  bool empty() const { return triangles_.empty(); }
  std::size_t size() const { return triangles_.size(); }
  // Triangle i in leaf order (the order of Nearest::triangle) and its index in the input list.
  const Triangle& triangle(std::size_t i) const { return triangles_[i]; }
  std::size_t source(std::size_t i) const { return source_[i]; }

  // Calls visit(i, squared distance) for every triangle i (leaf order) within sqrt(squared_radius)
  // of p (distance <= radius), in leaf order of the depth-first walk (deterministic).
  template <typename Visit>
  void for_each_within(const Vec3& p, double squared_radius, Visit&& visit) const {
    if (triangles_.empty()) return;
    std::array<std::uint32_t, 128> stack;
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (node.box.squared_distance(p) > squared_radius) continue;
      if (node.right == 0) {
        for (std::uint32_t i = node.begin; i < node.end; ++i) {
          const double d = squared_triangle_distance(p, triangles_[i]);
          if (d <= squared_radius) visit(static_cast<std::size_t>(i), d);
        }
        continue;
      }
      stack[top++] = node.right;
      stack[top++] = static_cast<std::uint32_t>(&node - nodes_.data()) + 1;
    }
  }

  struct Nearest {
    double squared_distance;
    std::size_t triangle;
  };

  // Precondition: !empty() and hint < triangle count. The search starts in the hint's leaf and
  // climbs to the root, searching each sibling subtree on the way: every triangle outside the
  // leaf lies in exactly one such sibling, and near the hint the sibling boxes are mostly
  // pruned at once, which halves the box tests of a search from the root.
  Nearest nearest(const Vec3& p, std::size_t hint) const {
    std::uint32_t node = leaf_of_[hint];
    Nearest best =
        scan_leaf(p, nodes_[node], Nearest{std::numeric_limits<double>::infinity(), hint});
    while (node != 0 && best.squared_distance > 0) {
      const std::uint32_t parent = nodes_[node].parent;
      const std::uint32_t sibling = node == parent + 1 ? nodes_[parent].right : parent + 1;
      best = search(p, sibling, best);
      node = parent;
    }
    return best;
  }

 private:
  static constexpr std::uint32_t leaf_size = 4;

  struct Node {
    Box box;
    std::uint32_t begin = 0, end = 0;  // triangle range (leaves)
    std::uint32_t right = 0;           // right child; 0 marks a leaf
    std::uint32_t parent = 0;          // the root is its own parent
  };

  Nearest scan_leaf(const Vec3& p, const Node& leaf, Nearest best) const {
    for (std::uint32_t i = leaf.begin; i < leaf.end; ++i) {
      const double d = squared_triangle_distance(p, triangles_[i]);
      if (d < best.squared_distance) best = {d, i};
    }
    return best;
  }

  // Depth-first search of one subtree. Each stack entry carries its box distance, so a box is
  // measured once; an entry is dropped when the best has improved past it by the time it is
  // popped.
  Nearest search(const Vec3& p, std::uint32_t start, Nearest best) const {
    struct Entry {
      std::uint32_t node;
      double squared_distance;
    };
    std::array<Entry, 128> stack;  // depth + 1 entries at most (median splits: depth <= 32)
    std::size_t top = 0;
    stack[top++] = {start, nodes_[start].box.squared_distance(p)};
    while (top > 0) {
      const Entry entry = stack[--top];
      if (entry.squared_distance >= best.squared_distance) continue;
      const Node& node = nodes_[entry.node];
      if (node.right == 0) {
        best = scan_leaf(p, node, best);
        continue;
      }
      const Entry left{entry.node + 1, nodes_[entry.node + 1].box.squared_distance(p)};
      const Entry right{node.right, nodes_[node.right].box.squared_distance(p)};
      // The nearer child goes on top; a child that cannot beat the best is not pushed.
      const bool left_nearer = left.squared_distance <= right.squared_distance;
      const Entry& near = left_nearer ? left : right;
      const Entry& far = left_nearer ? right : left;
      if (far.squared_distance < best.squared_distance) stack[top++] = far;
      if (near.squared_distance < best.squared_distance) stack[top++] = near;
    }
    return best;
  }

  // Boxes are merged bottom-up: only leaves look at triangle corners.
  std::uint32_t build(std::vector<std::uint32_t>& order, const std::vector<Vec3>& centroids,
                      std::uint32_t begin, std::uint32_t end, std::uint32_t parent) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{Box{}, begin, end, 0, parent});
    if (end - begin <= leaf_size) {
      nodes_[index].box = leaf_box(order, begin, end);
      for (std::uint32_t i = begin; i < end; ++i) leaf_of_[i] = index;
      return index;
    }
    Box spread{centroids[order[begin]], centroids[order[begin]]};
    for (std::uint32_t i = begin; i < end; ++i) spread.extend(centroids[order[i]]);
    const Vec3 extent = spread.max - spread.min;
    const int axis = extent[0] >= extent[1] ? (extent[0] >= extent[2] ? 0 : 2)
                                            : (extent[1] >= extent[2] ? 1 : 2);
    const std::uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                     [&](std::uint32_t x, std::uint32_t y) {
                       return centroids[x][axis] < centroids[y][axis] ||
                              (centroids[x][axis] == centroids[y][axis] && x < y);
                     });
    const std::uint32_t left = build(order, centroids, begin, middle, index);
    const std::uint32_t right = build(order, centroids, middle, end, index);
    Box box = nodes_[left].box;
    box.extend(nodes_[right].box.min);
    box.extend(nodes_[right].box.max);
    nodes_[index].box = box;
    nodes_[index].right = right;
    return index;
  }

  Box leaf_box(const std::vector<std::uint32_t>& order, std::uint32_t begin,
               std::uint32_t end) const {
    Box box{triangles_[order[begin]].a, triangles_[order[begin]].a};
    for (std::uint32_t i = begin; i < end; ++i) {
      box.extend(triangles_[order[i]].a);
      box.extend(triangles_[order[i]].b);
      box.extend(triangles_[order[i]].c);
    }
    return box;
  }

  std::vector<Triangle> triangles_;     // in leaf order
  std::vector<Node> nodes_;             // depth first: left child = node + 1, root = 0
  std::vector<std::uint32_t> leaf_of_;  // leaf node of each triangle (leaf order)
  std::vector<std::uint32_t> source_;   // input index of each triangle (leaf order)
};

inline TriangleTree triangle_tree(const Mesh& mesh) {
  std::vector<Triangle> triangles;
  triangles.reserve(mesh.n_faces());
  for (FaceHandle face : mesh.faces()) {
    const auto p = corners(mesh, face);
    triangles.push_back({p[0], p[1], p[2]});
  }
  return TriangleTree(std::move(triangles));
}

}  // namespace fishbone::geom::metrics_detail
