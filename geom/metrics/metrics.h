#pragma once
// Mesh metrics (DESIGN.md "Metrics"; Botsch & Kobbelt 2001, Section 3 "normal noise"): signed
// normal jumps, discrete mean curvature, normal noise and roughness of a face set, deviation from
// an exact reference surface, sampled Hausdorff distances between meshes, triangle shape and
// element counts. docs/metrics.md is the contract: exact definitions, units and JSON names (every
// struct field name below is its JSON name).
//
// A face set F is a list of face handles (`std::span<const FaceHandle>`). Order and duplicates do
// not matter: F is read as a set and every sum runs in increasing face (edge, vertex) index order,
// so the same set gives the same bits. Deleted faces and handles outside the mesh throw
// GeometryError. Overloads without a face list measure every face of the mesh. A face is read
// from its lexicographically smallest corner (its normal is (b - a) x (c - a) for those corners
// a, b, c counterclockwise), so no figure depends on which corner the mesh lists first. The
// noise and quality figures of a face set cost O(|F|) (O(|F|) memory for a small part of a big
// mesh); the reference figures also read the whole mesh's bounding box (O(V)).
//
// No NaN reaches a result: a degenerate face (zero normal) is skipped and counted, an empty set
// gives count 0 and zero values.

#include <array>
#include <cstddef>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/reference.h"

namespace fishbone::geom {

// Summary of a list of values. Empty list: count 0 and every value 0.
// std_dev is the population standard deviation (divides by count); median of an even count is
// the mean of the two middle values.
struct Statistics {
  std::size_t count = 0;
  double mean = 0;
  double rms = 0;
  double std_dev = 0;
  double min = 0;
  double median = 0;
  double max = 0;
  friend bool operator==(const Statistics&, const Statistics&) = default;
};
Statistics statistics(std::span<const double> values);

// `counts.size()` equal bins over [lower, upper]; bin i holds lower + i*w <= x < lower + (i+1)*w
// (w = (upper - lower) / bins), the last bin also holds x == upper; values outside the range are
// counted in the first or last bin.
struct Histogram {
  double lower = 0;
  double upper = 0;
  std::vector<std::size_t> counts;
  friend bool operator==(const Histogram&, const Histogram&) = default;
};
// Throws ArgumentError unless bins >= 1 and lower < upper.
Histogram histogram(std::span<const double> values, double lower, double upper, std::size_t bins);

// Signed normal jump of an edge in radians, in [-pi, pi]: the angle between the normals of its two
// faces, positive where the edge is convex, negative where concave (paper, Section 3). 0 for a
// boundary edge or an edge with a degenerate (zero-area) face. Computed as
// atan2((n1 x n2) . e, n1 . n2) with e the unit edge direction along the edge's first halfedge
// and n1 the normal of that halfedge's face, so it is exact to rounding at any angle; asked from
// the other side (e and the normals swapped) it is the same bits.
double normal_jump(const Mesh& mesh, EdgeHandle edge);

// Discrete mean curvature of a face in radians: the sum of the normal jumps of its three edges,
// from its smallest corner on (boundary edges contribute 0). 0 for a degenerate face.
double mean_curvature(const Mesh& mesh, FaceHandle face);

// Per face of the mesh, indexed by `face.idx()`: its discrete mean curvature (0 for deleted and
// degenerate faces). One pass over the mesh; the renderer colours by it.
std::vector<double> mean_curvatures(const Mesh& mesh);

struct NoiseOptions {
  std::size_t histogram_bins = 72;            // 5 degree bins over the default range
  double histogram_range = std::numbers::pi;  // bins cover [-range, range] radians
};

// Normal noise of a face set F (paper, Section 3; DESIGN.md "Metrics").
struct NoiseMetrics {
  std::size_t faces = 0;             // faces in F
  std::size_t degenerate_faces = 0;  // faces of F with a zero normal, left out of every figure
  Statistics normal_jump;  // over the interior edges of F (both faces in F, non-degenerate)
  Histogram normal_jump_histogram;  // of the same jumps
  Statistics mean_curvature;        // H over the non-degenerate faces of F
  double normal_noise = 0;          // standard deviation of H over F (= mean_curvature.std_dev)
  double roughness = 0;             // mean |H_f - H_g| over the interior edges of F
  friend bool operator==(const NoiseMetrics&, const NoiseMetrics&) = default;
};
// Throws GeometryError for a deleted or out-of-range face; ArgumentError for bad options.
NoiseMetrics normal_noise(const Mesh& mesh, std::span<const FaceHandle> faces,
                          const NoiseOptions& options = {});
NoiseMetrics normal_noise(const Mesh& mesh, const NoiseOptions& options = {});

// A face set F with what its noise and quality figures read of the mesh around it: each face's
// corners (counterclockwise, any first corner) and, for its members, the face across each edge.
// Every figure reads a face from its lexicographically smallest corner, so they depend on the
// faces' points, their adjacency and the order of F only: a face set gives the same bits in
// every mesh that holds it, and a neighbourhood extracted from a mesh gives the same bits as the
// mesh (normal_noise(mesh, F) == normal_noise(face_neighbourhood(mesh, F)), field for field).
// This is how a region of an edit is measured before (or without) building the edited mesh
// (geom/stitch/mesh_edit.h, new_faces_neighbourhood).
struct FaceNeighbourhood {
  struct Face {
    std::array<Vec3, 3> corners;
    // Per edge k (corners[k] -> corners[k + 1]): the index in `faces` of the face across it, or
    // -1 (a boundary edge). Read for members only.
    std::array<int, 3> across{-1, -1, -1};
  };
  std::vector<Face> faces;  // F first (the order of the sums: a mesh's face index order), then
                            // the faces next to F that are not in it (their normals are read)
  std::size_t members = 0;  // |F|
};
// F's neighbourhood in the mesh: F ascending by face index, then its neighbours. Throws as
// normal_noise does.
FaceNeighbourhood face_neighbourhood(const Mesh& mesh, std::span<const FaceHandle> faces);
// Throws ArgumentError for an inconsistent neighbourhood (an index out of range).
NoiseMetrics normal_noise(const FaceNeighbourhood& neighbourhood, const NoiseOptions& options = {});

// Deviation of F from the exact surface it samples.
struct ReferenceMetrics {
  Statistics normal_deviation_degrees;  // per non-degenerate face: angle (degrees) between the face
                                        // normal and the reference normal at the closest point of
                                        // its centroid
  Statistics vertex_distance;           // per vertex of F: distance to the reference surface
  double relative_mean_distance = 0;    // vertex_distance.mean / bounding-box diagonal of the mesh
  double relative_max_distance = 0;  // vertex_distance.max / bounding-box diagonal (0 if it is 0)
};
ReferenceMetrics reference_metrics(const Mesh& mesh, const ReferenceSurface& reference,
                                   std::span<const FaceHandle> faces);
ReferenceMetrics reference_metrics(const Mesh& mesh, const ReferenceSurface& reference);

// Triangle shape over F. aspect_ratio is the normalised "longest edge / shortest altitude":
// sqrt(3)/2 * l_max / h_min = sqrt(3) * l_max^2 / (4 * area), 1 for an equilateral triangle,
// growing without bound for needles and caps.
struct QualityMetrics {
  std::size_t degenerate_faces = 0;  // zero-area faces of F, left out of both figures
  Statistics min_angle_degrees;      // per face: its smallest interior angle
  Statistics aspect_ratio;
  friend bool operator==(const QualityMetrics&, const QualityMetrics&) = default;
};
QualityMetrics triangle_quality(const Mesh& mesh, std::span<const FaceHandle> faces);
QualityMetrics triangle_quality(const Mesh& mesh);
QualityMetrics triangle_quality(const FaceNeighbourhood& neighbourhood);  // over its members

// Element counts of the whole mesh (deleted elements not counted).
struct MeshCounts {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;
  std::size_t degenerate_faces = 0;
};
MeshCounts count_elements(const Mesh& mesh);

// Sampled one-sided Hausdorff distance from mesh `from` to mesh `to`. Samples on `from`: every
// vertex, and on every face the centroids of the k*k triangles of its regular k-subdivision
// (k = face_subdivision; k = 2 gives the centroid and the points (2/3, 1/6, 1/6) and rotations).
// Each sample's distance to the nearest point of `to`'s triangles is exact (point-triangle
// distance, found through a bounding-volume hierarchy over `to`'s triangles).
//   max:  the largest sample distance (vertices and face samples);
//   mean: the area-weighted mean over face samples, sum_f area_f * mean_s d(s) / sum_f area_f
//         (a quadrature of the mean distance over the surface); the plain vertex mean if `from`
//         has zero area.
struct HausdorffOptions {
  int face_subdivision = 2;  // k in [1, 16]
};
struct HausdorffResult {
  double max = 0;
  double mean = 0;
  std::size_t samples = 0;  // 0 (and max = mean = 0) when `from` has no vertices
};
// Throws GeometryError if `from` has vertices and `to` has no faces; ArgumentError for a
// face_subdivision outside [1, 16].
HausdorffResult hausdorff_one_sided(const Mesh& from, const Mesh& to,
                                    const HausdorffOptions& options = {});

struct HausdorffDistance {
  HausdorffResult a_to_b;
  HausdorffResult b_to_a;
  double max = 0;  // the symmetric (sampled) Hausdorff distance: max of both maxima
};
HausdorffDistance hausdorff(const Mesh& a, const Mesh& b, const HausdorffOptions& options = {});

// Everything at once, as the CLI prints it.
struct MetricsOptions {
  std::optional<std::vector<FaceHandle>> faces;  // F; the whole mesh when unset
  ReferencePtr reference;                        // reference metrics when set
  const Mesh* input = nullptr;  // Hausdorff against this mesh when set (whole meshes)
  NoiseOptions noise;
  HausdorffOptions sampling;
  // The whole mesh's element counts: a pass over every element, which a caller measuring a
  // small region of a big mesh may skip (MeshMetrics::counts is then all zero).
  bool counts = true;
};
struct MeshMetrics {
  MeshCounts counts;                           // of the whole mesh (unless options.counts is off)
  NoiseMetrics noise;                          // over F
  QualityMetrics quality;                      // over F
  std::optional<ReferenceMetrics> reference;   // over F, when a reference is given
  std::optional<HausdorffDistance> hausdorff;  // a = the measured mesh, b = options.input
};
MeshMetrics measure(const Mesh& mesh, const MetricsOptions& options = {});

}  // namespace fishbone::geom
