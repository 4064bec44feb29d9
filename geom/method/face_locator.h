#pragma once
// A bounding-volume hierarchy over the faces of a mesh, for the one query that needs the whole
// mesh: the first seed of a cut (DESIGN.md, "the first seed comes from a spatial index or the
// user's pick, every later seed from the previous rib"). Built once, in O(F log F); a query
// visits the boxes near the query point that the plane straddles, so its cost depends on the
// local density, not on the mesh size.
//
// For a single query a linear scan is cheaper than building the tree (about 50x on 1M faces), so
// the cut scans for its first seed and builds a FaceLocator only if it needs a second global
// query; `nearest_crossing_scan` is that scan (and the reference the tree is tested against).
//
// The locator stores face handles and boxes, not the mesh: queries take the mesh it was built
// from (checked by face count). It is immutable after construction and may be shared (the
// interpreter can keep one per mesh and pass it to every cut).

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/method/plane_cut.h"

namespace fishbone::geom {

// The same query as FaceLocator::nearest_crossing, by visiting every face: O(F), no allocation.
// Same result, same tie-breaking (lower face index).
struct FaceHit {
  FaceHandle face;
  Vec3 nearest{0, 0, 0};  // nearest point of the face's crossing segment
  double distance = 0;    // |nearest - point|
};
std::optional<FaceHit> nearest_crossing_scan(
    const Mesh& mesh, const Plane& plane, const Vec3& point,
    double max_distance = std::numeric_limits<double>::infinity());

class FaceLocator {
 public:
  // Indexes every (non-deleted) face of `mesh`. An empty mesh gives an empty locator.
  explicit FaceLocator(const Mesh& mesh);

  using Hit = FaceHit;

  // Among the faces the plane crosses (sign rule, geom/method/plane_cut.h), the one whose crossing
  // segment comes nearest to `point`, if that distance is <= max_distance. Ties go to the lower
  // face index. Throws ArgumentError if `mesh` has another face count than the mesh the
  // locator was built from.
  std::optional<Hit> nearest_crossing(
      const Mesh& mesh, const Plane& plane, const Vec3& point,
      double max_distance = std::numeric_limits<double>::infinity()) const;

  std::size_t face_count() const { return face_count_; }

 private:
  struct Node {
    Vec3 min{0, 0, 0};
    Vec3 max{0, 0, 0};
    int first = 0;  // leaf: first index into faces_; inner: index of the left child
    int count = 0;  // leaf: number of faces (> 0); inner: minus the index of the right child
  };
  // Fills nodes_[at] with the subtree of faces_[first, first + count).
  void build(const Mesh& mesh, const std::vector<Vec3>& centroids, int at, int first, int count);

  std::vector<Node> nodes_;
  std::vector<FaceHandle> faces_;
  std::size_t face_count_ = 0;
};

}  // namespace fishbone::geom
