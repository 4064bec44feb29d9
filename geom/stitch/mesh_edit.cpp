#include "geom/stitch/mesh_edit.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "geom/mesh/errors.h"
#include "geom/mesh/number_format.h"

namespace fishbone::geom {

namespace {

// Vertex ids of the edit: a target vertex index, or target.n_vertices() + k for new point k.
// Slots: slot 3t + e is the directed edge of new triangle t from corner e to corner e + 1.

VertexHandle vertex_at(int index) {
  return VertexHandle(index);
}
HalfedgeHandle halfedge_at(int index) {
  return HalfedgeHandle(index);
}
EdgeHandle edge_at(int index) {
  return EdgeHandle(index);
}
FaceHandle face_at(int index) {
  return FaceHandle(index);
}

bool contains(const std::vector<int>& sorted, int value) {
  return std::binary_search(sorted.begin(), sorted.end(), value);
}

// Where the new elements of one kind go and which old ones move: new elements fill the lowest
// holes first, then are appended; holes still left below the final size are filled by the
// last surviving elements, in order.
struct Allocation {
  std::vector<int> slots;                  // of the new elements, in order
  std::vector<std::pair<int, int>> moves;  // (from, to), to ascending
  int size = 0;                            // final element count
  int appended = 0;                        // new elements beyond the old size
};

Allocation allocate(const std::vector<int>& holes, int count, int size) {
  Allocation a;
  const int hole_count = static_cast<int>(holes.size());
  const int filled = std::min(count, hole_count);
  for (int k = 0; k < filled; ++k) a.slots.push_back(holes[static_cast<std::size_t>(k)]);
  a.appended = count - filled;
  for (int k = 0; k < a.appended; ++k) a.slots.push_back(size + k);
  a.size = size - hole_count + count;
  int source = a.size;
  for (int k = filled; k < hole_count; ++k) {
    const int hole = holes[static_cast<std::size_t>(k)];
    if (hole >= a.size) break;
    while (contains(holes, source)) ++source;
    a.moves.emplace_back(source++, hole);
  }
  return a;
}

// True when the two meshes hold the same properties (by name), i.e. the target holds only the
// standard ones a fresh Mesh has; then the copy can go into reserved storage.
template <typename Iterator>
bool same_names(Iterator a, Iterator a_end, Iterator b, Iterator b_end) {
  for (; a != a_end && b != b_end; ++a, ++b) {
    if ((*a == nullptr) != (*b == nullptr)) return false;
    if (*a != nullptr && (*a)->name() != (*b)->name()) return false;
  }
  return a == a_end && b == b_end;
}

bool same_properties(const Mesh& a, const Mesh& b) {
  return same_names(a.vprops_begin(), a.vprops_end(), b.vprops_begin(), b.vprops_end()) &&
         same_names(a.hprops_begin(), a.hprops_end(), b.hprops_begin(), b.hprops_end()) &&
         same_names(a.eprops_begin(), a.eprops_end(), b.eprops_begin(), b.eprops_end()) &&
         same_names(a.fprops_begin(), a.fprops_end(), b.fprops_begin(), b.fprops_end()) &&
         same_names(a.mprops_begin(), a.mprops_end(), b.mprops_begin(), b.mprops_end());
}

// Every property of one element kind (points, status, custom ones) moves with its element
// (BaseKernel's own vprops_swap and friends are protected).
template <typename Iterator>
void swap_properties(Iterator begin, Iterator end, int a, int b) {
  for (; begin != end; ++begin)
    if (*begin != nullptr) (*begin)->swap(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
}

// A face around a vertex v: (v, next, prev) counterclockwise.
struct Corner {
  int next;
  int prev;
};

class Editor {
 public:
  // `result` may be the target itself (edited in place): the target is only read before the
  // first write.
  Editor(const Mesh& target, const FaceReplacement& edit, Mesh& result)
      : target_(target),
        edit_(edit),
        result_(result),
        in_place_(&target == &result),
        target_vertices_(static_cast<int>(target.n_vertices())) {}

  // Every check, and where every element of the result goes; nothing is written.
  ReplacedMesh plan() {
    check_arguments();
    claim_slots();
    collect_vertices();
    for (std::size_t l = 0; l < ids_.size(); ++l) check_fan(l);
    plan_edges();
    allocate_elements();
    return summary();
  }

  ReplacedMesh run() {
    ReplacedMesh planned = plan();
    copy_target();
    write_vertices_and_faces();
    write_new_edges();
    write_triangles();
    free_halfedges();
    for (std::size_t l = 0; l < ids_.size(); ++l) link_vertex(l);
    for (const auto& [from, to] : faces_.moves) move_face(from, to);
    for (const auto& [from, to] : edges_.moves) move_edge(from, to);
    for (const auto& [from, to] : vertices_.moves) move_vertex(from, to);
    result_.resize(static_cast<std::size_t>(vertices_.size), static_cast<std::size_t>(edges_.size),
                   static_cast<std::size_t>(faces_.size));
    return planned;
  }

 private:
  // --- checks (nothing is written before they pass) ---

  [[noreturn]] void fail(int id, const char* what) const {
    throw GeometryError(
        fmt::format("replace_faces: the new triangles do not fit the mesh at {}: {}",
                    format_point(position(id)), what));
  }

  Vec3 position(int id) const {
    return id < target_vertices_
               ? target_.point(vertex_at(id))
               : edit_.new_points[static_cast<std::size_t>(id - target_vertices_)];
  }

  int slot_from(std::size_t slot) const { return edit_.new_triangles[slot / 3][slot % 3]; }
  int slot_to(std::size_t slot) const { return edit_.new_triangles[slot / 3][(slot % 3 + 1) % 3]; }
  int slot_third(std::size_t slot) const {
    return edit_.new_triangles[slot / 3][(slot % 3 + 2) % 3];
  }
  std::size_t slot_count() const { return 3 * edit_.new_triangles.size(); }

  bool removed(FaceHandle f) const { return removed_.count(f.idx()) != 0; }

  void check_arguments() {
    if (!in_place_ &&
        (result_.n_vertices() != 0 || result_.n_edges() != 0 || result_.n_faces() != 0))
      throw ArgumentError("result", "replace_faces: the result mesh must be empty");
    for (const FaceHandle f : edit_.removed) {
      if (!f.is_valid() || static_cast<std::size_t>(f.idx()) >= target_.n_faces() ||
          target_.status(f).deleted())
        throw ArgumentError(
            "edit",
            fmt::format("replace_faces: removed face {} is not a face of the target", f.idx()));
      if (!removed_.insert(f.idx()).second)
        throw ArgumentError(
            "edit", fmt::format("replace_faces: face {} is listed twice in `removed`", f.idx()));
    }
    const auto ids = static_cast<std::int64_t>(target_vertices_) +
                     static_cast<std::int64_t>(edit_.new_points.size());
    for (const auto& t : edit_.new_triangles)
      for (const int v : t)
        if (v < 0 || v >= ids)
          throw ArgumentError(
              "edit",
              fmt::format("replace_faces: a new triangle's index {} is out of range [0, {})", v,
                          ids));
    for (const auto& t : edit_.new_triangles)
      if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
        fail(t[0] == t[1] || t[0] == t[2] ? t[0] : t[1], "a triangle repeats a vertex");
  }

  void claim_slots() {
    claimed_.reserve(slot_count());
    for (std::size_t s = 0; s < slot_count(); ++s)
      if (!claimed_.emplace(directed_edge_key(slot_from(s), slot_to(s)), s).second)
        fail(slot_from(s),
             "a directed edge is used twice (a non-manifold edge or a flipped triangle)");
  }

  // The vertices whose faces change: the removed faces' corners and the new triangles'.
  void collect_vertices() {
    for (const FaceHandle f : edit_.removed)
      for (const VertexHandle v : target_.fv_range(f)) ids_.push_back(v.idx());
    for (std::size_t s = 0; s < slot_count(); ++s) ids_.push_back(slot_from(s));
    std::sort(ids_.begin(), ids_.end());
    ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
    local_.reserve(ids_.size());
    for (std::size_t l = 0; l < ids_.size(); ++l) local_.emplace(ids_[l], l);
    slots_at_.resize(ids_.size());
    for (std::size_t s = 0; s < slot_count(); ++s) slots_at_[local_.at(slot_from(s))].push_back(s);
    face_count_.assign(ids_.size(), 0);
    outgoing_.resize(ids_.size());
  }

  // The result's faces around vertex `ids_[l]` must be one fan, each directed edge once: the
  // corners (v, next, prev) chain next -> prev around the vertex, one chain or one cycle.
  void check_fan(std::size_t l) {
    const int id = ids_[l];
    std::vector<Corner> corners;
    if (id < target_vertices_) {
      for (const HalfedgeHandle h : target_.voh_range(vertex_at(id))) {
        outgoing_[l].push_back(h.idx());
        const FaceHandle f = target_.face_handle(h);
        if (f.is_valid() && !removed(f))
          corners.push_back({target_.to_vertex_handle(h).idx(),
                             target_.to_vertex_handle(target_.next_halfedge_handle(h)).idx()});
      }
    }
    for (const std::size_t s : slots_at_[l]) corners.push_back({slot_to(s), slot_third(s)});
    face_count_[l] = static_cast<int>(corners.size());
    if (corners.empty()) return;
    const char* twice = "a directed edge is used twice (a non-manifold edge or a flipped triangle)";
    std::vector<int> prevs;
    for (const Corner& c : corners) prevs.push_back(c.prev);
    std::sort(prevs.begin(), prevs.end());
    if (std::adjacent_find(prevs.begin(), prevs.end()) != prevs.end()) fail(id, twice);
    std::sort(corners.begin(), corners.end(),
              [](const Corner& a, const Corner& b) { return a.next < b.next; });
    for (std::size_t k = 1; k < corners.size(); ++k)
      if (corners[k].next == corners[k - 1].next) fail(id, twice);
    // A chain starts at a corner whose `next` is no corner's `prev` (a boundary gap before it).
    int start = corners.front().next, starts = 0;
    for (const Corner& c : corners)
      if (!contains(prevs, c.next)) {
        start = c.next;
        ++starts;
      }
    std::size_t reached = 0;
    for (int at = start; reached <= corners.size();) {
      const auto it = std::lower_bound(corners.begin(), corners.end(), at,
                                       [](const Corner& c, int v) { return c.next < v; });
      if (it == corners.end() || it->next != at) break;
      ++reached;
      at = it->prev;
      if (at == start) break;
    }
    if (starts > 1 || reached != corners.size())
      fail(id, "the faces around the vertex would form more than one fan");
  }

  // --- planning ---

  // Each slot's halfedge: an existing target edge, or a new edge (the first slot of the pair
  // gives its halfedge 0, the reverse slot, if any, its halfedge 1). Target edges whose faces
  // change are listed; those left with no face at all are deleted.
  void plan_edges() {
    slot_target_.assign(slot_count(), -1);
    slot_new_edge_.assign(slot_count(), -1);
    for (std::size_t s = 0; s < slot_count(); ++s) {
      const int a = slot_from(s), b = slot_to(s);
      if (a < target_vertices_ && b < target_vertices_) {
        const HalfedgeHandle h = target_.find_halfedge(vertex_at(a), vertex_at(b));
        if (h.is_valid()) {
          slot_target_[s] = h.idx();
          changed_edges_.push_back(h.idx() / 2);
          continue;
        }
      }
      const auto reverse = claimed_.find(directed_edge_key(b, a));
      if (reverse != claimed_.end() && reverse->second < s) {
        slot_new_edge_[s] = slot_new_edge_[reverse->second] + 1;  // always side 0
        continue;
      }
      slot_new_edge_[s] = 2 * static_cast<int>(new_edges_.size());
      new_edges_.push_back(s);
    }
    for (const FaceHandle f : edit_.removed)
      for (const HalfedgeHandle h : target_.fh_range(f)) changed_edges_.push_back(h.idx() / 2);
    std::sort(changed_edges_.begin(), changed_edges_.end());
    changed_edges_.erase(std::unique(changed_edges_.begin(), changed_edges_.end()),
                         changed_edges_.end());
    for (const int e : changed_edges_) {
      const bool first = has_face(halfedge_at(2 * e)), second = has_face(halfedge_at(2 * e + 1));
      if (!first && !second) {
        deleted_edges_.push_back(e);
        continue;
      }
      if (!first) freed_.push_back(2 * e);
      if (!second) freed_.push_back(2 * e + 1);
    }
  }

  // Whether a target halfedge has a face in the result (read from the target: before writing).
  bool has_face(HalfedgeHandle h) const {
    const FaceHandle f = target_.face_handle(h);
    if (f.is_valid() && !removed(f)) return true;
    const int from = target_.from_vertex_handle(h).idx(), to = target_.to_vertex_handle(h).idx();
    return claimed_.count(directed_edge_key(from, to)) != 0;
  }

  void allocate_elements() {
    std::vector<int> vertex_holes;
    int used_points = 0;
    for (std::size_t l = 0; l < ids_.size(); ++l) {
      if (ids_[l] < target_vertices_ && face_count_[l] == 0) vertex_holes.push_back(ids_[l]);
      if (ids_[l] >= target_vertices_) ++used_points;
    }
    std::vector<int> face_holes;
    for (const FaceHandle f : edit_.removed) face_holes.push_back(f.idx());
    std::sort(face_holes.begin(), face_holes.end());
    vertices_ = allocate(vertex_holes, used_points, target_vertices_);
    edges_ = allocate(deleted_edges_, static_cast<int>(new_edges_.size()),
                      static_cast<int>(target_.n_edges()));
    faces_ = allocate(face_holes, static_cast<int>(edit_.new_triangles.size()),
                      static_cast<int>(target_.n_faces()));
    removed_vertices_ = std::move(vertex_holes);
    removed_faces_ = std::move(face_holes);
    new_vertex_.assign(edit_.new_points.size(), -1);
    std::size_t next = 0;
    for (const int id : ids_)
      if (id >= target_vertices_)
        new_vertex_[static_cast<std::size_t>(id - target_vertices_)] = vertices_.slots[next++];
  }

  // --- writing ---

  VertexHandle result_vertex(int id) const {
    return vertex_at(
        id < target_vertices_ ? id : new_vertex_[static_cast<std::size_t>(id - target_vertices_)]);
  }

  HalfedgeHandle slot_halfedge(std::size_t slot) const {
    if (slot_target_[slot] >= 0) return halfedge_at(slot_target_[slot]);
    const int h = slot_new_edge_[slot];
    return halfedge_at(2 * edges_.slots[static_cast<std::size_t>(h / 2)] + h % 2);
  }

  // One copy of the target's arrays; when the target holds only the standard properties, into
  // storage reserved for the appended elements, so that growing does not copy a second time.
  void copy_target() {
    const auto vertices = target_.n_vertices() + static_cast<std::size_t>(vertices_.appended);
    const auto edges = target_.n_edges() + static_cast<std::size_t>(edges_.appended);
    const auto faces = target_.n_faces() + static_cast<std::size_t>(faces_.appended);
    if (in_place_) {
      // Growing may reallocate the arrays here: the caller owns them.
    } else if (same_properties(target_, result_)) {
      result_.reserve(vertices, edges, faces);
      result_.property(result_.points_property_handle()).data_vector() =
          target_.property(target_.points_property_handle()).data_vector();
      result_.assign_connectivity(target_);
    } else {
      result_ = target_;
    }
    if (vertices_.appended > 0 || edges_.appended > 0 || faces_.appended > 0)
      result_.resize(vertices, edges, faces);
  }

  void write_vertices_and_faces() {
    for (std::size_t k = 0; k < edit_.new_points.size(); ++k) {
      if (new_vertex_[k] < 0) continue;
      const VertexHandle v = vertex_at(new_vertex_[k]);
      result_.set_point(v, edit_.new_points[k]);
      result_.status(v).set_bits(0);
    }
    for (const int f : faces_.slots) result_.status(face_at(f)).set_bits(0);
  }

  void write_new_edges() {
    for (std::size_t k = 0; k < new_edges_.size(); ++k) {
      const int e = edges_.slots[k];
      const std::size_t s = new_edges_[k];
      result_.set_vertex_handle(halfedge_at(2 * e), result_vertex(slot_to(s)));
      result_.set_vertex_handle(halfedge_at(2 * e + 1), result_vertex(slot_from(s)));
      result_.set_face_handle(halfedge_at(2 * e + 1), FaceHandle());  // until a slot claims it
      result_.status(edge_at(e)).set_bits(0);
      result_.status(halfedge_at(2 * e)).set_bits(0);
      result_.status(halfedge_at(2 * e + 1)).set_bits(0);
    }
  }

  void write_triangles() {
    for (std::size_t s = 0; s < slot_count(); ++s) {
      const FaceHandle f = face_at(faces_.slots[s / 3]);
      const HalfedgeHandle h = slot_halfedge(s);
      result_.set_face_handle(h, f);
      result_.set_next_halfedge_handle(h, slot_halfedge(3 * (s / 3) + (s % 3 + 1) % 3));
      if (s % 3 == 0) result_.set_halfedge_handle(f, h);
    }
  }

  // Halfedges of removed faces that no new triangle takes become boundary halfedges.
  void free_halfedges() {
    for (const int h : freed_) result_.set_face_handle(halfedge_at(h), FaceHandle());
  }

  // The vertex's outgoing halfedge (its boundary halfedge if it has one, OpenMesh's
  // convention) and the link across its boundary gap. Its result halfedges are the target's
  // (but deleted edges; listed before writing) and the new edges'; their faces are written.
  void link_vertex(std::size_t l) {
    if (face_count_[l] == 0) return;
    const int id = ids_[l];
    HalfedgeHandle boundary_out, boundary_in, any_out;
    const auto visit = [&](HalfedgeHandle out) {
      const HalfedgeHandle in = result_.opposite_halfedge_handle(out);
      if (result_.face_handle(out).is_valid())
        any_out = out;
      else
        boundary_out = out;
      if (!result_.face_handle(in).is_valid()) boundary_in = in;
    };
    for (const int h : outgoing_[l])
      if (!contains(deleted_edges_, h / 2)) visit(halfedge_at(h));
    for (const std::size_t s : slots_at_[l]) visit(slot_halfedge(s));
    // Outgoing halfedges of new edges that no slot at this vertex owns: their boundary side.
    for (const std::size_t s : slots_at_[l]) {
      const std::size_t p = 3 * (s / 3) + (s % 3 + 2) % 3;  // the slot into this vertex
      if (slot_target_[p] < 0 && claimed_.count(directed_edge_key(slot_to(p), slot_from(p))) == 0)
        visit(result_.opposite_halfedge_handle(slot_halfedge(p)));
    }
    if (boundary_out.is_valid() != boundary_in.is_valid())
      throw InternalError("replace_faces: a boundary gap is not closed");
    if (boundary_out.is_valid()) result_.set_next_halfedge_handle(boundary_in, boundary_out);
    result_.set_halfedge_handle(result_vertex(id),
                                boundary_out.is_valid() ? boundary_out : any_out);
  }

  // --- compaction: an element moves into a hole; only the handles naming it change ---

  void move_face(int from, int to) {
    const FaceHandle f = face_at(from), g = face_at(to);
    const HalfedgeHandle first = result_.halfedge_handle(f);
    HalfedgeHandle h = first;
    do {
      result_.set_face_handle(h, g);
      h = result_.next_halfedge_handle(h);
    } while (h != first);
    result_.set_halfedge_handle(g, first);
    swap_properties(result_.fprops_begin(), result_.fprops_end(), from, to);
  }

  void move_edge(int from, int to) {
    const auto moved = [&](HalfedgeHandle h) {
      return h.idx() / 2 == from ? halfedge_at(2 * to + h.idx() % 2) : h;
    };
    HalfedgeHandle next[2], prev[2];
    for (int s = 0; s < 2; ++s) {
      const HalfedgeHandle old = halfedge_at(2 * from + s), now = halfedge_at(2 * to + s);
      next[s] = moved(result_.next_halfedge_handle(old));
      prev[s] = moved(result_.prev_halfedge_handle(old));
      result_.set_vertex_handle(now, result_.to_vertex_handle(old));
      result_.set_face_handle(now, result_.face_handle(old));
    }
    for (int s = 0; s < 2; ++s) {
      const HalfedgeHandle old = halfedge_at(2 * from + s), now = halfedge_at(2 * to + s);
      result_.set_next_halfedge_handle(now, next[s]);
      result_.set_next_halfedge_handle(prev[s], now);
      const FaceHandle f = result_.face_handle(now);
      if (f.is_valid() && result_.halfedge_handle(f) == old) result_.set_halfedge_handle(f, now);
      const VertexHandle v = result_.to_vertex_handle(halfedge_at(2 * to + 1 - s));
      if (result_.halfedge_handle(v) == old) result_.set_halfedge_handle(v, now);
    }
    swap_properties(result_.eprops_begin(), result_.eprops_end(), from, to);
    for (int s = 0; s < 2; ++s)
      swap_properties(result_.hprops_begin(), result_.hprops_end(), 2 * from + s, 2 * to + s);
  }

  void move_vertex(int from, int to) {
    const VertexHandle v = vertex_at(from), w = vertex_at(to);
    const HalfedgeHandle first = result_.halfedge_handle(v);
    // An isolated vertex (no halfedge: a target may hold one) moves with its properties only.
    if (!first.is_valid()) {
      result_.set_halfedge_handle(w, first);
      swap_properties(result_.vprops_begin(), result_.vprops_end(), from, to);
      return;
    }
    HalfedgeHandle h = first;
    do {
      result_.set_vertex_handle(result_.opposite_halfedge_handle(h), w);
      h = result_.next_halfedge_handle(result_.opposite_halfedge_handle(h));
    } while (h != first);
    result_.set_halfedge_handle(w, first);
    swap_properties(result_.vprops_begin(), result_.vprops_end(), from, to);
  }

  // --- the result ---

  static IndexChanges changes(const std::vector<int>& removed, const Allocation& allocation) {
    IndexChanges c;
    for (const int r : removed) c.changes.emplace_back(r, -1);
    for (const auto& [from, to] : allocation.moves) c.changes.emplace_back(from, to);
    std::sort(c.changes.begin(), c.changes.end());
    return c;
  }

  ReplacedMesh summary() const {
    ReplacedMesh r;
    for (const int f : faces_.slots) r.new_faces.push_back(face_at(f));
    for (const int v : new_vertex_)
      r.new_vertices.push_back(v >= 0 ? vertex_at(v) : VertexHandle());
    r.vertices = changes(removed_vertices_, vertices_);
    r.edges = changes(deleted_edges_, edges_);
    r.faces = changes(removed_faces_, faces_);
    r.vertex_count = static_cast<std::size_t>(vertices_.size);
    r.edge_count = static_cast<std::size_t>(edges_.size);
    r.face_count = static_cast<std::size_t>(faces_.size);
    return r;
  }

  const Mesh& target_;
  const FaceReplacement& edit_;
  Mesh& result_;
  const bool in_place_;
  const int target_vertices_;
  std::unordered_set<int> removed_;                         // removed face indices (lookup only)
  std::unordered_map<std::uint64_t, std::size_t> claimed_;  // (from, to) -> slot (lookup only)
  std::vector<int> ids_;                               // vertices whose faces change, ascending
  std::unordered_map<int, std::size_t> local_;         // id -> index into ids_ (lookup only)
  std::vector<std::vector<std::size_t>> slots_at_;     // slots leaving each of ids_
  std::vector<int> face_count_;                        // result faces at each of ids_
  std::vector<std::vector<int>> outgoing_;             // target halfedges leaving each of ids_
  std::vector<int> slot_target_;                       // per slot: its target halfedge, or -1
  std::vector<int> slot_new_edge_;                     // per slot: 2 x new edge + side, or -1
  std::vector<std::size_t> new_edges_;                 // per new edge: the slot of its halfedge 0
  std::vector<int> changed_edges_;                     // target edges whose faces change, ascending
  std::vector<int> deleted_edges_;                     // those left with no face, ascending
  std::vector<int> freed_;                             // halfedges of the others left with no face
  std::vector<int> removed_vertices_, removed_faces_;  // ascending
  std::vector<int> new_vertex_;                        // per new point: its result index, or -1
  Allocation vertices_, edges_, faces_;
};

}  // namespace

int IndexChanges::operator()(int target_index) const {
  const auto it = std::lower_bound(changes.begin(), changes.end(), target_index,
                                   [](const std::pair<int, int>& c, int i) { return c.first < i; });
  return it != changes.end() && it->first == target_index ? it->second : target_index;
}

VertexHandle ReplacedMesh::vertex(VertexHandle target_vertex) const {
  return VertexHandle(vertices(target_vertex.idx()));
}

EdgeHandle ReplacedMesh::edge(EdgeHandle target_edge) const {
  return EdgeHandle(edges(target_edge.idx()));
}

HalfedgeHandle ReplacedMesh::halfedge(HalfedgeHandle target_halfedge) const {
  const int e = edges(target_halfedge.idx() / 2);
  return e < 0 ? HalfedgeHandle() : HalfedgeHandle(2 * e + target_halfedge.idx() % 2);
}

FaceHandle ReplacedMesh::face(FaceHandle target_face) const {
  return FaceHandle(faces(target_face.idx()));
}

ReplacedMesh replace_faces(const Mesh& target, const FaceReplacement& edit, Mesh& result) {
  if (&target == &result)
    throw ArgumentError("result", "replace_faces: the result mesh must be empty (not the target)");
  return Editor(target, edit, result).run();
}

ReplacedMesh replace_faces_in_place(Mesh& mesh, const FaceReplacement& edit) {
  return Editor(mesh, edit, mesh).run();
}

ReplacedMesh plan_replace_faces(const Mesh& target, const FaceReplacement& edit) {
  Mesh unused;  // empty: the editor only reads the target when it plans
  return Editor(target, edit, unused).plan();
}

FaceNeighbourhood new_faces_neighbourhood(const Mesh& target, const FaceReplacement& edit,
                                          const ReplacedMesh& layout, std::size_t first) {
  const std::size_t count = edit.new_triangles.size();
  if (first > count || layout.new_faces.size() != count)
    throw ArgumentError(
        "layout",
        fmt::format(
            "new_faces_neighbourhood: {} new triangles, a layout of {} faces, triangles from {} on",
            count, layout.new_faces.size(), first));
  const int n = static_cast<int>(target.n_vertices());
  const auto point = [&](int id) {
    return id < n ? target.point(vertex_at(id)) : edit.new_points[static_cast<std::size_t>(id - n)];
  };
  std::unordered_map<std::uint64_t, std::size_t> triangle_with;  // directed edge -> triangle
  triangle_with.reserve(3 * count);
  for (std::size_t t = 0; t < count; ++t)
    for (std::size_t k = 0; k < 3; ++k)
      triangle_with.emplace(
          directed_edge_key(edit.new_triangles[t][k], edit.new_triangles[t][(k + 1) % 3]), t);

  // The members in the result's face order, then the faces across their edges.
  std::vector<std::size_t> members;
  for (std::size_t t = first; t < count; ++t) members.push_back(t);
  std::sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
    return layout.new_faces[a].idx() < layout.new_faces[b].idx();
  });
  FaceNeighbourhood result;
  result.members = members.size();
  // Key of a face: a new triangle t as t, a target face f as -1 - f.
  std::unordered_map<long, int> position;
  const auto new_triangle = [&](std::size_t t) {
    FaceNeighbourhood::Face face;
    for (std::size_t k = 0; k < 3; ++k) face.corners[k] = point(edit.new_triangles[t][k]);
    return face;
  };
  for (const std::size_t t : members) {
    position.emplace(static_cast<long>(t), static_cast<int>(result.faces.size()));
    result.faces.push_back(new_triangle(t));
  }
  const auto across = [&](int a, int b) -> int {
    if (const auto it = triangle_with.find(directed_edge_key(b, a)); it != triangle_with.end()) {
      const auto [at, added] =
          position.emplace(static_cast<long>(it->second), static_cast<int>(result.faces.size()));
      if (added) result.faces.push_back(new_triangle(it->second));
      return at->second;
    }
    if (a >= n || b >= n) return -1;
    const HalfedgeHandle h = target.find_halfedge(vertex_at(b), vertex_at(a));
    const FaceHandle f = h.is_valid() ? target.face_handle(h) : FaceHandle();
    if (!f.is_valid() || layout.faces(f.idx()) < 0) return -1;  // removed by the edit
    const auto [at, added] = position.emplace(-1L - f.idx(), static_cast<int>(result.faces.size()));
    if (added) {
      FaceNeighbourhood::Face face;
      HalfedgeHandle g = target.halfedge_handle(f);
      for (std::size_t k = 0; k < 3; ++k, g = target.next_halfedge_handle(g))
        face.corners[k] = target.point(target.from_vertex_handle(g));
      result.faces.push_back(face);
    }
    return at->second;
  };
  for (std::size_t p = 0; p < members.size(); ++p) {
    const auto& t = edit.new_triangles[members[p]];
    for (std::size_t k = 0; k < 3; ++k) {
      const int q = across(t[k], t[(k + 1) % 3]);
      result.faces[p].across[k] = q;
    }
  }
  return result;
}

}  // namespace fishbone::geom
