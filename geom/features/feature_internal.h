#pragma once
// Internals shared by the feature detection sources (geom/features/*.cpp); not part of the API.

#include <array>
#include <vector>

#include "geom/features/features.h"
#include "geom/mesh/mesh.h"

namespace fishbone::geom::feature_detail {

inline double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return Vec3(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

inline bool inside(const std::optional<FeatureRegion>& region, const Vec3& p) {
  if (!region) return true;
  for (int axis = 0; axis < 3; ++axis)
    if (p[axis] < region->min[axis] || p[axis] > region->max[axis]) return false;
  return true;
}

// Per face: unit normal, area, centroid (indexed by face index).
struct FaceTable {
  std::vector<Vec3> normal;
  std::vector<double> area;
  std::vector<Vec3> centroid;
};
FaceTable face_table(const Mesh& mesh);

// The faces whose centroid lies within a radius of a vertex, found by a walk over face
// neighbours from the vertex's fan (so a band never jumps to a surface across a thin wall).
class FaceGatherer {
 public:
  FaceGatherer(const Mesh& mesh, const FaceTable& table);
  // Valid until the next call.
  const std::vector<int>& around(VertexHandle vertex, double radius);

 private:
  const Mesh& mesh_;
  const FaceTable& table_;
  std::vector<int> stamp_;
  int current_ = 0;
  std::vector<int> faces_;
};

// One point of a feature line found around a vertex.
struct Sample {
  FeatureKind kind = FeatureKind::crease;
  Vec3 point{0, 0, 0};      // on the feature line
  Vec3 direction{0, 0, 0};  // unit, along it (sign arbitrary)
  double angle = 0;         // degrees
  bool convex = true;
  double radius = 0;  // blend
  double residual = 0;
  std::array<Vec3, 2> side{};  // unit directions from the line into each side (perpendicular to it)
  std::array<Vec3, 2> normal{};  // each side's normal
  double distance = 0;           // from the vertex it was found at to the line
  int vertex = -1;
};

// An ordered polyline traced through the samples, with the samples it swallowed.
struct Trace {
  std::vector<Vec3> points;  // about one mean edge length apart
  bool closed = false;
  std::vector<int> members;  // sample indices, sorted
};

// Traces every sample into polylines, best-placed samples first (step: the mean edge length).
std::vector<Trace> trace_samples(const std::vector<Sample>& samples, double step);

// One end of a trace (or of the feature made from it): the trace's index and which end.
struct EndRef {
  int trace = -1;
  bool at_start = true;
};

// Two ends that meet by construction: the pieces of a trace cut where its angle changes.
struct Link {
  EndRef a;
  EndRef b;
};

// The trace's length (closed: including the closing segment).
double polyline_length(const std::vector<Vec3>& points, bool closed);

// The feature record of a trace (points, angle, residual, score; no ends, room or width yet).
Feature make_feature(const Trace& trace, const std::vector<Sample>& samples, double edge);

// Cuts open traces where their angle changes markedly (the median angle of the samples over a
// window on either side differs by more than `min_change` degrees), so that every piece has one
// angle; no piece is shorter than `min_piece`. Returns the links between the pieces' ends.
std::vector<Link> split_at_angle_changes(std::vector<Trace>& traces,
                                         const std::vector<Sample>& samples, double radius,
                                         double min_piece, double min_change);

// The features of the traces (index for index). Ends of different features that meet (within a
// few band radii, their lines crossing near them, or linked) are extended to their common
// corner, and record it; an open feature on whose middle other features end (a T) is cut there,
// its trace too (no piece shorter than `min_piece`), and its pieces meet them at that corner.
std::vector<Feature> join_corners(std::vector<Trace>& traces, std::vector<Link> links,
                                  const std::vector<Sample>& samples, double edge, double radius,
                                  double min_piece);

// The traces of `short_traces` (shorter than the smallest length) that join two ends of the
// features `join_corners` makes of `traces` and `links`: a crease between two corners (or a
// corner and a free end) of longer features, such as a box's short edge between two faces'
// corners. Each kept trace is at least a band radius long and its line runs, at each of its
// ends, into a different end of those features (within `join_corners`' reach of it, half a
// band radius off its line).
std::vector<Trace> bridging_traces(const std::vector<Trace>& traces, const std::vector<Link>& links,
                                   const std::vector<Trace>& short_traces,
                                   const std::vector<Sample>& samples, double edge, double radius,
                                   double min_piece);

// Room beside each feature: the distance to the nearest other feature on each side.
void measure_room(std::vector<Feature>& features, const std::vector<Trace>& traces,
                  const std::vector<Sample>& samples, double radius);

// Blend samples: cylindrical bands of curvature above 1 / max_radius, bounded by flatter surface,
// away from the crease samples.
std::vector<Sample> blend_samples(const Mesh& mesh, const FaceTable& table,
                                  const std::vector<Sample>& creases, double radius,
                                  double max_radius, const FeatureOptions& options);

}  // namespace fishbone::geom::feature_detail
