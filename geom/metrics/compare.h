#pragma once
// Comparison against a reference mesh, the ground truth of a remeshed or repaired part (DESIGN.md,
// Metrics: "against a reference mesh"): the area-weighted mean angle between each face normal and
// the reference's normal at the closest reference point (the mean angular error of the
// mesh-denoising literature, independent of the connectivity), and the two-sided distance, over
// the whole mesh and within a band around the reference's sharp edges. docs/metrics.md is the
// contract (definitions, JSON names = the field names below).

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "geom/mesh/mesh.h"

namespace fishbone::geom {

struct CompareOptions {
  // A reference edge is sharp where the angle between its faces' normals is at least this.
  double sharp_angle_degrees = 60;
  // The band: faces whose centroid lies within this distance of a sharp reference edge
  // (model units, > 0; 0: default_band_width x the reference's bounding-box diagonal).
  double band_width = 0;
  // faces_within counts the faces whose angle is at most this (degrees).
  double angle_threshold_degrees = 1;
  // Optional polyline (2 or more points, or empty): only the sharp edges along it count for the
  // band: both ends within near_distance of it and neither beyond its end points (past the plane
  // through an end point orthogonal to the end segment). Measures one repaired edge. A closed
  // polyline (its last point equal to the first: a rim) has no ends.
  std::vector<Vec3> near;
  double near_distance = 0;  // > 0; 0: half the band width
  // The reference's normal at a closest point: its triangle's normal (faces, the default), or
  // the normals of the triangle's corners interpolated there (smooth: each corner's normal the
  // angle-weighted mean of the faces around it up to an edge that turns by more than
  // smooth_angle_degrees, so each side of a crease keeps its own). A tessellated curved face
  // stands for the smooth surface it was cut from; against its facets even a mesh on the exact
  // surface is off by up to half a facet's turn (docs/metrics.md, "Reference normals").
  enum class ReferenceNormals { faces, smooth };
  ReferenceNormals reference_normals = ReferenceNormals::faces;
  double smooth_angle_degrees = 20;  // in [0, 180)
  // Distance samples per face: the centroids of its regular k-subdivision, k in [1, 16]
  // (HausdorffOptions::face_subdivision), and every vertex.
  int face_subdivision = 2;
};
inline constexpr double default_band_width = 0.01;

// The angle between face normals and the reference's normal at the closest reference point to
// each face's centroid, over the non-degenerate faces of a region (degrees).
struct AngleError {
  std::size_t faces = 0;       // faces measured
  double area = 0;             // their total area
  double mean = 0;             // area-weighted mean
  double rms = 0;              // area-weighted root mean square
  double max = 0;              // largest
  double within_fraction = 0;  // faces with an angle <= angle_threshold_degrees / faces
};

// One side of the distance: samples of one mesh, each one's distance to the other mesh.
struct SideDistance {
  std::size_t samples = 0;
  double mean = 0;  // area-weighted over the face samples (the vertex mean without area)
  double rms = 0;   // likewise, root mean square
  double max = 0;   // over every sample (vertices and face samples)
};

struct DistanceError {
  SideDistance to_reference;    // samples of the mesh's region -> the reference
  SideDistance from_reference;  // samples of the reference's region -> the mesh
  double mean = 0;              // (to.mean + from.mean) / 2
  double rms = 0;               // sqrt((to.rms^2 + from.rms^2) / 2)
  double max = 0;               // max(to.max, from.max)
  double relative_mean = 0;     // over the reference's bounding-box diagonal
  double relative_rms = 0;
  double relative_max = 0;
};

struct RegionComparison {
  std::size_t faces = 0;            // faces of the mesh in the region
  std::size_t reference_faces = 0;  // faces of the reference in the region
  AngleError angle;
  DistanceError distance;
};

struct Comparison {
  double diagonal = 0;                 // the reference's bounding-box diagonal
  double band_width = 0;               // the band's width used (model units)
  double angle_threshold_degrees = 0;  // the threshold of AngleError::within_fraction
  CompareOptions::ReferenceNormals reference_normals = CompareOptions::ReferenceNormals::faces;
  double smooth_angle_degrees = 0;  // as used (smooth reference normals only)
  std::size_t sharp_edges = 0;      // sharp reference edges the band is around
  RegionComparison whole;           // every face of both meshes
  RegionComparison band;            // the faces within band_width of those sharp edges
};

// Throws GeometryError when the reference has no faces (nothing to compare against) or the mesh
// has none; std::invalid_argument for options out of range (named).
Comparison compare(const Mesh& mesh, const Mesh& reference, const CompareOptions& options = {});

// "faces" or "smooth"; and the inverse (nullopt for another name).
const char* reference_normals_name(CompareOptions::ReferenceNormals normals);
std::optional<CompareOptions::ReferenceNormals> reference_normals_named(std::string_view name);

}  // namespace fishbone::geom
