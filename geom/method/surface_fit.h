#pragma once
// Sampling a smooth reconstruction (resample(..., surface = "smooth"); docs/method-grid-stitch.md,
// "Sampling a smooth reconstruction"). The paper's samples lie on the input's faces, so a
// resampled curved region keeps the input's chord error (O(h^2) off the surface, h the input's
// edge length). Here each grid sample is moved onto a local smooth fit of the surface instead:
//  - Support, one-sided: from the sample's face (the face holding its rib segment), faces are
//    gathered across edges whose normal jump is below `crease_degrees`, whose normals lie within
//    `spread_degrees` of the sample's face and which reach within `radius` of the sample. A sharp
//    feature's edges stop the growth, so the fit never takes points from the other side of a
//    crease. The fitted points are the gathered faces' vertices within the radius whose faces
//    all lie within the spread (so the far corner of a triangle straddling an aliased crease is
//    left out too: its other faces are on the far side).
//  - Creases on the rib: where the rib turns by more than `crease_degrees` within half the radius,
//    the crease point is located where the fitted tangent lines of two anchors 1.5 radii from the
//    turn (one per side) meet; the knots within the radius of it are dropped, and each side's
//    curve runs from its last knot outside the radius to the crease point along its side's line.
//    An aliased crease (triangles straddling it) is then fitted from one side too. Where it
//    cannot be located, its stretch stays on the faces (crease).
//  - Fit: a cubic height field z = f(x, y) over the plane through the sample orthogonal to the
//    gathered faces' area-weighted normal (x along the rib, y along the feature), weighted
//    least squares with weight (1 - (d / radius)^2)^2 by distance d, made robust to outliers by
//    iteratively reweighted least squares (Tukey's biweight on the residuals, scale 1.4826 x
//    their median absolute value, never below `noise_floor` x radius). On a smooth surface the
//    fit is about h^4 off it where the faces are h^2.
//  - Placement: the sample moves within its rib's plane along the fitted normal's component in
//    that plane (the direction across the rib) to where that line meets the fitted surface
//    (Newton on the cubic), and is then projected onto the plane exactly, so every sample stays
//    on its rib's plane and the grid keeps its alignment. Its u and surface point (on the input's
//    faces) are unchanged: they say where it came from.
//  - Fallback: where the fit is poor the sample stays on the faces, and the reason is counted:
//    fewer than `min_points` points with weight (too_few_points), a system whose condition number
//    exceeds `max_condition` (ill_conditioned), a robust rms residual above `max_residual` x
//    radius or a point keeping weight off the fit by more than `max_peak` x radius (residual), or
//    no meeting point of the line with the fit within `max_move` x radius (no_intersection), a
//    crease turn of the rib whose point cannot be located (crease).
// Deterministic: the support is gathered in a fixed order from the mesh's handles, and every
// sum runs in that order.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/method/plane_cut.h"

namespace fishbone::geom {

struct Grid;
struct Rib;
struct Ribs;

// Where a grid's samples are placed: on the input's faces (the paper's, the default) or on a
// local smooth fit of the surface.
enum class GridSurface { faces, smooth };

// "faces" | "smooth"; throws ArgumentError("surface", ...) naming the accepted values.
GridSurface parse_grid_surface(std::string_view name);
std::string_view grid_surface_name(GridSurface surface);

struct SurfaceFitOptions {
  double support = 3.0;         // support radius, in mean edge lengths of the samples' faces
  double crease_degrees = 30;   // an edge with a larger normal jump bounds the support
  double spread_degrees = 45;   // faces farther from the sample face's normal are left out
  std::size_t min_points = 16;  // points with weight needed (the cubic has 10 coefficients)
  std::size_t iterations = 6;   // reweighting passes after the first solve
  double max_condition = 1e7;   // of the weighted system (coordinates scaled by the radius)
  double max_residual = 0.02;   // robust rms residual, as a fraction of the radius
  double max_peak = 0.05;       // largest residual of a point that keeps weight, likewise
  double max_move = 0.5;        // how far a sample may move, as a fraction of the radius
  double noise_floor = 1e-3;    // least residual scale of the reweighting, fraction of radius
};

enum class FitFallback { none, too_few_points, ill_conditioned, residual, no_intersection, crease };
inline constexpr std::size_t fit_fallback_kinds = 6;
std::string_view fit_fallback_name(FitFallback reason);  // "too few points", ...

struct FitResult {
  Vec3 position{0, 0, 0};  // on the fit (fallback: the face point given)
  Vec3 normal{0, 0, 0};    // the fit's unit normal there (fallback: zero)
  FitFallback fallback = FitFallback::none;
  double residual = 0;     // robust rms residual / radius (0 where not fitted)
  std::size_t points = 0;  // support points with weight
};

// The point of the fit of the surface around face point `p` of `face`, moved within `plane`
// (which must hold p up to rounding) as described above; `radius` > 0 is the support radius.
// Where the support from `face` has too few points (a sliver tilted away from its neighbours),
// it is gathered once more from the neighbour across the face's longest edge (retry = true).
FitResult fit_point(const Mesh& mesh, FaceHandle face, const Vec3& p, const Plane& plane,
                    double radius, const SurfaceFitOptions& options = {}, bool retry = true);

// What placing a grid on the fit did.
struct GridFitRecord {
  SurfaceFitOptions options;                          // the options used
  double radius = 0;                                  // the support radius used
  std::size_t fitted = 0;                             // samples moved onto the fit
  std::vector<std::size_t> fallbacks;                 // per rib: samples left on the faces
  std::vector<FitFallback> reasons;                   // per sample (row-major, as Grid::samples)
  std::array<std::size_t, fit_fallback_kinds> why{};  // per FitFallback (index 0 unused)
  std::size_t fallback_count() const;
  std::vector<std::size_t> fallback_ribs() const;  // ribs with a fallback, increasing
};

// Moves every sample of `grid` (made from `mesh` and `ribs` on the faces) onto the fit: the
// sample's face point on its rib at its u is the start, so a grid whose positions were moved
// already is placed again from its u. A ring grid's column m - 1 repeats column 0 bit for bit.
// Sets grid.surface = smooth and grid.fit. O(samples x support).
void place_on_fit(const Mesh& mesh, const Ribs& ribs, Grid& grid,
                  const SurfaceFitOptions& options = {});

// One piece of the fit's curve along a rib: a cubic Hermite piece from q0 to q1 (derivatives m0,
// m1) standing for the rib from u0 to u1, or (fallback) the rib's own segment.
struct FitPiece {
  double u0 = 0, u1 = 0;
  Vec3 q0{0, 0, 0}, q1{0, 0, 0}, m0{0, 0, 0}, m1{0, 0, 0};  // end points, end derivatives
  FitFallback fallback = FitFallback::none;
  double length = 0;

  Vec3 at(double t) const;
  Vec3 derivative(double t) const;
  double arc(double t) const;        // arc length over [0, t]
  double parameter(double s) const;  // the t at arc length s from q0
};

// The fit's curve along a rib between u = lo and hi: what place_on_fit samples (the same pieces
// for the same rib, plane, range, radius and options), so that a caller can place further points
// on it (reshape's outer parts on a smooth grid).
class RibFitCurve {
 public:
  RibFitCurve(const Mesh& mesh, const Rib& rib, const Plane& plane, double lo, double hi,
              double radius, const SurfaceFitOptions& options);
  // The curve's point standing for rib parameter u (in [lo, hi]), on the plane exactly; the
  // rib's own point on a fallback piece.
  Vec3 position_at(double u) const;
  // Points of the curve from u_from to u_to (either order), both included: every knot between
  // and `per_piece` - 1 more inside every piece (for fitting tangents to the curve).
  std::vector<Vec3> points(double u_from, double u_to, std::size_t per_piece) const;
  // The u values at 1/intervals, ..., intervals/intervals of the curve's arc length from u_from
  // to u_to (either order); the last is u_to exactly.
  std::vector<double> equal_arc(double u_from, double u_to, std::size_t intervals) const;

 private:
  double arc_to(double u) const;  // arc length from lo to u
  std::size_t piece_of(double u) const;
  const Rib* rib_;
  Plane plane_;
  std::vector<FitPiece> pieces_;
};

// "resample: surface = \"smooth\": 12 of 272 samples stay on the faces (8 residual, 4 too few
// points) on ribs 3, 4, 17" (ribs listed up to 12, then "and 5 more"); empty without fallbacks.
std::string fit_fallback_warning(const GridFitRecord& record, std::size_t samples);

}  // namespace fishbone::geom
