#pragma once
// Snapping a backbone onto the feature line (paper, section 4: "We can choose the local
// curvature maximum to trace a sharp feature line. This is a convenient method to snap the
// backbone to a feature line if the initial backbone did not fit ... we might have to recompute
// the ribs by intersecting the surface with a new set of planes being orthogonal to the new
// backbone"; DESIGN.md, "Trajectories": crest; LANGUAGE.md: `snap(backbone, ribs)`).
//
// One round: the crest trajectory of the current ribs (geom/method/trajectory.h), a new backbone
// fitted through its points, ribs cut again along it with the same station spec and reach. Rounds
// repeat until the backbone moves less than the tolerance (the ribs of a closed backbone,
// Ribs::loop, give a closed backbone again: SnapOptions::fit's closed is set from them): the
// movement is the largest distance between the new and the previous backbone at the new backbone's
// stations, each backbone evaluated at the same normalised arc length t.
// docs/method-trajectories.md has the decisions and figures.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/method/backbone.h"
#include "geom/method/ribs.h"
#include "geom/method/trajectory.h"

namespace fishbone::geom {

struct SnapOptions {
  // How the crest is found on each rib (window, min_turning).
  Crest crest;
  // The fit of the new backbone through the crest points. Default: approximate with smoothing 1
  // (make_backbone's dimensionless weight: it smooths noise of the order of the rib spacing), so
  // the staircase of an aliased crease does not make the backbone wiggle (measured: tangent
  // within 2.5 degrees of the crease instead of 15 when interpolating). Crest points on a
  // straight crease stay exactly on it (a smoothing spline of collinear points is on their line);
  // a feature curving with radius R at rib spacing h is pulled inwards by about (h / R)^4 R.
  BackboneOptions fit{BackboneFit::approximate, 1.0};
  // The station spec of the re-cuts. Absent: by count, as many stations as the given ribs have.
  // Ribs do not record their spec: pass the one the ribs were cut with to keep step or adaptive
  // placement.
  std::optional<StationSpec> stations;
  // Stop when the backbone moves less than tolerance x reach (> 0).
  double tolerance = 1e-3;
  // At most this many rounds (>= 1).
  std::size_t max_iterations = 10;
  // Also return the ribs cut along the snapped backbone (one more cut).
  bool cut_snapped = false;
  // Replace outlying crest points before each fit (docs/method-trajectories.md, "Snap"): each
  // crest point against a quadratic through its 8 neighbouring ribs' crest points; one farther
  // than 3.5 robust standard deviations of those residuals (and than 1e-3 x reach) is pulled
  // towards the quadratic's value down to that distance (Huber's clip: a staircase tooth of an
  // aliased edge, a rib whose crest took a neighbouring feature near a corner).
  bool robust = true;
};

struct SnapResult {
  Backbone backbone;           // the snapped backbone
  std::optional<Ribs> ribs;    // cut along it, when SnapOptions::cut_snapped
  std::size_t iterations = 0;  // rounds done (crest + fit), 1 .. max_iterations
  double movement = 0;         // the last round's movement (absolute, mesh units)
  bool converged = false;      // movement <= tolerance x reach; false: max_iterations reached,
                               // the last backbone is returned (the caller may warn)
  // The last round: the ribs whose crest points were replaced as outliers, and the stations
  // (index, distance) where the backbone still moved more than the tolerance.
  std::vector<std::size_t> outliers;
  std::vector<std::pair<std::size_t, double>> disagreeing;
  // Every round's movement, in order (the last is `movement`): how the snap settled.
  std::vector<double> movements;
};

// What a caller warns of when snap did not converge: the rounds, the movement, which stations
// still move and by how much, and the outliers replaced ("snap did not converge in 10 rounds:
// the backbone still moves 0.00283 at stations 19-24 (up to 0.00283 at station 21) ...").
std::string snap_warning(const SnapResult& result);
// What a caller remarks when snap converged: the rounds and each round's movement, and the
// outliers replaced ("snap converged in 3 rounds (the backbone moved 0.0123, 0.00041, 2.1e-06)").
std::string snap_remark(const SnapResult& result);

// Snaps `backbone` (whose ribs on `mesh` are `ribs`) onto the crest line. Every re-cut is seeded
// from the previous cut's first origin face. Throws GeometryError from the crest ("snap (round 2):
// crest: rib 12: no bend within ..."), from a re-cut, or when the crest points of two
// consecutive ribs coincide ("snap (round 1): the crest points of ribs 4 and 5 coincide ...");
// ArgumentError for a tolerance <= 0, max_iterations == 0, ribs whose count differs from
// their stations, or fewer than 2 ribs.
SnapResult snap(const Mesh& mesh, const Backbone& backbone, const Ribs& ribs,
                const SnapOptions& options);

}  // namespace fishbone::geom
