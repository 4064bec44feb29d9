#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "geom/mesh/errors.h"
#include "geom/mesh/io.h"
#include "geom/mesh/validate.h"

using namespace fishbone::geom;

namespace {

using Strings = std::vector<std::string>;

LoadedMesh load_off(const std::string& text) {
  return read_mesh_from_string(text, MeshFormat::off, "test.off");
}

// OFF text of a regular tetrahedron (outward faces) plus extra vertices and faces.
std::string tetrahedron_off(const std::string& extra_vertices = "", int extra_vertex_count = 0,
                            const std::string& extra_faces = "", int extra_face_count = 0,
                            const std::string& last_face = "3 1 2 3\n") {
  return "OFF\n" + std::to_string(4 + extra_vertex_count) + " " +
         std::to_string(4 + extra_face_count) + " 0\n" + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n" +
         extra_vertices + "3 0 2 1\n3 0 1 3\n3 0 3 2\n" + last_face + extra_faces;
}

// A torus grid of n x m quads, each split into two triangles: closed, genus 1.
IndexedTriangles torus(int n, int m) {
  IndexedTriangles torus;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      torus.points.emplace_back((2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u),
                                std::sin(v));
    }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      torus.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      torus.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return torus;
}

std::uint64_t below(std::mt19937_64& engine, std::uint64_t bound) {
  return engine() % bound;
}

}  // namespace

TEST_CASE("validate: a clean closed mesh has no warnings and the expected topology") {
  const LoadedMesh loaded = load_off(tetrahedron_off());
  CHECK(loaded.warnings.empty());
  const ValidationReport& report = loaded.report;
  CHECK(report.vertices == 4);
  CHECK(report.faces == 4);
  CHECK(report.edges == 6);
  CHECK(report.euler_characteristic == 2);
  CHECK(report.genus == 0);
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.components == 1);
  CHECK(report.boundary_loops == 0);
}

TEST_CASE("validate: non-manifold edges: a fin and a flipped face, faces dropped") {
  // A third face on edge 0-1 (a fin): dropped, its lone vertex goes with it.
  const LoadedMesh fin = load_off(tetrahedron_off("0.5 -1 0\n", 1, "3 0 1 4\n", 1));
  CHECK(fin.warnings ==
        Strings{"1 non-manifold edge (faces dropped: 1)", "1 isolated vertex removed"});
  CHECK(fin.report.non_manifold_edges == 1);
  CHECK(fin.report.faces_dropped == 1);
  CHECK(fin.report.closed);
  // The last face runs the wrong way round: all three of its edges are inconsistent.
  const LoadedMesh flipped = load_off(tetrahedron_off("", 0, "", 0, "3 1 3 2\n"));
  CHECK(flipped.warnings ==
        Strings{"3 non-manifold edges (faces dropped: 1)", "1 hole (boundary loop of 3 edges)"});
  CHECK(flipped.mesh.n_faces() == 3);
  CHECK(!flipped.report.closed);
  CHECK(validate(flipped.mesh).manifold);
}

TEST_CASE("validate: a non-manifold vertex is split into one vertex per fan") {
  // Two tetrahedra sharing only vertex 0.
  const std::string text =
      "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
      "3 0 5 4\n3 0 4 6\n3 0 6 5\n3 4 5 6\n";
  const LoadedMesh loaded = load_off(text);
  CHECK(loaded.warnings ==
        Strings{"1 non-manifold vertex (split by fan: 1 vertex added)", "2 components"});
  CHECK(loaded.mesh.n_vertices() == 8);
  CHECK(loaded.mesh.point(VertexHandle(7)) == Vec3(0, 0, 0));
  CHECK(loaded.report.closed);
  CHECK(loaded.report.genus == 0);
  CHECK(loaded.report.euler_characteristic == 4);
  // A bowtie of two triangles: open, so two holes as well.
  const LoadedMesh bowtie =
      load_off("OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n");
  CHECK(bowtie.warnings == Strings{"1 non-manifold vertex (split by fan: 1 vertex added)",
                                   "2 holes (boundary loops of 3 and 3 edges)", "2 components"});
}

TEST_CASE("validate: degenerate faces (repeated index, zero area) are removed") {
  // Vertex 4 is the exact midpoint of edge 0-1: face 0 4 1 has zero area.
  const LoadedMesh loaded = load_off(tetrahedron_off("0.5 0 0\n", 1, "3 0 4 1\n3 2 2 3\n", 2));
  CHECK(loaded.warnings == Strings{"2 degenerate faces removed", "1 isolated vertex removed"});
  CHECK(loaded.report.degenerate_faces == 2);
  CHECK(loaded.mesh.n_faces() == 4);
  CHECK(loaded.report.closed);
}

TEST_CASE("validate: holes are reported with their boundary loop lengths") {
  // A square of 2 triangles with a square hole: an annulus of 8 triangles.
  const std::string annulus =
      "OFF\n8 8 0\n0 0 0\n3 0 0\n3 3 0\n0 3 0\n1 1 0\n2 1 0\n2 2 0\n1 2 0\n"
      "3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";
  const LoadedMesh loaded = load_off(annulus);
  CHECK(loaded.warnings == Strings{"2 holes (boundary loops of 4 and 4 edges)"});
  CHECK(loaded.report.boundary_loop_edges == std::vector<int>{4, 4});
  CHECK(loaded.report.genus == 0);
  CHECK(loaded.report.euler_characteristic == 0);
  const LoadedMesh open = load_off(tetrahedron_off("", 0, "", -1, ""));
  CHECK(open.warnings == Strings{"1 hole (boundary loop of 3 edges)"});
  CHECK(open.report.genus == 0);
}

TEST_CASE("validate: two components and an isolated vertex") {
  const std::string two =
      "OFF\n9 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n9 9 9\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n";
  const LoadedMesh loaded = load_off(two);
  CHECK(loaded.warnings == Strings{"1 isolated vertex removed", "2 components"});
  CHECK(loaded.report.components == 2);
  CHECK(loaded.report.isolated_vertices == 1);
  CHECK(loaded.mesh.n_vertices() == 8);
  CHECK(loaded.report.closed);
}

TEST_CASE("validate: an empty mesh and a mesh without faces say so") {
  CHECK(load_off("OFF\n0 0 0\n").warnings == Strings{"no faces"});
  CHECK(load_off("OFF\n2 0 0\n0 0 0\n1 1 1\n").warnings ==
        Strings{"2 isolated vertices removed", "no faces"});
}

TEST_CASE("validate: meshes built in code") {
  const BuiltMesh built = build_mesh(torus(12, 7));
  CHECK(validation_warnings(built.report).empty());
  ValidationReport report = validate(built.mesh);
  CHECK(report.closed);
  CHECK(report.genus == 1);
  CHECK(report.euler_characteristic == 0);
  CHECK(report.edges == 3 * 12 * 7);
  CHECK(!report.repaired);

  // OpenMesh can hold a non-manifold vertex, a zero-area face and an isolated vertex.
  Mesh mesh;
  VertexHandle v[8];
  const Vec3 points[8] = {{0, 0, 0},   {1, 0, 0}, {1, 1, 0}, {-1, 0, 0},
                          {-1, -1, 0}, {2, 0, 0}, {3, 0, 0}, {9, 9, 9}};
  for (int i = 0; i < 8; ++i) v[i] = mesh.add_vertex(points[i]);
  mesh.add_face(v[0], v[1], v[2]);
  mesh.add_face(v[0], v[3], v[4]);
  mesh.add_face(v[1], v[5], v[6]);  // collinear: zero area
  report = validate(mesh);
  CHECK(report.non_manifold_vertices == 2);  // 0 and 1 both join two fans
  CHECK(!report.manifold);
  CHECK(validation_warnings(report) == Strings{"2 non-manifold vertices",
                                               "1 degenerate face (zero area)", "1 isolated vertex",
                                               "3 holes (boundary loops of 3, 3 and 3 edges)"});
}

TEST_CASE("validate: build_mesh rejects indices out of range") {
  IndexedTriangles bad;
  bad.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  bad.triangles = {{0, 1, 3}};
  CHECK_THROWS_AS(build_mesh(bad), GeometryError);
}

TEST_CASE("validate: a shuffled closed torus is rebuilt whole, whatever the face order") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    std::mt19937_64 engine(seed);
    IndexedTriangles input = torus(9 + static_cast<int>(seed), 5 + static_cast<int>(seed));
    for (std::size_t i = input.triangles.size(); i > 1; --i)
      std::swap(input.triangles[i - 1], input.triangles[below(engine, i)]);
    for (auto& triangle : input.triangles)  // rotate corners: same orientation
      std::rotate(triangle.begin(), triangle.begin() + below(engine, 3), triangle.end());
    const BuiltMesh built = build_mesh(input);
    INFO("seed " << seed);
    CHECK(validation_warnings(built.report).empty());
    CHECK(static_cast<std::size_t>(built.report.faces) == input.triangles.size());
    CHECK(built.report.genus == 1);
    CHECK(built.report.closed);
  }
}

TEST_CASE("validate: random triangle soups always become a valid 2-manifold") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    std::mt19937_64 engine(seed);
    IndexedTriangles soup;
    const int vertices = 4 + static_cast<int>(below(engine, 12));
    for (int v = 0; v < vertices; ++v)
      soup.points.emplace_back(static_cast<double>(below(engine, 5)),
                               static_cast<double>(below(engine, 5)),
                               static_cast<double>(below(engine, 5)));
    const int faces = 1 + static_cast<int>(below(engine, 40));
    for (int f = 0; f < faces; ++f)
      soup.triangles.push_back({static_cast<int>(below(engine, std::uint64_t(vertices))),
                                static_cast<int>(below(engine, std::uint64_t(vertices))),
                                static_cast<int>(below(engine, std::uint64_t(vertices)))});
    const BuiltMesh built = build_mesh(soup);
    INFO("seed " << seed);
    const ValidationReport check = validate(built.mesh);
    CHECK(check.manifold);
    CHECK(check.degenerate_faces == 0);
    CHECK(check.isolated_vertices == 0);
    CHECK(built.report.faces + built.report.faces_dropped + built.report.degenerate_faces == faces);
    // build_mesh's topology fields (computed from its analysis) are validate's on the Mesh.
    CHECK(built.report.vertices == check.vertices);
    CHECK(built.report.edges == check.edges);
    CHECK(built.report.faces == check.faces);
    CHECK(built.report.boundary_loop_edges == check.boundary_loop_edges);
    CHECK(built.report.components == check.components);
    CHECK(built.report.genus == check.genus);
    CHECK(built.report.euler_characteristic == check.euler_characteristic);
    CHECK(built.report.manifold == check.manifold);
    CHECK(built.report.closed == check.closed);
    // Rebuilding the repaired mesh finds nothing more to repair: every face survives.
    IndexedTriangles again;
    for (auto vertex : built.mesh.vertices()) again.points.push_back(built.mesh.point(vertex));
    for (auto face : built.mesh.faces()) {
      std::array<int, 3> corners{};
      int k = 0;
      for (auto vertex : built.mesh.fv_range(face))
        corners[static_cast<std::size_t>(k++)] = vertex.idx();
      again.triangles.push_back(corners);
    }
    const BuiltMesh rebuilt = build_mesh(again);
    // Giving up the arrays (their points become the Mesh's when every vertex stays) builds the
    // same Mesh.
    for (const IndexedTriangles* input : {&soup, &again}) {
      IndexedTriangles copy = *input;
      const BuiltMesh by_copy = build_mesh(*input);
      const BuiltMesh by_move = build_mesh(std::move(copy));
      REQUIRE(by_move.mesh.n_vertices() == by_copy.mesh.n_vertices());
      REQUIRE(by_move.mesh.n_faces() == by_copy.mesh.n_faces());
      for (auto vertex : by_copy.mesh.vertices())
        CHECK(by_move.mesh.point(vertex) == by_copy.mesh.point(vertex));
      for (auto halfedge : by_copy.mesh.halfedges())
        CHECK(by_move.mesh.to_vertex_handle(halfedge) == by_copy.mesh.to_vertex_handle(halfedge));
      CHECK(by_move.warnings == by_copy.warnings);
    }
    CHECK(rebuilt.report.faces == built.report.faces);
    CHECK(rebuilt.report.vertices == built.report.vertices);
    CHECK(rebuilt.report.non_manifold_edges + rebuilt.report.non_manifold_vertices +
              rebuilt.report.faces_dropped ==
          0);
  }
}

namespace {

// The same points and faces (corners in the order build_mesh gave them) added one by one with
// OpenMesh's add_face: the structure build_mesh promises to make.
Mesh rebuilt_by_add_face(const Mesh& mesh) {
  Mesh reference;
  for (auto vertex : mesh.vertices()) reference.add_vertex(mesh.point(vertex));
  for (auto face : mesh.faces()) {
    std::vector<VertexHandle> corners;
    for (auto vertex : mesh.fv_range(face)) corners.push_back(vertex);
    REQUIRE(reference.add_face(corners).is_valid());
  }
  return reference;
}

// Every connectivity record of the two meshes, element by element.
void check_same_structure(const Mesh& built, const Mesh& reference) {
  REQUIRE(built.n_vertices() == reference.n_vertices());
  REQUIRE(built.n_edges() == reference.n_edges());
  REQUIRE(built.n_faces() == reference.n_faces());
  int differences = 0;
  for (std::size_t v = 0; v < built.n_vertices(); ++v) {
    const VertexHandle vertex(static_cast<int>(v));
    differences += built.halfedge_handle(vertex) != reference.halfedge_handle(vertex);
    differences += built.point(vertex) != reference.point(vertex);
  }
  for (std::size_t h = 0; h < built.n_halfedges(); ++h) {
    const HalfedgeHandle halfedge(static_cast<int>(h));
    differences += built.to_vertex_handle(halfedge) != reference.to_vertex_handle(halfedge);
    differences += built.face_handle(halfedge) != reference.face_handle(halfedge);
    differences += built.next_halfedge_handle(halfedge) != reference.next_halfedge_handle(halfedge);
    differences += built.prev_halfedge_handle(halfedge) != reference.prev_halfedge_handle(halfedge);
  }
  for (std::size_t f = 0; f < built.n_faces(); ++f) {
    const FaceHandle face(static_cast<int>(f));
    differences += built.halfedge_handle(face) != reference.halfedge_handle(face);
  }
  CHECK(differences == 0);
}

}  // namespace

TEST_CASE("validate: build_mesh makes the halfedge structure OpenMesh's add_face makes") {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    INFO("seed " << seed);
    std::mt19937_64 engine(seed);
    // Random soups: fins, flipped faces and split vertices, repaired.
    IndexedTriangles soup;
    const int vertices = 4 + static_cast<int>(below(engine, 30));
    for (int v = 0; v < vertices; ++v)
      soup.points.emplace_back(static_cast<double>(below(engine, 7)),
                               static_cast<double>(below(engine, 7)),
                               static_cast<double>(below(engine, 7)));
    const int faces = 1 + static_cast<int>(below(engine, 120));
    for (int f = 0; f < faces; ++f)
      soup.triangles.push_back({static_cast<int>(below(engine, std::uint64_t(vertices))),
                                static_cast<int>(below(engine, std::uint64_t(vertices))),
                                static_cast<int>(below(engine, std::uint64_t(vertices)))});
    const BuiltMesh from_soup = build_mesh(soup);
    check_same_structure(from_soup.mesh, rebuilt_by_add_face(from_soup.mesh));
    // A shuffled torus with faces missing: patches that meet late and are re-linked.
    IndexedTriangles holes = torus(8 + static_cast<int>(seed % 5), 6 + static_cast<int>(seed % 4));
    for (std::size_t i = holes.triangles.size(); i > 1; --i)
      std::swap(holes.triangles[i - 1], holes.triangles[below(engine, i)]);
    holes.triangles.resize(holes.triangles.size() - below(engine, holes.triangles.size() / 3));
    const BuiltMesh from_holes = build_mesh(holes);
    check_same_structure(from_holes.mesh, rebuilt_by_add_face(from_holes.mesh));
  }
}

namespace {

void check_same_report(const ValidationReport& fast, const ValidationReport& general) {
  CHECK(fast.vertices == general.vertices);
  CHECK(fast.faces == general.faces);
  CHECK(fast.edges == general.edges);
  CHECK(fast.boundary_loops == general.boundary_loops);
  CHECK(fast.boundary_loop_edges == general.boundary_loop_edges);
  CHECK(fast.components == general.components);
  CHECK(fast.euler_characteristic == general.euler_characteristic);
  CHECK(fast.genus == general.genus);
  CHECK(fast.closed == general.closed);
  CHECK(fast.manifold == general.manifold);
  CHECK(fast.degenerate_faces == general.degenerate_faces);
  CHECK(fast.non_manifold_edges == general.non_manifold_edges);
  CHECK(fast.non_manifold_vertices == general.non_manifold_vertices);
  CHECK(fast.isolated_vertices == general.isolated_vertices);
  CHECK(fast.faces_dropped == general.faces_dropped);
  CHECK(fast.vertex_copies == general.vertex_copies);
  CHECK(fast.repaired == general.repaired);
}

// `extra`'s triangles appended to `base`, its vertex `shared` glued onto base's vertex `onto`
// (its other points appended): the two meet at one vertex.
IndexedTriangles glued(IndexedTriangles base, const IndexedTriangles& extra, int shared, int onto) {
  std::vector<int> index(extra.points.size());
  for (std::size_t v = 0; v < extra.points.size(); ++v) {
    if (static_cast<int>(v) == shared) {
      index[v] = onto;
      continue;
    }
    index[v] = static_cast<int>(base.points.size());
    base.points.push_back(extra.points[v]);
  }
  for (const auto& t : extra.triangles)
    base.triangles.push_back({index[static_cast<std::size_t>(t[0])],
                              index[static_cast<std::size_t>(t[1])],
                              index[static_cast<std::size_t>(t[2])]});
  return base;
}

IndexedTriangles tetrahedron(double offset) {
  IndexedTriangles tetrahedron;
  tetrahedron.points = {Vec3(offset, 0, 0), Vec3(offset + 1, 0, 0), Vec3(offset, 1, 0),
                        Vec3(offset, 0, 1)};
  tetrahedron.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return tetrahedron;
}

}  // namespace

TEST_CASE("validate: the clean-mesh fast path builds what the general path builds") {
  // build_mesh pairs the halfedges of a clean input vertex by vertex and skips the general
  // analysis (edge numbering, face dropping, fan splitting); an input with a non-manifold edge
  // or vertex goes the general way. Both must give the same Mesh, record by record, the same
  // report and warnings, on clean input, input that is clean but for degenerate faces and
  // isolated vertices, and input with each kind of defect.
  const auto compare = [](const IndexedTriangles& input, int non_manifold_vertices) {
    const BuiltMesh fast = build_mesh(input);
    const BuiltMesh general = detail::build_mesh_general(input);
    check_same_structure(fast.mesh, general.mesh);
    check_same_structure(fast.mesh, rebuilt_by_add_face(fast.mesh));
    check_same_report(fast.report, general.report);
    CHECK(fast.warnings == general.warnings);
    CHECK(fast.report.non_manifold_vertices == non_manifold_vertices);
    IndexedTriangles copy = input;
    const BuiltMesh moved = build_mesh(std::move(copy));
    check_same_structure(moved.mesh, general.mesh);
  };
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    INFO("seed " << seed);
    std::mt19937_64 engine(seed);
    IndexedTriangles clean = torus(7 + static_cast<int>(seed % 5), 5 + static_cast<int>(seed % 3));
    for (std::size_t i = clean.triangles.size(); i > 1; --i)
      std::swap(clean.triangles[i - 1], clean.triangles[below(engine, i)]);
    for (auto& triangle : clean.triangles)
      std::rotate(triangle.begin(), triangle.begin() + below(engine, 3), triangle.end());
    {
      INFO("closed torus");
      compare(clean, 0);
    }
    {
      INFO("a strip of the torus cut away: one boundary loop pair, no defect");
      IndexedTriangles strip = torus(8, 6);
      strip.triangles.resize(strip.triangles.size() - 12);  // the last ring of quads
      compare(strip, 0);
    }
    {
      INFO("degenerate faces and isolated vertices besides a clean torus");
      IndexedTriangles untidy = clean;
      untidy.points.push_back(Vec3(9, 9, 9));  // isolated
      untidy.triangles.insert(untidy.triangles.begin() + static_cast<long>(below(engine, 5)),
                              {0, 0, 1});  // repeated index
      untidy.points.push_back(untidy.points[0] * 2);
      untidy.triangles.push_back({0, 1, 0});
      compare(untidy, 0);
    }
    {
      INFO("two closed fans at one vertex (a tetrahedron glued on by a vertex)");
      compare(glued(clean, tetrahedron(10), 0, static_cast<int>(below(engine, 20))), 1);
    }
    {
      INFO("a closed fan and an open one at one vertex");
      IndexedTriangles open = tetrahedron(10);
      open.triangles.pop_back();  // the face away from vertex 0: vertex 0 keeps a closed fan
      IndexedTriangles open_at_glue = tetrahedron(10);
      open_at_glue.triangles.erase(open_at_glue.triangles.begin());  // vertex 0's fan opens
      compare(glued(clean, open_at_glue, 0, 3), 1);
      compare(glued(clean, open, 1, 3), 1);
    }
    {
      INFO("two open fans at one vertex, and one fan with a flipped face");
      IndexedTriangles a = tetrahedron(0), b = tetrahedron(10);
      a.triangles.erase(a.triangles.begin());
      b.triangles.erase(b.triangles.begin() + 1);
      compare(glued(a, b, 0, 0), 1);
      IndexedTriangles flipped = clean;
      std::swap(flipped.triangles[seed][1], flipped.triangles[seed][2]);
      compare(flipped,
              static_cast<int>(detail::build_mesh_general(flipped).report.non_manifold_vertices));
    }
    {
      INFO("a fin: a third face on an edge of the torus");
      IndexedTriangles fin = clean;
      const Triangle& t = fin.triangles[seed];
      fin.points.push_back(Vec3(5, 5, 5));
      fin.triangles.push_back({t[0], t[1], static_cast<int>(fin.points.size()) - 1});
      compare(fin, static_cast<int>(detail::build_mesh_general(fin).report.non_manifold_vertices));
    }
    {
      INFO("a random soup");
      IndexedTriangles soup;
      const int vertices = 4 + static_cast<int>(below(engine, 20));
      for (int v = 0; v < vertices; ++v)
        soup.points.emplace_back(static_cast<double>(below(engine, 7)),
                                 static_cast<double>(below(engine, 7)),
                                 static_cast<double>(below(engine, 7)));
      for (int f = 0; f < 1 + static_cast<int>(below(engine, 30)); ++f)
        soup.triangles.push_back({static_cast<int>(below(engine, std::uint64_t(vertices))),
                                  static_cast<int>(below(engine, std::uint64_t(vertices))),
                                  static_cast<int>(below(engine, std::uint64_t(vertices)))});
      compare(soup,
              static_cast<int>(detail::build_mesh_general(soup).report.non_manifold_vertices));
    }
  }
}
