#pragma once
// Ribs by local tracing (paper, section 4: "For each of the sample points v_i we create a rib
// curve by intersecting the given surface with the plane positioned at v_i and orthogonal to the
// backbone's tangent ... the plane intersection can be implemented by a local tracing scheme such
// that the computation costs do not depend on the overall complexity of the mesh"; DESIGN.md,
// "Ribs by local tracing", "Seeding a rib", "Tracing").
//
// A rib is the polyline in which a plane meets the mesh near a station. Conventions:
//  - Sign rule: vertices are classified by signed distance to the plane, 0 counting as positive
//    (geom/method/plane_cut.h). A crossed triangle has exactly two crossed edges.
//  - Every rib point is an edge point (edge, t) computed from the edge alone, so it lies exactly on
//    the mesh and, within rounding, on the plane. Where the plane passes exactly through a vertex,
//    every edge from it to a negative neighbour is crossed at the vertex itself (t = 0 or 1);
//    those coincident crossings are merged into one rib point (the first one's edge point, at
//    t = 0 or 1 of the shared vertex: crossings that coincide by rounding without being the
//    vertex, far from the origin, become the vertex too), so consecutive rib points never
//    coincide. A u within 1e-12 of a segment's end (as a fraction of it) is that rib point.
//    faces[k] is a face holding segment k (the faces that only touch a merged vertex are dropped).
//  - Origin: u = 0 at the point of the traced polyline nearest the station (ties: the first along
//    the trace). u is signed arc length along the rib.
//  - Orientation: u grows along the rib tangent r at the origin with r . hint > 0, where the hint
//    is `plane.normal x N` (N the normal of the face holding the origin) unless the caller passes
//    one. For station cuts plane.normal is the backbone tangent t, so u grows along t x N and
//    negative u lies on the same side of the backbone on every rib.
//  - Reach: tracing goes on in each direction until the first crossing at |u| >= reach (so an open
//    rib covers [-reach, reach] unless it meets a boundary), until a boundary edge (the rib is
//    open there), or until the loop closes. A loop no longer than 2 * reach is a closed rib; a
//    longer loop becomes an open rib ending at the reach on both sides.
//  - Closed ribs: points.back() repeats points.front() (same edge point; u differs by the
//    perimeter); the seam lies at the rib point opposite the origin, so u runs over about
//    [-perimeter/2, perimeter/2]. position_at and friends wrap u modulo the perimeter.
//  - Seeding: the first rib of a cut asks a global search for the crossed face nearest the
//    station, unless CutOptions::seed gives a face to start from. Every later rib starts at the
//    previous rib's origin face, walks greedily to the neighbour face whose centroid is nearer the
//    new station until none is nearer, then searches up to 8 rings of faces around it for crossed
//    faces and takes the crossing nearest the station. If that finds no crossing within the
//    reach, the global search is asked. Where the plane meets the surface in several components,
//    the seed is the crossing nearest the station among those searched, and the rib is that
//    crossing's component.
//  - Global search: the caller's FaceLocator if one is passed; otherwise the cut's first global
//    query scans the faces (O(F), cheaper than building a tree for one query) and a second one
//    builds a FaceLocator (O(F log F)) for the rest of the cut. Both give the same answer.
//  - Cost: one rib costs O(faces it crosses + faces the seed walk visits); nothing per rib is
//    proportional to the mesh. The global search runs once per cut in the normal case.
//
// Ribs hold handles and positions, not the mesh: handles refer to the mesh the ribs were cut from,
// which whoever keeps the ribs must keep too (the interpreter stores the mesh beside them). All
// position helpers work without the mesh. A Rib is a plain value, cheap to share behind a
// std::shared_ptr<const Ribs>.

#include <cstddef>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/surface_point.h"
#include "geom/method/backbone.h"
#include "geom/method/face_locator.h"
#include "geom/method/plane_cut.h"

namespace fishbone::geom {

struct RibPoint {
  SurfacePoint where;  // always an edge point (Kind::edge)
  Vec3 position{0, 0, 0};
  double u = 0;
};

// Why an open rib ends where it does.
enum class RibEnd { reach, boundary };

// How a rib's seed face was found: by the global search (face scan or FaceLocator), by the local
// search from the previous rib's origin face, or by the local search from a caller's face.
enum class SeedSource { index, previous_rib, hint };

// Work done for one rib (deterministic counts, for tests and benchmarks).
struct TraceStats {
  SeedSource seed = SeedSource::previous_rib;
  std::size_t walk_steps = 0;    // greedy walk moves towards the station
  std::size_t ring_faces = 0;    // faces examined by the ring search
  std::size_t traced_faces = 0;  // faces crossed by the tracing (before trimming to the reach)
};

struct Rib {
  Plane plane;
  Vec3 station{0, 0, 0};          // the point the origin is nearest to
  std::vector<RibPoint> points;   // ordered by u (strictly increasing)
  std::vector<FaceHandle> faces;  // faces[k] holds the segment points[k] -> points[k + 1]
  bool closed = false;
  RibEnd start = RibEnd::reach;    // open ribs: why the rib ends at u_min ...
  RibEnd end = RibEnd::reach;      // ... and at u_max
  std::size_t origin_segment = 0;  // the segment holding u = 0
  Vec3 origin{0, 0, 0};            // the rib point at u = 0
  Vec3 origin_normal{0, 0, 0};     // unit normal of faces[origin_segment]
  TraceStats stats;

  double u_min() const { return points.front().u; }
  double u_max() const { return points.back().u; }
  // Arc length of the rib (the perimeter of a closed rib).
  double length() const { return u_max() - u_min(); }
  FaceHandle origin_face() const { return faces[origin_segment]; }

  // Whether u lies on the rib: within [u_min, u_max] (1e-12 relative slack) for an open rib,
  // always for a closed one.
  bool contains(double u) const;
  // u mapped onto the rib: wrapped into [u_min, u_max) for a closed rib, clamped by the slack of
  // `contains` for an open one. Throws ArgumentError for an open rib that does not contain u.
  double normalize(double u) const;
  // The segment holding u: the last k with points[k].u <= u, at most the last segment. Throws
  // like normalize.
  std::size_t segment_at(double u) const;
  // Point at u, linear along the segment (points[k].position exactly at u = points[k].u).
  Vec3 position_at(double u) const;
  // Unit tangent (direction of growing u) of the segment at u.
  Vec3 tangent_at(double u) const;
  // u of the rib point nearest to p (ties: the smaller u).
  double nearest_u(const Vec3& p) const;
};

// The surface point at u: an edge point at a rib point, otherwise a face point in the segment's
// face. `mesh` must be the mesh the rib was cut from. Throws like Rib::normalize.
SurfacePoint surface_point_at(const Mesh& mesh, const Rib& rib, double u);

struct Ribs {
  std::vector<Station> stations;  // stations[i] is the station of ribs[i]
  std::vector<Rib> ribs;
  double reach = 0;
  // Cut along a closed backbone: the ribs go all round, rib n - 1 is followed by rib 0 (every
  // "next rib" below is taken modulo the count). Not to be confused with Rib::closed (a rib that
  // is itself a loop, around a cylinder).
  bool loop = false;
  // The rib after rib i: i + 1, or 0 after the last rib of a loop (n = none after an open
  // cut's last rib).
  std::size_t next(std::size_t i) const {
    return i + 1 < ribs.size() ? i + 1 : (loop ? 0 : ribs.size());
  }
  // Consecutive pairs (i, next(i)): n - 1 along an open cut, n round a loop.
  std::size_t pair_count() const {
    return ribs.empty() ? 0 : (loop ? ribs.size() : ribs.size() - 1);
  }
};

struct CutOptions {
  StationSpec stations;
  double reach = 0;  // > 0: how far each rib extends from its origin (arc length)
  // Optional: a face near the first station to seed the first rib from (a user's pick); the
  // global search then runs only if the local search fails.
  FaceHandle seed = FaceHandle();
  // Corner ends (docs/corners.md): a nonzero normal makes the rib at that end of an open
  // backbone lie in the plane through its station with that normal (the mitre plane between
  // the features meeting at a corner), and the planes of the ribs within `fan` of that end turn
  // towards it: normal = t + f (m / (m . t_end) - t_end), t the backbone tangent, m the given
  // normal, t_end the tangent at that end, f = 1 - d / fan at arc length d from the end (0
  // beyond), so the tangent of a plane's tilt grows linearly towards the end and consecutive
  // planes meet fan / tan(tilt at the end) from the backbone (they do not cross nearer).
  // Zero: the end rib is orthogonal to the backbone like every other.
  Vec3 start_normal{0, 0, 0};
  Vec3 end_normal{0, 0, 0};
  double fan = 0;  // arc length over which the planes turn (> 0; 0: the reach)
};

// Stations along the backbone and one rib per station, cut by the plane through the station
// orthogonal to the backbone tangent (turned towards a corner end's plane near that end,
// CutOptions::start_normal; Rib::plane holds each rib's plane). Along a closed backbone the ribs go
// all round (Ribs::loop; the stations do not repeat the first, geom/method/backbone.h), seeded one
// from the previous as along an open one, and oriented by the same rule, so negative u lies on the
// same side of the backbone all round, across the join between the last rib and the first too.
// Throws GeometryError when the mesh has no faces or a rib cannot be found ("station 17 (t = 0.28,
// at (1.2, 0.9, 0.95)): the cutting plane meets no surface within reach 0.8 of the station; ...");
// ArgumentError for reach <= 0, an invalid seed handle or an invalid StationSpec (see
// place_stations), an end normal on a closed backbone, a non-finite end normal or one more than 80
// degrees from the backbone's tangent there (the plane would hardly cross the backbone), a
// negative fan.
Ribs cut(const Mesh& mesh, const Backbone& backbone, const CutOptions& options);
// The same with a prebuilt index of `mesh` for the global search (never scans the faces).
Ribs cut(const Mesh& mesh, const FaceLocator& locator, const Backbone& backbone,
         const CutOptions& options);

// One rib in an arbitrary plane (re-cuts: untangle's tilted planes, snapping, the stitch's end
// ribs on another target).
struct RibTrace {
  Plane plane;                     // its normal need not be unit
  Vec3 station{0, 0, 0};           // the rib is traced from the crossing nearest the station
  Vec3 u_direction_hint{0, 0, 0};  // orients the rib; zero: plane.normal x N at the origin
  FaceHandle seed;                 // where the local search starts (see Seeding)
  double reach = 0;                // how far the rib extends (arc length), > 0
  // Where the local search finds nothing: the global search in this index (`seed` may then be
  // invalid, FaceHandle(), to start from the index directly); null: no global search.
  const FaceLocator* locator = nullptr;
};

// The rib the request describes. Throws GeometryError when no crossing lies within `reach` of
// the station near the seed (or, with a locator, anywhere); ArgumentError for reach <= 0,
// an invalid seed (no seed without a locator) or plane.
Rib trace_rib(const Mesh& mesh, const RibTrace& request);

}  // namespace fishbone::geom
