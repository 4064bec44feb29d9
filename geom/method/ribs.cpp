#include "geom/method/ribs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <utility>

#include "geom/mesh/errors.h"
#include "geom/mesh/number_format.h"

namespace fishbone::geom {

namespace {

// Rings of faces searched around the end of the seed walk before asking the index.
constexpr int kSeedRings = 8;

struct Crossing {
  SurfacePoint where;
  Vec3 position{0, 0, 0};
};

Crossing crossing_of(const Mesh& mesh, const Plane& plane, EdgeHandle edge) {
  Crossing crossing;
  crossing.where = edge_crossing(mesh, plane, edge);
  crossing.position = position(mesh, crossing.where);
  return crossing;
}

// ---------------------------------------------------------------------------------------------
// Seeding

struct LocalHit {
  FaceHandle face;
  double distance2 = std::numeric_limits<double>::infinity();
};

// Offers `face` to the running best crossing (nearest to the station; ties to the lower index).
void offer_face(const Mesh& mesh, const Plane& plane, const Vec3& station, FaceHandle face,
                std::optional<LocalHit>& best) {
  const auto crossing = face_crossing(mesh, plane, face);
  if (!crossing) return;
  const Vec3 q = nearest_on_segment(crossing->positions[0], crossing->positions[1], station);
  const double d2 = (q - station).sqrnorm();
  if (!best || d2 < best->distance2 || (d2 == best->distance2 && face.idx() < best->face.idx()))
    best = LocalHit{face, d2};
}

struct Walk {
  FaceHandle face;
  std::size_t steps = 0;
};

// Steepest descent over face centroids towards the station, moving to the face of the vertex
// one-ring (not only edge neighbours: on stretched, decimated-like meshes edge neighbours alone
// stall early). Terminates: the distance decreases strictly.
Walk walk_towards(const Mesh& mesh, FaceHandle start, const Vec3& station) {
  Walk walk{start, 0};
  double best = (face_centroid(mesh, start) - station).sqrnorm();
  for (;;) {
    FaceHandle next;
    for (const VertexHandle v : mesh.fv_range(walk.face))
      for (const FaceHandle g : mesh.vf_range(v)) {
        const double d2 = (face_centroid(mesh, g) - station).sqrnorm();
        if (d2 < best) {
          best = d2;
          next = g;
        }
      }
    if (!next.is_valid()) return walk;
    walk.face = next;
    ++walk.steps;
  }
}

struct RingSearch {
  std::optional<LocalHit> hit;
  std::size_t examined = 0;
};

// Breadth-first rings of faces (vertex adjacency) around `center`; stops one ring after the
// first ring holding a crossed face, or after kSeedRings rings.
RingSearch ring_search(const Mesh& mesh, const Plane& plane, const Vec3& station,
                       FaceHandle center) {
  RingSearch search;
  std::vector<FaceHandle> ring{center}, next_ring;
  std::unordered_set<int> seen{center.idx()};  // membership only: never iterated
  int found_at = -1;
  for (int r = 0; r <= kSeedRings && !ring.empty(); ++r) {
    for (const FaceHandle face : ring) {
      ++search.examined;
      offer_face(mesh, plane, station, face, search.hit);
    }
    if (search.hit && found_at < 0) found_at = r;
    if (found_at >= 0 && r >= found_at + 1) break;
    next_ring.clear();
    for (const FaceHandle face : ring)
      for (const VertexHandle v : mesh.fv_range(face))
        for (const FaceHandle g : mesh.vf_range(v))
          if (seen.insert(g.idx()).second) next_ring.push_back(g);
    ring.swap(next_ring);
  }
  return search;
}

// Global "nearest crossing" queries: the caller's index if given; otherwise the first query scans
// the faces (cheaper than building a tree for one query) and a second one builds the index. A
// purely local trace (trace_rib without a locator) makes no global query at all.
class GlobalSearch {
 public:
  GlobalSearch(const Mesh& mesh, const FaceLocator* given, bool allowed)
      : mesh_(mesh), given_(given), allowed_(allowed) {}

  bool available() const { return given_ != nullptr || allowed_; }

  std::optional<FaceHit> nearest(const Plane& plane, const Vec3& point,
                                 double max_distance = std::numeric_limits<double>::infinity()) {
    if (given_ != nullptr) return given_->nearest_crossing(mesh_, plane, point, max_distance);
    if (!allowed_) return std::nullopt;
    if (queries_++ == 0) return nearest_crossing_scan(mesh_, plane, point, max_distance);
    if (!built_) built_.emplace(mesh_);
    return built_->nearest_crossing(mesh_, plane, point, max_distance);
  }

 private:
  const Mesh& mesh_;
  const FaceLocator* given_;
  bool allowed_;
  std::size_t queries_ = 0;
  std::optional<FaceLocator> built_;
};

struct Seed {
  FaceHandle face;
  TraceStats stats;
};

std::optional<Seed> find_seed(const Mesh& mesh, const Plane& plane, const Vec3& station,
                              double reach, FaceHandle start, SeedSource local_source,
                              GlobalSearch& global) {
  Seed seed;
  if (start.is_valid()) {
    const Walk walk = walk_towards(mesh, start, station);
    const RingSearch search = ring_search(mesh, plane, station, walk.face);
    seed.stats.walk_steps = walk.steps;
    seed.stats.ring_faces = search.examined;
    if (search.hit && search.hit->distance2 <= reach * reach) {
      seed.face = search.hit->face;
      seed.stats.seed = local_source;
      return seed;
    }
  }
  if (const auto hit = global.nearest(plane, station, reach)) {
    seed.face = hit->face;
    seed.stats.seed = SeedSource::index;
    return seed;
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Tracing

// Where along the trace the point nearest the station lies so far (arc position: 0 at the seed
// segment's first point, growing along the plus front), for the stopping rule. Ties go to the
// smaller arc position, as in the final choice of the origin (the first in trace order).
struct Nearest {
  double distance2 = std::numeric_limits<double>::infinity();
  double arc = 0;

  void offer(const Vec3& a, double arc_a, const Vec3& b, double arc_b, const Vec3& station) {
    const Vec3 q = nearest_on_segment(a, b, station);
    const double d2 = (q - station).sqrnorm();
    const double length = (b - a).norm();
    const double arc_q = length > 0 ? arc_a + (arc_b - arc_a) * ((q - a).norm() / length) : arc_a;
    if (d2 < distance2 || (d2 == distance2 && arc_q < arc)) {
      distance2 = d2;
      arc = arc_q;
    }
  }
};

// One direction of the walk from the seed face.
struct Front {
  std::vector<Crossing> points;   // outward from the seed segment
  std::vector<FaceHandle> faces;  // faces[k] holds the segment ending at points[k]
  FaceHandle tip;                 // the last face entered
  HalfedgeHandle exit;            // the tip's crossed halfedge to leave by
  Vec3 last{0, 0, 0};             // crossing point on `exit`
  double arc = 0;                 // arc position of `last`
  double direction = 1;           // +1 plus front, -1 minus front
  bool done = false;
  bool closed = false;
  RibEnd end = RibEnd::reach;
};

// The crossings of one walk, and then (as it becomes a rib) its origin and u.
struct Trace {
  std::vector<Crossing> points;   // in arc order
  std::vector<FaceHandle> faces;  // faces[k] holds points[k] -> points[k + 1]
  bool loop = false;              // points.front() and points.back() are the same crossing
  RibEnd start = RibEnd::reach;
  RibEnd end = RibEnd::reach;
  std::size_t origin_segment = 0;
  Vec3 origin{0, 0, 0};
  std::vector<double> u;  // per point, once measured
};

class Tracer {
 public:
  Tracer(const Mesh& mesh, const Plane& plane, const Vec3& station)
      : mesh_(mesh), plane_(plane), station_(station) {}

  Trace run(FaceHandle seed, double reach) {
    const auto crossing = face_crossing(mesh_, plane_, seed);
    const Crossing a{crossing->points[0], crossing->positions[0]};
    const Crossing b{crossing->points[1], crossing->positions[1]};
    Front minus, plus;
    minus.tip = plus.tip = seed;
    minus.exit = crossing->halfedges[0];
    plus.exit = crossing->halfedges[1];
    minus.last = a.position;
    plus.last = b.position;
    minus.arc = 0;
    plus.arc = (b.position - a.position).norm();
    minus.direction = -1;
    nearest_.offer(a.position, 0, b.position, plus.arc, station_);
    // Each front walks until it is a full reach past the nearest point found so far. The nearest
    // point only moves towards the front that finds it, so a stopped front stays far enough.
    while (!plus.done && plus.arc - nearest_.arc < reach) step(plus, minus);
    if (!plus.closed)
      while (!minus.done && nearest_.arc - minus.arc < reach) step(minus, plus);
    return assemble(a, b, seed, minus, plus);
  }

 private:
  void step(Front& front, const Front& other) {
    if (++steps_ > mesh_.n_faces())
      throw GeometryError(
          "rib tracing: the plane crossings do not form simple curves (the mesh "
          "is not a manifold near the rib)");
    const HalfedgeHandle across = mesh_.opposite_halfedge_handle(front.exit);
    const FaceHandle next = mesh_.face_handle(across);
    if (!next.is_valid()) {
      front.done = true;
      front.end = RibEnd::boundary;
      return;
    }
    // Each face is crossed by one segment, so the two fronts can only meet at a tip: a loop.
    // The front leaves through the other tip's exit edge, so both fronts already end at the same
    // crossing; nothing is added.
    if (next == other.tip) {
      front.done = true;
      front.closed = true;
      return;
    }
    // Entering `next` through across = (a -> b); c is the third corner. a and b lie on different
    // sides, so the exit is b -> c if b and c differ, else c -> a.
    const HalfedgeHandle bc = mesh_.next_halfedge_handle(across);
    const HalfedgeHandle ca = mesh_.next_halfedge_handle(bc);
    const bool b_positive = plane_.positive(mesh_.point(mesh_.to_vertex_handle(across)));
    const bool c_positive = plane_.positive(mesh_.point(mesh_.to_vertex_handle(bc)));
    const HalfedgeHandle exit = b_positive != c_positive ? bc : ca;
    const Crossing crossing = crossing_of(mesh_, plane_, mesh_.edge_handle(exit));
    const double arc = front.arc + front.direction * (crossing.position - front.last).norm();
    nearest_.offer(front.last, front.arc, crossing.position, arc, station_);
    front.points.push_back(crossing);
    front.faces.push_back(next);
    front.tip = next;
    front.exit = exit;
    front.last = crossing.position;
    front.arc = arc;
  }

  // The trace in arc order: minus front reversed, the seed segment, the plus front. For a loop
  // both fronts end at the same crossing, so points.front() == points.back().
  Trace assemble(const Crossing& a, const Crossing& b, FaceHandle seed, const Front& minus,
                 const Front& plus) const {
    Trace trace;
    trace.loop = minus.closed || plus.closed;
    trace.points.reserve(minus.points.size() + plus.points.size() + 2);
    trace.points.insert(trace.points.end(), minus.points.rbegin(), minus.points.rend());
    trace.points.push_back(a);
    trace.points.push_back(b);
    trace.points.insert(trace.points.end(), plus.points.begin(), plus.points.end());
    trace.faces.reserve(trace.points.size() - 1);
    trace.faces.insert(trace.faces.end(), minus.faces.rbegin(), minus.faces.rend());
    trace.faces.push_back(seed);
    trace.faces.insert(trace.faces.end(), plus.faces.begin(), plus.faces.end());
    trace.start = minus.end;
    trace.end = plus.end;
    return trace;
  }

  const Mesh& mesh_;
  const Plane& plane_;
  Vec3 station_;
  Nearest nearest_;
  std::size_t steps_ = 0;
};

// ---------------------------------------------------------------------------------------------
// From a trace to a rib: origin, orientation, seam, reach

// Signed arc length from the origin (on origin_segment), growing with the index.
Trace measured(Trace trace) {
  const std::vector<Crossing>& p = trace.points;
  const std::size_t k = trace.origin_segment;
  std::vector<double> u(p.size(), 0.0);
  u[k] = 0.0 - (trace.origin - p[k].position).norm();
  u[k + 1] = (p[k + 1].position - trace.origin).norm();
  for (std::size_t i = k + 2; i < p.size(); ++i)
    u[i] = u[i - 1] + (p[i].position - p[i - 1].position).norm();
  for (std::size_t i = k; i-- > 0;) u[i] = u[i + 1] - (p[i + 1].position - p[i].position).norm();
  trace.u = std::move(u);
  return trace;
}

// The first segment at or around k (searching outward, cyclically for a loop) with non-zero
// length. Works on any point list with a `position` (trace crossings, rib points).
template <typename Point>
std::optional<std::size_t> solid_segment(const std::vector<Point>& points, std::size_t k,
                                         bool cyclic) {
  const std::size_t m = points.size() - 1;  // segments
  const auto solid = [&](std::size_t i) { return points[i + 1].position != points[i].position; };
  for (std::size_t d = 0; d <= m; ++d) {
    if (cyclic) {
      if (solid((k + d) % m)) return (k + d) % m;
      if (solid((k + m - d) % m)) return (k + m - d) % m;
      continue;
    }
    if (k + d < m && solid(k + d)) return k + d;
    if (d <= k && solid(k - d)) return k - d;
  }
  return std::nullopt;
}

// The crossing x written as the vertex it shares with crossing y's edge (an edge point of x's
// edge at t = 0 or 1, at the vertex's position), or nothing when the edges are the same or
// share no vertex. Two crossings of different edges at the same position are that vertex up to
// rounding: the plane passes through it (exactly, or off by an ulp far from the origin).
std::optional<Crossing> at_shared_vertex(const Mesh& mesh, const Crossing& x, const Crossing& y) {
  if (x.where.edge == y.where.edge) return std::nullopt;
  const HalfedgeHandle hx = mesh.halfedge_handle(x.where.edge, 0);
  const HalfedgeHandle hy = mesh.halfedge_handle(y.where.edge, 0);
  for (const VertexHandle v : {mesh.from_vertex_handle(hx), mesh.to_vertex_handle(hx)}) {
    if (v != mesh.from_vertex_handle(hy) && v != mesh.to_vertex_handle(hy)) continue;
    const double t = v == mesh.from_vertex_handle(hx) ? 0.0 : 1.0;
    return Crossing{SurfacePoint::on_edge(x.where.edge, t), mesh.point(v)};
  }
  return std::nullopt;
}

// Drops each crossing that coincides with the previous one, with the zero-length segment
// before it. Coincident crossings arise where the plane passes through a vertex (every edge from
// that vertex to a negative neighbour is crossed at the vertex itself); the kept crossing is the
// first of the run, written as the vertex (t = 0 or 1) when the run holds crossings of other
// edges. The segment after a run lies in the face that follows it, which holds the vertex, so
// faces[k] still holds segment k. (Keeping the first crossing's own edge point instead fails
// where the crossings coincide by rounding without being the vertex, t = 1e-12 at coordinates
// of 1000: the face after the run does not hold that edge; surface_point_at then threw.)
Trace merged(const Mesh& mesh, Trace trace) {
  std::vector<Crossing> points{trace.points.front()};
  std::vector<FaceHandle> faces;
  points.reserve(trace.points.size());
  faces.reserve(trace.faces.size());
  Vec3 run = trace.points.front().position;  // the position of the current run
  for (std::size_t i = 1; i < trace.points.size(); ++i) {
    if (trace.points[i].position == run) {
      if (const auto vertex = at_shared_vertex(mesh, points.back(), trace.points[i]))
        points.back() = *vertex;
      continue;
    }
    run = trace.points[i].position;
    points.push_back(trace.points[i]);
    faces.push_back(trace.faces[i - 1]);
  }
  // A loop ends where it starts: keep the exact repeat of the first crossing (as the shared
  // vertex if the last run merged it with another edge's crossing).
  if (trace.loop && points.size() > 1) {
    if (const auto vertex = at_shared_vertex(mesh, points.front(), points.back()))
      if (vertex->position == points.back().position) points.front() = *vertex;
    points.back() = points.front();
  }
  trace.points = std::move(points);
  trace.faces = std::move(faces);
  return trace;
}

// The origin: the nearest point to the station on the first nearest segment in trace order.
Trace located(Trace trace, const Vec3& station) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < trace.points.size(); ++k) {
    const Vec3 q =
        nearest_on_segment(trace.points[k].position, trace.points[k + 1].position, station);
    const double d2 = (q - station).sqrnorm();
    if (d2 < best) {
      best = d2;
      trace.origin_segment = k;
      trace.origin = q;
    }
  }
  return trace;
}

// Reversed so that u grows along the hint (default: plane normal x surface normal at the origin).
Trace oriented(Trace trace, const Mesh& mesh, const Plane& plane, const Vec3& hint) {
  const auto segment = solid_segment(trace.points, trace.origin_segment, trace.loop);
  if (!segment) return trace;
  const Vec3 direction = trace.points[*segment + 1].position - trace.points[*segment].position;
  const Vec3 wanted = hint.sqrnorm() > 0
                          ? hint
                          : OpenMesh::cross(plane.normal, face_normal(mesh, trace.faces[*segment]));
  if (OpenMesh::dot(direction, wanted) >= 0) return trace;
  std::reverse(trace.points.begin(), trace.points.end());
  std::reverse(trace.faces.begin(), trace.faces.end());
  trace.origin_segment = trace.faces.size() - 1 - trace.origin_segment;
  std::swap(trace.start, trace.end);
  return trace;
}

// A loop rotated to start and end at the crossing farthest along it from the origin (nearest to
// half the perimeter), then measured.
Trace seamed(Trace trace) {
  trace = measured(std::move(trace));
  const std::size_t m = trace.faces.size();
  const std::size_t k = trace.origin_segment;
  const double perimeter = trace.u.back() - trace.u.front();
  std::size_t seam = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < m; ++j) {
    const double forward = j > k ? trace.u[j] : trace.u[j] + perimeter;
    const double miss = std::abs(forward - 0.5 * perimeter);
    if (miss < best) {
      best = miss;
      seam = j;
    }
  }
  std::vector<Crossing> points;
  std::vector<FaceHandle> faces;
  points.reserve(m + 1);
  faces.reserve(m);
  for (std::size_t i = 0; i < m; ++i) {
    points.push_back(trace.points[(seam + i) % m]);
    faces.push_back(trace.faces[(seam + i) % m]);
  }
  points.push_back(points.front());
  trace.points = std::move(points);
  trace.faces = std::move(faces);
  trace.origin_segment = (k + m - seam) % m;
  return measured(std::move(trace));
}

// Only the points from the last at u <= -reach to the first at u >= reach (a measured trace).
Trace trimmed(Trace trace, double reach) {
  const std::size_t n = trace.u.size();
  std::size_t lo = 0, hi = n - 1;
  for (std::size_t i = 0; i <= trace.origin_segment; ++i)
    if (trace.u[i] <= -reach) lo = i;
  for (std::size_t i = n - 1; i > trace.origin_segment; --i)
    if (trace.u[i] >= reach) hi = i;
  if (lo > 0) trace.start = RibEnd::reach;
  if (hi < n - 1) trace.end = RibEnd::reach;
  const auto first = static_cast<std::ptrdiff_t>(lo);
  const auto last = static_cast<std::ptrdiff_t>(hi) + 1;
  trace.points = std::vector<Crossing>(trace.points.begin() + first, trace.points.begin() + last);
  trace.faces =
      std::vector<FaceHandle>(trace.faces.begin() + first, trace.faces.begin() + last - 1);
  trace.u = std::vector<double>(trace.u.begin() + first, trace.u.begin() + last);
  trace.origin_segment -= lo;
  return trace;
}

// The rib of a trace, or nothing when it has zero length (the plane only touches the surface).
std::optional<Rib> make_rib(const Mesh& mesh, const Plane& plane, const Vec3& station,
                            const Vec3& hint, double reach, Trace trace, TraceStats stats) {
  stats.traced_faces = trace.faces.size();
  trace = merged(mesh, std::move(trace));
  if (trace.points.size() < 2) return std::nullopt;
  trace = oriented(located(std::move(trace), station), mesh, plane, hint);
  trace = trace.loop ? seamed(std::move(trace)) : measured(std::move(trace));
  const double length = trace.u.back() - trace.u.front();
  if (!(length > 0)) return std::nullopt;
  // A loop longer than both reaches together is an open rib, ending at the reach on both sides.
  const bool closed = trace.loop && length <= 2 * reach;
  if (trace.loop && !closed) trace.start = trace.end = RibEnd::reach;
  if (!closed) trace = trimmed(std::move(trace), reach);

  Rib rib;
  rib.plane = plane;
  rib.station = station;
  rib.points.reserve(trace.points.size());
  for (std::size_t i = 0; i < trace.points.size(); ++i)
    rib.points.push_back(RibPoint{trace.points[i].where, trace.points[i].position, trace.u[i]});
  rib.faces = std::move(trace.faces);
  rib.closed = closed;
  rib.start = trace.start;
  rib.end = trace.end;
  rib.origin_segment = trace.origin_segment;
  rib.origin = trace.origin;
  rib.origin_normal = face_normal(mesh, rib.faces[rib.origin_segment]);
  rib.stats = stats;
  return rib;
}

// ---------------------------------------------------------------------------------------------
// One rib, with the wording of its errors supplied by the caller.

struct Wording {
  std::function<std::string()> subject;  // "station 17 (t = 0.28, at (1.2, 0.9, 0.95))"
  const char* advice;                    // what to change
};

// The request's rib; `local_source` says where its seed came from, `global` is the search to
// fall back on (its locator, not request.locator, is used).
Rib trace_one(const Mesh& mesh, const RibTrace& request, SeedSource local_source,
              GlobalSearch& global, const Wording& wording) {
  const Plane& plane = request.plane;
  const Vec3& station = request.station;
  const double reach = request.reach;
  const auto seed = find_seed(mesh, plane, station, reach, request.seed, local_source, global);
  if (!seed) {
    std::string nearest;
    std::string advice = wording.advice;
    if (global.available()) {
      // Only on the way to an error: a scan, whatever the search has built so far.
      const auto hit = nearest_crossing_scan(mesh, plane, station);
      nearest = hit ? fmt::format(
                          " (the plane meets the surface {:.4g} from the station at the "
                          "nearest, at {})",
                          hit->distance, format_point(hit->nearest))
                    : std::string(" (the plane does not meet the mesh at all)");
      // No reach can help there: the station is beyond the end of the surface.
      if (!hit)
        advice =
            "the station is beyond the end of the mesh: keep the backbone on the surface (move "
            "its end picks onto the mesh); a larger reach cannot help";
    }
    throw GeometryError(fmt::format(
        "{}: the cutting plane meets no surface within reach {:.4g} of the station{}; {}",
        wording.subject(), reach, nearest, advice));
  }
  Tracer tracer(mesh, plane, station);
  auto rib = make_rib(mesh, plane, station, request.u_direction_hint, reach,
                      tracer.run(seed->face, reach), seed->stats);
  if (!rib)
    throw GeometryError(fmt::format(
        "{}: the cutting plane only touches the surface at {} (the rib has zero length); move "
        "the station so that the plane cuts through the surface",
        wording.subject(), format_point(station)));
  return std::move(*rib);
}

void check_reach(double reach) {
  if (!(reach > 0) || !std::isfinite(reach))
    throw ArgumentError("reach", fmt::format("reach must be > 0, got {:.4g}", reach));
}

void check_face(const Mesh& mesh, FaceHandle face, const char* what) {
  if (!face.is_valid()) return;
  if (face.idx() >= static_cast<int>(mesh.n_faces()) || mesh.status(face).deleted())
    throw ArgumentError("seed",
                        fmt::format("{}: face {} is not a face of the mesh (it has {} faces)", what,
                                    face.idx(), mesh.n_faces()));
}

// The tilt an end's plane adds to the tangent there (m / (m . t) - t, orthogonal to t); zero
// without a corner end.
Vec3 end_tilt(const Vec3& normal, const Vec3& tangent, const char* which) {
  if (normal == Vec3(0, 0, 0)) return Vec3(0, 0, 0);
  const double length = normal.norm();
  if (!std::isfinite(length))
    throw ArgumentError(which, fmt::format("cut: {} must be finite", which));
  const Vec3 m = normal / length;
  const double along = OpenMesh::dot(m, tangent);
  // cos(80 degrees): a plane tilted further hardly crosses the backbone.
  if (std::abs(along) < 0.1736)
    throw ArgumentError(
        which, fmt::format("cut: {} {} is {:.1f} degrees from the backbone's tangent there {}; "
                           "an end plane must cross the backbone: give a normal within 80 "
                           "degrees of the tangent (or of its opposite)",
                           which, format_point(m),
                           std::acos(std::clamp(along, -1.0, 1.0)) * 180 / std::numbers::pi,
                           format_point(tangent)));
  return m / along - tangent;
}

// The plane normal of a station's rib: the tangent, turned towards the corner ends' planes
// within `fan` of them (CutOptions::start_normal).
Vec3 rib_normal(const Station& station, double length, double fan, const Vec3& start_tilt,
                const Vec3& end_tilt) {
  const double f_start = std::max(0.0, 1.0 - station.s / fan);
  const double f_end = std::max(0.0, 1.0 - (length - station.s) / fan);
  const Vec3 normal = station.tangent + f_start * start_tilt + f_end * end_tilt;
  return normal / normal.norm();
}

Ribs cut_with(const Mesh& mesh, GlobalSearch& global, const Backbone& backbone,
              const CutOptions& options) {
  if (mesh.n_faces() == 0)
    throw GeometryError("cut: the mesh has no faces; ribs need a surface to cut");
  check_reach(options.reach);
  check_face(mesh, options.seed, "cut: seed");
  Ribs ribs;
  ribs.reach = options.reach;
  ribs.loop = backbone.closed();
  ribs.stations = place_stations(backbone, options.stations);
  const bool corner_ends =
      options.start_normal != Vec3(0, 0, 0) || options.end_normal != Vec3(0, 0, 0);
  if (corner_ends && backbone.closed())
    throw ArgumentError("start_normal",
                        "cut: a closed backbone has no ends; start_normal and end_normal need an "
                        "open one");
  if (!(options.fan >= 0) || !std::isfinite(options.fan))
    throw ArgumentError("fan", fmt::format("cut: fan must be >= 0, got {:.4g}", options.fan));
  const double fan = options.fan > 0 ? options.fan : options.reach;
  const Vec3 start_tilt = end_tilt(options.start_normal, backbone.tangent(0), "start_normal");
  const Vec3 end_tilt_ =
      end_tilt(options.end_normal, backbone.tangent(backbone.length()), "end_normal");
  ribs.ribs.reserve(ribs.stations.size());
  for (std::size_t i = 0; i < ribs.stations.size(); ++i) {
    const Station& station = ribs.stations[i];
    RibTrace request;
    request.plane =
        make_plane(station.position,
                   corner_ends ? rib_normal(station, backbone.length(), fan, start_tilt, end_tilt_)
                               : station.tangent);
    request.station = station.position;
    request.seed = i == 0 ? options.seed : ribs.ribs.back().origin_face();
    request.reach = options.reach;
    const SeedSource source = i == 0 ? SeedSource::hint : SeedSource::previous_rib;
    const Wording wording{[&] {
                            return fmt::format("station {} (t = {:.4g}, at {})", i, station.t,
                                               format_point(station.position));
                          },
                          backbone.closed()
                              ? "the backbone may be too far from the surface: move it closer or "
                                "increase reach; a closed backbone must follow the loop all "
                                "round (its last pick is joined to its first)"
                              : "the backbone may be too far from the surface: move it closer or "
                                "increase reach"};
    ribs.ribs.push_back(trace_one(mesh, request, source, global, wording));
  }
  return ribs;
}

}  // namespace

Rib trace_rib(const Mesh& mesh, const RibTrace& request) {
  if (mesh.n_faces() == 0)
    throw GeometryError("rib: the mesh has no faces; ribs need a surface to cut");
  check_reach(request.reach);
  check_face(mesh, request.seed, "rib: seed");
  if (request.locator == nullptr && !request.seed.is_valid())
    throw ArgumentError("seed", "rib: needs a seed face (or a face locator)");
  RibTrace unit = request;
  unit.plane = make_plane(request.plane.point, request.plane.normal);
  const Wording wording{[&] { return fmt::format("rib at {}", format_point(request.station)); },
                        "the station may be too far from the surface: move it closer or "
                        "increase reach"};
  GlobalSearch global(mesh, request.locator, false);
  return trace_one(mesh, unit, SeedSource::hint, global, wording);
}

Ribs cut(const Mesh& mesh, const Backbone& backbone, const CutOptions& options) {
  GlobalSearch global(mesh, nullptr, true);
  return cut_with(mesh, global, backbone, options);
}

Ribs cut(const Mesh& mesh, const FaceLocator& locator, const Backbone& backbone,
         const CutOptions& options) {
  GlobalSearch global(mesh, &locator, false);
  return cut_with(mesh, global, backbone, options);
}

// ---------------------------------------------------------------------------------------------
// Rib helpers

bool Rib::contains(double u) const {
  if (closed) return true;
  const double slack = 1e-12 * (length() + std::abs(u));
  return u >= u_min() - slack && u <= u_max() + slack;
}

double Rib::normalize(double u) const {
  if (closed) {
    const double perimeter = length();
    double wrapped = std::fmod(u - u_min(), perimeter);
    if (wrapped < 0) wrapped += perimeter;
    const double result = u_min() + wrapped;
    return result < u_max() ? result : u_min();
  }
  if (!contains(u))
    throw ArgumentError(
        "u", fmt::format("rib: u = {:.6g} lies outside the rib's range [{:.6g}, {:.6g}]", u,
                         u_min(), u_max()));
  return std::clamp(u, u_min(), u_max());
}

std::size_t Rib::segment_at(double u) const {
  u = normalize(u);
  const auto it = std::upper_bound(points.begin(), points.end(), u,
                                   [](double value, const RibPoint& p) { return value < p.u; });
  const std::ptrdiff_t k = (it - points.begin()) - 1;
  return static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(points.size()) - 2));
}

namespace {

// A fraction within this of 0 or 1 is the rib point itself.
constexpr double kPointSnap = 1e-12;

// Parameter of u along segment k of the rib, in [0, 1]; within kPointSnap of an end, exactly
// that end. A u meant to be a rib point's but off by rounding (the middle column of a grid
// between offsets c - w and c + w of a crest on a corner: (c - w) / 2 + (c + w) / 2 != c) then
// gives the rib point's own edge point, not a face point a few ulps beside it that lies on the
// edge without being on it (the stitch would cut a sliver of zero area there).
double segment_fraction(const Rib& rib, std::size_t k, double u) {
  const double du = rib.points[k + 1].u - rib.points[k].u;
  if (!(du > 0)) return 0.0;
  const double lambda = std::clamp((u - rib.points[k].u) / du, 0.0, 1.0);
  return lambda < kPointSnap ? 0.0 : lambda > 1 - kPointSnap ? 1.0 : lambda;
}

}  // namespace

Vec3 Rib::position_at(double u) const {
  u = normalize(u);
  const std::size_t k = segment_at(u);
  const double lambda = segment_fraction(*this, k, u);
  if (lambda == 0) return points[k].position;
  if (lambda == 1) return points[k + 1].position;
  return (1.0 - lambda) * points[k].position + lambda * points[k + 1].position;
}

Vec3 Rib::tangent_at(double u) const {
  const auto k = solid_segment(points, segment_at(u), closed);
  if (!k) return Vec3(0, 0, 0);
  const Vec3 direction = points[*k + 1].position - points[*k].position;
  return direction / direction.norm();
}

double Rib::nearest_u(const Vec3& p) const {
  double best = std::numeric_limits<double>::infinity();
  double best_u = u_min();
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const Vec3& a = points[k].position;
    const Vec3& b = points[k + 1].position;
    const Vec3 q = nearest_on_segment(a, b, p);
    const double d2 = (q - p).sqrnorm();
    if (d2 < best) {
      best = d2;
      const double length = (b - a).norm();
      best_u = points[k].u +
               (length > 0 ? (q - a).norm() / length : 0.0) * (points[k + 1].u - points[k].u);
    }
  }
  return best_u;
}

SurfacePoint surface_point_at(const Mesh& mesh, const Rib& rib, double u) {
  u = rib.normalize(u);
  const std::size_t k = rib.segment_at(u);
  const double lambda = segment_fraction(rib, k, u);
  if (lambda == 0) return rib.points[k].where;
  if (lambda == 1) return rib.points[k + 1].where;
  const FaceHandle face = rib.faces[k];
  const Vec3 a = barycentric_in(mesh, rib.points[k].where, face);
  const Vec3 b = barycentric_in(mesh, rib.points[k + 1].where, face);
  return SurfacePoint::in_face(face, (1.0 - lambda) * a + lambda * b);
}

}  // namespace fishbone::geom
