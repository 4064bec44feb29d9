#pragma once
// Feature modeling on a resampled grid, rib by rib (paper, section 5: "select two trajectories,
// remove the part of the fishbone that lies between them and replace it by another mesh that
// fits to the boundary conditions imposed by the remaining parts ... a Hermite interpolation
// problem"; DESIGN.md, "Profiles" and "Construction notes: Fillet"). docs/reshape.md has the
// decisions and the measured figures.
//
// reshape(grid, a, b, profile): on every rib i (planar: grid.planes[i]) the rib segment between
// the two inner trajectories a and b is replaced by the profile solved for that rib:
//  - Set-up: P1, P2 = the rib points at a.u[i], b.u[i]; d1 = the direction of the rib arriving at
//    P1 from the outer part (grid column 0 to a), d2 = its direction leaving P2 into the other
//    outer part (b to column m - 1), each fitted by least squares to the rib polyline over the
//    outer part (or its `tangent_length` next to the trajectory; TangentFit below), oriented
//    along the columns, and the rib's curvature there (the same parabola's; read by a profile
//    with curved sides). All in the rib plane's 2D coordinates (geom/profile/profile.h), origin
//    P1. On a grid on a smooth fit (GridSurface::smooth) the rib is the fit's curve along it
//    (RibFitCurve, geom/method/surface_fit.h): P1, P2, the tangents and the outer samples are
//    taken on it, and the end ribs (taper weight 0) keep the grid's own rows.
//  - Columns: j_a, j_b are the same on every rib: the rounded median over the ribs of a's and
//    b's fraction of the grid's arc length, times m - 1 (clamped so that each outer part keeps
//    at least one interval, and moved apart if the profile needs more columns between them).
//    Columns 0..j_a are the outer part resampled at equal arc length on the source rib (column 0
//    unchanged, column j_a exactly P1), columns j_b..m - 1 likewise; columns j_a..j_b carry the
//    profile sampled with allocate_samples over ALL ribs at once, so every element has the same
//    columns on every rib (its boundaries are trajectories; with r = 0 one column lies exactly
//    on the corner X).
//  - The edited samples (strictly between j_a and j_b) are not on the source mesh: their
//    GridSample::where is a vertex point with an invalid handle (at_vertex(VertexHandle()):
//    is_valid() and is_on_source() below are false), and their u is a parameter, not a point of
//    the source rib: u = a + (b - a) * (arc length fraction along the sampled profile). Every
//    other sample is on its rib: position = Rib::position_at(u), where = surface_point_at(mesh,
//    rib, u).
//  - Chaining: the outer parts are read from the source ribs, so a reshaped grid may be reshaped
//    again between trajectories whose outer parts are still on the source (an edit replaces the
//    previous one between the same trajectories, it does not accumulate); an outer part holding
//    edited samples is an error.
//  - Taper (options.taper = T > 0; ignored on a loop grid round a closed backbone, which has no
//    ends: every rib follows its profile fully): the edit fades in over T ribs at both ends (weight
//    w = smoothstep(min(i, n - 1 - i) / T)): each profile sample q becomes o + w (q - o), o the
//    source rib's point at the same u (its arc-length fraction between a and b). Ribs 0 and
//    n - 1 (w = 0) are the source rows instead: the rows resampling gives (equal arc-length
//    steps on the rib between the boundary columns), for a resampled grid its own end ribs, bit
//    for bit. So the stitch can embed the end ribs as the source's rib polylines, and every
//    variant of the profile (another radius) keeps the patch's whole boundary, which lets
//    stitches reuse their cut (geom/stitch/stitch.h, cut_boundary; see docs/reshape.md).
// The boundary columns 0 and m - 1, the planes, stations, t, end-rib polylines, reach, source
// identity and orientation are those of the input grid.
//
// Errors (GeometryError, messages complete on their own):
//  - "fillet radius 0.6 does not fit on rib 17 (t = 0.28): the largest radius that fits on every
//    rib is 0.41" (fillet, sharp: radius; chamfer: width; three_arc: r1 with its r2 and angle).
//    The largest value (largest_fitting_value) is printed so that it succeeds when used
//    (format_fitting).
//  - any other failure of the profile on a rib: "reshape: rib 4 (t = 0.2): <the profile's
//    message>" (tangents that do not meet ahead, parallel tangents off-line, ...). A flat rib
//    (no turning, P2 on the first tangent line) is not an error: it gives a straight segment.
//  - trajectories outside the grid or crossing: "reshape: trajectory a lies outside the grid on
//    rib 3 (u = 0.9; the grid covers u in [-0.5, 0.5] there): a and b must be inner
//    trajectories", "reshape: trajectories a and b cross or coincide on rib 6 ...";
//  - too few columns between a and b for the profile's elements, an outer part with edited
//    samples, ribs/mesh that are not the grid's sources, a ring grid.
// ArgumentError: a trajectory or profile list of the wrong size, profiles with different
// element structures on different ribs, a non-finite u, negative tangent_length.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/method/grid.h"
#include "geom/method/ribs.h"
#include "geom/profile/profile.h"

namespace fishbone::geom {

// How the tangent just outside a trajectory is estimated from the outer part of the rib (both
// fits are continuous least squares over the rib polyline, each segment weighted by its length;
// both are exact on a straight outer part; docs/reshape.md has the measurements):
//  - parabola (default): the tangent at the trajectory of the least-squares parabola in the
//    fitted line's frame: follows a curved outer part (0.1-0.4 degrees rms on a faceted
//    cylinder) at some cost in noise (3x the line's spread on a noisy flat);
//  - line: the direction of the least-squares line: the least noisy, but on a curved outer part
//    it is the chord's direction, off the tangent by about half the part's turning;
//  - automatic: the parabola where its quadratic term is significant (F-test of the parabola
//    against the line at 95%, n = the polyline's points, at least one degree of freedom), else
//    the line. stdlib/repair.fish's profiled repairs (sharpen, blend, ...) use it.
enum class TangentFit { parabola, line, automatic };

struct ReshapeOptions {
  TangentFit tangent_fit = TangentFit::parabola;
  // Arc length of the outer part, ending at the trajectory, over which each tangent is fitted;
  // 0 = the whole outer part (from the grid's boundary column to the trajectory).
  double tangent_length = 0;
  // Ribs at each end over which the edit fades in; 0 = every rib follows its profile fully.
  std::size_t taper = 0;
  // The mesh's identity (geom/method/grid.h, identify), when the caller knows it: identify hashes
  // the whole mesh (O(V + F)), the rest of a reshape costs O(grid).
  std::optional<MeshIdentity> mesh_identity;
};

// One rib's set-up: the rib plane (origin P1, normal = the rib's cutting plane normal) and the
// Hermite problem in its coordinates.
struct RibHermite {
  RibPlane plane;
  HermiteProblem problem;
};

struct ReshapeResult {
  Grid grid;
  std::size_t first_column = 0;  // j_a: column of trajectory a on every rib
  std::size_t last_column = 0;   // j_b: column of trajectory b on every rib
  SampleAllocation allocation;   // intervals per profile element between j_a and j_b
  // Grid column of each element boundary: j_a + element_columns(allocation) (elements + 1).
  std::vector<std::size_t> element_columns;
  std::vector<RibHermite> setups;          // per rib
  std::vector<ProfileSolution> solutions;  // per rib, in its rib plane's coordinates
  std::vector<double> weights;             // per rib: 1 = the profile, 0 = the source (taper)
  // Per sample (index i * m + j): whether it is a point of the source mesh (its `where` valid).
  std::vector<bool> on_source;
};

// The reshaped grid. `mesh` and `ribs` must be those the grid was made from; `a`, `b` one u per
// rib, strictly inside the grid's u range on every rib, a before b in column order;
// `profiles[i]` is rib i's profile (parameters evaluated at grid.t[i] by the caller), all with
// the same element structure. Throws as described above.
ReshapeResult reshape(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                      std::span<const double> a, std::span<const double> b,
                      std::span<const Profile> profiles, const ReshapeOptions& options = {});
// The same profile on every rib.
ReshapeResult reshape(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                      std::span<const double> a, std::span<const double> b, const Profile& profile,
                      const ReshapeOptions& options = {});

// The Hermite set-up of every rib (what reshape solves), with the same checks of its inputs.
std::vector<RibHermite> reshape_setups(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                                       std::span<const double> a, std::span<const double> b,
                                       const ReshapeOptions& options = {});

// The largest value of the profiles' main parameter ("radius" for fillet and sharp, "width" for
// chamfer, "r1" for three_arc with each rib's r2 and angle) that fits every rib: the minimum over
// the ribs of profile_limit, and the rib where it is reached (the first such). std::nullopt for
// a general profile. Throws GeometryError naming the rib where no such profile solves the
// problem at all.
struct ReshapeLimit {
  std::string parameter;
  double largest = 0;
  std::size_t rib = 0;
};
std::optional<ReshapeLimit> largest_fitting_value(std::span<const RibHermite> setups,
                                                  std::span<const Profile> profiles);

// The shortest decimal text of a value v that is <= v (within 1e-13 relative, less than the
// profiles' acceptance slack of 1e-12) and >= v (1 - 1e-4): the largest value as the messages
// print it, so that the printed value fits when it is used (0.4350757 -> "0.43507").
std::string format_fitting(double value);

// Whether a grid sample is a point of the source mesh: false for the samples reshape edited
// (their `where` is a vertex point with an invalid handle).
bool is_on_source(const GridSample& sample);

// The part of a reshaped grid that reshape changed: its columns from the last one before the
// first edited sample (on every rib) to the first one after the last edited sample, i.e. the
// columns of trajectories a and b (ReshapeResult::first_column, last_column, on the source), with
// every row. Outside them a reshaped grid is a resampling of the source ribs at equal arc
// length, whose quads are chords of the source's faces: stitched, they replace the source's
// faces by a second chord of the same surface (on fandisk's faceted sides 0.46 -> 0.79 degrees
// mean against fandisk.off, docs/reshape.md "Stitching only the edited part"). Stitching this
// part instead keeps the source's faces outside a and b. A grid without edited samples, or one
// edited up to a boundary column, is returned as it is; the fit record's per-sample reasons
// (surface = "smooth") are cropped with the samples, its counts stay the whole grid's. Throws
// ArgumentError for a ring grid (its columns wrap round).
Grid edited_part(const Grid& grid);

}  // namespace fishbone::geom
