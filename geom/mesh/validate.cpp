#include "geom/mesh/validate.h"

#include <fmt/format.h>
#include <algorithm>
#include <numeric>
#include <utility>

#include "geom/mesh/errors.h"

namespace fishbone::geom {

namespace {

// ---- small helpers --------------------------------------------------------------------------

class UnionFind {
 public:
  explicit UnionFind(int size) { reset(size); }
  // Back to `size` singletons, keeping the storage (reused for every vertex's fans).
  void reset(int size) {
    parent_.resize(static_cast<std::size_t>(size));
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int find(int item) {
    while (parent_[at(item)] != item) {
      parent_[at(item)] = parent_[at(parent_[at(item)])];  // path halving
      item = parent_[at(item)];
    }
    return item;
  }
  // The smaller root survives, so roots do not depend on the order of the unions' arguments.
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[at(std::max(a, b))] = std::min(a, b);
  }

 private:
  static std::size_t at(int item) { return static_cast<std::size_t>(item); }
  std::vector<int> parent_;
};

std::size_t at(int index) {
  return static_cast<std::size_t>(index);
}

bool has_zero_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = OpenMesh::cross(b - a, c - a);
  return n[0] == 0 && n[1] == 0 && n[2] == 0;
}

// ---- analysis of the triangle list ----------------------------------------------------------
// Corners are numbered 3 * face + k; halfedge 3 * face + k runs from corner k to corner k + 1.

struct TriangleAnalysis {
  const IndexedTriangles& input;
  std::vector<char> live;               // per triangle: not degenerate and not dropped
  std::vector<int> corner_offset;       // vertex -> first entry in corners (CSR)
  std::vector<int> corners;             // corners of live triangles, grouped by vertex
  std::vector<int> edge_of;             // per halfedge: undirected edge id
  std::vector<char> edge_non_manifold;  // per edge
  std::vector<int> corner_vertex;       // per corner: vertex after splitting (empty: no split)
  std::vector<int> opposite;            // per halfedge of a live triangle: the other halfedge
                                        // of its edge (-1: none, a boundary edge)
  int vertex_count = 0;                 // input vertices plus copies
  bool clean = false;  // found by match_clean_halfedges: nothing but degenerate faces removed
  ValidationReport defects;

  int vertex(int halfedge) const { return input.triangles[at(halfedge / 3)][at(halfedge % 3)]; }
  int next_vertex(int halfedge) const {
    return input.triangles[at(halfedge / 3)][at((halfedge % 3 + 1) % 3)];
  }
  // The vertex a corner uses in the Mesh: its input vertex or the copy made for its fan.
  int target(std::size_t corner) const {
    return corner_vertex.empty() ? input.triangles[corner / 3][corner % 3] : corner_vertex[corner];
  }
};

// One pass over the triangles: checks the indices (GeometryError at the first triangle with one
// out of range), marks the degenerate triangles dead (a repeated index, or zero area) and counts
// the live corners of each vertex into corner_offset[v + 2] (for build_vertex_corners).
void scan_triangles(TriangleAnalysis& analysis) {
  const auto& input = analysis.input;
  const auto vertices = static_cast<unsigned>(input.points.size());
  analysis.live.assign(input.triangles.size(), 1);
  analysis.corner_offset.assign(at(static_cast<int>(vertices)) + 2, 0);
  for (std::size_t face = 0; face < input.triangles.size(); ++face) {
    const auto& t = input.triangles[face];
    for (int index : t)
      if (static_cast<unsigned>(index) >= vertices)
        throw GeometryError(fmt::format("triangle {} uses vertex {}, but there are {} vertices",
                                        face, index, vertices));
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
        has_zero_area(input.points[at(t[0])], input.points[at(t[1])], input.points[at(t[2])])) {
      analysis.live[face] = 0;
      ++analysis.defects.degenerate_faces;
      continue;
    }
    for (int v : t) ++analysis.corner_offset[at(v) + 2];
  }
}

// Vertex -> corners of live triangles, in triangle order (a counting sort on the counts
// scan_triangles made): the corners of v are corners[corner_offset[v] .. corner_offset[v + 1]).
void build_vertex_corners(TriangleAnalysis& analysis) {
  const auto& triangles = analysis.input.triangles;
  auto& offset = analysis.corner_offset;
  std::partial_sum(offset.begin(), offset.end(), offset.begin());  // [v + 1]: where v starts
  analysis.corners.resize(at(offset.back()));
  for (std::size_t face = 0; face < triangles.size(); ++face)
    if (analysis.live[face])
      for (int k = 0; k < 3; ++k)
        analysis.corners[at(offset[at(triangles[face][at(k)]) + 1]++)] =
            static_cast<int>(3 * face) + k;
  offset.pop_back();  // [v + 1]: where v ends
}

// The fast path for what most files are, a clean manifold: pairs every live halfedge with its
// opposite, vertex by vertex, and says whether the live triangles are clean, i.e. no two live
// halfedges run from one vertex to another (every non-manifold edge has two running one way)
// and every vertex has one fan. False: the general path (number_edges ..
// split_non_manifold_vertices) takes over and counts.
// Per vertex v, the corner whose incoming side starts at w is found through a stamp on w; the
// corner across a corner's outgoing side v -> w is the one whose incoming side starts at w (its
// successor around v), and the fan is walked once from the first corner.
bool match_clean_halfedges(TriangleAnalysis& analysis) {
  const auto& triangles = analysis.input.triangles;
  const int vertices = static_cast<int>(analysis.input.points.size());
  analysis.opposite.resize(3 * triangles.size());  // every live halfedge is written below
  std::vector<int> stamp(at(vertices), -1);        // w -> the vertex v whose corner comes from w
  std::vector<int> from_slot(at(vertices));        // w -> that corner (local index)
  struct Local {
    int end;          // the vertex the corner's outgoing side runs to
    int successor;    // the corner across that side (-1: a boundary side)
    int predecessor;  // the corner whose successor this one is (-1: none)
  };
  std::vector<Local> local_corners;
  for (int v = 0; v < vertices; ++v) {
    const int begin = analysis.corner_offset[at(v)];
    const int count = analysis.corner_offset[at(v) + 1] - begin;
    if (count == 0) continue;
    const int* corners = analysis.corners.data() + begin;
    if (local_corners.size() < at(count)) local_corners.resize(at(count));
    Local* local = local_corners.data();
    for (int i = 0; i < count; ++i) {
      const int corner = corners[i];
      const Triangle& t = triangles[at(corner / 3)];
      const int k = corner % 3;
      local[i] = {t[at(k == 2 ? 0 : k + 1)], -1, -1};
      const int from = t[at(k == 0 ? 2 : k - 1)];
      if (stamp[at(from)] == v) return false;  // two halfedges from -> v: a non-manifold edge
      stamp[at(from)] = v;
      from_slot[at(from)] = i;
    }
    for (int i = 0; i < count; ++i) {
      const int end = local[i].end;
      int& opposite = analysis.opposite[at(corners[i])];  // of the side v -> end
      if (stamp[at(end)] != v) {
        opposite = -1;  // no side end -> v: a boundary edge
        continue;
      }
      const int across = from_slot[at(end)];
      const int corner = corners[across];
      opposite = corner - corner % 3 + (corner % 3 == 0 ? 2 : corner % 3 - 1);  // end -> v
      local[i].successor = across;
      local[across].predecessor = i;
    }
    // One fan: the corners reached from the first one, forwards and then backwards (unless
    // the fan closed into a cycle), are all of them.
    int reached = 1;
    int i = local[0].successor;
    for (; i > 0 && reached <= count; i = local[i].successor) ++reached;
    if (i < 0)
      for (i = local[0].predecessor; i >= 0 && reached <= count; i = local[i].predecessor)
        ++reached;
    if (reached != count) return false;
  }
  analysis.vertex_count = vertices;
  analysis.clean = true;
  return true;
}

// Gives every halfedge of a live triangle the id of its undirected edge. Each edge is found
// from its smaller vertex, among that vertex's corners, so the work is local: a per-vertex
// stamp says which other vertices already have an edge from this one (no sort, no hash). The
// ids' order is of no consequence: they only index per-edge records.
void number_edges(TriangleAnalysis& analysis) {
  analysis.edge_of.assign(3 * analysis.input.triangles.size(), -1);
  const int vertices = static_cast<int>(analysis.input.points.size());
  std::vector<int> stamp(at(vertices), -1);  // other vertex -> the vertex whose edge it holds
  std::vector<int> edge_to(at(vertices));    // other vertex -> that edge
  // Per edge of the current vertex: halfedges, and those leaving the vertex (both saturating).
  std::vector<unsigned char> uses, forward;
  for (int v = 0; v < vertices; ++v) {
    const int first_edge = static_cast<int>(analysis.edge_non_manifold.size());
    const auto count = [&](int other, int halfedge, bool leaving) {
      if (other <= v) return;
      if (stamp[at(other)] != v) {
        stamp[at(other)] = v;
        edge_to[at(other)] = static_cast<int>(analysis.edge_non_manifold.size());
        analysis.edge_non_manifold.push_back(0);
        uses.push_back(0);
        forward.push_back(0);
      }
      const int edge = edge_to[at(other)];
      analysis.edge_of[at(halfedge)] = edge;
      if (uses[at(edge)] < 3) ++uses[at(edge)];
      if (leaving && forward[at(edge)] < 2) ++forward[at(edge)];
    };
    for (int i = analysis.corner_offset[at(v)]; i < analysis.corner_offset[at(v) + 1]; ++i) {
      const int corner = analysis.corners[at(i)];
      const int outgoing = corner;
      const int incoming = corner - corner % 3 + (corner % 3 + 2) % 3;
      count(analysis.next_vertex(outgoing), outgoing, true);
      count(analysis.vertex(incoming), incoming, false);
    }
    for (int edge = first_edge; edge < static_cast<int>(uses.size()); ++edge) {
      const bool bad = uses[at(edge)] > 2 || (uses[at(edge)] == 2 && forward[at(edge)] != 1);
      analysis.edge_non_manifold[at(edge)] = bad ? 1 : 0;
      analysis.defects.non_manifold_edges += bad ? 1 : 0;
    }
  }
}

// Takes the live triangles in order and drops each one that would give an edge a third face
// or a second face running the same way.
void drop_non_manifold_faces(TriangleAnalysis& analysis) {
  if (analysis.defects.non_manifold_edges == 0) return;
  std::vector<unsigned char> used(analysis.edge_non_manifold.size(), 0);  // bit 1 / 2: direction
  for (std::size_t face = 0; face < analysis.live.size(); ++face) {
    if (!analysis.live[face]) continue;
    unsigned char direction[3];
    bool fits = true;
    for (int k = 0; k < 3; ++k) {
      const int halfedge = static_cast<int>(3 * face) + k;
      direction[k] = analysis.vertex(halfedge) < analysis.next_vertex(halfedge) ? 1 : 2;
      fits = fits && (used[at(analysis.edge_of[at(halfedge)])] & direction[k]) == 0;
    }
    if (!fits) {
      analysis.live[face] = 0;
      ++analysis.defects.faces_dropped;
      continue;
    }
    for (int k = 0; k < 3; ++k) used[at(analysis.edge_of[3 * face + at(k)])] |= direction[k];
  }
}

// Groups the live corners of each vertex into fans (corners joined by a shared edge); every
// fan but the one holding the vertex's first corner gets a copy of the vertex.
void split_non_manifold_vertices(TriangleAnalysis& analysis) {
  const int vertices = static_cast<int>(analysis.input.points.size());
  analysis.vertex_count = vertices;
  std::vector<int> fan_corners;
  std::vector<int> vertex_of_root;
  // Per edge: the vertex whose corners last met it, and the first of those corners (local).
  std::vector<int> stamp(analysis.edge_non_manifold.size(), -1);
  std::vector<int> first_corner(analysis.edge_non_manifold.size());
  UnionFind fans(0);
  for (int v = 0; v < vertices; ++v) {
    fan_corners.clear();
    for (int i = analysis.corner_offset[at(v)]; i < analysis.corner_offset[at(v) + 1]; ++i) {
      const int corner = analysis.corners[at(i)];
      if (analysis.live[at(corner / 3)]) fan_corners.push_back(corner);
    }
    if (fan_corners.size() < 2) continue;
    // Corners sharing an edge are in one fan (the roots do not depend on the order of unions).
    fans.reset(static_cast<int>(fan_corners.size()));
    for (std::size_t local = 0; local < fan_corners.size(); ++local) {
      const int corner = fan_corners[local];
      for (int halfedge : {corner, corner - corner % 3 + (corner % 3 + 2) % 3}) {
        const int edge = analysis.edge_of[at(halfedge)];
        if (stamp[at(edge)] == v) {
          fans.unite(static_cast<int>(local), first_corner[at(edge)]);
        } else {
          stamp[at(edge)] = v;
          first_corner[at(edge)] = static_cast<int>(local);
        }
      }
    }
    // Locals are visited in triangle order, so the fan of the vertex's first face keeps it.
    vertex_of_root.assign(fan_corners.size(), -1);
    int fans_found = 0;
    for (std::size_t local = 0; local < fan_corners.size(); ++local) {
      const int root = fans.find(static_cast<int>(local));
      if (vertex_of_root[at(root)] < 0)
        vertex_of_root[at(root)] = fans_found++ == 0 ? v : analysis.vertex_count++;
      if (vertex_of_root[at(root)] == v) continue;
      if (analysis.corner_vertex.empty()) {  // the first split: now every corner needs a record
        analysis.corner_vertex.resize(3 * analysis.input.triangles.size());
        for (std::size_t corner = 0; corner < analysis.corner_vertex.size(); ++corner)
          analysis.corner_vertex[corner] = analysis.input.triangles[corner / 3][corner % 3];
      }
      analysis.corner_vertex[at(fan_corners[local])] = vertex_of_root[at(root)];
    }
    if (fans_found > 1) {
      ++analysis.defects.non_manifold_vertices;
      analysis.defects.vertex_copies += fans_found - 1;
    }
  }
}

// The opposite of every live halfedge from the general analysis (-1 on the boundary): once
// the non-manifold faces are dropped, an edge has at most two live halfedges, running opposite
// ways, and the vertex splits keep both on one edge (a fan holds the faces across its edges).
void pair_halfedges(TriangleAnalysis& analysis) {
  analysis.opposite.assign(3 * analysis.input.triangles.size(), -1);
  std::vector<int> first(analysis.edge_non_manifold.size(), -1);  // per edge: its first halfedge
  for (std::size_t face = 0; face < analysis.live.size(); ++face) {
    if (!analysis.live[face]) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const int halfedge = static_cast<int>(3 * face + k);
      int& other = first[at(analysis.edge_of[at(halfedge)])];
      if (other < 0) {
        other = halfedge;
      } else {
        analysis.opposite[at(halfedge)] = other;
        analysis.opposite[at(other)] = halfedge;
      }
    }
  }
}

// Builds the Mesh's halfedge structure that OpenMesh's add_face makes, face by face in input
// order, from the analysis (every edge and vertex of the live triangles manifold, so add_face
// would accept every face). add_face's records then follow from the topology alone:
//  - edges are numbered in order of first use (face order, then side order); an edge's
//    halfedge 0 runs the way its first face runs, halfedge 1 the other way;
//  - a face's halfedge is its last side (corner 2 to corner 0);
//  - next/prev: around the face, and for a boundary halfedge the one boundary halfedge leaving
//    its end vertex (a manifold vertex has one);
//  - a vertex's outgoing halfedge: the boundary halfedge leaving it, or where there is none,
//    the halfedge leaving it in its last face: add_face keeps a boundary halfedge at every
//    boundary vertex, and the face that closes the vertex's fan takes that halfedge inside.
// A test compares the records with add_face's, element by element.
// `points`: the input's points when the caller gives them up (else null); where every input
// vertex is kept, unrenumbered and uncopied, they become the Mesh's point array unmoved.
// `boundary` receives the boundary halfedges.
Mesh assemble_mesh(TriangleAnalysis& analysis, std::vector<Vec3>* points,
                   std::vector<HalfedgeHandle>& boundary) {
  const auto& input = analysis.input;
  const int vertices = static_cast<int>(input.points.size());
  std::size_t faces = 0;
  for (char live : analysis.live) faces += live ? 1 : 0;
  // The analysis vertices the Mesh keeps, in order, and their input vertices: when clean,
  // those with a live corner (no copies); else as the live corners say.
  std::vector<int> source;  // analysis vertex -> input vertex (-1: unused); empty when clean
  if (!analysis.clean) {
    source.assign(at(analysis.vertex_count), -1);
    for (std::size_t face = 0; face < analysis.live.size(); ++face)
      if (analysis.live[face])
        for (std::size_t k = 0; k < 3; ++k)
          source[at(analysis.target(3 * face + k))] = input.triangles[face][k];
  }
  const auto source_of = [&](int v) {
    if (!source.empty()) return source[at(v)];
    return analysis.corner_offset[at(v) + 1] > analysis.corner_offset[at(v)] ? v : -1;
  };
  int used = 0;
  for (int v = 0; v < analysis.vertex_count; ++v) used += source_of(v) >= 0 ? 1 : 0;
  analysis.defects.isolated_vertices = vertices + analysis.defects.vertex_copies - used;
  std::vector<int> handle;  // analysis vertex -> Mesh vertex; empty: the same numbers
  if (used != analysis.vertex_count) {
    handle.assign(at(analysis.vertex_count), -1);
    int next = 0;
    for (int v = 0; v < analysis.vertex_count; ++v)
      if (source_of(v) >= 0) handle[at(v)] = next++;
  }
  const auto mesh_vertex = [&](std::size_t corner) {
    const int v = analysis.target(corner);
    return VertexHandle(handle.empty() ? v : handle[at(v)]);
  };
  // Mesh halfedge of every live halfedge, in place of its opposite: 2e for the first of edge
  // e, 2e + 1 for the second; a boundary halfedge (no opposite) is stored as ~2e.
  std::vector<int>& code = analysis.opposite;
  int edges = 0;
  for (std::size_t face = 0; face < analysis.live.size(); ++face) {
    if (!analysis.live[face]) continue;
    for (std::size_t h = 3 * face; h < 3 * face + 3; ++h) {
      const int other = code[h];
      if (other < 0)
        code[h] = ~(2 * edges++);
      else if (at(other) > h)
        code[h] = 2 * edges++;
      else
        code[h] = code[at(other)] + 1;  // already numbered, and not a boundary halfedge
    }
  }
  Mesh mesh;
  const bool same_vertices =
      points != nullptr && handle.empty() && analysis.vertex_count == vertices;
  // Taken before the resize, which then leaves the (right-sized) point array as it is.
  if (same_vertices) mesh.property(mesh.points_pph()).data_vector().swap(*points);
  mesh.resize(at(used), at(edges), faces);
  if (!same_vertices)
    for (int v = 0; v < analysis.vertex_count; ++v)
      if (source_of(v) >= 0)
        mesh.set_point(VertexHandle(handle.empty() ? v : handle[at(v)]),
                       input.points[at(source_of(v))]);
  int made = 0;
  for (std::size_t face = 0; face < analysis.live.size(); ++face) {
    if (!analysis.live[face]) continue;
    const FaceHandle handle_of_face(made++);
    const std::array<VertexHandle, 3> corner = {mesh_vertex(3 * face), mesh_vertex(3 * face + 1),
                                                mesh_vertex(3 * face + 2)};
    std::array<HalfedgeHandle, 3> side;
    for (std::size_t k = 0; k < 3; ++k) {
      const int c = code[3 * face + k];
      side[k] = HalfedgeHandle(c < 0 ? ~c : c);
      if (c < 0) {
        const HalfedgeHandle outside(~c ^ 1);
        mesh.set_vertex_handle(outside, corner[k]);
        boundary.push_back(outside);
      }
    }
    for (std::size_t k = 0; k < 3; ++k) {
      mesh.set_vertex_handle(side[k], corner[(k + 1) % 3]);
      mesh.set_face_handle(side[k], handle_of_face);
      mesh.set_next_halfedge_handle(side[k], side[(k + 1) % 3]);
      mesh.set_halfedge_handle(corner[k], side[k]);  // the last face's, unless on the boundary
    }
    mesh.set_halfedge_handle(handle_of_face, side[2]);
  }
  for (const HalfedgeHandle outside : boundary)
    mesh.set_halfedge_handle(mesh.from_vertex_handle(outside), outside);
  for (const HalfedgeHandle outside : boundary)
    mesh.set_next_halfedge_handle(outside, mesh.halfedge_handle(mesh.to_vertex_handle(outside)));
  return mesh;
}

// ---- topology of a Mesh ---------------------------------------------------------------------

struct ComponentSizes {
  int vertices = 0, edges = 0, faces = 0, boundary_loops = 0;
};

// The boundary halfedge that follows `incoming` (a boundary halfedge) on the same fan of its
// end vertex. OpenMesh links the boundary halfedges around a non-manifold vertex across fans in
// arbitrary order; rotating through the faces of the fan gives the geometric loop instead.
OpenMesh::SmartHalfedgeHandle next_on_boundary(const Mesh& mesh,
                                               OpenMesh::SmartHalfedgeHandle incoming) {
  auto outgoing = incoming.opp();
  for (std::size_t step = 0; step <= mesh.n_halfedges(); ++step) {
    if (outgoing.is_boundary()) return outgoing;
    outgoing = outgoing.prev().opp();
  }
  return incoming.next();  // unreachable on a consistent mesh
}

// The boundary halfedges of a Mesh (deleted ones left out).
std::vector<HalfedgeHandle> boundary_halfedges(const Mesh& mesh) {
  std::vector<HalfedgeHandle> boundary;
  for (auto halfedge : mesh.halfedges())
    if (halfedge.is_boundary()) boundary.push_back(halfedge);
  return boundary;
}

// The boundary loops through `boundary` (all the Mesh's boundary halfedges): their lengths, and
// a vertex of each in `loop_start_vertex`.
std::vector<int> trace_boundary_loops(const Mesh& mesh, const std::vector<HalfedgeHandle>& boundary,
                                      std::vector<int>& loop_start_vertex) {
  std::vector<int> lengths;
  std::vector<char> seen;  // allocated at the first boundary halfedge: closed meshes need none
  for (const HalfedgeHandle first : boundary) {
    if (seen.empty()) seen.assign(mesh.n_halfedges(), 0);
    if (seen[at(first.idx())]) continue;
    const OpenMesh::SmartHalfedgeHandle start = make_smart(first, mesh);
    int length = 0;
    auto halfedge = start;
    do {
      seen[at(halfedge.idx())] = 1;
      ++length;
      halfedge = next_on_boundary(mesh, halfedge);
    } while (halfedge != start && !seen[at(halfedge.idx())]);
    lengths.push_back(length);
    loop_start_vertex.push_back(start.from().idx());
  }
  return lengths;
}

// Components and genus; the report's vertices, edges, faces are counted already. `assembled`:
// a Mesh from assemble_mesh (no deleted or isolated elements), walked by index.
void count_components(const Mesh& mesh, const std::vector<int>& loop_start_vertex,
                      ValidationReport& report, bool assembled) {
  const int vertices = static_cast<int>(mesh.n_vertices());
  UnionFind sets(vertices);
  int roots = 0, isolated = 0;
  if (assembled) {
    for (int edge = 0; edge < static_cast<int>(mesh.n_edges()); ++edge)
      sets.unite(mesh.to_vertex_handle(HalfedgeHandle(2 * edge)).idx(),
                 mesh.to_vertex_handle(HalfedgeHandle(2 * edge + 1)).idx());
    for (int vertex = 0; vertex < vertices; ++vertex) roots += sets.find(vertex) == vertex ? 1 : 0;
  } else {
    for (auto edge : mesh.edges()) sets.unite(edge.v0().idx(), edge.v1().idx());
    for (auto vertex : mesh.vertices()) {
      roots += sets.find(vertex.idx()) == vertex.idx() ? 1 : 0;
      isolated += mesh.is_isolated(vertex) ? 1 : 0;
    }
  }
  // One component (the usual case): its sizes are the Mesh's, no per-element lookups.
  if (roots - isolated == 1) {
    report.components = 1;
    const int chi = report.vertices - isolated - report.edges + report.faces;
    report.genus = (2 - chi - static_cast<int>(loop_start_vertex.size())) / 2;
    return;
  }
  // Components numbered by their root in vertex order; sizes kept per component only.
  std::vector<int> component_of(mesh.n_vertices(), -1);
  std::vector<ComponentSizes> sizes;
  auto component = [&](int vertex) -> ComponentSizes& {
    int& index = component_of[at(sets.find(vertex))];
    if (index < 0) {
      index = static_cast<int>(sizes.size());
      sizes.emplace_back();
    }
    return sizes[at(index)];
  };
  for (auto vertex : mesh.vertices())
    if (!mesh.is_isolated(vertex)) ++component(vertex.idx()).vertices;
  for (auto edge : mesh.edges()) ++component(edge.v0().idx()).edges;
  for (auto face : mesh.faces()) ++component(face.halfedge().from().idx()).faces;
  for (int vertex : loop_start_vertex) ++component(vertex).boundary_loops;
  for (const auto& component_sizes : sizes) {
    ++report.components;
    const int chi = component_sizes.vertices - component_sizes.edges + component_sizes.faces;
    report.genus += (2 - chi - component_sizes.boundary_loops) / 2;
  }
}

// OpenMesh's is_manifold(vertex) without its circulator objects: no outgoing halfedge after
// the vertex's own is a boundary halfedge (the walk is bounded, should a Mesh be corrupt).
bool is_manifold_vertex(const Mesh& mesh, VertexHandle vertex) {
  const HalfedgeHandle first = mesh.halfedge_handle(vertex);
  if (!first.is_valid()) return true;
  HalfedgeHandle outgoing = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(first));
  const std::size_t steps = mesh.n_halfedges();
  for (std::size_t step = 0; outgoing != first && step < steps; ++step) {
    if (mesh.is_boundary(outgoing)) return false;
    outgoing = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(outgoing));
  }
  return true;
}

// validate()'s size and topology fields for a Mesh that assemble_mesh built (no deleted
// elements), without the walks whose answers the analysis has: its defect fields are the
// analysis's (the caller's), and a vertex is non-manifold where more than one boundary
// halfedge leaves it (what OpenMesh's is_manifold finds by circulating around it).
ValidationReport assembled_report(const Mesh& mesh, const std::vector<HalfedgeHandle>& boundary) {
  ValidationReport report;
  report.vertices = static_cast<int>(mesh.n_vertices());
  report.edges = static_cast<int>(mesh.n_edges());
  report.faces = static_cast<int>(mesh.n_faces());
  std::vector<int> loop_start_vertex;
  report.boundary_loop_edges = trace_boundary_loops(mesh, boundary, loop_start_vertex);
  report.boundary_loops = static_cast<int>(report.boundary_loop_edges.size());
  if (report.boundary_loops > 0) {
    std::vector<unsigned char> leaving(mesh.n_vertices(), 0);  // boundary halfedges, saturating
    for (const HalfedgeHandle halfedge : boundary) {
      unsigned char& count = leaving[at(mesh.from_vertex_handle(halfedge).idx())];
      if (count < 2 && ++count == 2) ++report.non_manifold_vertices;
    }
  }
  count_components(mesh, loop_start_vertex, report, true);
  std::sort(report.boundary_loop_edges.begin(), report.boundary_loop_edges.end(), std::greater<>());
  report.euler_characteristic = report.vertices - report.edges + report.faces;
  report.manifold = report.non_manifold_vertices == 0;
  report.closed = report.faces > 0 && report.boundary_loops == 0 && report.manifold;
  return report;
}

}  // namespace

ValidationReport validate(const Mesh& mesh) {
  ValidationReport report;
  for (auto vertex : mesh.vertices()) {
    ++report.vertices;
    if (mesh.is_isolated(vertex))
      ++report.isolated_vertices;
    else if (!is_manifold_vertex(mesh, vertex))
      ++report.non_manifold_vertices;
  }
  for (auto face : mesh.faces()) {
    ++report.faces;
    // The corners in the order of OpenMesh's face-vertex circulator.
    const HalfedgeHandle first = mesh.halfedge_handle(face);
    const HalfedgeHandle second = mesh.next_halfedge_handle(first);
    const Vec3& a = mesh.point(mesh.to_vertex_handle(first));
    const Vec3& b = mesh.point(mesh.to_vertex_handle(second));
    const Vec3& c = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(second)));
    if (has_zero_area(a, b, c)) ++report.degenerate_faces;
  }
  for ([[maybe_unused]] auto edge : mesh.edges()) ++report.edges;
  std::vector<int> loop_start_vertex;
  report.boundary_loop_edges =
      trace_boundary_loops(mesh, boundary_halfedges(mesh), loop_start_vertex);
  report.boundary_loops = static_cast<int>(report.boundary_loop_edges.size());
  count_components(mesh, loop_start_vertex, report, false);
  std::sort(report.boundary_loop_edges.begin(), report.boundary_loop_edges.end(), std::greater<>());
  report.euler_characteristic = report.vertices - report.edges + report.faces;
  report.manifold = report.non_manifold_vertices == 0;
  report.closed = report.faces > 0 && report.boundary_loops == 0 && report.manifold;
  return report;
}

namespace {

BuiltMesh build_mesh(const IndexedTriangles& input, std::vector<Vec3>* movable_points,
                     bool fast_path) {
  TriangleAnalysis analysis{input, {}, {}, {}, {}, {}, {}, {}, 0, false, {}};
  scan_triangles(analysis);
  build_vertex_corners(analysis);
  if (!fast_path || !match_clean_halfedges(analysis)) {
    number_edges(analysis);
    drop_non_manifold_faces(analysis);
    split_non_manifold_vertices(analysis);
    pair_halfedges(analysis);
  }
  // Not needed any more: released before the Mesh's arrays are made, which can reuse them.
  std::vector<int>().swap(analysis.corners);
  std::vector<int>().swap(analysis.edge_of);
  std::vector<HalfedgeHandle> boundary;
  BuiltMesh built{assemble_mesh(analysis, movable_points, boundary), {}, {}};
  built.report = assembled_report(built.mesh, boundary);
  built.report.degenerate_faces = analysis.defects.degenerate_faces;
  built.report.non_manifold_edges = analysis.defects.non_manifold_edges;
  built.report.non_manifold_vertices = analysis.defects.non_manifold_vertices;
  built.report.isolated_vertices = analysis.defects.isolated_vertices;
  built.report.faces_dropped = analysis.defects.faces_dropped;
  built.report.vertex_copies = analysis.defects.vertex_copies;
  // Something was repaired: a defect was found in the input and removed or split.
  const auto& d = analysis.defects;
  built.report.repaired = d.degenerate_faces > 0 || d.non_manifold_edges > 0 ||
                          d.non_manifold_vertices > 0 || d.isolated_vertices > 0 ||
                          d.faces_dropped > 0 || d.vertex_copies > 0;
  built.warnings = validation_warnings(built.report);
  return built;
}

}  // namespace

BuiltMesh build_mesh(const IndexedTriangles& input) {
  return build_mesh(input, nullptr, true);
}

BuiltMesh build_mesh(IndexedTriangles&& input) {
  return build_mesh(input, &input.points, true);
}

BuiltMesh detail::build_mesh_general(const IndexedTriangles& input) {
  return build_mesh(input, nullptr, false);
}

namespace {

std::string count_of(int count, const char* singular, const char* plural) {
  return fmt::format("{} {}", count, count == 1 ? singular : plural);
}

std::string describe_holes(const std::vector<int>& lengths) {
  constexpr std::size_t listed = 5;
  std::string text = count_of(static_cast<int>(lengths.size()), "hole", "holes");
  text += lengths.size() == 1 ? " (boundary loop of " : " (boundary loops of ";
  for (std::size_t i = 0; i < lengths.size() && i < listed; ++i) {
    if (i > 0) text += (i + 1 == lengths.size()) ? " and " : ", ";
    text += std::to_string(lengths[i]);
  }
  if (lengths.size() > listed) text += fmt::format(" and {} more", lengths.size() - listed);
  return text + " edges)";
}

}  // namespace

std::vector<std::string> validation_warnings(const ValidationReport& report) {
  std::vector<std::string> lines;
  const bool repaired = report.repaired;
  if (report.non_manifold_edges > 0)
    lines.push_back(count_of(report.non_manifold_edges, "non-manifold edge", "non-manifold edges") +
                    (repaired ? fmt::format(" (faces dropped: {})", report.faces_dropped) : ""));
  if (report.non_manifold_vertices > 0)
    lines.push_back(
        count_of(report.non_manifold_vertices, "non-manifold vertex", "non-manifold vertices") +
        (repaired ? fmt::format(" (split by fan: {} added)",
                                count_of(report.vertex_copies, "vertex", "vertices"))
                  : ""));
  if (report.degenerate_faces > 0)
    lines.push_back(count_of(report.degenerate_faces, "degenerate face", "degenerate faces") +
                    (repaired ? " removed" : " (zero area)"));
  if (report.isolated_vertices > 0)
    lines.push_back(count_of(report.isolated_vertices, "isolated vertex", "isolated vertices") +
                    (repaired ? " removed" : ""));
  if (report.faces == 0) lines.emplace_back("no faces");
  if (report.boundary_loops > 0) lines.push_back(describe_holes(report.boundary_loop_edges));
  if (report.components > 1)
    lines.push_back(count_of(report.components, "component", "components"));
  return lines;
}

}  // namespace fishbone::geom
