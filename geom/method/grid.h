#pragma once
// The grid: m samples at equal arc length on every rib, between two trajectories (paper,
// section 4: "On each rib C_i we take a set of uniformly spaced samples p_ij (with respect to
// arc-length parameterization). If we connect the j-th sample from every rib, we obtain a curve
// T_j ... another trajectory"; DESIGN.md, "Grid and patch").
//
// Sample (i, j) lies on rib i at u_ij = a_i + (b_i - a_i) * j / (m - 1): column j is itself a
// trajectory (one u per rib), sample 0 is exactly at a_i and sample m - 1 exactly at b_i. This
// alignment along ribs and trajectories is the whole point of the method; every later stage
// (smoothing, profiles, patch, stitch) keeps it.
//
// Conventions:
//  - Rib i of the grid is ribs.ribs[i]; a trajectory is one u per rib (geom/method/trajectory.h's
//    Trajectory::u), passed here as a span of size ribs.ribs.size().
//  - a > b on every rib is accepted: the columns then run from a to b (u decreasing with j).
//    b - a must have the same sign on every rib (the trajectories must not cross or touch).
//  - Orientation: the grid records whether the quad (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)
//    turns counterclockwise seen from the side the source mesh's normals point to (`flip` is
//    false) or clockwise (`flip` is true); the patch orders its triangles so that they agree with
//    the source's normals (a vote over all quads, weighted by area).
//  - Ring grids (make_ring_grid): on closed ribs, the grid goes once around every rib from
//    `start`: u_ij = start_i + perimeter_i * j / (m - 1). Column m - 1 is column 0 one turn later
//    (the same position, surface point and rib, u larger by the perimeter); the patch welds them,
//    so m samples give m - 1 strips (the cylinder's n-gon sweep of the paper, section 3).
//  - Loop grids: on ribs round a closed backbone (Ribs::loop), make_grid's rows go all round:
//    rib n - 1 is followed by rib 0 (Grid::loop), the patch closes the strip between them, and
//    its boundary is two closed loops, trajectory a and trajectory b (an annulus). There are no
//    end ribs: first_rib and last_rib are kept for the record only. A ring grid on a loop of
//    ribs (a torus) is not supported.
//  - A Grid holds positions, u values, surface points on the source mesh, the rib planes and
//    stations, the end ribs' polylines, the station parameters t and the source mesh's identity
//    (counts and a digest, not the mesh). It is an immutable value once made: every stage returns
//    a new Grid (share it as std::shared_ptr<const Grid>).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/surface_point.h"
#include "geom/method/plane_cut.h"
#include "geom/method/ribs.h"
#include "geom/method/surface_fit.h"

namespace fishbone::geom {

// Which mesh a grid was sampled from, without holding it: element counts and a 64-bit digest of
// every vertex position (bit patterns) and every face's corner indices. Two meshes with the same
// identity are taken to be the same mesh (surface points of one are valid on the other).
struct MeshIdentity {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::uint64_t digest = 0;
  friend bool operator==(const MeshIdentity&, const MeshIdentity&) = default;
};
// O(V + F). Deleted elements are skipped.
MeshIdentity identify(const Mesh& mesh);

struct GridSample {
  double u = 0;            // rib coordinate on rib i
  Vec3 position{0, 0, 0};  // rib i's point at u (Rib::position_at)
  SurfacePoint where;      // the same point on the source mesh (surface_point_at)
};

struct Grid {
  std::size_t rib_count = 0;        // n >= 2
  std::size_t sample_count = 0;     // m >= 2 (ring grids: m >= 4, i.e. at least 3 strips)
  bool ring = false;                // whole closed ribs: column m - 1 is column 0 one turn later
  bool loop = false;                // round a closed backbone: rib n - 1 is followed by rib 0
  bool flip = false;                // see Orientation above
  std::vector<GridSample> samples;  // row-major: sample (i, j) at i * m + j
  std::vector<Plane> planes;        // planes[i]: rib i's cutting plane
  std::vector<Vec3> stations;       // stations[i]: the point rib i's origin is nearest to
  std::vector<double> t;            // t[i]: rib i's station parameter in [0, 1]
  Rib first_rib;                    // rib 0 and rib n - 1, whole (their polylines bound the
  Rib last_rib;                     // patch; handles refer to the source mesh)
  double reach = 0;                 // the ribs' reach (for re-tracing an end rib elsewhere)
  MeshIdentity source;
  // Where the positions lie (geom/method/surface_fit.h): on the faces (position = the rib's
  // point at u), or on a local smooth fit (in the rib's plane; `where` and u are the face point
  // it came from), with what placing them did (fallbacks per rib).
  GridSurface surface = GridSurface::faces;
  GridFitRecord fit;

  std::size_t index(std::size_t i, std::size_t j) const { return i * sample_count + j; }
  const GridSample& at(std::size_t i, std::size_t j) const { return samples[index(i, j)]; }
  // Column j as a trajectory: its u on every rib.
  std::vector<double> column(std::size_t j) const;
};

struct GridOptions {
  std::size_t samples = 2;                   // m >= 2 for make_grid, >= 4 for make_ring_grid
  GridSurface surface = GridSurface::faces;  // smooth: place_on_fit(..., fit) after sampling
  SurfaceFitOptions fit{};
};

// The u of sample j of m (m >= 2) on a rib between a and b, as make_grid places it: exactly a
// and b at the ends, (1 - s) a + s b with s = j / (m - 1) between (equal arc-length steps).
double column_u(double a, double b, std::size_t j, std::size_t m);

// The grid between trajectories a and b (one u per rib each) on the ribs cut from `mesh`.
// Throws GeometryError:
//  - "trajectory a runs off rib 14 at u = 0.93: the rib covers u in [-0.8, 0.8]; ..." (an open
//    rib that does not contain a or b; a span longer than a closed rib's perimeter);
//  - "trajectories a and b coincide on rib 3 ..." / "... cross between ribs 6 and 7 ...";
//  - "ribs 14 and 15 overlap within the grid (u in [-0.5, 0.5] on rib 15): ...; untangle the
//    ribs (untangle(ribs, width = 0.5))": a point of rib i + 1 inside the grid's u range lies
//    behind rib i's plane, or a point of rib i in front of rib i + 1's plane (DESIGN.md,
//    "Overlap"; the check is geom/method/untangle.h's overlaps()).
//  - "rib 59 lies 0.012 from rib 3 (...): the backbone comes back to where it started; ... make
//    the backbone closed": an open cut with an end station within 0.75 of the mean station
//    spacing of a station other than its neighbour (a whole rim picked with an open backbone).
// Throws ArgumentError for fewer than 2 ribs, m < 2, or a trajectory whose size is not
// the rib count, or a non-finite u.
Grid make_grid(const Mesh& mesh, const Ribs& ribs, std::span<const double> a,
               std::span<const double> b, const GridOptions& options);

// The ring grid once around every closed rib, column 0 at `start` (one u per rib). Throws
// GeometryError naming an open rib ("rib 4 is open (it ends at a boundary at u = 1.2): a ring
// grid needs closed ribs; increase reach to more than half the perimeter"), or overlapping ribs
// as above, or ribs round a closed backbone (the grid would be a torus); ArgumentError
// as make_grid (m >= 4 here).
Grid make_ring_grid(const Mesh& mesh, const Ribs& ribs, std::span<const double> start,
                    const GridOptions& options);

// Checks a trajectory's values given to a grid stage (make_grid, reshape): one finite u per rib;
// throws ArgumentError(name, "<stage>: trajectory <name> has 3 values, one per rib is needed
// (10 ribs)") otherwise.
void check_trajectory_values(std::span<const double> u, std::size_t rib_count, const char* name,
                             std::string_view stage);

// Checks that `mesh` and `ribs` are those `grid` was made from (as many ribs, the same cutting
// planes, identify(mesh) == grid.source), for the stages that take a grid with its sources
// (smooth, reshape); throws GeometryError "<stage>: ..." saying which differs and what to pass.
// `mesh_identity`: identify(mesh) when the caller knows it (identify hashes the whole mesh,
// O(V + F), where the rest of the check is O(ribs)).
void check_grid_sources(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                        std::string_view stage,
                        const std::optional<MeshIdentity>& mesh_identity = std::nullopt);

}  // namespace fishbone::geom
