#pragma once
// Test shapes with known answers (DESIGN.md, "Test geometry"): each generator samples an exact
// reference surface with a face budget, a sampling pattern and a seed. The same arguments give
// the same mesh, bit for bit (own distributions on std::mt19937_64, geom/mesh/random.h; the only
// platform dependence left is the last bit of std::sin/cos/tan). docs/shapes.md has the figures.
//
// Sampling patterns (the acceptance figures of the method are calibrated on these definitions).
// Each shape has a parameter domain per patch: (u, v) with u across the feature and v along it;
// "spacing" below is the grid spacing in that domain (arc length on the surface).
//  - aligned:   a regular grid aligned to the feature: grid lines along the feature, rows across
//               it, near-isotropic cells (across spacing = along spacing), one fixed quad diagonal.
//  - random:    the aligned grid with every vertex jittered IN THE PARAMETER DOMAIN (so it stays
//               exactly on the surface) by uniform [-0.4, 0.4] x the local spacing, independently
//               in both directions; vertices on a boundary or on a seam between patches jitter
//               only along it, patch corners stay fixed; every quad's diagonal is a coin flip,
//               except where the jitter made that split fold (a triangle negative in the
//               domain or facing away from the exact normals), then it is the other diagonal
//               (the aliasing of the paper's Figure 1).
//  - decimated: the along-feature spacing is `decimated_stretch` (4) times the across spacing
//               for the same budget; every row across the feature is shifted along itself by a
//               random phase, uniform in [0, 1) of the across spacing (rows with fixed end points
//               shift their interior points by phase - 1/2, i.e. within [-1/2, 1/2) spacing, so
//               they never reach an end point); consecutive rows are joined by a zipper strip
//               (advance on the row whose next point has the smaller row parameter; ties advance
//               the lower row) (paper, Figure 4 right).
// Every vertex lies on the reference surface (<= 1e-12 relative to the shape's size).
//
// Face budget: `faces` in [100, 50'000'000]; the generators pick their grid counts so that the
// face count is within 10% of the budget (in practice within 2% above a few thousand faces;
// the smallest budgets are limited by the coarsest grid a shape allows, documented per shape).
//
// Throws ArgumentError for parameters outside their documented ranges (the message
// names the parameter, its value and the accepted range).

#include <cstdint>
#include <string>
#include <string_view>

#include "geom/mesh/mesh.h"
#include "geom/mesh/reference.h"

namespace fishbone::geom {

enum class Sampling { aligned, random, decimated };

// "aligned" | "random" | "decimated"; throws ArgumentError naming the accepted values.
Sampling parse_sampling(std::string_view name);
std::string_view sampling_name(Sampling sampling);

// Jitter amplitude of `random` sampling, as a fraction of the local spacing.
inline constexpr double random_jitter = 0.4;
// Along-feature spacing of `decimated` sampling, as a multiple of the across-feature spacing.
inline constexpr double decimated_stretch = 4.0;
// Accepted face budgets.
inline constexpr std::size_t min_face_budget = 100;
inline constexpr std::size_t max_face_budget = 50'000'000;

struct ShapeOptions {
  std::size_t faces = 20000;  // face budget, in [min_face_budget, max_face_budget]
  Sampling sampling = Sampling::aligned;
  std::uint64_t seed = 1;  // used by random and decimated; aligned ignores it
};

struct Shape {
  Mesh mesh;
  ReferencePtr reference;
};

// Open cylinder (no caps), axis z, centred at the origin: radius `radius` > 0, z in
// [-length/2, length/2], length > 0. Feature direction: the axis (z). Grid: `segments` (n)
// columns around (angle 2*pi*i/n, every vertex exactly on the circle) and m rings along,
// 2*n*m faces. `segments` = 0 derives n from the budget so that the around spacing 2*pi*r/n
// equals the along spacing length/m (times `decimated_stretch` for decimated); `segments` >= 3
// fixes n (m = budget / (2n), rounded, >= 1; a budget below 2n is rejected). The aligned
// cylinder's strips are planar rectangles, so its normal jump is exactly 2*pi/n across strips
// and 0 within. The two boundary rings jitter (random) or shift (decimated) only around the
// circle. Two boundary loops, Euler characteristic 0. Normals point away from the axis.
// Throws ArgumentError for radius <= 0, length <= 0, segments < 0 or in {1, 2},
// non-finite values, a bad budget.
struct CylinderParams {
  double radius = 1;
  double length = 4;
  int segments = 0;
};
Shape cylinder(const CylinderParams& params, const ShapeOptions& options);

// Axis-aligned box centred at the origin with side lengths `size` (all > 0); every edge and
// corner is a rolling-ball blend of radius `blend` (0 < blend < min(size)/2). The exact surface
// is the boundary of the Minkowski sum of the inner box (half extents size/2 - blend) with a
// ball of radius `blend`: 6 flat faces, 12 quarter-cylinder edge blends, 8 sphere-octant
// corners, tangent-continuous. Closed, genus 0 (V - E + F = 2), normals outward.
// Grid: each quarter arc across an edge blend has 2k segments (k >= 2, i.e. >= 4 segments,
// for budgets >= 1000; k >= 1 below) of arc length about the flat spacing (decimated: a
// quarter of it; the flat faces and the rows along the edges have the stretched spacing).
// Each box face has its own grid and each sphere-octant corner is three gnomonic k x k quad
// patches, so the seams match with no T-junctions. Rows across an edge blend are arcs of the
// rolling ball's circle. Random jitters in the lattice coordinates of each face: vertices on a
// seam between flat, edge and corner patches only along it, patch corners fixed; the middle
// line of an edge blend (where two lattice faces meet) is no seam, its vertices also jitter
// across it, along the arc. Decimated shifts the interior points of every interior row along
// its arc (the end rows next to the corners and the flat seams stay fixed). Smallest face
// count: 108 (k = 1, one flat segment per side).
// Throws ArgumentError for a size component <= 0, blend <= 0, blend >= min(size)/2,
// non-finite values, a bad budget.
struct BlendBoxParams {
  Vec3 size{4, 2, 2};
  double blend = 0.3;
};
Shape blend_box(const BlendBoxParams& params, const ShapeOptions& options);

// Closed cylinder (axis z, centred at the origin) of `radius` and `height` whose two rims are
// rolling-ball blends of radius `blend` (0 < blend < min(radius, height/2)): a feature whose
// centre curve is a circle, so ribs overlap on the inside of a tight bend. The exact surface is
// the boundary of the disk-cylinder {rho <= radius - blend, |z| <= height/2 - blend} offset by
// `blend`: a surface of revolution whose profile is bottom disk, quarter-torus rim, side wall,
// quarter-torus rim, top disk. Closed, genus 0, normals outward.
// Grid: n >= 6 meridians (angle 2*pi*i/n) times the profile rows of rims and wall (each rim arc
// k segments, k >= 4 for budgets >= 1000, >= 2 below); each disk is n_d = round(n / 2 pi)
// concentric rings (ring r has about n*r/n_d points, at least 5; the outermost is the rim's
// seam) joined by zipper strips, with a fan of triangles at the centre, so there is no
// degenerate triangle. Feature direction: around the axis (theta). Random jitters the rims
// and the wall in (theta, profile lattice coordinate), seams only in theta; disk vertices
// jitter in (radius, theta) by up to 0.4 of the ring spacing and of their ring's angular
// spacing, halved (up to 8 times, then not moved) where a move would fold one of their
// triangles. Decimated stretches theta and shifts every meridian's interior profile points
// (the two disk seams stay fixed); the disks keep their rings. Smallest face count: 72.
// At the coarsest budgets (about 100 faces: 8 meridians) random jitter can fold single rim
// triangles (signed volume stays positive); very thin shapes (blend << radius) at small budgets
// have anisotropic rim cells (docs/shapes.md).
// Throws ArgumentError for radius <= 0, height <= 0, blend <= 0,
// blend >= min(radius, height/2), non-finite values, a bad budget.
struct CurvedBlendParams {
  double radius = 2;
  double height = 1;
  double blend = 0.3;
};
Shape curved_blend(const CurvedBlendParams& params, const ShapeOptions& options);

// Two squares of side `size` meeting along the x axis at dihedral angle `angle_degrees`
// (0 < angle < 180), symmetric about the plane y = 0, the crease on top: a convex ridge along
// the x axis with the squares falling away towards -z and out to +-y. Parameter domain
// (x, s): x in [-size/2, size/2] along the crease, s in [-size, size] the signed arc length
// across it (s < 0 the square at y < 0); with a = angle/2 the surface point is
// (x, s sin a, -|s| cos a), so every vertex lies exactly on one of the two planes. Normals
// point up: (0, +-cos a, sin a), z component > 0. Open: one boundary loop, Euler
// characteristic 1. The normal jump across the crease is pi - angle.
// By default the crease is a line of mesh edges: the grid has an even number of rows across
// (s = 0 is a grid line), crease vertices jitter only along x, and decimated rows shift each
// half separately (s = 0 stays a vertex). `aliased` lets the crease fall inside triangles:
// aligned uses an odd number of rows across (s = 0 runs through the middle of a row of quads),
// random jitters the crease vertices in s too, decimated shifts whole rows across s = 0; then
// triangles spanning s < 0 and s > 0 straddle the crease (as on scanned or remeshed parts).
// Throws ArgumentError for angle outside (0, 180), size <= 0, non-finite values, a bad
// budget.
struct CreaseParams {
  double angle_degrees = 90;
  double size = 2;
  bool aliased = false;
};
Shape crease(const CreaseParams& params, const ShapeOptions& options);

}  // namespace fishbone::geom
