#include "geom/mesh/validate.h"

#include <fmt/format.h>
#include <OpenMesh/Core/System/omstream.hh>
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

// OpenMesh reports refused faces on its global console streams; geom never prints, so the
// streams are muted while a Mesh is built and restored to their previous state afterwards.
class OpenMeshConsoleMute {
 public:
  OpenMeshConsoleMute()
      : err_(omerr().is_enabled()), log_(omlog().is_enabled()), out_(omout().is_enabled()) {
    omerr().disable();
    omlog().disable();
    omout().disable();
  }
  ~OpenMeshConsoleMute() {
    if (err_) omerr().enable();
    if (log_) omlog().enable();
    if (out_) omout().enable();
  }
  OpenMeshConsoleMute(const OpenMeshConsoleMute&) = delete;
  OpenMeshConsoleMute& operator=(const OpenMeshConsoleMute&) = delete;

 private:
  bool err_, log_, out_;
};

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
  int vertex_count = 0;                 // input vertices plus copies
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

void check_indices(const IndexedTriangles& input) {
  const auto count = static_cast<long long>(input.points.size());
  for (std::size_t face = 0; face < input.triangles.size(); ++face)
    for (int index : input.triangles[face])
      if (index < 0 || index >= count)
        throw GeometryError(fmt::format("triangle {} uses vertex {}, but there are {} vertices",
                                        face, index, count));
}

void remove_degenerate(TriangleAnalysis& analysis) {
  const auto& input = analysis.input;
  analysis.live.assign(input.triangles.size(), 1);
  for (std::size_t face = 0; face < input.triangles.size(); ++face) {
    const auto& t = input.triangles[face];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
        has_zero_area(input.points[at(t[0])], input.points[at(t[1])], input.points[at(t[2])])) {
      analysis.live[face] = 0;
      ++analysis.defects.degenerate_faces;
    }
  }
}

// Vertex -> corners of live triangles, in triangle order (counting sort).
void build_vertex_corners(TriangleAnalysis& analysis) {
  const auto& triangles = analysis.input.triangles;
  const std::size_t vertices = analysis.input.points.size();
  analysis.corner_offset.assign(vertices + 1, 0);
  for (std::size_t face = 0; face < triangles.size(); ++face)
    if (analysis.live[face])
      for (int v : triangles[face]) ++analysis.corner_offset[at(v) + 1];
  std::partial_sum(analysis.corner_offset.begin(), analysis.corner_offset.end(),
                   analysis.corner_offset.begin());
  analysis.corners.resize(at(analysis.corner_offset.back()));
  std::vector<int> fill(analysis.corner_offset.begin(), analysis.corner_offset.end() - 1);
  for (std::size_t face = 0; face < triangles.size(); ++face)
    if (analysis.live[face])
      for (int k = 0; k < 3; ++k)
        analysis.corners[at(fill[at(triangles[face][at(k)])]++)] = static_cast<int>(3 * face) + k;
}

// Gives every halfedge of a live triangle the id of its undirected edge. Each edge is found
// from its smaller vertex, among that vertex's corners, so the work is local.
void number_edges(TriangleAnalysis& analysis) {
  analysis.edge_of.assign(3 * analysis.input.triangles.size(), -1);
  std::vector<std::pair<int, int>> around;  // (other vertex, halfedge)
  const int vertices = static_cast<int>(analysis.input.points.size());
  for (int v = 0; v < vertices; ++v) {
    around.clear();
    for (int i = analysis.corner_offset[at(v)]; i < analysis.corner_offset[at(v) + 1]; ++i) {
      const int corner = analysis.corners[at(i)];
      const int outgoing = corner;
      const int incoming = corner - corner % 3 + (corner % 3 + 2) % 3;
      if (analysis.next_vertex(outgoing) > v)
        around.emplace_back(analysis.next_vertex(outgoing), outgoing);
      if (analysis.vertex(incoming) > v) around.emplace_back(analysis.vertex(incoming), incoming);
    }
    std::sort(around.begin(), around.end());
    for (std::size_t first = 0; first < around.size();) {
      std::size_t last = first;
      int forward = 0;
      while (last < around.size() && around[last].first == around[first].first) {
        if (analysis.vertex(around[last].second) == v) ++forward;
        ++last;
      }
      const int edge = static_cast<int>(analysis.edge_non_manifold.size());
      const std::size_t uses = last - first;
      const bool bad = uses > 2 || (uses == 2 && forward != 1);
      analysis.edge_non_manifold.push_back(bad ? 1 : 0);
      analysis.defects.non_manifold_edges += bad ? 1 : 0;
      for (std::size_t i = first; i < last; ++i) analysis.edge_of[at(around[i].second)] = edge;
      first = last;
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
  std::vector<std::pair<int, int>> edges;  // (edge, local corner)
  std::vector<int> vertex_of_root;
  UnionFind fans(0);
  for (int v = 0; v < vertices; ++v) {
    fan_corners.clear();
    edges.clear();
    for (int i = analysis.corner_offset[at(v)]; i < analysis.corner_offset[at(v) + 1]; ++i) {
      const int corner = analysis.corners[at(i)];
      if (!analysis.live[at(corner / 3)]) continue;
      const int local = static_cast<int>(fan_corners.size());
      fan_corners.push_back(corner);
      edges.emplace_back(analysis.edge_of[at(corner)], local);
      edges.emplace_back(analysis.edge_of[at(corner - corner % 3 + (corner % 3 + 2) % 3)], local);
    }
    if (fan_corners.size() < 2) continue;
    std::sort(edges.begin(), edges.end());
    fans.reset(static_cast<int>(fan_corners.size()));
    for (std::size_t i = 1; i < edges.size(); ++i)
      if (edges[i].first == edges[i - 1].first) fans.unite(edges[i].second, edges[i - 1].second);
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

Mesh assemble_mesh(TriangleAnalysis& analysis) {
  const auto& input = analysis.input;
  const int vertices = static_cast<int>(input.points.size());
  std::vector<int> source(at(analysis.vertex_count), -1);  // new vertex -> input vertex
  std::vector<char> used(at(analysis.vertex_count), 0);
  std::size_t faces = 0;
  for (std::size_t face = 0; face < analysis.live.size(); ++face) {
    if (!analysis.live[face]) continue;
    ++faces;
    for (std::size_t k = 0; k < 3; ++k) {
      const int v = analysis.target(3 * face + k);
      used[at(v)] = 1;
      source[at(v)] = input.triangles[face][k];
    }
  }
  Mesh mesh;
  mesh.reserve(at(analysis.vertex_count), 3 * faces / 2 + 3, faces);
  std::vector<VertexHandle> handle(at(analysis.vertex_count));
  for (int v = 0; v < analysis.vertex_count; ++v) {
    if (!used[at(v)]) {
      if (v < vertices) ++analysis.defects.isolated_vertices;
      continue;
    }
    handle[at(v)] = mesh.add_vertex(input.points[at(source[at(v)])]);
  }
  const OpenMeshConsoleMute mute;
  for (std::size_t face = 0; face < analysis.live.size(); ++face) {
    if (!analysis.live[face]) continue;
    const auto added = mesh.add_face(handle[at(analysis.target(3 * face))],
                                     handle[at(analysis.target(3 * face + 1))],
                                     handle[at(analysis.target(3 * face + 2))]);
    // Cannot happen after the repairs above; counted rather than trusted.
    if (!added.is_valid()) ++analysis.defects.faces_dropped;
  }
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

std::vector<int> trace_boundary_loops(const Mesh& mesh, std::vector<int>& loop_start_vertex) {
  std::vector<int> lengths;
  std::vector<char> seen;  // allocated at the first boundary halfedge: closed meshes need none
  for (auto start : mesh.halfedges()) {
    if (!start.is_boundary()) continue;
    if (seen.empty()) seen.assign(mesh.n_halfedges(), 0);
    if (seen[at(start.idx())]) continue;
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

void count_components(const Mesh& mesh, const std::vector<int>& loop_start_vertex,
                      ValidationReport& report) {
  UnionFind sets(static_cast<int>(mesh.n_vertices()));
  for (auto edge : mesh.edges()) sets.unite(edge.v0().idx(), edge.v1().idx());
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

}  // namespace

ValidationReport validate(const Mesh& mesh) {
  ValidationReport report;
  for (auto vertex : mesh.vertices()) {
    ++report.vertices;
    if (mesh.is_isolated(vertex))
      ++report.isolated_vertices;
    else if (!mesh.is_manifold(vertex))
      ++report.non_manifold_vertices;
  }
  for (auto face : mesh.faces()) {
    ++report.faces;
    auto corner = mesh.cfv_begin(face);
    const Vec3& a = mesh.point(*corner);
    const Vec3& b = mesh.point(*++corner);
    const Vec3& c = mesh.point(*++corner);
    if (has_zero_area(a, b, c)) ++report.degenerate_faces;
  }
  for ([[maybe_unused]] auto edge : mesh.edges()) ++report.edges;
  std::vector<int> loop_start_vertex;
  report.boundary_loop_edges = trace_boundary_loops(mesh, loop_start_vertex);
  report.boundary_loops = static_cast<int>(report.boundary_loop_edges.size());
  count_components(mesh, loop_start_vertex, report);
  std::sort(report.boundary_loop_edges.begin(), report.boundary_loop_edges.end(), std::greater<>());
  report.euler_characteristic = report.vertices - report.edges + report.faces;
  report.manifold = report.non_manifold_vertices == 0;
  report.closed = report.faces > 0 && report.boundary_loops == 0 && report.manifold;
  return report;
}

BuiltMesh build_mesh(const IndexedTriangles& input) {
  check_indices(input);
  TriangleAnalysis analysis{input, {}, {}, {}, {}, {}, {}, 0, {}};
  remove_degenerate(analysis);
  build_vertex_corners(analysis);
  number_edges(analysis);
  drop_non_manifold_faces(analysis);
  split_non_manifold_vertices(analysis);
  BuiltMesh built{assemble_mesh(analysis), {}, {}};
  built.report = validate(built.mesh);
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
