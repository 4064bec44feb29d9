#pragma once
// The exact surface a generated shape was sampled from. Metrics compare a mesh against it
// (face-normal deviation, vertex distance); tests use it for exact answers.

#include <memory>
#include <string>

#include "geom/mesh/mesh.h"

namespace fishbone::geom {

struct ClosestPoint {
  Vec3 point;           // nearest point of the reference surface
  Vec3 normal;          // unit outward normal of the reference surface there
  double distance = 0;  // |query - point|
};

class ReferenceSurface {
 public:
  virtual ~ReferenceSurface() = default;
  // Nearest point of the exact surface to `query`, with its outward unit normal. Where the
  // nearest point is not unique (the axis of a cylinder), any one of them.
  virtual ClosestPoint closest(const Vec3& query) const = 0;
  // A short human description, e.g. "cylinder radius 1 length 4".
  virtual std::string describe() const = 0;
};

using ReferencePtr = std::shared_ptr<const ReferenceSurface>;

}  // namespace fishbone::geom
