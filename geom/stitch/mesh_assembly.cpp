#include "geom/stitch/mesh_assembly.h"

#include <fmt/format.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/number_format.h"

namespace fishbone::geom {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

// Outgoing slots of every vertex, as compressed lists (offsets into one array).
struct Outgoing {
  std::vector<std::uint32_t> offset;  // size vertices + 1
  std::vector<std::uint32_t> slot;
};

// Corner slots: slot 3t + e is the directed edge of triangle t from corner e to corner e + 1.
template <typename From>
Outgoing outgoing_lists(std::size_t slots, std::size_t vertices, From from) {
  Outgoing out{std::vector<std::uint32_t>(vertices + 1, 0), std::vector<std::uint32_t>(slots, 0)};
  for (std::uint32_t s = 0; s < slots; ++s) ++out.offset[from(s) + 1];
  for (std::size_t v = 0; v < vertices; ++v) out.offset[v + 1] += out.offset[v];
  std::vector<std::uint32_t> fill(out.offset.begin(), out.offset.end() - 1);
  for (std::uint32_t s = 0; s < slots; ++s) out.slot[fill[from(s)]++] = s;
  return out;
}

class Assembler {
 public:
  Assembler(const IndexedTriangles& input, Mesh& mesh) : input_(input), mesh_(mesh) {}

  void run() {
    compact_vertices();
    pair_halfedges();
    fill_kernel();
    check_fans();
  }

 private:
  [[noreturn]] void fail(std::uint32_t vertex, const char* what) const {
    throw GeometryError(fmt::format("the triangles do not form an oriented 2-manifold at {}: {}",
                                    format_point(points_[vertex]), what));
  }

  void compact_vertices() {
    const std::size_t n = input_.points.size();
    index_.assign(n, kNone);
    for (const auto& t : input_.triangles)
      for (const int v : t) {
        if (v < 0 || static_cast<std::size_t>(v) >= n)
          throw ArgumentError("triangles", "assemble_mesh: a triangle index is out of range");
        index_[static_cast<std::size_t>(v)] = 0;
      }
    for (std::size_t v = 0; v < n; ++v)
      if (index_[v] == 0) {
        index_[v] = static_cast<std::uint32_t>(points_.size());
        points_.push_back(input_.points[v]);
      }
    slots_ = static_cast<std::uint32_t>(3 * input_.triangles.size());
  }

  // The compact vertices a slot runs from and to.
  std::uint32_t from(std::uint32_t s) const {
    return index_[static_cast<std::size_t>(input_.triangles[s / 3][s % 3])];
  }
  std::uint32_t to(std::uint32_t s) const {
    return index_[static_cast<std::size_t>(input_.triangles[s / 3][(s % 3 + 1) % 3])];
  }

  // Every slot gets an edge; the slot that creates the edge is its halfedge 0, the twin (the
  // reverse slot, if any) its halfedge 1.
  void pair_halfedges() {
    const Outgoing out =
        outgoing_lists(slots_, points_.size(), [this](std::uint32_t s) { return from(s); });
    const std::uint32_t count = slots_;
    halfedge_.assign(count, kNone);
    twin_.assign(count, kNone);
    for (std::uint32_t s = 0; s < count; ++s) {
      const std::uint32_t a = from(s), b = to(s);
      if (a == b) fail(a, "a triangle repeats a vertex");
      for (std::uint32_t k = out.offset[a]; k < out.offset[a + 1]; ++k)
        if (out.slot[k] != s && to(out.slot[k]) == b) fail(a, "a directed edge is used twice");
      for (std::uint32_t k = out.offset[b]; k < out.offset[b + 1]; ++k)
        if (to(out.slot[k]) == a) twin_[s] = out.slot[k];
    }
    edges_ = 0;
    for (std::uint32_t s = 0; s < count; ++s) {
      if (halfedge_[s] != kNone) continue;
      halfedge_[s] = 2 * edges_;
      if (twin_[s] != kNone) halfedge_[twin_[s]] = 2 * edges_ + 1;
      ++edges_;
    }
  }

  void fill_kernel() {
    if (mesh_.n_vertices() != 0 || mesh_.n_faces() != 0)
      throw ArgumentError("mesh", "assemble_mesh: the mesh must be empty");
    const std::size_t faces = input_.triangles.size();
    mesh_.resize(points_.size(), edges_, faces);
    for (std::size_t v = 0; v < points_.size(); ++v)
      mesh_.set_point(VertexHandle(static_cast<int>(v)), points_[v]);
    // Interior halfedges: vertex, face, next (which also sets prev).
    std::vector<std::uint32_t> any_out(points_.size(), kNone);
    for (std::uint32_t s = 0; s < slots_; ++s) {
      const HalfedgeHandle h(static_cast<int>(halfedge_[s]));
      const std::uint32_t t = s / 3, next = 3 * t + (s % 3 + 1) % 3;
      mesh_.set_vertex_handle(h, VertexHandle(static_cast<int>(to(s))));
      mesh_.set_face_handle(h, FaceHandle(static_cast<int>(t)));
      mesh_.set_next_halfedge_handle(h, HalfedgeHandle(static_cast<int>(halfedge_[next])));
      if (s % 3 == 0) mesh_.set_halfedge_handle(FaceHandle(static_cast<int>(t)), h);
      if (any_out[from(s)] == kNone) any_out[from(s)] = halfedge_[s];
    }
    // Boundary halfedges: the reverse of a slot without twin, from b to a, no face; its next is
    // the boundary halfedge leaving a (one per boundary vertex in a manifold).
    std::vector<std::uint32_t> boundary_out(points_.size(), kNone);
    for (std::uint32_t s = 0; s < slots_; ++s) {
      if (twin_[s] != kNone) continue;
      const std::uint32_t h = halfedge_[s] ^ 1u;
      mesh_.set_vertex_handle(HalfedgeHandle(static_cast<int>(h)),
                              VertexHandle(static_cast<int>(from(s))));
      mesh_.set_face_handle(HalfedgeHandle(static_cast<int>(h)), FaceHandle());
      const std::uint32_t b = to(s);
      if (boundary_out[b] != kNone)
        fail(b, "a vertex lies on two boundary gaps (two fans meet there)");
      boundary_out[b] = h;
    }
    for (std::uint32_t s = 0; s < slots_; ++s) {
      if (twin_[s] != kNone) continue;
      const std::uint32_t h = halfedge_[s] ^ 1u;
      if (boundary_out[from(s)] == kNone) fail(from(s), "a boundary does not continue");
      mesh_.set_next_halfedge_handle(HalfedgeHandle(static_cast<int>(h)),
                                     HalfedgeHandle(static_cast<int>(boundary_out[from(s)])));
    }
    // A boundary vertex's outgoing halfedge is its boundary halfedge (OpenMesh's convention).
    for (std::size_t v = 0; v < points_.size(); ++v) {
      const std::uint32_t h = boundary_out[v] != kNone ? boundary_out[v] : any_out[v];
      mesh_.set_halfedge_handle(VertexHandle(static_cast<int>(v)),
                                HalfedgeHandle(static_cast<int>(h)));
    }
    out_degree_.assign(points_.size(), 0);
    for (std::uint32_t s = 0; s < slots_; ++s) ++out_degree_[from(s)];
  }

  // Every vertex's faces must be reachable by circulating around it (one fan): count the
  // outgoing halfedges met against the vertex's outgoing slots.
  void check_fans() const {
    for (std::size_t v = 0; v < points_.size(); ++v) {
      const HalfedgeHandle start = mesh_.halfedge_handle(VertexHandle(static_cast<int>(v)));
      HalfedgeHandle h = start;
      std::uint32_t faces = 0;
      for (std::uint32_t guard = 0; guard <= out_degree_[v] + 1; ++guard) {
        if (mesh_.face_handle(h).is_valid()) ++faces;
        h = mesh_.next_halfedge_handle(mesh_.opposite_halfedge_handle(h));
        if (h == start) break;
      }
      if (h != start || faces != out_degree_[v])
        fail(static_cast<std::uint32_t>(v), "the vertex's faces form more than one fan");
    }
  }

  const IndexedTriangles& input_;
  Mesh& mesh_;
  std::vector<Vec3> points_;
  std::vector<std::uint32_t> index_;  // input point -> compact vertex (kNone: unused)
  std::uint32_t slots_ = 0;
  std::vector<std::uint32_t> halfedge_, twin_, out_degree_;
  std::uint32_t edges_ = 0;
};

}  // namespace

void assemble_mesh(const IndexedTriangles& triangles, Mesh& mesh) {
  Assembler(triangles, mesh).run();
}

}  // namespace fishbone::geom
