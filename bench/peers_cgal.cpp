// The CGAL side of bench/peers: see peers_cgal.h. CGAL 5.5 (Debian's libcgal-dev).

#include "bench/peers_cgal.h"

#include <CGAL/AABB_halfedge_graph_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

namespace fishbone::peers {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using VertexIndex = SurfaceMesh::Vertex_index;
using FaceIndex = SurfaceMesh::Face_index;
using EdgeIndex = SurfaceMesh::Edge_index;
using SegmentPrimitive = CGAL::AABB_halfedge_graph_segment_primitive<SurfaceMesh>;
using EdgeTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, SegmentPrimitive>>;
using MeshSlicer = CGAL::Polygon_mesh_slicer<SurfaceMesh, Kernel>;

SurfaceMesh to_surface_mesh(const Soup& soup) {
  SurfaceMesh mesh;
  mesh.reserve(static_cast<SurfaceMesh::size_type>(soup.points.size()),
               static_cast<SurfaceMesh::size_type>(3 * soup.triangles.size() / 2),
               static_cast<SurfaceMesh::size_type>(soup.triangles.size()));
  std::vector<VertexIndex> vertices;
  vertices.reserve(soup.points.size());
  for (const Point& p : soup.points) vertices.push_back(mesh.add_vertex(Point3(p[0], p[1], p[2])));
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto& [a, b, c] = soup.triangles[t];
    const FaceIndex face =
        mesh.add_face(vertices[static_cast<std::size_t>(a)], vertices[static_cast<std::size_t>(b)],
                      vertices[static_cast<std::size_t>(c)]);
    if (face == SurfaceMesh::null_face())
      throw std::runtime_error("CGAL Surface_mesh rejects triangle " + std::to_string(t) +
                               " (non-manifold or inconsistently oriented)");
  }
  return mesh;
}

Soup to_soup(SurfaceMesh& mesh) {
  mesh.collect_garbage();
  Soup soup;
  soup.points.reserve(mesh.number_of_vertices());
  for (VertexIndex v : mesh.vertices()) {
    const Point3& p = mesh.point(v);
    soup.points.push_back({p.x(), p.y(), p.z()});
  }
  soup.triangles.reserve(mesh.number_of_faces());
  for (FaceIndex f : mesh.faces()) {
    std::array<int, 3> triangle{};
    int k = 0;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      triangle[static_cast<std::size_t>(k++)] = static_cast<int>(v.idx());
    soup.triangles.push_back(triangle);
  }
  return soup;
}

}  // namespace

RemeshResult remesh(const Soup& soup, const RemeshOptions& options) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  SurfaceMesh mesh = to_surface_mesh(soup);
  auto constrained = mesh.add_property_map<EdgeIndex, bool>("e:constrained", false).first;
  PMP::detect_sharp_edges(mesh, options.sharp_angle_degrees, constrained);
  std::vector<FaceIndex> region;
  region.reserve(options.region.size());
  for (int t : options.region) region.push_back(FaceIndex(static_cast<SurfaceMesh::size_type>(t)));
  RemeshResult result;
  for (FaceIndex f : region)
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      if (get(constrained, mesh.edge(h))) ++result.constrained_edges;
  PMP::isotropic_remeshing(region, options.target_edge_length, mesh,
                           CGAL::parameters::number_of_iterations(options.iterations)
                               .edge_is_constrained_map(constrained)
                               .protect_constraints(false));
  result.mesh = to_soup(mesh);
  return result;
}

struct Slicer::Impl {
  SurfaceMesh mesh;
  EdgeTree tree;
  MeshSlicer slicer;
  explicit Impl(const Soup& soup)
      : mesh(to_surface_mesh(soup)),
        tree(edges(mesh).first, edges(mesh).second, mesh),
        slicer(mesh, tree) {
    tree.build();
  }
};

Slicer::Slicer(const Soup& soup) : impl_(std::make_unique<Impl>(soup)) {}
Slicer::~Slicer() = default;

std::vector<Point> Slicer::slice_through(const Point& point, const Point& normal, const Point& seed,
                                         double* seed_distance, std::size_t* polylines) const {
  const Kernel::Plane_3 plane(Point3(point[0], point[1], point[2]),
                              Kernel::Vector_3(normal[0], normal[1], normal[2]));
  std::vector<std::vector<Point3>> sliced;
  impl_->slicer(plane, std::back_inserter(sliced));
  if (polylines) *polylines = sliced.size();
  // The polyline through the seed: the one with the segment nearest it.
  const Point3 s(seed[0], seed[1], seed[2]);
  double best = std::numeric_limits<double>::infinity();
  std::size_t chosen = sliced.size();
  for (std::size_t k = 0; k < sliced.size(); ++k) {
    const auto& line = sliced[k];
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const double d = CGAL::squared_distance(s, Kernel::Segment_3(line[i], line[i + 1]));
      if (d < best) {
        best = d;
        chosen = k;
      }
    }
  }
  std::vector<Point> result;
  if (chosen < sliced.size())
    for (const Point3& p : sliced[chosen]) result.push_back({p.x(), p.y(), p.z()});
  if (seed_distance) *seed_distance = chosen < sliced.size() ? std::sqrt(best) : best;
  return result;
}

}  // namespace fishbone::peers
