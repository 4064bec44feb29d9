#include "geom/stitch/stitch_seam.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "geom/stitch/triangulate.h"

namespace fishbone::geom::seam {

namespace {

class Mender {
 public:
  Mender(const Mesh& target, RegionCut& cut, const std::vector<std::pair<int, int>>& patch_edges)
      : soup_(cut.outside),
        first_new_(static_cast<int>(target.n_vertices())),
        first_new_point_(cut.first_new_point),
        target_(target),
        replaced_(cut.replaced_faces),
        alive_(soup_.triangles.size(), 1),
        origins_(soup_.triangles.size()) {
    for (std::size_t t = 0; t < origins_.size(); ++t) origins_[t] = {static_cast<int>(t)};
    for (const std::size_t t : cut.cut_triangles) index(t);
    for (const auto& [a, b] : patch_edges) edges_.insert(undirected_edge_key(a, b));
  }

  // The crossings of one step that stay on the seam.
  std::vector<int> mend(const SeamStep& step) {
    std::vector<int> remaining, chain;
    int anchor = step.from;
    std::vector<int> sequence = step.crossings;
    sequence.push_back(step.to);
    for (const int c : sequence) {
      const bool is_end = c == step.to;
      if (!is_end && c >= first_new_) {
        chain.push_back(c);
        continue;
      }
      // A target vertex on the seam (a crossing snapped onto it) stays: it is an anchor.
      if (!chain.empty() && !collapse(anchor, c, chain)) {
        const std::vector<int> left = one_by_one(anchor, c, chain);
        remaining.insert(remaining.end(), left.begin(), left.end());
      }
      if (!is_end) remaining.push_back(c);
      anchor = c;
      chain.clear();
    }
    return remaining;
  }

  // Where the whole chain cannot leave the seam, its crossings one at a time, each between its
  // neighbours on the seam: fewer crossings stay, so the patch's fan has fewer, wider triangles.
  // The crossings that stay, in order.
  // A removal changes only its two seam neighbours' stars, so after one the walk steps back one
  // crossing rather than starting over: linear in the chain (end ribs can hold a thousand).
  std::vector<int> one_by_one(int a, int b, std::vector<int> chain) {
    for (std::size_t k = 0; k < chain.size();) {
      const int left = k == 0 ? a : chain[k - 1];
      const int right = k + 1 == chain.size() ? b : chain[k + 1];
      if (!collapse(left, right, {chain[k]})) {
        ++k;
        continue;
      }
      chain.erase(chain.begin() + static_cast<std::ptrdiff_t>(k));
      if (k > 0) --k;
    }
    return chain;
  }

  // Drops the replaced triangles in place (no second copy of a million-triangle list).
  void compact() {
    std::size_t kept = 0;
    for (std::size_t t = 0; t < soup_.triangles.size(); ++t)
      if (alive_[t]) soup_.triangles[kept++] = soup_.triangles[t];
    soup_.triangles.resize(kept);
  }

 private:
  // A vertex's position: the target's own below first_new, else a new point of the soup.
  const Vec3& point(int v) const {
    return v < first_new_
               ? target_.point(VertexHandle(v))
               : soup_.points[first_new_point_ + static_cast<std::size_t>(v - first_new_)];
  }

  // Records triangle t in the stars of its new vertices and its edges among the known edges.
  void index(std::size_t t) {
    const Triangle& tri = soup_.triangles[t];
    bool has_new = false;
    for (const int v : tri)
      if (v >= first_new_) {
        stars_[v].push_back(static_cast<int>(t));
        has_new = true;
      }
    if (!has_new) return;
    for (int e = 0; e < 3; ++e)
      edges_.insert(undirected_edge_key(tri[static_cast<std::size_t>(e)],
                                        tri[static_cast<std::size_t>((e + 1) % 3)]));
  }

  bool edge_exists(int a, int b, const std::unordered_set<std::uint64_t>& stale) const {
    const std::uint64_t key = undirected_edge_key(a, b);
    if (stale.count(key)) return false;
    if (edges_.count(key)) return true;
    if (a < first_new_ && b < first_new_ && a < static_cast<int>(target_.n_vertices()) &&
        b < static_cast<int>(target_.n_vertices()))
      return target_.find_halfedge(VertexHandle(a), VertexHandle(b)).is_valid();
    return false;
  }

  std::vector<int> star_of(const std::vector<int>& chain) const {
    std::vector<int> triangles;
    for (const int c : chain) {
      const auto it = stars_.find(c);
      if (it == stars_.end()) continue;
      for (const int t : it->second)
        if (alive_[static_cast<std::size_t>(t)]) triangles.push_back(t);
    }
    std::sort(triangles.begin(), triangles.end());
    triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
    return triangles;
  }

  // The boundary of the union of `triangles` as one loop starting at `start`, or nothing when
  // it is not a single simple loop through `start`.
  std::optional<std::vector<int>> boundary_loop(const std::vector<int>& triangles, int start,
                                                std::unordered_set<std::uint64_t>& stale) const {
    std::unordered_set<std::uint64_t> directed;
    for (const int t : triangles) {
      const Triangle& tri = soup_.triangles[static_cast<std::size_t>(t)];
      for (int e = 0; e < 3; ++e)
        directed.insert(directed_edge_key(tri[static_cast<std::size_t>(e)],
                                          tri[static_cast<std::size_t>((e + 1) % 3)]));
    }
    std::unordered_map<int, int> next;
    for (const int t : triangles) {
      const Triangle& tri = soup_.triangles[static_cast<std::size_t>(t)];
      for (int e = 0; e < 3; ++e) {
        const int a = tri[static_cast<std::size_t>(e)],
                  b = tri[static_cast<std::size_t>((e + 1) % 3)];
        if (directed.count(directed_edge_key(b, a))) {
          stale.insert(undirected_edge_key(a, b));
          continue;
        }
        if (!next.emplace(a, b).second) return std::nullopt;  // two boundary edges leave a
      }
    }
    std::vector<int> loop{start};
    for (std::size_t guard = 0; guard <= next.size(); ++guard) {
      const auto it = next.find(loop.back());
      if (it == next.end()) return std::nullopt;
      if (it->second == start) break;
      loop.push_back(it->second);
    }
    if (loop.size() != next.size()) return std::nullopt;
    return loop;
  }

  // Replaces the star of `chain` (the crossings between anchors a and b) by a triangulation of
  // its boundary polygon without them. False (nothing changed) where that is not safe.
  bool collapse(int a, int b, const std::vector<int>& chain) {
    const std::vector<int> triangles = star_of(chain);
    if (triangles.empty()) return false;
    std::unordered_set<std::uint64_t> stale;
    const auto loop = boundary_loop(triangles, b, stale);
    if (!loop) return false;
    // The loop must run b -> c_r -> ... -> c_1 -> a, then around the outside back to b.
    const std::size_t r = chain.size();
    if (loop->size() < r + 2) return false;
    for (std::size_t k = 0; k < r; ++k)
      if ((*loop)[k + 1] != chain[r - 1 - k]) return false;
    if ((*loop)[r + 1] != a) return false;
    // No vertex may vanish but the crossings (a target vertex inside the star would).
    std::unordered_set<int> on_loop(loop->begin(), loop->end());
    for (const int t : triangles)
      for (const int v : soup_.triangles[static_cast<std::size_t>(t)])
        if (!on_loop.count(v)) return false;
    if (loop->size() == r + 2) {
      // The star lies between the seam and an edge a -> b (crossings just beside a seam vertex
      // leave such slivers): without it the seam is that edge, if a face holds b -> a beyond.
      if (!face_beyond(b, a, triangles)) return false;
      for (const int t : triangles) alive_[static_cast<std::size_t>(t)] = 0;
      return true;
    }
    std::vector<int> polygon{b, a};
    polygon.insert(polygon.end(), loop->begin() + static_cast<std::ptrdiff_t>(r + 2), loop->end());
    const auto result = triangulate(polygon, triangles, stale);
    const std::vector<int> origins = origins_of(triangles);
    if (!result || !keeps_shape(origins, *result)) return false;
    for (const int t : triangles) alive_[static_cast<std::size_t>(t)] = 0;
    for (const Triangle& tri : *result) {
      soup_.triangles.push_back(tri);
      alive_.push_back(1);
      origins_.push_back(origins);
      index(soup_.triangles.size() - 1);
      for (int e = 0; e < 3; ++e)
        edges_.insert(undirected_edge_key(tri[static_cast<std::size_t>(e)],
                                          tri[static_cast<std::size_t>((e + 1) % 3)]));
    }
    return true;
  }

  // Whether a face outside `star` holds the directed edge from -> to: a live cut piece, or a
  // face of the target that the cut left whole.
  bool face_beyond(int from, int to, const std::vector<int>& star) const {
    for (std::size_t t = 0; t < soup_.triangles.size(); ++t) {
      if (!alive_[t] || std::binary_search(star.begin(), star.end(), static_cast<int>(t))) continue;
      const Triangle& tri = soup_.triangles[t];
      for (int e = 0; e < 3; ++e)
        if (tri[static_cast<std::size_t>(e)] == from &&
            tri[static_cast<std::size_t>((e + 1) % 3)] == to)
          return true;
    }
    if (from >= first_new_ || to >= first_new_) return false;
    const HalfedgeHandle h = target_.find_halfedge(VertexHandle(from), VertexHandle(to));
    if (!h.is_valid() || !target_.face_handle(h).is_valid()) return false;
    // A target face the cut left whole is not in the soup; a replaced one is gone (inside) or
    // in pieces (checked above).
    return !std::binary_search(replaced_.begin(), replaced_.end(), target_.face_handle(h));
  }

  Vec3 unit_normal(const Triangle& tri) const {
    const Vec3& p0 = point(tri[0]);
    const Vec3 n = OpenMesh::cross(point(tri[1]) - p0, point(tri[2]) - p0);
    const double length = n.norm();
    return length > 0 ? n / length : Vec3(0, 0, 0);
  }

  // The cut pieces (triangles as the cut made them) that the star's triangles replace.
  std::vector<int> origins_of(const std::vector<int>& star) const {
    std::vector<int> origins;
    for (const int t : star) {
      const auto& o = origins_[static_cast<std::size_t>(t)];
      origins.insert(origins.end(), o.begin(), o.end());
    }
    std::sort(origins.begin(), origins.end());
    origins.erase(std::unique(origins.begin(), origins.end()), origins.end());
    return origins;
  }

  // The new triangles may not tilt further from the mean normal of the cut pieces they replace
  // than those pieces did, plus kShapeSlack. Where the seam crosses a curved surface, the patch's
  // boundary edge is a chord below the surface, and triangles from it to nearby target vertices
  // would stand up steeply; there the crossings stay (the patch's fan bridges the gap instead,
  // its apex a whole grid step away, so its fold stays small). Judged against the cut's own
  // pieces, not against triangles earlier removals made, so removing crossings one at a time
  // cannot tilt further, step by step, than removing them together could.
  bool keeps_shape(const std::vector<int>& star, const std::vector<Triangle>& replacement) const {
    static constexpr double kShapeSlack = 0.035;  // radians, about 2 degrees
    Vec3 mean(0, 0, 0);
    for (const int t : star) mean += unit_normal(soup_.triangles[static_cast<std::size_t>(t)]);
    if (!(mean.sqrnorm() > 0)) return false;
    mean /= mean.norm();
    const auto angle = [&](const Vec3& n) {
      return std::atan2(OpenMesh::cross(n, mean).norm(), OpenMesh::dot(n, mean));
    };
    double widest = 0;
    for (const int t : star)
      widest = std::max(widest, angle(unit_normal(soup_.triangles[static_cast<std::size_t>(t)])));
    for (const Triangle& tri : replacement) {
      const Vec3 n = unit_normal(tri);
      if (!(n.sqrnorm() > 0) || angle(n) > widest + kShapeSlack) return false;
    }
    return true;
  }

  // Ear clipping of the polygon projected along the star's mean normal; every new diagonal must
  // be a new edge of the mesh. Nothing when the projection is not counterclockwise or no valid
  // ear is left.
  std::optional<std::vector<Triangle>> triangulate(
      const std::vector<int>& polygon, const std::vector<int>& star,
      const std::unordered_set<std::uint64_t>& stale) const {
    Vec3 normal(0, 0, 0);
    for (const int t : star) {
      const Triangle& tri = soup_.triangles[static_cast<std::size_t>(t)];
      const Vec3& p0 = point(tri[0]);
      normal += OpenMesh::cross(point(tri[1]) - p0, point(tri[2]) - p0);
    }
    if (!(normal.sqrnorm() > 0)) return std::nullopt;
    normal /= normal.norm();
    const Vec3 seed = std::abs(normal[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    const Vec3 e1 = OpenMesh::cross(normal, seed).normalized();
    const Vec3 e2 = OpenMesh::cross(normal, e1);
    // The polygon's corners k = 0..n-1 in the plane; ear_clip works on these local indices.
    std::vector<PolygonPoint> flat;
    for (const int v : polygon) {
      const Vec3& p = point(v);
      flat.push_back(PolygonPoint{OpenMesh::dot(p, e1), OpenMesh::dot(p, e2), p});
    }
    double area = 0;
    for (std::size_t k = 0; k < flat.size(); ++k) {
      const PolygonPoint& p = flat[k];
      const PolygonPoint& q = flat[(k + 1) % flat.size()];
      area += p.x * q.y - p.y * q.x;
    }
    if (!(area > 0)) return std::nullopt;
    EarClipOptions clip;
    clip.tolerance = 1e-12 * area;
    clip.no_ear = NoEar::give_up;
    clip.may_join = [&](int a, int c) {
      return !edge_exists(polygon[static_cast<std::size_t>(a)],
                          polygon[static_cast<std::size_t>(c)], stale);
    };
    std::vector<int> local(polygon.size());
    for (std::size_t k = 0; k < local.size(); ++k) local[k] = static_cast<int>(k);
    auto triangles = ear_clip(std::move(local), flat, clip);
    if (!triangles) return std::nullopt;
    for (Triangle& t : *triangles)
      for (int& v : t) v = polygon[static_cast<std::size_t>(v)];
    return triangles;
  }

  IndexedTriangles& soup_;
  int first_new_;
  std::size_t first_new_point_;  // where vertex first_new_ is in soup_.points
  const Mesh& target_;
  const std::vector<FaceHandle>& replaced_;  // ascending
  std::vector<char> alive_;
  std::vector<std::vector<int>> origins_;  // per soup triangle: the cut pieces it replaces
  std::unordered_map<int, std::vector<int>> stars_;  // lookup only
  std::unordered_set<std::uint64_t> edges_;          // lookup only
};

}  // namespace

std::vector<std::vector<int>> remove_crossings(
    const Mesh& target, RegionCut& cut, const std::vector<SeamStep>& steps,
    const std::vector<std::pair<int, int>>& patch_edges) {
  Mender mender(target, cut, patch_edges);
  std::vector<std::vector<int>> remaining;
  remaining.reserve(steps.size());
  for (const SeamStep& step : steps) remaining.push_back(mender.mend(step));
  mender.compact();
  return remaining;
}

}  // namespace fishbone::geom::seam
