// Replacing faces of a mesh in place (geom/stitch/mesh_edit.h): over closed and open shapes and
// several seeds, a removed disk re-triangulated in several ways gives a valid mesh equal (as a set
// of triangles) to assemble_mesh of the same triangle list, with fully consistent halfedges and
// untouched elements at their indices; planning gives the same layout without building, and the
// new faces' figures read from the edit are the built result's; bad edits throw and leave the
// target alone; an empty edit copies the target exactly.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/random.h"
#include "geom/mesh/validate.h"
#include "geom/metrics/metrics.h"
#include "geom/shapes/shapes.h"
#include "geom/stitch/mesh_assembly.h"
#include "geom/stitch/mesh_edit.h"

using namespace fishbone::geom;

namespace {

// ---- checks over the whole mesh -------------------------------------------------------------

// The first inconsistency of the halfedge structure, or "" (every element checked).
std::string connectivity_problem(const Mesh& mesh) {
  const auto n_halfedges = static_cast<int>(mesh.n_halfedges());
  std::vector<int> out_degree(mesh.n_vertices(), 0);
  std::vector<char> boundary_out(mesh.n_vertices(), 0);
  for (int i = 0; i < n_halfedges; ++i) {
    const HalfedgeHandle h(i);
    const HalfedgeHandle next = mesh.next_halfedge_handle(h), prev = mesh.prev_halfedge_handle(h);
    const HalfedgeHandle opposite = mesh.opposite_halfedge_handle(h);
    if (!next.is_valid() || !prev.is_valid() || next.idx() >= n_halfedges ||
        prev.idx() >= n_halfedges)
      return "halfedge " + std::to_string(i) + ": next or prev out of range";
    if (mesh.prev_halfedge_handle(next) != h) return "prev(next(h)) != h at " + std::to_string(i);
    if (mesh.next_halfedge_handle(prev) != h) return "next(prev(h)) != h at " + std::to_string(i);
    const VertexHandle from = mesh.to_vertex_handle(opposite);
    if (!mesh.to_vertex_handle(h).is_valid() || !from.is_valid() ||
        static_cast<std::size_t>(from.idx()) >= mesh.n_vertices() ||
        static_cast<std::size_t>(mesh.to_vertex_handle(h).idx()) >= mesh.n_vertices())
      return "halfedge " + std::to_string(i) + ": vertex out of range";
    if (mesh.to_vertex_handle(prev) != from)
      return "to(prev(h)) != from(h) at " + std::to_string(i);
    if (mesh.to_vertex_handle(h) == from) return "halfedge " + std::to_string(i) + " is a loop";
    const FaceHandle f = mesh.face_handle(h);
    if (f.is_valid()) {
      if (static_cast<std::size_t>(f.idx()) >= mesh.n_faces()) return "face out of range";
      if (mesh.face_handle(next) != f ||
          mesh.next_halfedge_handle(mesh.next_halfedge_handle(next)) != h)
        return "face loop of halfedge " + std::to_string(i) + " is not a triangle";
    } else {
      if (mesh.face_handle(next).is_valid()) return "boundary halfedge followed by a face halfedge";
      if (!mesh.face_handle(opposite).is_valid()) return "an edge without faces";
      boundary_out[static_cast<std::size_t>(from.idx())] = 1;
    }
    ++out_degree[static_cast<std::size_t>(from.idx())];
    if (mesh.status(h).deleted()) return "a deleted halfedge";
  }
  for (const FaceHandle f : mesh.faces()) {
    if (mesh.status(f).deleted()) return "a deleted face";
    const HalfedgeHandle h = mesh.halfedge_handle(f);
    if (!h.is_valid() || mesh.face_handle(h) != f)
      return "face " + std::to_string(f.idx()) + ": wrong halfedge";
  }
  for (const EdgeHandle e : mesh.edges())
    if (mesh.status(e).deleted()) return "a deleted edge";
  for (const VertexHandle v : mesh.vertices()) {
    const std::string name = "vertex " + std::to_string(v.idx());
    if (mesh.status(v).deleted()) return name + " is deleted";
    const HalfedgeHandle first = mesh.halfedge_handle(v);
    if (!first.is_valid()) return name + " is isolated";
    if (mesh.from_vertex_handle(first) != v) return name + ": its halfedge does not leave it";
    if (boundary_out[static_cast<std::size_t>(v.idx())] && mesh.face_handle(first).is_valid())
      return name + " is on a boundary but its halfedge is not";
    int reached = 0;
    HalfedgeHandle h = first;
    do {
      if (mesh.from_vertex_handle(h) != v) return name + ": circulation leaves the vertex";
      h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h));
    } while (h != first && ++reached <= n_halfedges);
    if (reached + 1 != out_degree[static_cast<std::size_t>(v.idx())])
      return name + ": circulation does not reach all its halfedges (more than one fan)";
  }
  return "";
}

using Point = std::tuple<double, double, double>;
using Triangle = std::array<Point, 3>;

Point as_tuple(const Vec3& p) {
  return {p[0], p[1], p[2]};
}

// A triangle by its corner positions, rotated to start at the smallest (orientation kept).
Triangle canonical(Triangle t) {
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

std::vector<Triangle> triangle_set(const Mesh& mesh) {
  std::vector<Triangle> set;
  for (const FaceHandle f : mesh.faces()) {
    Triangle t;
    int k = 0;
    for (const VertexHandle v : mesh.fv_range(f))
      t[static_cast<std::size_t>(k++)] = as_tuple(mesh.point(v));
    set.push_back(canonical(t));
  }
  std::sort(set.begin(), set.end());
  return set;
}

// Two meshes identical element for element: sizes, points, every handle and status flag.
bool identical(const Mesh& a, const Mesh& b) {
  if (a.n_vertices() != b.n_vertices() || a.n_edges() != b.n_edges() || a.n_faces() != b.n_faces())
    return false;
  for (const VertexHandle v : a.vertices())
    if (a.point(v) != b.point(v) || a.halfedge_handle(v) != b.halfedge_handle(v) ||
        a.status(v).bits() != b.status(v).bits())
      return false;
  for (const HalfedgeHandle h : a.halfedges())
    if (a.to_vertex_handle(h) != b.to_vertex_handle(h) || a.face_handle(h) != b.face_handle(h) ||
        a.next_halfedge_handle(h) != b.next_halfedge_handle(h) ||
        a.prev_halfedge_handle(h) != b.prev_halfedge_handle(h) ||
        a.status(h).bits() != b.status(h).bits())
      return false;
  for (const EdgeHandle e : a.edges())
    if (a.status(e).bits() != b.status(e).bits()) return false;
  for (const FaceHandle f : a.faces())
    if (a.halfedge_handle(f) != b.halfedge_handle(f) || a.status(f).bits() != b.status(f).bits())
      return false;
  return true;
}

// ---- regions and edits ----------------------------------------------------------------------

std::array<int, 3> corners(const Mesh& mesh, FaceHandle f) {
  std::array<int, 3> c{};
  int k = 0;
  for (const VertexHandle v : mesh.fv_range(f)) c[static_cast<std::size_t>(k++)] = v.idx();
  return c;
}

// A disk of up to `count` faces grown from `seed` across edges: a face joins when it shares
// one edge with the disk and brings a new vertex, or two edges (it fills a notch), so the
// region stays a topological disk with a simple boundary.
std::vector<FaceHandle> grow_disk(const Mesh& mesh, FaceHandle seed, std::size_t count) {
  std::vector<char> in(mesh.n_faces(), 0), queued(mesh.n_faces(), 0);
  std::vector<int> vertex_uses(mesh.n_vertices(), 0);
  std::vector<FaceHandle> disk;
  std::deque<FaceHandle> queue{seed};
  queued[static_cast<std::size_t>(seed.idx())] = 1;
  while (!queue.empty() && disk.size() < count) {
    const FaceHandle f = queue.front();
    queue.pop_front();
    queued[static_cast<std::size_t>(f.idx())] = 0;
    int shared = 0;
    for (const HalfedgeHandle h : mesh.fh_range(f)) {
      const FaceHandle g = mesh.face_handle(mesh.opposite_halfedge_handle(h));
      if (g.is_valid() && in[static_cast<std::size_t>(g.idx())]) ++shared;
    }
    int new_vertices = 0;
    for (const int v : corners(mesh, f))
      new_vertices += vertex_uses[static_cast<std::size_t>(v)] == 0;
    const bool joins = disk.empty() || (shared == 1 && new_vertices == 1) || shared == 2;
    if (!joins) continue;
    in[static_cast<std::size_t>(f.idx())] = 1;
    disk.push_back(f);
    for (const int v : corners(mesh, f)) ++vertex_uses[static_cast<std::size_t>(v)];
    for (const HalfedgeHandle h : mesh.fh_range(f)) {
      const FaceHandle g = mesh.face_handle(mesh.opposite_halfedge_handle(h));
      if (g.is_valid() && !in[static_cast<std::size_t>(g.idx())] &&
          !queued[static_cast<std::size_t>(g.idx())]) {
        queued[static_cast<std::size_t>(g.idx())] = 1;
        queue.push_back(g);
      }
    }
  }
  return disk;
}

// Target vertices all of whose faces are in `faces`, ascending.
std::vector<int> interior_vertices(const Mesh& mesh, const std::vector<FaceHandle>& faces) {
  std::set<int> region;
  for (const FaceHandle f : faces) region.insert(f.idx());
  std::set<int> candidates;
  for (const FaceHandle f : faces)
    for (const int v : corners(mesh, f)) candidates.insert(v);
  std::vector<int> inside;
  for (const int v : candidates) {
    bool all = true;
    for (const FaceHandle g : mesh.vf_range(VertexHandle(v)))
      all = all && region.count(g.idx()) != 0;
    if (all) inside.push_back(v);
  }
  return inside;
}

enum class Fill { same_triangles, fan, new_interior, split };

// Replaces `faces` (a disk) by: its own triangles; a fan from the boundary to a new centre
// point; its own triangles with the interior vertices replaced by new points at the same
// positions; or every face split 1-to-3 at its centroid, interior vertices replaced as well.
FaceReplacement make_edit(const Mesh& mesh, const std::vector<FaceHandle>& faces, Fill fill) {
  FaceReplacement edit;
  edit.removed = faces;
  const int n = static_cast<int>(mesh.n_vertices());
  if (fill == Fill::fan) {
    std::set<int> region;
    for (const FaceHandle f : faces) region.insert(f.idx());
    Vec3 centre(0, 0, 0);
    int count = 0;
    for (const FaceHandle f : faces)
      for (const HalfedgeHandle h : mesh.fh_range(f)) {
        const FaceHandle g = mesh.face_handle(mesh.opposite_halfedge_handle(h));
        if (g.is_valid() && region.count(g.idx()) != 0) continue;
        edit.new_triangles.push_back(
            {mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx(), n});
        centre += mesh.point(mesh.from_vertex_handle(h));
        ++count;
      }
    edit.new_points.push_back(centre / count);
    return edit;
  }
  std::vector<int> renamed;  // interior vertex -> new point
  if (fill != Fill::same_triangles) {
    for (const int v : interior_vertices(mesh, faces)) {
      renamed.push_back(v);
      edit.new_points.push_back(mesh.point(VertexHandle(v)));
    }
  }
  const auto name = [&](int v) {
    const auto it = std::lower_bound(renamed.begin(), renamed.end(), v);
    return it != renamed.end() && *it == v ? n + static_cast<int>(it - renamed.begin()) : v;
  };
  for (const FaceHandle f : faces) {
    const auto c = corners(mesh, f);
    const std::array<int, 3> t{name(c[0]), name(c[1]), name(c[2])};
    if (fill != Fill::split) {
      edit.new_triangles.push_back(t);
      continue;
    }
    const int m = n + static_cast<int>(edit.new_points.size());
    edit.new_points.push_back(face_centroid(mesh, f));
    for (int e = 0; e < 3; ++e)
      edit.new_triangles.push_back(
          {t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)], m});
  }
  return edit;
}

// The same result built from scratch: the target's remaining faces and the new triangles.
IndexedTriangles equivalent_soup(const Mesh& mesh, const FaceReplacement& edit) {
  IndexedTriangles soup;
  for (const VertexHandle v : mesh.vertices()) soup.points.push_back(mesh.point(v));
  soup.points.insert(soup.points.end(), edit.new_points.begin(), edit.new_points.end());
  std::set<int> removed;
  for (const FaceHandle f : edit.removed) removed.insert(f.idx());
  for (const FaceHandle f : mesh.faces())
    if (removed.count(f.idx()) == 0) soup.triangles.push_back(corners(mesh, f));
  soup.triangles.insert(soup.triangles.end(), edit.new_triangles.begin(), edit.new_triangles.end());
  return soup;
}

struct NamedShape {
  std::string name;
  Mesh mesh;
};

std::vector<NamedShape> shapes(std::uint64_t seed) {
  ShapeOptions options;
  options.sampling = Sampling::random;
  options.seed = seed;
  options.faces = 6000;
  std::vector<NamedShape> list;
  list.push_back({"blend_box", blend_box({}, options).mesh});
  list.push_back({"cylinder", cylinder({}, options).mesh});
  list.push_back({"crease", crease({}, options).mesh});
  list.push_back({"curved_blend", curved_blend({}, options).mesh});
  return list;
}

// Every check of one edit: validity, connectivity, the sizes, the triangles against
// assemble_mesh, the new faces' corners, and the untouched elements at their mapped indices.
void check_edit(const Mesh& target, const FaceReplacement& edit) {
  const Mesh before(target);
  Mesh result;
  const ReplacedMesh replaced = replace_faces(target, edit, result);
  REQUIRE(identical(target, before));
  Mesh in_place(target);
  const ReplacedMesh replaced_in_place = replace_faces_in_place(in_place, edit);
  CHECK(identical(in_place, result));
  CHECK(replaced_in_place.new_faces == replaced.new_faces);
  CHECK(replaced_in_place.vertices.changes == replaced.vertices.changes);
  CHECK(replaced_in_place.faces.changes == replaced.faces.changes);
  INFO(connectivity_problem(result));
  REQUIRE(connectivity_problem(result).empty());

  // Planned without building: the same layout, element for element, and the result's sizes.
  const ReplacedMesh planned = plan_replace_faces(target, edit);
  CHECK(planned.new_faces == replaced.new_faces);
  CHECK(planned.new_vertices == replaced.new_vertices);
  CHECK(planned.vertices.changes == replaced.vertices.changes);
  CHECK(planned.edges.changes == replaced.edges.changes);
  CHECK(planned.faces.changes == replaced.faces.changes);
  CHECK(planned.vertex_count == result.n_vertices());
  CHECK(planned.edge_count == result.n_edges());
  CHECK(planned.face_count == result.n_faces());
  // The new faces' figures read from the edit are the built result's, bit for bit (all of
  // them, and the second half alone: neighbours that are new faces outside the set).
  for (const std::size_t first : {std::size_t{0}, edit.new_triangles.size() / 2}) {
    const FaceNeighbourhood around = new_faces_neighbourhood(target, edit, planned, first);
    const std::vector<FaceHandle> faces(
        replaced.new_faces.begin() + static_cast<std::ptrdiff_t>(first), replaced.new_faces.end());
    CHECK(around.members == faces.size());
    CHECK(normal_noise(around) == normal_noise(result, faces));
    CHECK(triangle_quality(around) == triangle_quality(result, faces));
  }

  const ValidationReport in = validate(target), out = validate(result);
  CHECK(out.manifold);
  CHECK(out.closed == in.closed);
  CHECK(out.genus == in.genus);
  CHECK(out.components == in.components);
  CHECK(out.boundary_loops == in.boundary_loops);
  CHECK(out.isolated_vertices == 0);
  CHECK(result.n_faces() == target.n_faces() - edit.removed.size() + edit.new_triangles.size());

  Mesh assembled;
  assemble_mesh(equivalent_soup(target, edit), assembled);
  CHECK(result.n_vertices() == assembled.n_vertices());
  CHECK(result.n_edges() == assembled.n_edges());
  CHECK(triangle_set(result) == triangle_set(assembled));

  // New triangles: the listed faces, corners in the listed order (up to rotation).
  REQUIRE(replaced.new_faces.size() == edit.new_triangles.size());
  const auto n = static_cast<int>(target.n_vertices());
  const auto vertex_of = [&](int id) {
    return id < n ? replaced.vertex(VertexHandle(id))
                  : replaced.new_vertices[static_cast<std::size_t>(id - n)];
  };
  for (std::size_t t = 0; t < edit.new_triangles.size(); ++t) {
    const auto c = corners(result, replaced.new_faces[t]);
    std::array<int, 3> expected{};
    for (int k = 0; k < 3; ++k)
      expected[static_cast<std::size_t>(k)] =
          vertex_of(edit.new_triangles[t][static_cast<std::size_t>(k)]).idx();
    std::array<int, 3> got = c;
    std::rotate(got.begin(), std::find(got.begin(), got.end(), expected[0]), got.end());
    CHECK(got == expected);
  }
  // Untouched faces are where the maps say, with the same corners; most keep their index.
  std::set<int> removed;
  for (const FaceHandle f : edit.removed) removed.insert(f.idx());
  std::size_t kept_index = 0, surviving = 0;
  for (const FaceHandle f : target.faces()) {
    if (removed.count(f.idx()) != 0) {
      CHECK(!replaced.face(f).is_valid());
      continue;
    }
    ++surviving;
    const FaceHandle g = replaced.face(f);
    REQUIRE(g.is_valid());
    kept_index += g == f;
    const auto a = corners(target, f), b = corners(result, g);
    CHECK(b ==
          std::array<int, 3>{vertex_of(a[0]).idx(), vertex_of(a[1]).idx(), vertex_of(a[2]).idx()});
    for (const HalfedgeHandle h : target.fh_range(f)) {
      const HalfedgeHandle k = replaced.halfedge(h);
      REQUIRE(k.is_valid());
      CHECK(result.face_handle(k) == g);
      CHECK(result.to_vertex_handle(k) == vertex_of(target.to_vertex_handle(h).idx()));
    }
  }
  CHECK(surviving - kept_index <= edit.removed.size());
  for (const VertexHandle v : target.vertices()) {
    const VertexHandle w = replaced.vertex(v);
    if (w.is_valid()) CHECK(result.point(w) == target.point(v));
  }
  CHECK(replaced.vertices.changes.size() <= 3 * edit.removed.size());
}

}  // namespace

TEST_CASE("mesh_edit: a disk re-triangulated in four ways equals assemble_mesh of the same list") {
  const std::array<Fill, 4> fills{Fill::same_triangles, Fill::fan, Fill::new_interior, Fill::split};
  const std::array<std::size_t, 3> sizes{1, 40, 400};
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    for (const NamedShape& shape : shapes(seed)) {
      RandomEngine engine(seed * 977 + shape.name.size());
      for (const std::size_t size : sizes) {
        const FaceHandle start(static_cast<int>(uniform_index(engine, shape.mesh.n_faces())));
        const auto disk = grow_disk(shape.mesh, start, size);
        REQUIRE(disk.size() == size);
        for (const Fill fill : fills) {
          INFO(shape.name << " seed " << seed << " faces " << size << " fill "
                          << static_cast<int>(fill));
          check_edit(shape.mesh, make_edit(shape.mesh, disk, fill));
        }
      }
    }
}

TEST_CASE("mesh_edit: removing the interior vertices deletes them, new points fill their holes") {
  ShapeOptions options;
  options.sampling = Sampling::random;
  options.faces = 4000;
  const Mesh mesh = blend_box({}, options).mesh;
  const auto disk = grow_disk(mesh, FaceHandle(1234), 300);
  const auto inside = interior_vertices(mesh, disk);
  REQUIRE(inside.size() > 50);

  // Same count of new points: each takes an interior vertex's slot, nothing moves.
  FaceReplacement same = make_edit(mesh, disk, Fill::new_interior);
  Mesh result;
  const ReplacedMesh r = replace_faces(mesh, same, result);
  CHECK(result.n_vertices() == mesh.n_vertices());
  for (std::size_t k = 0; k < inside.size(); ++k) {
    CHECK(r.new_vertices[k].idx() == inside[k]);
    CHECK(!r.vertex(VertexHandle(inside[k])).is_valid());
  }
  CHECK(r.vertices.changes.size() == inside.size());  // the removed ones only
  std::vector<int> new_face_index;
  for (const FaceHandle f : r.new_faces) new_face_index.push_back(f.idx());
  std::vector<int> removed_index;
  for (const FaceHandle f : disk) removed_index.push_back(f.idx());
  std::sort(removed_index.begin(), removed_index.end());
  CHECK(new_face_index == removed_index);  // new faces fill the holes, lowest first

  // A fan: one new point, the other holes are filled from the end of the arrays.
  FaceReplacement fan = make_edit(mesh, disk, Fill::fan);
  Mesh fanned;
  const ReplacedMesh f = replace_faces(mesh, fan, fanned);
  CHECK(fanned.n_vertices() == mesh.n_vertices() - inside.size() + 1);
  CHECK(f.new_vertices[0].idx() == inside[0]);
  std::size_t moved = 0;
  for (const auto& [from, to] : f.vertices.changes) {
    if (to < 0) continue;
    ++moved;
    CHECK(from >= static_cast<int>(fanned.n_vertices()));
    CHECK(fanned.point(VertexHandle(to)) == mesh.point(VertexHandle(from)));
  }
  CHECK(moved > 0);
  INFO(connectivity_problem(fanned));
  CHECK(connectivity_problem(fanned).empty());
}

TEST_CASE("mesh_edit: new triangles can close a boundary of the target") {
  CylinderParams params;
  ShapeOptions options;
  options.faces = 2000;
  const Mesh mesh = cylinder(params, options).mesh;
  // One boundary loop: a fan from its halfedges (no face on them) to a new centre.
  FaceReplacement edit;
  const int n = static_cast<int>(mesh.n_vertices());
  HalfedgeHandle start;
  for (const HalfedgeHandle h : mesh.halfedges())
    if (mesh.is_boundary(h)) {
      start = h;
      break;
    }
  REQUIRE(start.is_valid());
  HalfedgeHandle h = start;
  Vec3 centre(0, 0, 0);
  do {
    edit.new_triangles.push_back(
        {mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx(), n});
    centre += mesh.point(mesh.from_vertex_handle(h));
    h = mesh.next_halfedge_handle(h);
  } while (h != start);
  edit.new_points.push_back(centre / static_cast<double>(edit.new_triangles.size()));
  Mesh result;
  replace_faces(mesh, edit, result);
  INFO(connectivity_problem(result));
  CHECK(connectivity_problem(result).empty());
  const ValidationReport report = validate(result);
  CHECK(report.boundary_loops == 1);
  CHECK(report.manifold);
  CHECK(report.genus == 0);
  Mesh assembled;
  assemble_mesh(equivalent_soup(mesh, edit), assembled);
  CHECK(triangle_set(result) == triangle_set(assembled));
}

TEST_CASE("mesh_edit: other properties move with their elements") {
  ShapeOptions options;
  options.faces = 3000;
  Mesh mesh = curved_blend({}, options).mesh;
  OpenMesh::FPropHandleT<int> tag;
  mesh.add_property(tag, "tag");
  for (const FaceHandle f : mesh.faces()) mesh.property(tag, f) = f.idx();
  const auto disk = grow_disk(mesh, FaceHandle(100), 200);
  const FaceReplacement edit = make_edit(mesh, disk, Fill::fan);
  Mesh result;
  const ReplacedMesh r = replace_faces(mesh, edit, result);
  OpenMesh::FPropHandleT<int> copied;
  REQUIRE(result.get_property_handle(copied, "tag"));
  std::size_t moved = 0;
  for (const FaceHandle f : mesh.faces()) {
    const FaceHandle g = r.face(f);
    if (!g.is_valid()) continue;
    moved += g != f;
    CHECK(result.property(copied, g) == f.idx());
  }
  CHECK(moved > 0);
  CHECK(connectivity_problem(result).empty());
}

TEST_CASE("mesh_edit: bad edits throw, naming a point, and leave target and result alone") {
  ShapeOptions options;
  options.sampling = Sampling::random;
  options.faces = 2000;
  const Mesh mesh = blend_box({}, options).mesh;
  const Mesh before(mesh);
  const int n = static_cast<int>(mesh.n_vertices());
  const auto disk = grow_disk(mesh, FaceHandle(50), 30);
  const auto c = corners(mesh, FaceHandle(700));  // a face outside the disk

  const auto geometry_error = [&](const FaceReplacement& edit, const std::string& what) {
    Mesh result;
    INFO(what);
    CHECK_THROWS_WITH(replace_faces(mesh, edit, result),
                      Catch::Contains("at (") && Catch::Contains(what));
    CHECK(result.n_vertices() == 0);
    CHECK(result.n_faces() == 0);
    CHECK(identical(mesh, before));
    Mesh in_place(mesh);
    CHECK_THROWS_AS(replace_faces_in_place(in_place, edit), GeometryError);
    CHECK(identical(in_place, before));
    CHECK_THROWS_WITH(plan_replace_faces(mesh, edit), Catch::Contains(what));
  };
  const auto invalid = [&](const FaceReplacement& edit) {
    Mesh result;
    CHECK_THROWS_AS(replace_faces(mesh, edit, result), ArgumentError);
    CHECK(result.n_faces() == 0);
    CHECK(identical(mesh, before));
    Mesh in_place(mesh);
    CHECK_THROWS_AS(replace_faces_in_place(in_place, edit), ArgumentError);
    CHECK(identical(in_place, before));
    CHECK_THROWS_AS(plan_replace_faces(mesh, edit), ArgumentError);
  };

  FaceReplacement edit;
  edit.new_points = {Vec3(9, 9, 9)};
  edit.new_triangles = {{c[0], c[1], n}};  // c0 -> c1 already has a face
  geometry_error(edit, "directed edge is used twice");
  edit.new_triangles = {{c[1], c[0], n}};  // a third face on an interior edge
  geometry_error(edit, "directed edge is used twice");
  edit.new_points = {Vec3(9, 9, 9), Vec3(9, 9, 8)};
  edit.new_triangles = {{c[0], n, n + 1}};  // touches the closed fan of c0 at a vertex only
  geometry_error(edit, "more than one fan");
  edit.new_triangles = {{c[0], n, n}};
  geometry_error(edit, "repeats a vertex");

  FaceReplacement flipped = make_edit(mesh, disk, Fill::same_triangles);
  std::swap(flipped.new_triangles[7][0], flipped.new_triangles[7][1]);
  geometry_error(flipped, "directed edge is used twice");
  FaceReplacement twice = make_edit(mesh, disk, Fill::same_triangles);
  twice.new_triangles.push_back(twice.new_triangles[3]);
  geometry_error(twice, "directed edge is used twice");
  FaceReplacement partial = make_edit(mesh, disk, Fill::fan);
  partial.new_triangles.erase(partial.new_triangles.begin() + 2);  // the fan leaves a gap
  CHECK_NOTHROW([&] {
    Mesh r;
    replace_faces(mesh, partial, r);
  }());  // a hole is fine...
  partial.new_triangles.erase(partial.new_triangles.begin() +
                              5);  // ...two gaps at the centre are not
  geometry_error(partial, "more than one fan");

  FaceReplacement range;
  range.new_triangles = {{c[0], c[1], n}};  // no new point n
  invalid(range);
  range.new_triangles = {{c[0], -1, c[2]}};
  invalid(range);
  FaceReplacement removed;
  removed.removed = {FaceHandle(static_cast<int>(mesh.n_faces()))};
  invalid(removed);
  removed.removed = {FaceHandle(3), FaceHandle(4), FaceHandle(3)};
  invalid(removed);
  Mesh full(mesh);
  CHECK_THROWS_AS(replace_faces(mesh, FaceReplacement{}, full), ArgumentError);
  CHECK_THROWS_AS(replace_faces(full, FaceReplacement{}, full), ArgumentError);
}

TEST_CASE("mesh_edit: an empty edit copies the target exactly") {
  for (const NamedShape& shape : shapes(5)) {
    INFO(shape.name);
    Mesh result;
    const ReplacedMesh r = replace_faces(shape.mesh, FaceReplacement{}, result);
    CHECK(identical(result, shape.mesh));
    CHECK(r.new_faces.empty());
    CHECK(r.vertices.changes.empty());
    CHECK(r.edges.changes.empty());
    CHECK(r.faces.changes.empty());
    CHECK(connectivity_problem(result).empty());
    Mesh in_place(shape.mesh);
    replace_faces_in_place(in_place, FaceReplacement{});
    CHECK(identical(in_place, shape.mesh));
  }
}

TEST_CASE("mesh_edit: the connectivity check finds a broken mesh") {
  ShapeOptions options;
  options.faces = 500;
  Mesh mesh = blend_box({}, options).mesh;
  REQUIRE(connectivity_problem(mesh).empty());
  Mesh broken(mesh);
  broken.set_halfedge_handle(
      VertexHandle(0), broken.opposite_halfedge_handle(broken.halfedge_handle(VertexHandle(0))));
  CHECK(!connectivity_problem(broken).empty());
  Mesh unlinked(mesh);
  const HalfedgeHandle h(10);
  unlinked.set_next_halfedge_handle(
      h, unlinked.next_halfedge_handle(unlinked.next_halfedge_handle(h)));
  CHECK(!connectivity_problem(unlinked).empty());
}

TEST_CASE("mesh_edit: an isolated vertex at the end of the arrays moves into a hole intact") {
  ShapeOptions options;
  options.sampling = Sampling::random;
  options.faces = 4000;
  Mesh mesh = blend_box({}, options).mesh;
  const Vec3 lonely(7, 8, 9);
  mesh.add_vertex(lonely);  // no face uses it: it has no halfedge
  const auto disk = grow_disk(mesh, FaceHandle(1234), 300);
  REQUIRE(interior_vertices(mesh, disk).size() > 1);
  Mesh fanned;
  const ReplacedMesh r = replace_faces(mesh, make_edit(mesh, disk, Fill::fan), fanned);
  const VertexHandle moved = r.vertex(VertexHandle(static_cast<int>(mesh.n_vertices()) - 1));
  REQUIRE(moved.is_valid());
  CHECK(moved.idx() < static_cast<int>(mesh.n_vertices()) - 1);
  CHECK(fanned.point(moved) == lonely);
  CHECK(!fanned.halfedge_handle(moved).is_valid());
  CHECK(validate(fanned).isolated_vertices == 1);
  CHECK(validate(fanned).manifold);
}
