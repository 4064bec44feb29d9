// The corner rebuilt by re-triangulation (feature_corner_patch.h; docs/corners.md,
// "Re-triangulating the corner").

#include "geom/features/feature_corner_patch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "geom/features/feature_internal.h"

namespace fishbone::geom::feature_detail {

namespace {

constexpr double pi = std::numbers::pi;

struct P2 {
  double x = 0, y = 0;
};

// Twice the signed area of (a, b, c): positive counter-clockwise.
double orient(const P2& a, const P2& b, const P2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Positive when d lies inside the circle through the counter-clockwise a, b, c.
double incircle(const P2& a, const P2& b, const P2& c, const P2& d) {
  const double ax = a.x - d.x, ay = a.y - d.y, bx = b.x - d.x, by = b.y - d.y, cx = c.x - d.x,
               cy = c.y - d.y;
  return (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay) +
         (cx * cx + cy * cy) * (ax * by - bx * ay);
}

// 1 for an equilateral triangle, 0 for a flat one (4 sqrt(3) area / the sum of its squared
// edges).
double quality(const P2& a, const P2& b, const P2& c) {
  const double l = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                   (c.x - b.x) * (c.x - b.x) + (c.y - b.y) * (c.y - b.y) +
                   (a.x - c.x) * (a.x - c.x) + (a.y - c.y) * (a.y - c.y);
  return l > 0 ? 2 * std::sqrt(3.0) * orient(a, b, c) / l : 0;
}

double segment_distance(const P2& p, const P2& a, const P2& b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double len = ex * ex + ey * ey;
  double t = len > 0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - a.x - t * ex, p.y - a.y - t * ey);
}

// Whether the closed segments ab and cd meet.
bool segments_meet(const P2& a, const P2& b, const P2& c, const P2& d) {
  const double d1 = orient(a, b, c), d2 = orient(a, b, d), d3 = orient(c, d, a),
               d4 = orient(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  const auto on = [](const P2& p, const P2& q, const P2& x, double o) {
    return o == 0 && std::min(p.x, q.x) <= x.x && x.x <= std::max(p.x, q.x) &&
           std::min(p.y, q.y) <= x.y && x.y <= std::max(p.y, q.y);
  };
  return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

// A triangulation of a simple counter-clockwise polygon (its first points) with points inside
// it, constrained to the polygon's edges, made Delaunay inside by edge flips.
class PolygonTriangulation {
 public:
  explicit PolygonTriangulation(std::vector<P2> polygon)
      : points_(std::move(polygon)), sides_(points_.size()) {}

  const std::vector<P2>& points() const { return points_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

  // Ear clipping, the best-shaped ear first; false when the polygon has no ear left (it is
  // not simple).
  bool clip() {
    std::vector<int> ring(sides_);
    for (std::size_t i = 0; i < sides_; ++i) ring[i] = static_cast<int>(i);
    while (ring.size() > 3) {
      const std::size_t n = ring.size();
      std::size_t best = n;
      double best_quality = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const int a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
        const P2 &pa = points_[a], &pb = points_[b], &pc = points_[c];
        if (!(orient(pa, pb, pc) > 0)) continue;
        bool empty = true;
        for (const int other : ring) {
          if (other == a || other == b || other == c) continue;
          const P2& p = points_[other];
          if (orient(pa, pb, p) >= 0 && orient(pb, pc, p) >= 0 && orient(pc, pa, p) >= 0) {
            empty = false;
            break;
          }
        }
        if (!empty) continue;
        const double q = quality(pa, pb, pc);
        if (best == n || q > best_quality) {
          best = i;
          best_quality = q;
        }
      }
      if (best == n) return false;
      add({ring[(best + n - 1) % n], ring[best], ring[(best + 1) % n]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(best));
    }
    if (!(orient(points_[ring[0]], points_[ring[1]], points_[ring[2]]) > 0)) return false;
    add({ring[0], ring[1], ring[2]});
    return true;
  }

  // Inserts a point strictly inside one triangle (false, and nothing done, when it lies in none).
  bool insert(const P2& p) {
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
      const auto [a, b, c] = triangles_[t];
      const P2 &pa = points_[a], &pb = points_[b], &pc = points_[c];
      const double area = orient(pa, pb, pc);
      const double eps = 1e-9 * area;
      if (orient(pa, pb, p) > eps && orient(pb, pc, p) > eps && orient(pc, pa, p) > eps) {
        const int added = static_cast<int>(points_.size());
        points_.push_back(p);
        set(t, {a, b, added});
        add({b, c, added});
        add({c, a, added});
        return true;
      }
    }
    return false;
  }

  // Lawson's flips of the edges inside the polygon until every one is locally Delaunay.
  void make_delaunay() {
    const std::size_t limit = 100 * (triangles_.size() + 1);
    std::size_t flips = 0;
    for (bool again = true; again && flips < limit;) {
      again = false;
      for (std::size_t t = 0; t < triangles_.size(); ++t)
        for (int side = 0; side < 3; ++side) {
          const auto tri = triangles_[t];
          const int a = tri[side], b = tri[(side + 1) % 3], c = tri[(side + 2) % 3];
          if (fixed(a, b)) continue;
          const auto other = owner_.find({b, a});
          if (other == owner_.end()) continue;
          const std::size_t u = other->second;
          const auto& ot = triangles_[u];
          int d = ot[0];
          for (const int x : ot)
            if (x != a && x != b) d = x;
          const P2 &pa = points_[a], &pb = points_[b], &pc = points_[c], &pd = points_[d];
          if (!(incircle(pa, pb, pc, pd) >
                1e-12 * std::abs(orient(pa, pb, pc)) * std::abs(orient(pa, pb, pc))))
            continue;
          if (!(orient(pc, pa, pd) > 0 && orient(pd, pb, pc) > 0)) continue;
          set(t, {c, a, d});
          set(u, {d, b, c});
          again = true;
          if (++flips >= limit) return;
          break;
        }
    }
  }

 private:
  bool fixed(int a, int b) const {
    const auto n = static_cast<int>(sides_);
    if (a >= n || b >= n) return false;
    return (a + 1) % n == b || (b + 1) % n == a;
  }
  void add(const std::array<int, 3>& t) {
    triangles_.push_back(t);
    own(triangles_.size() - 1);
  }
  void set(std::size_t t, const std::array<int, 3>& tri) {
    for (int side = 0; side < 3; ++side)
      owner_.erase({triangles_[t][side], triangles_[t][(side + 1) % 3]});
    triangles_[t] = tri;
    own(t);
  }
  void own(std::size_t t) {
    for (int side = 0; side < 3; ++side)
      owner_[{triangles_[t][side], triangles_[t][(side + 1) % 3]}] = t;
  }

  std::vector<P2> points_;
  std::size_t sides_;
  std::vector<std::array<int, 3>> triangles_;
  std::map<std::pair<int, int>, std::size_t> owner_;  // directed edge -> its triangle
};

}  // namespace

CornerPatch patch_corner(Mesh& mesh, const CornerModel& model,
                         const std::vector<VertexHandle>& ball) {
  CornerPatch result;
  const auto fail = [&](std::string why) {
    result.why = std::move(why);
    return result;
  };
  const std::size_t k = model.normal.size();
  const Vec3 corner = model.corner;
  // The faces around the ball's vertices: a disk, its boundary one simple loop beyond the radius.
  std::vector<char> inner(mesh.n_vertices(), 0);
  for (const VertexHandle v : ball) {
    if (mesh.is_boundary(v))
      return fail("re-triangulating it: the faces within its radius reach the mesh's border");
    inner[static_cast<std::size_t>(v.idx())] = 1;
  }
  std::vector<char> region(mesh.n_faces(), 0);
  std::vector<FaceHandle> faces;
  for (const VertexHandle v : ball)
    for (const FaceHandle f : mesh.vf_range(v))
      if (!region[static_cast<std::size_t>(f.idx())]) {
        region[static_cast<std::size_t>(f.idx())] = 1;
        faces.push_back(f);
      }
  std::sort(faces.begin(), faces.end(),
            [](FaceHandle a, FaceHandle b) { return a.idx() < b.idx(); });
  std::vector<HalfedgeHandle> leaving(mesh.n_vertices());
  std::size_t boundary = 0;
  double edge_sum = 0;
  for (const FaceHandle f : faces)
    for (const HalfedgeHandle h : mesh.fh_range(f)) {
      edge_sum += mesh.calc_edge_length(h);
      const FaceHandle across = mesh.opposite_face_handle(h);
      if (!across.is_valid())
        return fail("re-triangulating it: the faces within its radius reach the mesh's border");
      if (region[static_cast<std::size_t>(across.idx())]) continue;
      auto& out = leaving[static_cast<std::size_t>(mesh.from_vertex_handle(h).idx())];
      if (out.is_valid())
        return fail(
            "re-triangulating it: the faces within its radius are no disk (their border "
            "touches itself)");
      out = h;
      ++boundary;
    }
  const std::size_t edges = (3 * faces.size() + boundary) / 2;
  if (static_cast<long>(ball.size() + boundary) - static_cast<long>(edges) +
          static_cast<long>(faces.size()) !=
      1)
    return fail("re-triangulating it: the faces within its radius are no disk");
  // The loop, counter-clockwise about the outward normal (the faces on its left).
  VertexHandle first;
  for (const VertexHandle v : mesh.vertices())
    if (leaving[static_cast<std::size_t>(v.idx())].is_valid()) {
      first = v;
      break;
    }
  std::vector<VertexHandle> loop;
  std::vector<Vec3> was;     // the normal of the face inside each loop edge
  std::vector<Vec3> beside;  // the normal of the face outside each loop edge
  for (VertexHandle v = first; loop.size() <= boundary;) {
    const HalfedgeHandle h = leaving[static_cast<std::size_t>(v.idx())];
    loop.push_back(v);
    was.push_back(face_normal(mesh, mesh.face_handle(h)));
    beside.push_back(face_normal(mesh, mesh.opposite_face_handle(h)));
    v = mesh.to_vertex_handle(h);
    if (v == first) break;
  }
  if (loop.size() != boundary)
    return fail("re-triangulating it: the faces within its radius are no disk (two borders)");
  const std::size_t m = loop.size();
  const double h = edge_sum / (3.0 * static_cast<double>(faces.size()));
  if (!(h > 0)) return fail("re-triangulating it: the faces within its radius are degenerate");
  // Seen along the axis the loop goes once about the corner, counter-clockwise (a random
  // sampling's border may step back a little).
  const Vec3 seed = std::abs(model.axis[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 e1 = cross(model.axis, seed).normalized();
  const Vec3 e2 = cross(model.axis, e1);
  const auto around = [&](const Vec3& x) { return std::atan2(dot(e2, x), dot(e1, x)); };
  const auto wrap = [](double a) {
    while (a <= -pi) a += 2 * pi;
    while (a > pi) a -= 2 * pi;
    return a;
  };
  std::vector<double> angle(m);
  for (std::size_t i = 0; i < m; ++i) angle[i] = around(mesh.point(loop[i]) - corner);
  double total = 0;
  for (std::size_t i = 0; i < m; ++i) total += wrap(angle[(i + 1) % m] - angle[i]);
  if (std::abs(total - 2 * pi) > 1e-6)
    return fail("re-triangulating it: its faces' border does not go once about it");
  // Where each crease line leaves the ball: of the ends of the loop edges it crosses (seen
  // along the axis), the one nearest to the line.
  const auto off_line = [&](const Vec3& p, std::size_t s) {
    const double t = std::max(0.0, dot(p - model.base[s], model.line[s]));
    return (p - model.base[s] - t * model.line[s]).norm();
  };
  std::vector<std::size_t> end(k);
  for (std::size_t s = 0; s < k; ++s) {
    const double theta = around(model.line[s]);
    std::size_t best = m;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < m; ++i) {
      const double from = wrap(angle[i] - theta), to = wrap(angle[(i + 1) % m] - theta);
      if ((from > 0) == (to > 0) || std::abs(from - to) > pi) continue;
      for (const std::size_t j : {i, (i + 1) % m}) {
        const double off = off_line(mesh.point(loop[j]), s);
        if (off < nearest) {
          nearest = off;
          best = j;
        }
      }
    }
    if (best == m) return fail("re-triangulating it: a crease line misses its faces' border");
    end[s] = best;
  }
  for (std::size_t s = 1; s < k; ++s)
    if (!((end[s] + m - end[0]) % m > (end[s - 1] + m - end[0]) % m))
      return fail("re-triangulating it: two of its crease lines leave it through one vertex");
  // The new vertices: the corner point, the points along each crease line (about the edge
  // length apart), then those inside the sectors.
  const auto base_index = static_cast<int>(mesh.n_vertices());
  std::vector<Vec3> added{corner};
  std::vector<std::vector<int>> on_line(k);  // ids, outward
  for (std::size_t s = 0; s < k; ++s) {
    const double reach = dot(mesh.point(loop[end[s]]) - model.base[s], model.line[s]);
    if (!(reach > 0)) return fail("re-triangulating it: a crease line leaves it backwards");
    const long count = std::max(1L, std::lround(reach / h));
    for (long j = 1; j < count; ++j) {
      on_line[s].push_back(base_index + static_cast<int>(added.size()));
      added.push_back(model.base[s] +
                      (reach * static_cast<double>(j) / static_cast<double>(count)) *
                          model.line[s]);
    }
  }
  const auto position = [&](int id) {
    return id >= base_index ? added[static_cast<std::size_t>(id - base_index)]
                            : mesh.point(VertexHandle(id));
  };
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::size_t> sector_of;
  for (std::size_t s = 0; s < k; ++s) {
    const std::size_t t = (s + 1) % k;
    // The sector's polygon, counter-clockwise: the corner, out along line s, the loop's arc,
    // back along line s + 1.
    std::vector<int> ids{base_index};
    for (const int id : on_line[s]) ids.push_back(id);
    for (std::size_t i = end[s];; i = (i + 1) % m) {
      ids.push_back(loop[i].idx());
      if (i == end[t]) break;
    }
    for (auto id = on_line[t].rbegin(); id != on_line[t].rend(); ++id) ids.push_back(*id);
    const Vec3 normal = model.normal[s];
    const Vec3 u = model.line[s], v = cross(normal, u);
    const Vec3 origin = corner - (dot(normal, corner) - model.offset[s]) * normal;
    const auto flat = [&](const Vec3& x) { return P2{dot(x - origin, u), dot(x - origin, v)}; };
    std::vector<P2> polygon;
    for (const int id : ids) polygon.push_back(flat(position(id)));
    const std::size_t n = polygon.size();
    double area = 0;
    for (std::size_t i = 0; i < n; ++i) area += orient(P2{}, polygon[i], polygon[(i + 1) % n]);
    if (!(area > 0))
      return fail(
          fmt::format("re-triangulating it: sector {} turns the wrong way in its plane", s));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;
        if (segments_meet(polygon[i], polygon[i + 1], polygon[j], polygon[(j + 1) % n]))
          return fail(fmt::format(
              "re-triangulating it: sector {}'s polygon crosses itself in its plane", s));
      }
    PolygonTriangulation mesh2d(polygon);
    if (!mesh2d.clip())
      return fail(fmt::format("re-triangulating it: sector {}'s polygon has no ear", s));
    // Points inside, on circles about the corner about the edge length apart, kept half an
    // edge length from the polygon's sides and from each other.
    double far = 0;
    for (const P2& p : polygon) far = std::max(far, std::hypot(p.x, p.y));
    const P2 last = flat(corner + model.line[t]);
    double wedge = std::atan2(last.y, last.x);
    if (wedge <= 0) wedge += 2 * pi;
    std::vector<P2> inside;
    for (int ring = 1; ring * h < far; ++ring) {
      const double rho = ring * h;
      const long count = std::max(1L, std::lround(rho * wedge / h));
      for (long i = 1; i < count; ++i) {
        const double phi = wedge * static_cast<double>(i) / static_cast<double>(count);
        const P2 p{rho * std::cos(phi), rho * std::sin(phi)};
        bool room = true;
        for (std::size_t j = 0; j < n && room; ++j)
          room = segment_distance(p, polygon[j], polygon[(j + 1) % n]) >= 0.5 * h;
        for (const P2& q : inside) room = room && std::hypot(p.x - q.x, p.y - q.y) >= 0.5 * h;
        if (room && mesh2d.insert(p)) inside.push_back(p);
      }
    }
    mesh2d.make_delaunay();
    std::vector<int> id_of = ids;
    for (const P2& p : inside) {
      id_of.push_back(base_index + static_cast<int>(added.size()));
      added.push_back(origin + p.x * u + p.y * v);
    }
    for (const auto& tri : mesh2d.triangles()) {
      triangles.push_back({id_of[static_cast<std::size_t>(tri[0])],
                           id_of[static_cast<std::size_t>(tri[1])],
                           id_of[static_cast<std::size_t>(tri[2])]});
      sector_of.push_back(s);
    }
  }
  // No new face folds or flattens: each faces the way of its sector's plane, and the faces on
  // the loop the way of the faces they replace there.
  const double sliver = 1e-6 * model.radius * model.radius;
  std::map<std::pair<int, int>, std::size_t> on_loop;
  for (std::size_t i = 0; i < m; ++i) on_loop[{loop[i].idx(), loop[(i + 1) % m].idx()}] = i;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const Vec3 a = position(tri[0]), b = position(tri[1]), c = position(tri[2]);
    const Vec3 n = cross(b - a, c - a);
    if (!(n.norm() > 2 * sliver)) return fail("re-triangulating it would leave a sliver");
    if (!(dot(n, model.normal[sector_of[t]]) > 0))
      return fail("re-triangulating it would fold a face against its sector's plane");
    for (int side = 0; side < 3; ++side) {
      const auto edge = on_loop.find({tri[side], tri[(side + 1) % 3]});
      if (edge != on_loop.end() && !(dot(n, was[edge->second]) > 0) &&
          !(dot(n, beside[edge->second]) > 0))
        return fail("re-triangulating it would fold a face on its border");
    }
  }
  // The mesh without the ball, the new vertices and faces after the old ones.
  Mesh out;
  std::vector<VertexHandle> map(mesh.n_vertices());
  for (const VertexHandle v : mesh.vertices())
    if (!inner[static_cast<std::size_t>(v.idx())])
      map[static_cast<std::size_t>(v.idx())] = out.add_vertex(mesh.point(v));
  std::vector<VertexHandle> made;
  for (const Vec3& p : added) made.push_back(out.add_vertex(p));
  const auto handle = [&](int id) {
    return id >= base_index ? made[static_cast<std::size_t>(id - base_index)]
                            : map[static_cast<std::size_t>(id)];
  };
  for (const FaceHandle f : mesh.faces()) {
    if (region[static_cast<std::size_t>(f.idx())]) continue;
    std::array<VertexHandle, 3> corners;
    std::size_t i = 0;
    for (const VertexHandle v : mesh.fv_range(f))
      corners[i++] = map[static_cast<std::size_t>(v.idx())];
    if (!out.add_face(corners[0], corners[1], corners[2]).is_valid())
      return fail("re-triangulating it: a face outside it could not be added back");
  }
  for (const auto& tri : triangles)
    if (!out.add_face(handle(tri[0]), handle(tri[1]), handle(tri[2])).is_valid())
      return fail("re-triangulating it would make the mesh non-manifold");
  mesh = out;
  result.added = added.size();
  return result;
}

}  // namespace fishbone::geom::feature_detail
