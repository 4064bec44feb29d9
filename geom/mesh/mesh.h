#pragma once
// The mesh type shared by every geometry algorithm: an OpenMesh triangle mesh with
// double-precision points (DESIGN.md, Vocabulary: "mesh").

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace fishbone::geom {

using Vec3 = OpenMesh::Vec3d;

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  // Status flags are needed to delete faces when a patch is stitched in.
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
  FaceAttributes(OpenMesh::Attributes::Status);
};

using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;
using VertexHandle = Mesh::VertexHandle;
using FaceHandle = Mesh::FaceHandle;
using EdgeHandle = Mesh::EdgeHandle;
using HalfedgeHandle = Mesh::HalfedgeHandle;

// Axis-aligned bounding box of the mesh's vertices; `diagonal()` is the size used for relative
// tolerances ("<= 1e-12 x size").
struct Bounds {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  double diagonal() const { return (max - min).norm(); }
  Vec3 center() const { return 0.5 * (min + max); }
};

// Bounding box of the vertices (all zero for an empty mesh).
Bounds bounds(const Mesh& mesh);

// Unit normal of a triangle face from its corner positions (zero vector for a degenerate face).
Vec3 face_normal(const Mesh& mesh, FaceHandle face);

// Centroid of a triangle face.
Vec3 face_centroid(const Mesh& mesh, FaceHandle face);

}  // namespace fishbone::geom
