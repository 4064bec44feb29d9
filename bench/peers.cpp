// fishbone side by side with CGAL (issue 15, part 2; docs/benchmarks.md has the figures).
//
// 1. Feature regions. The same sharp edges as the example scripts repair (examples/
//    fandisk_edges.fish, examples/anchor_edges.fish, and an aliased generated crease with random
//    and with decimated sampling), three meshes each, measured against the ground truth:
//      input     the aliased part;
//      CGAL      Polygon_mesh_processing::isotropic_remeshing of the part's faces within the
//                grid's half-width w of the edge, the edges detect_sharp_edges finds (60 degrees
//                unless --sharp-angle) constrained, its target edge length searched so that the
//                band holds as many vertices as fishbone's result;
//      fishbone  the example's repair (edge_patch of examples/real_edges.fish, stitched).
//    Figures: compare() (geom/metrics/compare.h) of the whole mesh and of the band within w/2
//    of the edge's true line (the examples' band), and triangle_quality over the faces whose
//    centroid lies in that band. With --out DIR, each region under specular shading, input |
//    CGAL | fishbone side by side (DIR/peers_<case>.png).
// 2. Rib cutting: the same 200 ribs (reach 0.4) of a random crease of 10k to 1M faces by
//    fishbone's local tracing (geom/method/ribs, a prebuilt FaceLocator) and by CGAL's
//    Polygon_mesh_slicer (its AABB tree of edges built once; per rib, the slice through the
//    rib's plane and the choice of the polyline through the rib's origin). Processor time.
//
//   bench_peers [repository = .] [--out DIR] [--sharp-angle DEG] [--ribs-only | --regions-only]
//
// --sharp-angle: detect_sharp_edges' threshold for CGAL's constraints (default 60 degrees, the
// project's "sharp", data/README.md).
//
// Prints figures; asserts nothing (exit 1 only when a step fails).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench/peers_cgal.h"
#include "geom/mesh/io_detail.h"
#include "geom/mesh/validate.h"
#include "geom/method/backbone.h"
#include "geom/method/face_locator.h"
#include "geom/method/ribs.h"
#include "geom/metrics/compare.h"
#include "geom/metrics/metrics.h"
#include "geom/render/render.h"
#include "geom/shapes/shapes.h"
#include "lang/diagnostics.h"
#include "lang/interpreter.h"
#include "lang/modules.h"
#include "stdlib/objects.h"
#include "stdlib/stdlib.h"

namespace {

using namespace fishbone;
using geom::Mesh;
using geom::Vec3;

double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

peers::Soup soup_of(const Mesh& mesh) {
  const geom::IndexedTriangles arrays = geom::io_detail::mesh_arrays(mesh);
  peers::Soup soup;
  soup.points.reserve(arrays.points.size());
  for (const Vec3& p : arrays.points) soup.points.push_back({p[0], p[1], p[2]});
  soup.triangles = arrays.triangles;
  return soup;
}

Mesh mesh_of(const peers::Soup& soup) {
  geom::IndexedTriangles arrays;
  for (const peers::Point& p : soup.points) arrays.points.emplace_back(p[0], p[1], p[2]);
  arrays.triangles = soup.triangles;
  geom::BuiltMesh built = geom::build_mesh(arrays);
  const geom::ValidationReport& r = built.report;
  if (r.degenerate_faces || r.non_manifold_edges || r.non_manifold_vertices ||
      r.isolated_vertices || r.faces_dropped || r.vertex_copies)
    std::fprintf(stderr,
                 "bench_peers: CGAL's result: %d degenerate faces, %d non-manifold edges, %d "
                 "non-manifold vertices, %d isolated vertices (repaired to build the mesh)\n",
                 r.degenerate_faces, r.non_manifold_edges, r.non_manifold_vertices,
                 r.isolated_vertices);
  return built.mesh;
}

// Distance from p to the polyline, or infinity where p lies beyond its ends (past the plane
// through an end point orthogonal to the end segment), as compare()'s `near` reads a polyline.
double distance_within_ends(const Vec3& p, const std::vector<Vec3>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec3 d = line[i + 1] - line[i];
    double t = OpenMesh::dot(p - line[i], d) / OpenMesh::dot(d, d);
    if ((i == 0 && t < 0) || (i + 2 == line.size() && t > 1)) continue;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, (p - (line[i] + t * d)).norm());
  }
  return best;
}

// Distance from p to the polyline, ends included.
double distance_to(const Vec3& p, const std::vector<Vec3>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec3 d = line[i + 1] - line[i];
    const double t = std::clamp(OpenMesh::dot(p - line[i], d) / OpenMesh::dot(d, d), 0.0, 1.0);
    best = std::min(best, (p - (line[i] + t * d)).norm());
  }
  return best;
}

Vec3 centroid(const Mesh& mesh, geom::FaceHandle face) {
  Vec3 sum(0, 0, 0);
  for (auto v : mesh.fv_range(face)) sum += mesh.point(v);
  return sum / 3.0;
}

std::size_t band_vertices(const Mesh& mesh, const std::vector<Vec3>& line, double radius) {
  std::size_t count = 0;
  for (auto v : mesh.vertices())
    if (distance_within_ends(mesh.point(v), line) <= radius) ++count;
  return count;
}

std::vector<geom::FaceHandle> band_faces(const Mesh& mesh, const std::vector<Vec3>& line,
                                         double radius) {
  std::vector<geom::FaceHandle> faces;
  for (auto f : mesh.faces())
    if (distance_within_ends(centroid(mesh, f), line) <= radius) faces.push_back(f);
  return faces;
}

// One edge of one part: the input, its ground truth, fishbone's repair, the edge's true line
// (inside the grid's ends) and the grid's half-width.
struct Region {
  std::string name;
  Mesh part, truth, fishbone;
  std::vector<Vec3> line;
  double w = 0;
};

struct Scripted {
  std::string script;                              // file name in examples/, or a name for `text`
  std::string text;                                // the script; empty: read examples/<script>
  std::vector<std::pair<int, std::string>> edges;  // index into the script's `edges`, case name
};

// Evaluates the script's part, truth, results[k], edges[k].line and width(edges[k]) as the
// example scripts define them.
bool load_regions(const std::string& repository, const Scripted& scripted,
                  std::vector<Region>& regions) {
  const std::string folder = repository + "/examples";
  std::string text = scripted.text;
  if (text.empty()) {
    std::ifstream in(folder + "/" + scripted.script);
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  const auto builtins = stdlib::make_builtins();
  lang::MapModuleProvider embedded = stdlib::embedded_modules();
  lang::FolderModuleProvider modules(&embedded);
  lang::InterpreterOptions options;
  options.evaluation.resources.files.allowed = {repository + "/data"};  // --allow-path data
  lang::Interpreter interpreter(*builtins, modules, options);
  lang::Diagnostics diagnostics;
  const auto fail = [&](const std::string& what) {
    std::fprintf(stderr, "bench_peers: %s: %s\n%s", scripted.script.c_str(), what.c_str(),
                 diagnostics.format().c_str());
    return false;
  };
  if (!interpreter.load(scripted.script, text, folder, diagnostics) ||
      !interpreter.check(diagnostics))
    return fail("does not load");
  // The value keeps its mesh alive (a mesh of the cache may be replaced by a later evaluation).
  const auto mesh = [&](const std::string& expression) -> std::shared_ptr<const Mesh> {
    const auto value = interpreter.evaluate(expression, diagnostics);
    const auto object = value ? value->as<stdlib::MeshObject>() : nullptr;
    return object ? std::shared_ptr<const Mesh>(object, &object->mesh()) : nullptr;
  };
  const auto part = mesh("part");
  const auto truth = mesh("truth");
  if (!part || !truth) return fail("no part or truth");
  for (const auto& [k, name] : scripted.edges) {
    const std::string edge = "edges[" + std::to_string(k) + "]";
    const auto result = mesh("results[" + std::to_string(k) + "]");
    const auto line = interpreter.evaluate(edge + ".line", diagnostics);
    const auto w = interpreter.evaluate("width(" + edge + ")", diagnostics);
    if (!result || !line || !w) return fail(edge);
    Region region;
    region.name = name;
    region.part = *part;
    region.truth = *truth;
    region.fishbone = *result;
    for (const lang::Value& point : line->as_list()) {
      const lang::Vector& v = point.as_vector();
      region.line.emplace_back(v[0], v[1], v[2]);
    }
    region.w = w->as_number();
    regions.push_back(std::move(region));
  }
  return true;
}

// An aliased crease (the generated counterpart of the real parts' staircases), repaired as the
// examples repair an edge; its ground truth is the aligned crease, every face in one of the
// two planes.
std::string crease_script(const std::string& sampling) {
  return "use \"real_edges\"\n"
         "part = crease(angle = 90, size = 2, aliased = true, faces = 20000, sampling = \"" +
         sampling +
         "\", seed = 1)\n"
         "truth = crease(angle = 90, size = 2, faces = 200)\n"
         "w = 0.1\n"
         "fn width(edge) = w\n"
         "edges = [{picks = [(-0.9, 0, 0), (0, 0, 0), (0.9, 0, 0)],\n"
         "          line = [(-0.8, 0, 0), (0.8, 0, 0)], ribs = 64}]\n"
         "results = [stitch(part, edge_patch(part, edges[0], w))]\n";
}

struct Measured {
  std::size_t vertices = 0;  // in the band
  geom::Comparison comparison;
  geom::QualityMetrics quality;  // of the faces whose centroid is in the band
};

Measured measure(const Mesh& mesh, const Region& region) {
  geom::CompareOptions options;
  options.band_width = region.w / 2;
  options.near = region.line;
  Measured m;
  m.vertices = band_vertices(mesh, region.line, region.w / 2);
  m.comparison = geom::compare(mesh, region.truth, options);
  m.quality = geom::triangle_quality(mesh, band_faces(mesh, region.line, region.w / 2));
  return m;
}

struct CgalRun {
  Mesh mesh;
  double target = 0;
  std::size_t constrained = 0, region_faces = 0;
  int tries = 0;
  double seconds = 0;  // processor time of the last remeshing
};

// CGAL's remeshing of the part's faces within w of the edge's line, its target edge length
// searched (n ~ L^-2 steps, then bisection) until the band's vertex count matches `vertices`.
CgalRun cgal_region(const Region& region, std::size_t vertices, double sharp_angle) {
  const peers::Soup soup = soup_of(region.part);
  peers::RemeshOptions options;
  options.sharp_angle_degrees = sharp_angle;
  double edge_sum = 0;
  std::size_t edge_count = 0;
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto& tri = soup.triangles[t];
    const auto point = [&](int i) {
      const auto& p = soup.points[static_cast<std::size_t>(i)];
      return Vec3(p[0], p[1], p[2]);
    };
    const Vec3 c = (point(tri[0]) + point(tri[1]) + point(tri[2])) / 3.0;
    if (distance_to(c, region.line) > region.w) continue;
    options.region.push_back(static_cast<int>(t));
    for (int k = 0; k < 3; ++k) {
      edge_sum += (point(tri[static_cast<std::size_t>(k)]) -
                   point(tri[static_cast<std::size_t>((k + 1) % 3)]))
                      .norm();
      ++edge_count;
    }
  }
  CgalRun best;
  best.region_faces = options.region.size();
  std::size_t best_miss = std::numeric_limits<std::size_t>::max();
  double length = edge_sum / static_cast<double>(edge_count);
  double low = 0, high = 0;  // bracket: count(low) > vertices > count(high)
  for (int attempt = 0; attempt < 14; ++attempt) {
    options.target_edge_length = length;
    const double begin = cpu_seconds();
    const peers::RemeshResult result = peers::remesh(soup, options);
    const double seconds = cpu_seconds() - begin;
    Mesh mesh = mesh_of(result.mesh);
    const std::size_t count = band_vertices(mesh, region.line, region.w / 2);
    const std::size_t miss = count > vertices ? count - vertices : vertices - count;
    if (miss < best_miss) {
      best_miss = miss;
      best.mesh = mesh;
      best.target = length;
      best.constrained = result.constrained_edges;
      best.seconds = seconds;
    }
    best.tries = attempt + 1;
    if (miss == 0) break;
    if (count > vertices)
      low = length;
    else
      high = length;
    length = low > 0 && high > 0
                 ? 0.5 * (low + high)
                 : length * std::sqrt(static_cast<double>(count) / static_cast<double>(vertices));
  }
  return best;
}

void print_row(const char* what, const Measured& m) {
  const geom::Comparison& c = m.comparison;
  std::printf(
      "  %-9s band %5zu v %5zu f | angle whole %7.4f band %8.5f (within 1 deg %6.2f%%) | "
      "distance band mean %.2e max %.2e (rel %.2e), whole max rel %.2e | min angle median "
      "%5.2f min %5.2f, aspect median %5.3f max %6.2f\n",
      what, m.vertices, c.band.faces, c.whole.angle.mean, c.band.angle.mean,
      100 * c.band.angle.within_fraction, c.band.distance.mean, c.band.distance.max,
      c.band.distance.relative_max, c.whole.distance.relative_max,
      m.quality.min_angle_degrees.median, m.quality.min_angle_degrees.min,
      m.quality.aspect_ratio.median, m.quality.aspect_ratio.max);
}

// The three meshes of a region, framed around the middle of the edge, seen along the input's
// mean normal there (about the sum of the two sides' normals) tilted along the edge (as
// docs/real-meshes.md's close-ups).
void write_picture(const Region& region, const std::vector<const Mesh*>& meshes,
                   const std::string& path) {
  const Vec3 middle = 0.5 * (region.line.front() + region.line.back());
  const Vec3 along = (region.line.back() - region.line.front()).normalized();
  Vec3 normal(0, 0, 0);
  for (auto f : region.part.faces())
    if ((centroid(region.part, f) - middle).norm() <= region.w) {
      std::array<Vec3, 3> p;
      std::size_t k = 0;
      for (auto v : region.part.fv_range(f))
        if (k < 3) p[k++] = region.part.point(v);
      normal += OpenMesh::cross(p[1] - p[0], p[2] - p[0]);  // twice the area, outward
    }
  geom::RenderOptions options;
  options.width = 360;
  options.height = 270;
  options.view_direction = normal.normalized() + 0.35 * along;
  options.frame = geom::Frame{middle, 1.6 * region.w};
  std::vector<geom::Image> images;
  for (const Mesh* mesh : meshes) images.push_back(geom::render(*mesh, options));
  const std::vector<std::uint8_t> png = geom::encode_png(geom::side_by_side(images));
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
}

bool regions_part(const std::string& repository, const std::string& out, double sharp_angle) {
  std::vector<Region> regions;
  const std::vector<Scripted> scripts = {
      {"crease_random.fish", crease_script("random"), {{0, "crease_random"}}},
      {"crease_decimated.fish", crease_script("decimated"), {{0, "crease_decimated"}}},
      {"fandisk_edges.fish",
       "",
       {{0, "fandisk_end_side"},
        {1, "fandisk_front_low"},
        {2, "fandisk_top_side"},
        {3, "fandisk_step_top"},
        {4, "fandisk_back_top"},
        {5, "fandisk_back_front"}}},
      {"anchor_edges.fish",
       "",
       {{0, "anchor_plate_step"},
        {1, "anchor_beam_inner"},
        {2, "anchor_beam_left"},
        {3, "anchor_beam_right"},
        {4, "anchor_beam_top"}}}};
  for (const Scripted& s : scripts)
    if (!load_regions(repository, s, regions)) return false;
  std::printf(
      "Feature regions: band = within w/2 of the edge's true line; angles in degrees "
      "(area-weighted mean to the ground truth's normal); CGAL: isotropic_remeshing of the faces "
      "within w, detect_sharp_edges(%g degrees) constrained, 3 iterations\n",
      sharp_angle);
  for (const Region& region : regions) {
    const Measured input = measure(region.part, region);
    const Measured fishbone = measure(region.fishbone, region);
    const CgalRun cgal = cgal_region(region, fishbone.vertices, sharp_angle);
    const Measured peer = measure(cgal.mesh, region);
    std::printf(
        "%s (w = %.3f): CGAL target edge length %.5f (%d tries, %.1f ms cpu), %zu region "
        "faces, %zu constrained edges in it; band error fishbone / CGAL = %.3g\n",
        region.name.c_str(), region.w, cgal.target, cgal.tries, 1e3 * cgal.seconds,
        cgal.region_faces, cgal.constrained,
        fishbone.comparison.band.angle.mean / peer.comparison.band.angle.mean);
    print_row("input", input);
    print_row("CGAL", peer);
    print_row("fishbone", fishbone);
    if (!out.empty())
      write_picture(region, {&region.part, &cgal.mesh, &region.fishbone},
                    out + "/peers_" + region.name + ".png");
  }
  return true;
}

// 200 ribs of a random crease along x, reach 0.4, by both.
void ribs_part(std::size_t faces) {
  const geom::Shape shape = geom::crease({90, 2, false}, {faces, geom::Sampling::random, 1});
  const Mesh& mesh = shape.mesh;
  const geom::Backbone backbone =
      geom::make_backbone({Vec3(-0.9, 0.02, 0), Vec3(0, -0.02, 0), Vec3(0.9, 0.01, 0)}, {});
  const geom::CutOptions options{geom::StationSpec::by_count(200), 0.4};
  const int repetitions = 3;

  double begin = cpu_seconds();
  const geom::FaceLocator locator(mesh);
  const double fishbone_index = cpu_seconds() - begin;
  double fishbone_cut = 1e300;
  geom::Ribs ribs;
  for (int r = 0; r < repetitions; ++r) {
    begin = cpu_seconds();
    ribs = geom::cut(mesh, locator, backbone, options);
    fishbone_cut = std::min(fishbone_cut, cpu_seconds() - begin);
  }
  std::size_t traced = 0;
  for (const geom::Rib& rib : ribs.ribs) traced += rib.stats.traced_faces;

  const peers::Soup soup = soup_of(mesh);
  begin = cpu_seconds();
  const peers::Slicer slicer(soup);
  const double cgal_tree = cpu_seconds() - begin;
  double cgal_cut = 1e300, worst_seed = 0;
  std::size_t points = 0, polylines = 0;
  for (int r = 0; r < repetitions; ++r) {
    points = polylines = 0;
    worst_seed = 0;
    begin = cpu_seconds();
    for (const geom::Rib& rib : ribs.ribs) {
      double seed_distance = 0;
      std::size_t sliced = 0;
      const auto line = slicer.slice_through(
          {rib.plane.point[0], rib.plane.point[1], rib.plane.point[2]},
          {rib.plane.normal[0], rib.plane.normal[1], rib.plane.normal[2]},
          {rib.origin[0], rib.origin[1], rib.origin[2]}, &seed_distance, &sliced);
      points += line.size();
      polylines += sliced;
      worst_seed = std::max(worst_seed, seed_distance);
    }
    cgal_cut = std::min(cgal_cut, cpu_seconds() - begin);
  }
  const double n = static_cast<double>(ribs.ribs.size());
  std::printf(
      "%8zu faces | fishbone %8.2f us/rib (index %7.1f ms, %zu faces traced) | CGAL slicer %8.2f "
      "us/rib (tree %7.1f ms, %zu polylines, %zu points kept, origin off by %.1e) | slicer / "
      "fishbone %6.1f; with index and tree amortised over the 200 ribs %5.2f\n",
      mesh.n_faces(), 1e6 * fishbone_cut / n, 1e3 * fishbone_index, traced, 1e6 * cgal_cut / n,
      1e3 * cgal_tree, polylines, points, worst_seed, cgal_cut / fishbone_cut,
      (cgal_cut + cgal_tree) / (fishbone_cut + fishbone_index));
}

}  // namespace

int main(int argc, char** argv) {
  std::string repository = ".", out;
  bool ribs = true, regions = true;
  double sharp_angle = 60;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc)
      out = argv[++i];
    else if (arg == "--sharp-angle" && i + 1 < argc)
      sharp_angle = std::strtod(argv[++i], nullptr);
    else if (arg == "--ribs-only")
      regions = false;
    else if (arg == "--regions-only")
      ribs = false;
    else if (!arg.empty() && arg[0] != '-')
      repository = arg;
    else {
      std::fprintf(stderr,
                   "usage: bench_peers [repository = .] [--out DIR] [--sharp-angle DEG] "
                   "[--ribs-only | --regions-only]\n");
      return 2;
    }
  }
  try {
    if (!out.empty()) std::filesystem::create_directories(out);
    if (regions && !regions_part(repository, out, sharp_angle)) return 1;
    if (ribs) {
      std::printf(
          "Rib cutting: 200 ribs (reach 0.4) across a random crease (size 2, 90 degrees); "
          "processor time, best of 3\n");
      for (std::size_t faces : {10'000u, 100'000u, 1'000'000u}) ribs_part(faces);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bench_peers: %s\n", error.what());
    return 1;
  }
  return 0;
}
