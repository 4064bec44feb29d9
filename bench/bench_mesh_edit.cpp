// Replacing a few thousand faces of a big mesh (geom/stitch/mesh_edit.h) against rebuilding the
// whole mesh from its triangle list (geom/stitch/mesh_assembly.h), against copying the mesh alone,
// and against OpenMesh's delete_face + garbage_collection. Usage: bench_mesh_edit [face budget,
// default 1000000] [replaced faces, default 3000]. The target is a random blend box; the replaced
// faces are a band across the middle of one long edge blend. Two edits: "same size" (the band's
// triangles, its interior vertices replaced by new points at the same places: what a stitch of an
// equally fine patch does) and "grown" (each face split 1-to-3 at its centroid as well: the arrays
// must grow). Prints wall, user and system seconds (getrusage), the best of 5 runs; asserts
// nothing.

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <set>
#include <vector>

#include "geom/mesh/validate.h"
#include "geom/shapes/shapes.h"
#include "geom/stitch/mesh_assembly.h"
#include "geom/stitch/mesh_edit.h"

using namespace fishbone::geom;

namespace {

struct Times {
  double wall = 0, user = 0, system = 0;
};

double seconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

// Runs `setup` (untimed), then `work` (timed), then `teardown` (untimed), 5 times; the best.
Times best_of(const std::function<void()>& setup, const std::function<void()>& work,
              const std::function<void()>& teardown) {
  Times best{1e30, 1e30, 1e30};
  for (int run = 0; run < 5; ++run) {
    setup();
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    const auto start = std::chrono::steady_clock::now();
    work();
    const auto stop = std::chrono::steady_clock::now();
    getrusage(RUSAGE_SELF, &after);
    teardown();
    best.wall = std::min(best.wall, std::chrono::duration<double>(stop - start).count());
    best.user = std::min(best.user, seconds(after.ru_utime) - seconds(before.ru_utime));
    best.system = std::min(best.system, seconds(after.ru_stime) - seconds(before.ru_stime));
  }
  return best;
}

void print(const char* what, const Times& t) {
  std::printf("%-44s %9.1f %9.1f %9.1f\n", what, 1e3 * t.wall, 1e3 * t.user, 1e3 * t.system);
}

// The `count` faces of the +y +z edge blend (along x) nearest to x = 0.
std::vector<FaceHandle> blend_band(const Mesh& mesh, const BlendBoxParams& params,
                                   std::size_t count) {
  const double y = params.size[1] / 2 - params.blend, z = params.size[2] / 2 - params.blend;
  std::vector<std::pair<double, int>> band;
  for (const FaceHandle f : mesh.faces()) {
    const Vec3 c = face_centroid(mesh, f);
    if (c[1] > y && c[2] > z) band.emplace_back(std::abs(c[0]), f.idx());
  }
  std::sort(band.begin(), band.end());
  band.resize(std::min(count, band.size()));
  std::vector<FaceHandle> faces;
  for (const auto& b : band) faces.push_back(FaceHandle(b.second));
  return faces;
}

std::array<int, 3> corners(const Mesh& mesh, FaceHandle f) {
  std::array<int, 3> c{};
  int k = 0;
  for (const VertexHandle v : mesh.fv_range(f)) c[static_cast<std::size_t>(k++)] = v.idx();
  return c;
}

FaceReplacement make_edit(const Mesh& mesh, const std::vector<FaceHandle>& faces, bool grow) {
  FaceReplacement edit;
  edit.removed = faces;
  const std::set<int> region = [&] {
    std::set<int> s;
    for (const FaceHandle f : faces) s.insert(f.idx());
    return s;
  }();
  std::vector<int> renamed;  // interior vertex -> new point
  std::set<int> candidates;
  for (const FaceHandle f : faces)
    for (const int v : corners(mesh, f)) candidates.insert(v);
  for (const int v : candidates) {
    bool inside = true;
    for (const FaceHandle g : mesh.vf_range(VertexHandle(v)))
      inside = inside && region.count(g.idx()) != 0;
    if (inside) {
      renamed.push_back(v);
      edit.new_points.push_back(mesh.point(VertexHandle(v)));
    }
  }
  const int n = static_cast<int>(mesh.n_vertices());
  const auto name = [&](int v) {
    const auto it = std::lower_bound(renamed.begin(), renamed.end(), v);
    return it != renamed.end() && *it == v ? n + static_cast<int>(it - renamed.begin()) : v;
  };
  for (const FaceHandle f : faces) {
    const auto c = corners(mesh, f);
    const std::array<int, 3> t{name(c[0]), name(c[1]), name(c[2])};
    if (!grow) {
      edit.new_triangles.push_back(t);
      continue;
    }
    const int m = n + static_cast<int>(edit.new_points.size());
    edit.new_points.push_back(face_centroid(mesh, f));
    for (std::size_t e = 0; e < 3; ++e) edit.new_triangles.push_back({t[e], t[(e + 1) % 3], m});
  }
  return edit;
}

IndexedTriangles equivalent_soup(const Mesh& mesh, const FaceReplacement& edit) {
  IndexedTriangles soup;
  soup.points.reserve(mesh.n_vertices() + edit.new_points.size());
  for (const VertexHandle v : mesh.vertices()) soup.points.push_back(mesh.point(v));
  soup.points.insert(soup.points.end(), edit.new_points.begin(), edit.new_points.end());
  std::vector<char> removed(mesh.n_faces(), 0);
  for (const FaceHandle f : edit.removed) removed[static_cast<std::size_t>(f.idx())] = 1;
  soup.triangles.reserve(mesh.n_faces() + edit.new_triangles.size());
  for (const FaceHandle f : mesh.faces())
    if (!removed[static_cast<std::size_t>(f.idx())]) soup.triangles.push_back(corners(mesh, f));
  soup.triangles.insert(soup.triangles.end(), edit.new_triangles.begin(), edit.new_triangles.end());
  return soup;
}

void bench_edit(const Mesh& target, const FaceReplacement& edit, const char* name) {
  std::printf("\n%s: %zu faces removed, %zu points and %zu triangles added\n", name,
              edit.removed.size(), edit.new_points.size(), edit.new_triangles.size());
  std::printf("%-44s %9s %9s %9s\n", "ms (best of 5)", "wall", "user", "system");
  std::unique_ptr<Mesh> result;
  ReplacedMesh replaced;
  print("replace_faces",
        best_of([&] { result = std::make_unique<Mesh>(); },
                [&] { replaced = replace_faces(target, edit, *result); }, [&] { result.reset(); }));
  Mesh owned;
  print("replace_faces_in_place (no copy)",
        best_of([&] { owned = target; }, [&] { replaced = replace_faces_in_place(owned, edit); },
                [] {}));
  IndexedTriangles soup;
  print("  building the equivalent triangle list",
        best_of([] {}, [&] { soup = equivalent_soup(target, edit); }, [] {}));
  print("assemble_mesh of the list",
        best_of([&] { result = std::make_unique<Mesh>(); }, [&] { assemble_mesh(soup, *result); },
                [&] { result.reset(); }));
  std::unique_ptr<Mesh> copy;
  print("copy + delete_face + garbage_collection", best_of([] {},
                                                           [&] {
                                                             copy = std::make_unique<Mesh>(target);
                                                             for (const FaceHandle f : edit.removed)
                                                               copy->delete_face(f, true);
                                                             copy->garbage_collection();
                                                           },
                                                           [&] { copy.reset(); }));
  std::printf("  (replace_faces: %zu vertex, %zu edge, %zu face index changes)\n",
              replaced.vertices.changes.size(), replaced.edges.changes.size(),
              replaced.faces.changes.size());
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t budget = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  const std::size_t band = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 3000;
  const BlendBoxParams params;
  ShapeOptions options;
  options.faces = budget;
  options.sampling = Sampling::random;
  options.seed = 1;
  const Mesh target = blend_box(params, options).mesh;
  std::printf("random blend box: %zu faces, %zu vertices\n", target.n_faces(), target.n_vertices());
  std::unique_ptr<Mesh> copy;
  std::printf("%-44s %9s %9s %9s\n", "ms (best of 5)", "wall", "user", "system");
  print("copy alone (Mesh m(target))",
        best_of([] {}, [&] { copy = std::make_unique<Mesh>(target); }, [&] { copy.reset(); }));
  const auto faces = blend_band(target, params, band);
  bench_edit(target, make_edit(target, faces, false), "same size");
  bench_edit(target, make_edit(target, faces, true), "grown");
  return 0;
}
