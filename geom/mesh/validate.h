#pragma once
// Mesh validation and repair (docs/mesh-io.md, "Defects and how they are repaired").
//
// Two entry points:
//  - `build_mesh` takes an indexed triangle list (what a mesh file holds), finds its defects,
//    repairs them and builds a Mesh that is always a valid OpenMesh 2-manifold, possibly with
//    boundary. OpenMesh cannot represent non-manifold input (its `add_face` refuses a "complex
//    edge" and prints to its error stream), so the analysis runs on the triangle list first.
//  - `validate` inspects a Mesh built in code (generators, stitched results) without changing it.
// `validation_warnings` turns either report into human-readable lines.

#include <array>
#include <string>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/triangle_soup.h"

namespace fishbone::geom {

// What validation found. Plain data; the field names are the keys of a JSON report.
// For a report from `build_mesh`, the size and topology fields (vertices .. closed, manifold)
// describe the Mesh that was built, and the defect fields (degenerate_faces ..
// isolated_vertices, faces_dropped, vertex_copies) count what was found in the input and
// repaired (`repaired` is true exactly when one of them is not zero: something was repaired;
// a clean file gives false). For a report from `validate`, everything describes the Mesh as it
// is (`repaired` is false).
struct ValidationReport {
  int vertices = 0;
  int faces = 0;
  int edges = 0;
  int boundary_loops = 0;
  std::vector<int> boundary_loop_edges;  // edge count of each boundary loop, longest first
  int components = 0;                    // connected through shared vertices; isolated
                                         // vertices are not components
  int euler_characteristic = 0;          // vertices - edges + faces
  int genus = 0;               // sum over components of (2 - chi - boundary loops) / 2; exact for
                               // manifold components, closed or with boundary
  bool closed = false;         // at least one face, no boundary, manifold
  bool manifold = true;        // no non-manifold edge or vertex
  int degenerate_faces = 0;    // a repeated vertex or exactly zero area
  int non_manifold_edges = 0;  // used by > 2 faces, or by 2 faces with the same direction
  int non_manifold_vertices = 0;  // faces around the vertex form more than one fan
  int isolated_vertices = 0;      // used by no face (once degenerate and dropped faces are
                                  // gone); build_mesh removes them
  int faces_dropped = 0;          // faces left out to make every edge manifold
  int vertex_copies = 0;          // vertices added to split non-manifold vertices by fan
  bool repaired = false;
};

// The repaired mesh and what was found on the way. (OpenMesh meshes have no move constructor:
// a Mesh is copied when moved, so this one struct travels up to the caller by copy elision.)
struct BuiltMesh {
  Mesh mesh;                          // a valid 2-manifold, possibly with boundary
  ValidationReport report;            // the mesh built + the defects repaired
  std::vector<std::string> warnings;  // validation_warnings(report); readers put theirs first
};

// Validates `input` and builds a 2-manifold Mesh from it. Repairs, in this order:
//  1. degenerate triangles (a repeated index, or a cross product that is exactly zero) are
//     removed;
//  2. faces are taken in input order and a face is dropped when one of its edges already has
//     two faces or one face with the same direction (non-manifold edge / inconsistent
//     orientation), so the first faces given win;
//  3. a vertex whose remaining faces form k > 1 fans is split: the fan holding its first face
//     keeps it, every other fan gets a copy (appended after the input's vertices);
//  4. vertices used by no remaining face are removed.
// The other vertices keep their input order, faces their input order, so a clean input
// round-trips index for index. OpenMesh's console streams are silenced while the Mesh is built.
// Precondition: every index is in [0, points.size()); throws GeometryError otherwise.
BuiltMesh build_mesh(const IndexedTriangles& input);
// The same, and where the Mesh keeps every input vertex in its place, input.points becomes its
// point array without a copy (input is left valid but unspecified).
BuiltMesh build_mesh(IndexedTriangles&& input);

namespace detail {
// build_mesh without its fast path for clean input (every edge and vertex manifold already):
// the general analysis for every input. It builds the same Mesh, report and warnings; the
// tests compare the two.
BuiltMesh build_mesh_general(const IndexedTriangles& input);
}  // namespace detail

// Sizes, topology and defects of a Mesh (deleted elements are not counted). A Mesh can hold
// non-manifold vertices (two fans sharing a vertex), zero-area faces and isolated vertices,
// never a non-manifold edge.
ValidationReport validate(const Mesh& mesh);

// One line per defect, e.g. "3 non-manifold edges (faces dropped: 2)",
// "1 hole (boundary loop of 12 edges)", "2 degenerate faces removed", "5 isolated vertices
// removed", "2 components". Empty for a closed, manifold, single-component mesh.
std::vector<std::string> validation_warnings(const ValidationReport& report);

}  // namespace fishbone::geom
