#pragma once
// Untangling overlapping ribs (paper, section 4 and Figure 6: "When the feature is strongly
// curved we may run into the problem of overlapping rib curves ... we generate two additional
// trajectories [w_i] and [w'_i] with constant distance along the ribs. In the presence of
// overlapping ribs, these trajectories will have kinks and loops. By applying a simple low-pass
// filter operator to the outer trajectories we can straighten out these degeneracies. After the
// filtering, the three points v_i, w_i, and w'_i which are associated with the ith rib, define a
// tilted plane"; DESIGN.md, "Untangle", "Construction notes: Overlap").
// docs/method-trajectories.md has the decisions and the measured figures.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/method/ribs.h"
#include "geom/method/trajectory.h"

namespace fishbone::geom {

// Ribs `first` and `first + 1` overlap (round a loop, Ribs::loop, `first` = n - 1 is the pair
// of the last rib and rib 0): a point of rib first + 1 inside its u range lies behind
// plane `first`, or a point of rib `first` inside its u range lies in front of plane first + 1
// ("behind" and "in front" along the direction from station first to station first + 1).
struct RibOverlap {
  std::size_t first = 0;
  double depth = 0;  // > 0: the largest distance of an offending point beyond the other plane
};

// The overlapping consecutive pairs, in rib order, with the u range [u_low[i], u_high[i]] on
// rib i (either order; unwrapped on a closed rib, at most one perimeter long). The check is exact
// for the polylines: a segment's distance to a plane is linear, so its rib points and the range
// ends decide. A point counts as beyond when it is more than 1e-12 x reach beyond the plane.
// Throws ArgumentError when the spans' sizes differ from the rib count or a u is not
// finite; ArgumentError (Rib::normalize) when a range end is not on an open rib.
std::vector<RibOverlap> overlaps(const Ribs& ribs, std::span<const double> u_low,
                                 std::span<const double> u_high);
// The same u range [u_min, u_max] on every rib (the grid's range around the backbone).
std::vector<RibOverlap> overlaps(const Ribs& ribs, double u_min, double u_max);

struct UntangleOptions {
  // Distance (rib arc length, > 0) of the two side trajectories from the centre.
  double width = 0;
  // The centre trajectory. Absent: the backbone's u = 0.
  std::optional<Trajectory> centre;
  // Strength of the low-pass filter along the feature: the standard deviation (backbone arc
  // length) of the filter's kernel. 0 = default_untangle_filter x width. The filter is
  // k = ceil(2 (filter / h)^2) passes of [1/4, 1/2, 1/4] over the side points with both end
  // points kept (h = backbone length / (ribs - 1), the mean station spacing): a discrete heat
  // flow whose kernel has variance k / 2 stations^2. Round a loop of ribs every point is
  // filtered, cyclically (no ends to keep).
  double filter = 0;
};
inline constexpr double default_untangle_filter = 1.0;

struct UntangleResult {
  // Every rib re-cut in the plane through its station and its two filtered side points (the
  // end ribs keep their planes: their side points are kept, and lie in the old plane). Stations
  // are the input's (positions and backbone tangents unchanged); each rib's plane is in
  // Rib::plane, oriented like the old one; u = 0 is the new rib's point nearest its station.
  Ribs ribs;
  // Overlaps of the input within [centre - width, centre + width].
  std::vector<RibOverlap> before;
  // Overlaps left after re-cutting, within the range between the (projected) filtered side
  // points on each new rib. Empty when untangling succeeded; otherwise a stronger filter or a
  // smaller width may help (the caller decides whether that is an error).
  std::vector<RibOverlap> remaining;
  std::size_t filter_passes = 0;
};

// Re-cuts every rib with a tilted plane (DESIGN.md "Untangle"): the side trajectories
// centre -+ width, their 3D points low-pass filtered along the feature, the plane through the
// station and the two filtered points (where those three are nearly collinear: the plane
// through the two filtered points nearest the old plane), oriented like the old plane, traced
// from the old rib's origin face with u growing along plane normal x surface normal (as cut()
// orients, so negative u stays on the same side). Throws
// GeometryError when a side trajectory runs off a rib ("untangle(width = 0.9): rib 3 does not
// reach u = 0.9 ...") or a tilted plane meets no surface ("untangle: rib 3: ..."); std::invalid_
// argument for width <= 0, a negative filter, a centre with another rib count, fewer than 2 ribs.
UntangleResult untangle(const Mesh& mesh, const Ribs& ribs, const UntangleOptions& options);

}  // namespace fishbone::geom
