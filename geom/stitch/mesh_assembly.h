#pragma once
// Building a Mesh from a 2-manifold triangle list in linear time, without OpenMesh's add_face
// (which checks and relinks per face and costs about 0.6 us per face: most of a stitch into a
// million-face mesh). The halfedges are paired through per-vertex lists of outgoing edges, and
// the kernel's arrays are filled directly (resize once, then set every handle).
//
// The triangles must form an oriented 2-manifold, possibly with boundary: every directed edge
// used once, every vertex's faces one fan. Points no triangle uses are left out (the others keep
// their order); faces keep the list's order, so face k of the result is triangle k.

#include "geom/mesh/mesh.h"
#include "geom/mesh/triangle_soup.h"

namespace fishbone::geom {

// Fills `mesh` (which must be empty) with the triangles. An output parameter on purpose:
// OpenMesh meshes have no move constructor, so returning one by value may copy it (0.5 s for a
// million faces) where the compiler does not elide the copy. Throws GeometryError naming a
// point when the list is not an oriented 2-manifold (a directed edge used twice, a vertex
// whose faces form more than one fan) and ArgumentError for an index out of range or a
// non-empty mesh.
void assemble_mesh(const IndexedTriangles& triangles, Mesh& mesh);

}  // namespace fishbone::geom
