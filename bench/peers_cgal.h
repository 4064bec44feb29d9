#pragma once
// The CGAL side of bench/peers (issue 15, part 2; docs/benchmarks.md): CGAL's isotropic
// remeshing constrained by its sharp-edge detection, and its Polygon_mesh_slicer. The only
// translation unit that includes CGAL (compiled with CGAL's flags, alone): the interface is plain
// arrays, so nothing of fishbone is compiled with CGAL and nothing of CGAL leaks out.

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace fishbone::peers {

using Point = std::array<double, 3>;

struct Soup {
  std::vector<Point> points;
  std::vector<std::array<int, 3>> triangles;  // counterclockwise
};

struct RemeshOptions {
  double target_edge_length = 0;    // > 0
  double sharp_angle_degrees = 60;  // detect_sharp_edges: edges at least this sharp
  int iterations = 3;
  std::vector<int> region;  // the triangles to remesh (indices into Soup::triangles)
};

struct RemeshResult {
  Soup mesh;                          // the whole mesh, the region remeshed
  std::size_t constrained_edges = 0;  // sharp edges detected in the region (constrained)
};

// CGAL::Polygon_mesh_processing::isotropic_remeshing of the region's faces at the target edge
// length, the edges detect_sharp_edges finds (over the whole mesh) marked as constrained (split
// and collapsed only along themselves, never flipped; protect_constraints off), the rest of the
// mesh kept. Throws std::runtime_error if the soup is not a valid polygon mesh for CGAL.
RemeshResult remesh(const Soup& soup, const RemeshOptions& options);

// CGAL::Polygon_mesh_slicer over a Surface_mesh copy of the soup, its AABB tree of edges built
// once in the constructor (the costly part, timed by the caller) and shared by every slice.
class Slicer {
 public:
  explicit Slicer(const Soup& soup);
  ~Slicer();
  Slicer(const Slicer&) = delete;
  Slicer& operator=(const Slicer&) = delete;

  // The plane through `point` with `normal` slices the mesh; of the polylines, the one that
  // passes nearest `seed` (its distance in *seed_distance when given; empty when the plane
  // misses the mesh). `polylines`, when given, receives how many the slicer returned.
  std::vector<Point> slice_through(const Point& point, const Point& normal, const Point& seed,
                                   double* seed_distance = nullptr,
                                   std::size_t* polylines = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fishbone::peers
