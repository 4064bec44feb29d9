#pragma once
// Feature detection on triangle meshes, aliased ones included (issue #11; the paper, section 6:
// "If we would have a reliable technique for feature detection, we could combine it with our
// resampling technique to implement a fully automatic resampling scheme").
//
// A per-edge dihedral threshold fails on aliased meshes: a 90-degree edge cut by a staircase is
// two 45-degree edges, and noise makes false hits. Detection works at the scale of a band a few
// edges wide instead (docs/features.md):
//  - crease: around every vertex next to a sharp-looking edge, the faces within the band are split
//    into two sides by their normals (2-means), each side's plane is fitted from the faces whose
//    normals agree with it (robust to the staircase faces between), and the crease is the two
//    planes' intersection line, met where the vertex is;
//  - blend: vertices whose normals turn in one direction only (a cylindrical band, curvature above
//    1 / max_radius) that is bounded by flatter surface on both sides; per cross-section a circle
//    fit gives the radius and the middle of the blend;
//  - the samples are traced into ordered polylines (a march along the samples' directions),
//    cut where their angle changes markedly and where other features end on their middle (a T),
//    so that each record has one angle; ends that meet are joined at their corner (the pieces of
//    a cut meet there), and each feature records the room beside it (how far the nearest other
//    feature is on each side).
// The result is deterministic (no hash order, fixed tie-breaks) and independent of the mesh's
// face order only up to the order of features of equal rank.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "geom/mesh/mesh.h"

namespace fishbone::geom {

enum class FeatureKind { crease, blend };

// An axis-aligned box restricting detection to the vertices inside it.
struct FeatureRegion {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
};

struct FeatureOptions {
  double min_angle = 30;   // degrees: creases and blends that turn less are not reported
  double max_angle = 180;  // degrees
  double min_length = 0;   // 0: 8 x the mean edge length
  double scale = 0;        // band radius of the side fits; 0: 2.5 x the mean edge length
  double max_radius = 0;   // largest blend radius looked for; 0: 12 mean edges or a tenth
                           // of the bounding-box diagonal, whichever is larger
  bool blends = true;      // look for blends too
  std::optional<FeatureRegion> region;  // only vertices inside (all of the mesh when empty)
};

// Where a feature's polyline ends: free, or at a corner where it meets other features.
struct FeatureEnd {
  bool corner = false;
  Vec3 point{0, 0, 0};
  std::vector<int> meets;  // indices of the other features meeting at the corner (sorted)
  // The corner's mitre plane for this feature (mitre_corners): its unit normal, along the
  // backbone's tangent there (into the feature at its start, out of it at its end); zero where
  // the end is not mitred (a free end, a T, more than three features, a plane too steep).
  Vec3 mitre{0, 0, 0};
};

struct Feature {
  FeatureKind kind = FeatureKind::crease;
  std::vector<Vec3> points;  // ordered along the feature, about 3 mean edge lengths apart
  bool closed = false;       // a loop: points.front() follows points.back()
  double length = 0;         // of the polyline (closed: including the closing segment)
  double angle = 0;          // degrees: the normal turn across the feature (median)
  bool convex = true;
  double radius = 0;    // blend: the fitted radius (median); crease: 0
  double residual = 0;  // RMS of the side fits (crease) or circle fits (blend), length
  FeatureEnd start;
  FeatureEnd end;
  // Distance from the feature to the nearest other feature on its left and right (left: the side
  // of the first fitted plane; infinity where none is found within the mesh).
  double room_left = std::numeric_limits<double>::infinity();
  double room_right = std::numeric_limits<double>::infinity();
  double score = 0;    // rank: length x sin(angle / 2) / (1 + residual / edge)
  double spacing = 0;  // the mesh's mean edge length
  // A grid half-width that suits the feature: the blend's arc plus two spacings (a crease:
  // three spacings), at most 40% of the room on its tighter side, at least 1.5 spacings, but
  // never more than half that room.
  double width = 0;
  // `points`, but at each mitred end (FeatureEnd::mitre) the stretch nearer to the corner than
  // 1.5 `width` replaced by a straight run to it (mitre_corners).
  std::vector<Vec3> to_corners;
};

// The features of `mesh`, ranked by score (best first). Throws GeometryError for an empty mesh
// and ArgumentError, naming the option, for options out of range (angles outside [0, 180],
// min > max, negative lengths, an empty region).
std::vector<Feature> find_features(const Mesh& mesh, const FeatureOptions& options = {});

// Mitred corner ends (docs/corners.md): at a corner where this feature and one or two others end,
// each feature's line near it is fitted to its points from 1.5 to 5.5 grid half-widths (`width`)
// away (past the join to the corner and the stretch where the corner disturbs the detection; at
// most the middle third of the feature), and the mitre plane halves the angles between the
// lines: normal d_A - d_B for two features, (d_A + d_B) x (d_A + d_C) for three, d the unit
// directions away from the corner. Sets each
// corner end's `mitre` (zero where the plane would be more than 70 degrees from the feature)
// and each feature's `to_corners`. find_features calls it.
void mitre_corners(std::vector<Feature>& features);

// A corner of crease features, for sharpen_corners: the corner point as detected, the unit
// directions of the creases leaving it (one per crease ending there, two for a crease running
// on through it: a T) and the radius of the ball around it that is rebuilt.
struct CornerSpec {
  Vec3 point{0, 0, 0};
  std::vector<Vec3> rays;
  double radius = 0;
};

// The corners of `features` (their corner ends, grouped by point, in the order of the features
// and their ends): every crease feature ending there or running through it (a T) gives its
// rays; the radius is `scale` x the largest half-width (`width`) of those features (a repair
// that stops short of the corner stops its own half-width away: the ball reaches there), at
// most 0.4 x the distance to the nearest other corner. A corner where a blend ends is left out.
std::vector<CornerSpec> feature_corners(const std::vector<Feature>& features, double scale = 1);

// What sharpen_corners did at one corner.
struct CornerRebuild {
  Vec3 point{0, 0, 0};  // the planes' intersection (rebuilt) or the detected point
  bool rebuilt = false;
  std::size_t moved = 0;  // vertices put onto the planes (counted on the planar model, before a
                          // curved sector's points are lifted onto its quadric)
  std::size_t kept = 0;   // vertices within the radius left where they were (a move would fold)
  bool patched = false;   // rebuilt by re-triangulating the faces within the radius (`moved`:
                          // the vertices placed on the model)
  double off_planes = 0;  // (rebuilt) area-weighted mean angle, degrees, between the faces within
                          // 1.5 x the radius and the nearest of the sectors' planes (before the
                          // lift)
  std::string why;        // why the corner was left as it was (empty when rebuilt)
  double radius = 0;      // the radius it was rebuilt at (smaller than its spec's where a curved
                          // sector turned too much, a fold or a detail stopped it there), else
                          // the spec's
};

struct SharpenedCorners {
  Mesh mesh;
  std::vector<CornerRebuild> corners;  // one per spec, in order
};

// Rebuilds each corner from its sharpened sides (docs/corners.md, "Rebuilding the corner
// point"): the creases' rays split the surface around the corner into sectors (a sector whose
// two halves fit planes more than 12 degrees apart gets a crease of its own there); each
// sector's plane is fitted to the faces between radius and 2 x radius from the corner (those
// nearer to no other corner, away from the rays; a curved sector's plane is the tangent plane at
// the corner of a quadric fitted to them, where it turns by at most 8 degrees within the radius,
// and the points the rebuild puts on it are lifted onto the quadric afterwards;
// where it turns more, a move folds a face, or a vertex within the radius lies off the model by
// more than the fit's tolerance away from every crease line (a detail the rebuild would erase,
// docs/corners.md, "A detail near a corner"), the corner is tried again at a smaller radius,
// docs/corners.md, "A smaller radius");
// the corner point is the planes' intersection,
// the crease lines the intersections of neighbouring sectors' planes, and every vertex within
// the radius of the corner point moves onto that piecewise planar model (to its nearest point,
// or, where that leaves more vertices unmoved, along the corner's axis), the vertex nearest the
// corner point onto it, the edges across a crease line split there; or the faces around those
// vertices are re-triangulated, each sector's polygon (the boundary loop's arc, the crease lines'
// points, the corner point) in its plane, the way kept whose faces near the corner lie nearer
// the planes (`off_planes`). A corner whose sectors are not planar, whose planes do not meet in
// one point near the detected one, or whose rebuilds would fold or flatten a face, is left as it
// was (`why`). The mesh stays closed and manifold with its genus (a few vertices added by the
// splits; a re-triangulated corner renumbers the vertices and faces, those kept in their order).
SharpenedCorners sharpen_corners(const Mesh& mesh, const std::vector<CornerSpec>& corners);

// "crease" or "blend".
std::string feature_kind_name(FeatureKind kind);

// Mean length of the mesh's edges (0 for a mesh without edges).
double mean_edge_length(const Mesh& mesh);

}  // namespace fishbone::geom
