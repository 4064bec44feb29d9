#pragma once
// Test shapes with known answers (DESIGN.md, "Test geometry"): each generator samples an exact
// reference surface with a face budget, a sampling pattern and a seed. The same arguments give
// the same mesh, bit for bit, on any machine (own distributions on std::mt19937_64,
// geom/random.h).
//
// Sampling patterns (the acceptance figures of the method are calibrated on these definitions):
//  - aligned:   a regular grid aligned to the feature (rows along it, columns around it);
//  - random:    every interior vertex jittered along the surface by up to 0.4 of the local
//               spacing in both directions, quad diagonals chosen at random (paper, Figure 1);
//  - decimated: stretched along the feature, each row shifted by a random phase (Figure 4 right).
// Vertices always lie on the reference surface (<= 1e-12 relative to the shape's size).
//
// Throws std::invalid_argument for parameters outside their documented ranges.

#include <cstdint>
#include <string>
#include <string_view>

#include "geom/mesh.h"
#include "geom/reference.h"

namespace fishbone::geom {

enum class Sampling { aligned, random, decimated };

// "aligned" | "random" | "decimated"; throws std::invalid_argument naming the accepted values.
Sampling parse_sampling(std::string_view name);
std::string_view sampling_name(Sampling sampling);

struct ShapeOptions {
  std::size_t faces = 20000;  // face budget: the mesh has about this many faces (>= 100)
  Sampling sampling = Sampling::aligned;
  std::uint64_t seed = 1;
};

struct Shape {
  Mesh mesh;
  ReferencePtr reference;
};

// Open cylinder, axis z, centred at the origin. `segments` > 0 fixes the number of strips
// around the axis (the aligned cylinder's normal jump across strips is then 2*pi/segments);
// 0 derives it from the face budget so that triangles are near isotropic.
struct CylinderParams {
  double radius = 1;
  double length = 4;
  int segments = 0;
};
Shape cylinder(const CylinderParams& params, const ShapeOptions& options);

// Axis-aligned box centred at the origin with side lengths `size`; every edge and corner is a
// rolling-ball blend of radius `blend` (0 < blend < min(size)/2). Closed, genus 0.
struct BlendBoxParams {
  Vec3 size{4, 2, 2};
  double blend = 0.3;
};
Shape blend_box(const BlendBoxParams& params, const ShapeOptions& options);

// Closed cylinder (axis z, centred at the origin) of `radius` and `height` whose two rims are
// rolling-ball blends of radius `blend`: a feature whose centre curve is a circle, so ribs
// overlap on the inside of a tight bend. Closed, genus 0.
struct CurvedBlendParams {
  double radius = 2;
  double height = 1;
  double blend = 0.3;
};
Shape curved_blend(const CurvedBlendParams& params, const ShapeOptions& options);

// Two squares of side `size` meeting along the x axis at dihedral angle `angle_degrees`
// (0 < angle < 180), symmetric about the plane y = 0, the crease on top (a convex ridge along
// the x axis, the squares falling away towards -z). By default the crease is a line of mesh
// edges and its vertices jitter only along it; `aliased` lets the jitter cross the crease, so
// staircase triangles straddle it (as on scanned or remeshed parts). Open (one boundary loop).
struct CreaseParams {
  double angle_degrees = 90;
  double size = 2;
  bool aliased = false;
};
Shape crease(const CreaseParams& params, const ShapeOptions& options);

}  // namespace fishbone::geom
