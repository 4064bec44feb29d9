#include "geom/stitch/mesh_cut.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "geom/mesh/errors.h"
#include "geom/mesh/number_format.h"
#include "geom/stitch/triangulate.h"

namespace fishbone::geom {

namespace {

using Kind = SurfacePoint::Kind;

// ---------------------------------------------------------------------------------------------
// Loop points after snapping and merging

struct Node {
  SurfacePoint where;
  Vec3 position{0, 0, 0};
  std::size_t piece = 0;
  int vertex = -1;  // id in the result: a mesh vertex index, or n_vertices + k for new vertex k
};

// Faces holding the point (its face, the faces of its edge, the faces around its vertex), in
// increasing index order.
std::vector<FaceHandle> incident_faces(const Mesh& mesh, const SurfacePoint& point) {
  std::vector<FaceHandle> faces;
  switch (point.kind) {
    case Kind::vertex:
      for (const FaceHandle f : mesh.vf_range(point.vertex)) faces.push_back(f);
      break;
    case Kind::edge:
      for (int side = 0; side < 2; ++side) {
        const FaceHandle f = mesh.face_handle(mesh.halfedge_handle(point.edge, side));
        if (f.is_valid()) faces.push_back(f);
      }
      break;
    case Kind::face:
      faces.push_back(point.face);
      break;
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

bool has_face(const std::vector<FaceHandle>& faces, FaceHandle f) {
  return std::binary_search(faces.begin(), faces.end(), f);
}

// Whether p and q both lie on one edge of the mesh (the segment between them runs along it).
bool along_edge(const Mesh& mesh, const SurfacePoint& p, const SurfacePoint& q) {
  const auto on_edge = [&](VertexHandle v, EdgeHandle e) {
    const HalfedgeHandle h = mesh.halfedge_handle(e, 0);
    return mesh.from_vertex_handle(h) == v || mesh.to_vertex_handle(h) == v;
  };
  if (p.kind == Kind::vertex && q.kind == Kind::vertex)
    return mesh.find_halfedge(p.vertex, q.vertex).is_valid();
  if (p.kind == Kind::vertex && q.kind == Kind::edge) return on_edge(p.vertex, q.edge);
  if (p.kind == Kind::edge && q.kind == Kind::vertex) return on_edge(q.vertex, p.edge);
  if (p.kind == Kind::edge && q.kind == Kind::edge) return p.edge == q.edge;
  return false;
}

class Namer {
 public:
  explicit Namer(const RegionCutOptions& options) : options_(options) {}
  std::string operator()(std::size_t piece) const {
    return options_.describe_piece ? options_.describe_piece(piece)
                                   : fmt::format("piece {}", piece);
  }

 private:
  const RegionCutOptions& options_;
};

void check_point(const Mesh& mesh, const CutPoint& point) {
  if (!is_valid(mesh, point.where))
    throw ArgumentError("loops", "cut_region: a loop point is not a valid point of the mesh");
  for (int axis = 0; axis < 3; ++axis)
    if (!std::isfinite(point.position[axis]))
      throw ArgumentError("loops", "cut_region: a loop point has a non-finite position");
}

bool same_element(const SurfacePoint& a, const SurfacePoint& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case Kind::vertex:
      return a.vertex == b.vertex;
    case Kind::edge:
      return a.edge == b.edge && a.t == b.t;
    case Kind::face:
      return a.face == b.face && a.barycentric == b.barycentric;
  }
  return false;
}

// Whether the point lies within `reach` of vertex v, measured as a fraction of the element it
// is on: v itself, an edge point at parameter distance <= reach from v, a face point whose
// weight of v is >= 1 - reach.
bool near_vertex(const Mesh& mesh, const SurfacePoint& p, VertexHandle v, double reach) {
  switch (p.kind) {
    case Kind::vertex:
      return p.vertex == v;
    case Kind::edge: {
      const HalfedgeHandle h = mesh.halfedge_handle(p.edge, 0);
      if (mesh.from_vertex_handle(h) == v) return p.t <= reach;
      if (mesh.to_vertex_handle(h) == v) return 1 - p.t <= reach;
      return false;
    }
    case Kind::face: {
      const auto corners = face_corners(mesh, p.face);
      for (int k = 0; k < 3; ++k)
        if (corners[static_cast<std::size_t>(k)] == v) return p.barycentric[k] >= 1 - reach;
      return false;
    }
  }
  return false;
}

// A loop after snapping and merging, with the node each input point went into.
struct MergedLoop {
  std::vector<Node> nodes;
  std::vector<std::size_t> of_input;
};

// Snaps the points, then merges (cyclically) (1) consecutive points on one element and (2)
// "pinches": a path that snaps onto vertex v, passes a few crossings around v just too far from
// it to snap (within kPinchReach x snap), and snaps onto v again (a plane passing close by a
// vertex), so that no vertex is visited twice by a short detour; everything between goes into
// v. A merged run keeps its
// first point's position; a snapped point takes the position of its new element.
class LoopMerger {
 public:
  LoopMerger(const Mesh& mesh, const std::vector<CutPoint>& loop, double snap, std::size_t& snapped)
      : mesh_(mesh), pinch_reach_(kPinchReach * snap) {
    for (const CutPoint& point : loop) check_point(mesh, point);
    std::vector<SurfacePoint> where;
    for (const CutPoint& point : loop) where.push_back(snap_point(mesh, point.where, snap));
    const std::size_t n = loop.size();
    for (std::size_t k = 0; k < n; ++k) {
      const CutPoint& point = loop[k];
      bool moved = !same_element(where[k], point.where);
      if (moved) {
        // A snap may not carry a point past a neighbour on the loop: that would fold the
        // triangles between them. It must move less than half the way to either neighbour,
        // unless it lands on a neighbour's element (then the two merge).
        const CutPoint& before = loop[(k + n - 1) % n];
        const CutPoint& after = loop[(k + 1) % n];
        const double shift = (position(mesh, where[k]) - point.position).norm();
        const double room = 0.5 * std::min((point.position - before.position).norm(),
                                           (point.position - after.position).norm());
        const bool merges = same_element(where[k], where[(k + n - 1) % n]) ||
                            same_element(where[k], where[(k + 1) % n]);
        if (!(shift < room) && !merges) {
          where[k] = point.where;
          moved = false;
        }
      }
      if (moved && point.where.kind != Kind::vertex) ++snapped;
      nodes_.push_back(
          Node{where[k], moved ? position(mesh, where[k]) : point.position, point.piece, -1});
    }
    parent_.resize(nodes_.size());
    for (std::size_t k = 0; k < nodes_.size(); ++k) parent_[k] = k;
    alive_.assign(nodes_.size(), 1);
    alive_count_ = nodes_.size();
  }

  MergedLoop run() {
    merge_runs();
    pinch();
    MergedLoop merged;
    std::vector<std::size_t> index(nodes_.size(), 0);
    for (std::size_t k = 0; k < nodes_.size(); ++k)
      if (alive_[k]) {
        index[k] = merged.nodes.size();
        merged.nodes.push_back(nodes_[k]);
      }
    for (std::size_t k = 0; k < nodes_.size(); ++k) merged.of_input.push_back(index[root(k)]);
    return merged;
  }

 private:
  std::size_t root(std::size_t k) const {
    while (parent_[k] != k) k = parent_[k];
    return k;
  }

  std::size_t next_alive(std::size_t k) const {
    for (std::size_t step = 1; step <= nodes_.size(); ++step) {
      const std::size_t j = (k + step) % nodes_.size();
      if (alive_[j]) return j;
    }
    return k;
  }

  void absorb(std::size_t into, std::size_t k) {
    alive_[k] = 0;
    --alive_count_;
    parent_[k] = into;
  }

  void merge_runs() {
    for (std::size_t k = 0; k < nodes_.size() && alive_count_ > 1; ++k) {
      if (!alive_[k]) continue;
      for (std::size_t j = next_alive(k); j != k && same_element(nodes_[j].where, nodes_[k].where);
           j = next_alive(k))
        absorb(k, j);
    }
  }

  void pinch() {
    constexpr std::size_t kWindow = 64;
    for (std::size_t k = 0; k < nodes_.size(); ++k) {
      if (!alive_[k] || nodes_[k].where.kind != Kind::vertex) continue;
      const VertexHandle v = nodes_[k].where.vertex;
      std::size_t j = next_alive(k);
      for (std::size_t steps = 0; steps < kWindow && j != k; ++steps, j = next_alive(j)) {
        if (!near_vertex(mesh_, nodes_[j].where, v, pinch_reach_)) break;
        if (nodes_[j].where.kind != Kind::vertex) continue;
        for (std::size_t x = next_alive(k); x != j; x = next_alive(k)) absorb(k, x);
        absorb(k, j);
        j = k;  // rescan from k
        steps = 0;
      }
    }
    merge_runs();
  }

  static constexpr double kPinchReach = 10;

  const Mesh& mesh_;
  double pinch_reach_;
  std::vector<Node> nodes_;
  std::vector<std::size_t> parent_;
  std::vector<char> alive_;
  std::size_t alive_count_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Planar triangulation of one touched face

// A point of a touched face's planar graph: `at` in reference coordinates (x, y: the barycentric
// weights of corners 1 and 2, the face mapped affinely onto the reference triangle (0,0), (1,0),
// (0,1), orientation kept) and in space, with its vertex id in the result.
struct LocalPoint {
  PolygonPoint at;
  int vertex = -1;
};

// Orientation tolerance in reference coordinates (the face is mapped onto a unit triangle):
// points this close to a line count as on it. Loop points are often collinear (a sample lies on
// the straight rib segment between two rib points), and rounding must not turn such a point
// into one just outside an ear's diagonal (the ear would leave a zero-area triangle behind).
constexpr double kOrientTolerance = 1e-12;

bool segments_meet(const PolygonPoint& a, const PolygonPoint& b, const PolygonPoint& c,
                   const PolygonPoint& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  const auto within = [](const PolygonPoint& p, const PolygonPoint& q, const PolygonPoint& r) {
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

// One touched face: its loop points and segments, in local indices.
struct FaceWork {
  FaceHandle face;
  std::vector<std::size_t> interior;  // node indices of face points in it
  struct Chord {
    std::size_t a, b;  // node indices
  };
  std::vector<Chord> chords;
};

struct LoopNodeRef {
  std::size_t loop = 0, index = 0;
};

class Cutter {
 public:
  Cutter(const Mesh& mesh, const RegionCutOptions& options)
      : mesh_(mesh), options_(options), name_(options) {}

  RegionCut run(std::span<const std::vector<CutPoint>> loops) {
    build_nodes(loops);
    assign_vertices();
    collect_segments();
    triangulate_touched();
    flood_fill();
    check_topology();
    return assemble();
  }

 private:
  // ---- nodes and vertices --------------------------------------------------------------------

  void build_nodes(std::span<const std::vector<CutPoint>> loops) {
    for (const auto& loop : loops) {
      if (loop.empty()) throw ArgumentError("loops", "cut_region: a loop has no points");
      MergedLoop merged = LoopMerger(mesh_, loop, options_.snap, result_.snapped_points).run();
      if (merged.nodes.size() < 3)
        throw GeometryError(fmt::format(
            "the patch boundary collapses to {} point{} of the mesh near {}: the region is "
            "smaller than the mesh's faces can resolve",
            merged.nodes.size(), merged.nodes.size() == 1 ? "" : "s",
            format_point(loop.front().position)));
      input_to_node_.push_back(std::move(merged.of_input));
      loops_.push_back(std::move(merged.nodes));
    }
  }

  int new_vertex(const Vec3& position) {
    new_points_.push_back(position);
    return static_cast<int>(mesh_.n_vertices() + new_points_.size() - 1);
  }

  void assign_vertices() {
    std::unordered_map<int, std::vector<std::pair<double, int>>> edge_points;  // lookup only
    for (auto& nodes : loops_)
      for (Node& node : nodes) {
        switch (node.where.kind) {
          case Kind::vertex:
            node.vertex = node.where.vertex.idx();
            break;
          case Kind::edge: {
            auto& on_edge = edge_points[node.where.edge.idx()];
            const auto same = std::find_if(on_edge.begin(), on_edge.end(),
                                           [&](const auto& e) { return e.first == node.where.t; });
            node.vertex = same != on_edge.end() ? same->second : new_vertex(node.position);
            if (same == on_edge.end()) on_edge.emplace_back(node.where.t, node.vertex);
            break;
          }
          case Kind::face:
            node.vertex = new_vertex(node.position);
            break;
        }
      }
    check_simple_vertices();
  }

  // Each vertex is visited once by all loops together: a second visit means the boundary
  // touches or crosses itself there.
  void check_simple_vertices() const {
    std::unordered_map<int, LoopNodeRef> first;  // lookup only
    for (std::size_t l = 0; l < loops_.size(); ++l)
      for (std::size_t k = 0; k < loops_[l].size(); ++k) {
        const auto [it, inserted] = first.emplace(loops_[l][k].vertex, LoopNodeRef{l, k});
        if (inserted) continue;
        const Node& a = loops_[it->second.loop][it->second.index];
        const Node& b = loops_[l][k];
        throw GeometryError(fmt::format(
            "the patch boundary is not simple: {} and {} pass through the same point {} of the "
            "target",
            name_(a.piece), name_(b.piece), format_point(b.position)));
      }
  }

  // ---- segments ------------------------------------------------------------------------------

  FaceWork& work_for(FaceHandle face) {
    const auto [it, inserted] = work_index_.emplace(face.idx(), work_.size());
    if (inserted) work_.push_back(FaceWork{face, {}, {}});
    return work_[it->second];
  }

  void collect_segments() {
    for (std::size_t l = 0; l < loops_.size(); ++l) {
      const auto& nodes = loops_[l];
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        const Node& p = nodes[k];
        const Node& q = nodes[(k + 1) % nodes.size()];
        path_edges_.insert(undirected_edge_key(p.vertex, q.vertex));
        loop_edges_.emplace_back(p.vertex, q.vertex);
        if (along_edge(mesh_, p.where, q.where)) continue;
        const FaceHandle face = chord_face(p, q);
        work_for(face).chords.push_back(
            FaceWork::Chord{encode(l, k), encode(l, (k + 1) % nodes.size())});
      }
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        const Node& p = nodes[k];
        if (p.where.kind == Kind::face) work_for(p.where.face).interior.push_back(encode(l, k));
        if (p.where.kind != Kind::edge) continue;
        for (const FaceHandle f : incident_faces(mesh_, p.where)) work_for(f);
        edge_nodes_[p.where.edge.idx()].push_back(encode(l, k));
      }
    }
    // Faces in index order, so the result does not depend on the loops' starting points.
    std::sort(work_.begin(), work_.end(),
              [](const FaceWork& a, const FaceWork& b) { return a.face < b.face; });
    touched_.assign(mesh_.n_faces(), -1);
    for (std::size_t w = 0; w < work_.size(); ++w)
      touched_[static_cast<std::size_t>(work_[w].face.idx())] = static_cast<int>(w);
    for (auto& [edge, list] : edge_nodes_) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }

  FaceHandle chord_face(const Node& p, const Node& q) const {
    const std::vector<FaceHandle> fp = incident_faces(mesh_, p.where);
    const std::vector<FaceHandle> fq = incident_faces(mesh_, q.where);
    for (const FaceHandle f : fp)
      if (has_face(fq, f)) return f;
    throw GeometryError(fmt::format(
        "the patch boundary is broken between {} at {} and {} at {}: the two points lie in no "
        "common face of the target (the path between them could not be embedded)",
        name_(p.piece), format_point(p.position), name_(q.piece), format_point(q.position)));
  }

  // Node references packed in one integer (loop, index).
  std::size_t encode(std::size_t loop, std::size_t index) const { return loop * stride_ + index; }
  const Node& node(std::size_t code) const { return loops_[code / stride_][code % stride_]; }

  // ---- per-face triangulation ----------------------------------------------------------------

  Vec3 vertex_position(int vertex) const {
    const auto n = static_cast<int>(mesh_.n_vertices());
    if (vertex >= n) return new_points_[static_cast<std::size_t>(vertex - n)];
    return mesh_.point(VertexHandle(vertex));
  }

  void triangulate_touched() {
    for (std::size_t w = 0; w < work_.size(); ++w) triangulate(w);
  }

  void triangulate(std::size_t w) {
    const FaceWork& work = work_[w];
    const auto corners = face_corners(mesh_, work.face);
    std::vector<LocalPoint> points;
    std::unordered_map<std::size_t, int> local_of_node;  // lookup only
    std::vector<int> perimeter;
    std::array<int, 3> corner_local{};
    for (int k = 0; k < 3; ++k) {
      const VertexHandle from = corners[static_cast<std::size_t>(k)];
      const VertexHandle to = corners[static_cast<std::size_t>((k + 1) % 3)];
      corner_local[static_cast<std::size_t>(k)] = static_cast<int>(points.size());
      perimeter.push_back(static_cast<int>(points.size()));
      points.push_back(corner_point(k, from));
      for (const auto& [s, code] : side_points(from, to)) {
        local_of_node[code] = static_cast<int>(points.size());
        perimeter.push_back(static_cast<int>(points.size()));
        points.push_back(side_point(k, s, node(code).vertex));
      }
    }
    for (const std::size_t code : work.interior) {
      const Vec3 b = barycentric_in(mesh_, node(code).where, work.face);
      local_of_node[code] = static_cast<int>(points.size());
      points.push_back(
          LocalPoint{{b[1], b[2], vertex_position(node(code).vertex)}, node(code).vertex});
    }
    // A loop point on a corner (a vertex node) is that corner's local point.
    const auto local = [&](std::size_t code) {
      const auto it = local_of_node.find(code);
      if (it != local_of_node.end()) return it->second;
      for (std::size_t k = 0; k < 3; ++k)
        if (corners[k].idx() == node(code).vertex) return corner_local[k];
      throw GeometryError("cut_region: a loop segment ends outside its face (internal error)");
    };
    std::vector<std::pair<int, int>> chords;
    for (const auto& chord : work.chords) chords.emplace_back(local(chord.a), local(chord.b));
    std::vector<PolygonPoint> flat;
    for (const LocalPoint& p : points) flat.push_back(p.at);
    check_chords(work, chords, flat);
    EarClipOptions clip;
    clip.tolerance = kOrientTolerance;
    clip.no_ear = NoEar::clip_anyway;  // the topology never fails
    for (const auto& polygon : regions(flat, perimeter, chords)) {
      const std::vector<Triangle> local_triangles = *ear_clip(polygon, flat, clip);
      for (const Triangle& t : local_triangles) {
        const Triangle ids{points[static_cast<std::size_t>(t[0])].vertex,
                           points[static_cast<std::size_t>(t[1])].vertex,
                           points[static_cast<std::size_t>(t[2])].vertex};
        const int sub = static_cast<int>(sub_triangles_.size());
        sub_triangles_.push_back(ids);
        sub_parent_.push_back(w);
        for (int e = 0; e < 3; ++e)
          sub_edge_.emplace(directed_edge_key(ids[static_cast<std::size_t>(e)],
                                              ids[static_cast<std::size_t>((e + 1) % 3)]),
                            sub);
      }
    }
  }

  LocalPoint corner_point(int k, VertexHandle v) const {
    const double x = k == 1 ? 1.0 : 0.0, y = k == 2 ? 1.0 : 0.0;
    return LocalPoint{{x, y, vertex_position(v.idx())}, v.idx()};
  }

  // Reference coordinates of the point at fraction s along side k (corner k to corner k + 1).
  LocalPoint side_point(int k, double s, int vertex) const {
    LocalPoint p;
    if (k == 0) p.at.x = s, p.at.y = 0;
    if (k == 1) p.at.x = 1.0 - s, p.at.y = s;
    if (k == 2) p.at.x = 0, p.at.y = 1.0 - s;
    p.at.position = vertex_position(vertex);
    p.vertex = vertex;
    return p;
  }

  // Loop points on the edge from -> to, as (fraction from `from`, node code), sorted.
  std::vector<std::pair<double, std::size_t>> side_points(VertexHandle from,
                                                          VertexHandle to) const {
    std::vector<std::pair<double, std::size_t>> result;
    const HalfedgeHandle h = mesh_.find_halfedge(from, to);
    const EdgeHandle e = mesh_.edge_handle(h);
    const auto it = edge_nodes_.find(e.idx());
    if (it == edge_nodes_.end()) return result;
    const bool same_direction = mesh_.halfedge_handle(e, 0) == h;
    for (const std::size_t code : it->second) {
      const double t = node(code).where.t;
      result.emplace_back(same_direction ? t : 1.0 - t, code);
    }
    std::sort(result.begin(), result.end());
    return result;
  }

  void check_chords(const FaceWork& work, const std::vector<std::pair<int, int>>& chords,
                    const std::vector<PolygonPoint>& points) const {
    for (std::size_t i = 0; i < chords.size(); ++i)
      for (std::size_t k = i + 1; k < chords.size(); ++k) {
        const auto [a, b] = chords[i];
        const auto [c, d] = chords[k];
        const bool shared = a == c || a == d || b == c || b == d;
        const bool same = (a == c && b == d) || (a == d && b == c);
        if (!same && (shared || !segments_meet(points[static_cast<std::size_t>(a)],
                                               points[static_cast<std::size_t>(b)],
                                               points[static_cast<std::size_t>(c)],
                                               points[static_cast<std::size_t>(d)])))
          continue;
        const Node& first = node(work.chords[i].a);
        const Node& second = node(work.chords[k].a);
        throw GeometryError(fmt::format(
            "the patch boundary is not simple: {} crosses {} in the target face {} near {}",
            name_(first.piece), name_(second.piece), work.face.idx(),
            format_point(face_centroid(mesh_, work.face))));
      }
  }

  // The bounded faces of the planar graph (perimeter + chords), each a counterclockwise polygon.
  static std::vector<std::vector<int>> regions(const std::vector<PolygonPoint>& points,
                                               const std::vector<int>& perimeter,
                                               const std::vector<std::pair<int, int>>& chords) {
    const std::size_t n = points.size();
    std::vector<std::vector<int>> neighbours(n);
    for (std::size_t k = 0; k < perimeter.size(); ++k) {
      const int a = perimeter[k], b = perimeter[(k + 1) % perimeter.size()];
      neighbours[static_cast<std::size_t>(a)].push_back(b);
      neighbours[static_cast<std::size_t>(b)].push_back(a);
    }
    for (const auto& [a, b] : chords) {
      neighbours[static_cast<std::size_t>(a)].push_back(b);
      neighbours[static_cast<std::size_t>(b)].push_back(a);
    }
    // Counterclockwise order of the neighbours around each point.
    for (std::size_t v = 0; v < n; ++v) {
      auto& list = neighbours[v];
      const PolygonPoint& p = points[v];
      std::sort(list.begin(), list.end(), [&](int a, int b) {
        const PolygonPoint& qa = points[static_cast<std::size_t>(a)];
        const PolygonPoint& qb = points[static_cast<std::size_t>(b)];
        return std::atan2(qa.y - p.y, qa.x - p.x) < std::atan2(qb.y - p.y, qb.x - p.x);
      });
    }
    std::vector<std::vector<char>> used(n);
    for (std::size_t v = 0; v < n; ++v) used[v].assign(neighbours[v].size(), 0);
    std::vector<std::vector<int>> faces;
    for (std::size_t start = 0; start < n; ++start)
      for (std::size_t slot = 0; slot < neighbours[start].size(); ++slot) {
        if (used[start][slot]) continue;
        std::vector<int> cycle;
        int u = static_cast<int>(start);
        std::size_t s = slot;
        for (std::size_t guard = 0; guard <= 2 * n + 2 * chords.size() + 4; ++guard) {
          used[static_cast<std::size_t>(u)][s] = 1;
          cycle.push_back(u);
          const int v = neighbours[static_cast<std::size_t>(u)][s];
          const auto& around = neighbours[static_cast<std::size_t>(v)];
          const std::size_t back =
              static_cast<std::size_t>(std::find(around.begin(), around.end(), u) - around.begin());
          // Keep the face on the left: the neighbour just clockwise of u around v.
          const std::size_t next = (back + around.size() - 1) % around.size();
          u = v;
          s = next;
          if (u == static_cast<int>(start) && s == slot) break;
        }
        double area = 0;
        for (std::size_t k = 0; k < cycle.size(); ++k) {
          const PolygonPoint& a = points[static_cast<std::size_t>(cycle[k])];
          const PolygonPoint& b = points[static_cast<std::size_t>(cycle[(k + 1) % cycle.size()])];
          area += a.x * b.y - a.y * b.x;
        }
        if (area > 0 && cycle.size() >= 3) faces.push_back(std::move(cycle));
      }
    return faces;
  }

  // ---- flood fill ----------------------------------------------------------------------------

  // The item (untouched face f: f.idx(); sub-triangle s: F + s) holding the directed edge a -> b;
  // -1 where no face holds it (a boundary of the mesh).
  long item_with_edge(int a, int b) const {
    const auto it = sub_edge_.find(directed_edge_key(a, b));
    if (it != sub_edge_.end()) return static_cast<long>(mesh_.n_faces()) + it->second;
    const auto n = static_cast<int>(mesh_.n_vertices());
    if (a >= n || b >= n) return -2;
    const HalfedgeHandle h = mesh_.find_halfedge(VertexHandle(a), VertexHandle(b));
    if (!h.is_valid()) return -2;
    const FaceHandle f = mesh_.face_handle(h);
    if (!f.is_valid()) return -1;
    if (touched_[static_cast<std::size_t>(f.idx())] >= 0) return -2;
    return f.idx();
  }

  Triangle item_vertices(long item) const {
    const auto faces = static_cast<long>(mesh_.n_faces());
    if (item >= faces) return sub_triangles_[static_cast<std::size_t>(item - faces)];
    const auto c = face_corners(mesh_, FaceHandle(static_cast<int>(item)));
    return {c[0].idx(), c[1].idx(), c[2].idx()};
  }

  char& inside(long item) {
    const auto faces = static_cast<long>(mesh_.n_faces());
    return item >= faces ? sub_inside_[static_cast<std::size_t>(item - faces)]
                         : face_inside_[static_cast<std::size_t>(item)];
  }

  void flood_fill() {
    face_inside_.assign(mesh_.n_faces(), 0);
    sub_inside_.assign(sub_triangles_.size(), 0);
    std::vector<long> seeds, opposite;
    for (const auto& [a, b] : loop_edges_) {
      const long left = item_with_edge(a, b);
      if (left < 0)
        throw GeometryError(fmt::format(
            "the patch boundary could not be embedded in the target at {} (no face left of it "
            "there: it runs along a boundary of the target)",
            format_point(vertex_position(a))));
      seeds.push_back(left);
      opposite.push_back(item_with_edge(b, a));
    }
    std::vector<long> queue{seeds.front()};
    inside(seeds.front()) = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const long item = queue[head];
      const auto v = item_vertices(item);
      for (int e = 0; e < 3; ++e) {
        const int a = v[static_cast<std::size_t>(e)], b = v[static_cast<std::size_t>((e + 1) % 3)];
        if (path_edges_.count(undirected_edge_key(a, b))) continue;
        const long next = item_with_edge(b, a);
        if (next == -1)
          throw GeometryError(fmt::format(
              "the region inside the patch boundary reaches a boundary of the target mesh at {}: "
              "the target has a hole there, or the boundary does not enclose a region of its "
              "surface",
              format_point(vertex_position(a))));
        if (next < 0)
          throw GeometryError(
              fmt::format("cut_region: inconsistent cut between {} and {} (internal error)",
                          format_point(vertex_position(a)), format_point(vertex_position(b))));
        if (inside(next)) continue;
        inside(next) = 1;
        queue.push_back(next);
      }
    }
    region_ = std::move(queue);
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      if (!inside(seeds[k]))
        throw GeometryError(fmt::format(
            "the region inside the patch boundary is not connected: the part left of the "
            "boundary at {} is cut off from the part at {}",
            format_point(vertex_position(loop_edges_[k].first)),
            format_point(vertex_position(loop_edges_.front().first))));
      if (opposite[k] >= 0 && inside(opposite[k]))
        throw GeometryError(fmt::format(
            "the patch boundary does not separate the target's surface: the region left of it "
            "reaches its right side (at {}); the target's orientation may disagree with the "
            "patch's, or the boundary is not simple",
            format_point(vertex_position(loop_edges_[k].first))));
    }
  }

  void check_topology() const {
    const std::size_t faces = region_.size();
    const std::size_t boundary = loop_edges_.size();
    std::vector<char> seen(mesh_.n_vertices() + new_points_.size(), 0);
    std::size_t vertices = 0;
    Vec3 sum(0, 0, 0);
    for (const long item : region_)
      for (const int v : item_vertices(item))
        if (!seen[static_cast<std::size_t>(v)]) {
          seen[static_cast<std::size_t>(v)] = 1;
          ++vertices;
          sum += vertex_position(v);
        }
    const long chi = static_cast<long>(vertices) + static_cast<long>(faces) -
                     static_cast<long>((3 * faces + boundary) / 2);
    const long expected = 2 - static_cast<long>(loops_.size());
    if ((3 * faces + boundary) % 2 == 0 && chi == expected) return;
    const char* shape = loops_.size() == 1 ? "a disk" : "an annulus";
    throw GeometryError(fmt::format(
        "the region inside the patch boundary is not {}: its Euler characteristic is {} ({}'s "
        "is {}), so the target's surface inside the boundary has a handle or a hole, near {} "
        "(the centre of the region)",
        shape, chi, shape, expected,
        format_point(sum / static_cast<double>(std::max<std::size_t>(vertices, 1)))));
  }

  // ---- result --------------------------------------------------------------------------------

  RegionCut assemble() {
    RegionCut& result = result_;
    auto& points = result.outside.points;
    const std::size_t own = options_.list_untouched ? mesh_.n_vertices() : 0;
    points.reserve(own + new_points_.size() + options_.extra_points);
    if (options_.list_untouched)
      for (const VertexHandle v : mesh_.all_vertices()) points.push_back(mesh_.point(v));
    result.first_new_point = points.size();
    points.insert(points.end(), new_points_.begin(), new_points_.end());
    // Sub-triangles grouped by their parent face, in creation order.
    std::vector<std::size_t> first_sub(work_.size() + 1, 0);
    for (const std::size_t parent : sub_parent_) ++first_sub[parent + 1];
    for (std::size_t w = 0; w < work_.size(); ++w) first_sub[w + 1] += first_sub[w];
    auto& triangles = result.outside.triangles;
    triangles.reserve((options_.list_untouched ? mesh_.n_faces() : 0) + sub_triangles_.size() +
                      options_.extra_triangles);
    for (const FaceHandle f : mesh_.faces()) {
      const int w = touched_[static_cast<std::size_t>(f.idx())];
      if (w < 0) {
        if (face_inside_[static_cast<std::size_t>(f.idx())]) {
          result.removed_faces.push_back(f);
          result.replaced_faces.push_back(f);
          continue;
        }
        if (!options_.list_untouched) continue;
        const auto c = face_corners(mesh_, f);
        triangles.push_back({c[0].idx(), c[1].idx(), c[2].idx()});
        continue;
      }
      result.replaced_faces.push_back(f);
      bool removed = false;
      for (std::size_t s = first_sub[static_cast<std::size_t>(w)];
           s < first_sub[static_cast<std::size_t>(w) + 1]; ++s) {
        if (sub_inside_[s]) {
          removed = true;
          continue;
        }
        result.cut_triangles.push_back(triangles.size());
        triangles.push_back(sub_triangles_[s]);
      }
      if (removed) result.removed_faces.push_back(f);
    }
    for (std::size_t l = 0; l < loops_.size(); ++l) {
      std::vector<int> ids;
      for (const std::size_t k : input_to_node_[l]) ids.push_back(loops_[l][k].vertex);
      result.loop_vertices.push_back(std::move(ids));
    }
    return std::move(result);
  }

  const Mesh& mesh_;
  const RegionCutOptions& options_;
  Namer name_;
  RegionCut result_;
  std::vector<std::vector<Node>> loops_;
  std::vector<std::vector<std::size_t>> input_to_node_;
  std::size_t stride_ = std::size_t{1} << 32;
  std::vector<Vec3> new_points_;
  std::vector<FaceWork> work_;
  std::unordered_map<int, std::size_t> work_index_;               // lookup only
  std::unordered_map<int, std::vector<std::size_t>> edge_nodes_;  // lookup only
  std::vector<int> touched_;                      // per face: index into work_, or -1
  std::unordered_set<std::uint64_t> path_edges_;  // lookup only
  std::vector<std::pair<int, int>> loop_edges_;
  std::vector<Triangle> sub_triangles_;
  std::vector<std::size_t> sub_parent_;
  std::unordered_map<std::uint64_t, int> sub_edge_;  // lookup only
  std::vector<char> face_inside_, sub_inside_;
  std::vector<long> region_;
};

}  // namespace

SurfacePoint snap_point(const Mesh& mesh, const SurfacePoint& point, double snap) {
  switch (point.kind) {
    case Kind::vertex:
      return point;
    case Kind::edge: {
      const HalfedgeHandle h = mesh.halfedge_handle(point.edge, 0);
      if (point.t <= snap) return SurfacePoint::at_vertex(mesh.from_vertex_handle(h));
      if (point.t >= 1 - snap) return SurfacePoint::at_vertex(mesh.to_vertex_handle(h));
      return point;
    }
    case Kind::face: {
      const auto corners = face_corners(mesh, point.face);
      Vec3 w = point.barycentric;
      for (int k = 0; k < 3; ++k) w[k] = std::max(w[k], 0.0);
      int small = 0, largest = 0;
      for (int k = 0; k < 3; ++k) {
        if (w[k] <= snap) ++small;
        if (w[k] > w[largest]) largest = k;
      }
      if (small == 0) return point;
      if (small >= 2) return SurfacePoint::at_vertex(corners[static_cast<std::size_t>(largest)]);
      int drop = 0;
      for (int k = 0; k < 3; ++k)
        if (w[k] <= snap) drop = k;
      const VertexHandle a = corners[static_cast<std::size_t>((drop + 1) % 3)];
      const VertexHandle b = corners[static_cast<std::size_t>((drop + 2) % 3)];
      const double wb = w[(drop + 2) % 3] / (w[(drop + 1) % 3] + w[(drop + 2) % 3]);
      const HalfedgeHandle h = mesh.find_halfedge(a, b);
      const EdgeHandle e = mesh.edge_handle(h);
      const double t = mesh.halfedge_handle(e, 0) == h ? wb : 1.0 - wb;
      return snap_point(mesh, SurfacePoint::on_edge(e, t), snap);
    }
  }
  return point;
}

RegionCut cut_region(const Mesh& mesh, std::span<const std::vector<CutPoint>> loops,
                     const RegionCutOptions& options) {
  if (!(options.snap >= 0 && options.snap <= 0.1))
    throw ArgumentError(
        "snap", fmt::format("cut_region: snap must be in [0, 0.1], got {:.4g}", options.snap));
  if (loops.empty()) throw ArgumentError("loops", "cut_region: needs at least one loop");
  return Cutter(mesh, options).run(loops);
}

}  // namespace fishbone::geom
