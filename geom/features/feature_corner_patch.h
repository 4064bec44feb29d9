#pragma once
// The corner rebuilt by re-triangulation (sharpen_corners' step 4 where moving the vertices
// would fold a face; docs/corners.md, "Re-triangulating the corner"); internal to
// geom/features.

#include <cstddef>
#include <string>
#include <vector>

#include "geom/mesh/mesh.h"

namespace fishbone::geom::feature_detail {

// The piecewise planar model of a corner (sharpen_corners' step 3): k sectors in order about the
// axis, sector s between crease line s and crease line s + 1 (mod k).
struct CornerModel {
  Vec3 corner{0, 0, 0};      // the corner point
  Vec3 axis{0, 0, 0};        // the corner's normal (unit)
  double radius = 0;         // of the ball rebuilt
  std::vector<Vec3> normal;  // sector s's plane: normal[s] . x = offset[s] (unit normal)
  std::vector<double> offset;
  std::vector<Vec3> line;  // crease line s: base[s] + t line[s], t > 0 (unit), on the planes
  std::vector<Vec3> base;  // of sectors s - 1 and s
};

struct CornerPatch {
  std::string why;        // empty when the patch was made
  std::size_t added = 0;  // vertices placed on the model (the corner point, on the crease lines,
                          // inside the sectors)
};

// Replaces the faces around `ball` (the vertices within the radius, reached over edges: they go)
// by a triangulation of each sector's polygon (the boundary loop's arc between two crease lines,
// those lines' points and the corner point) in its plane. `mesh` is left as it was when `why`
// is set.
CornerPatch patch_corner(Mesh& mesh, const CornerModel& model,
                         const std::vector<VertexHandle>& ball);

}  // namespace fishbone::geom::feature_detail
