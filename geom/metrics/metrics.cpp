#include "geom/metrics/metrics.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include "geom/mesh/errors.h"
#include "geom/metrics/metrics_detail.h"

namespace fishbone::geom {

using namespace metrics_detail;

namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

// ---- face sets ----------------------------------------------------------------------------

// F as a sorted list of distinct, live faces: every later sum runs in index order, so the
// result does not depend on how the caller listed the faces.
std::vector<FaceHandle> canonical_faces(const Mesh& mesh, std::span<const FaceHandle> faces) {
  std::vector<FaceHandle> sorted;
  sorted.reserve(faces.size());
  for (FaceHandle face : faces) {
    if (!face.is_valid() || static_cast<std::size_t>(face.idx()) >= mesh.n_faces())
      throw GeometryError(fmt::format("face {} is not a face of the mesh (it has {} faces)",
                                      face.idx(), mesh.n_faces()));
    if (mesh.status(face).deleted())
      throw GeometryError(fmt::format("face {} is deleted and cannot be measured", face.idx()));
    sorted.push_back(face);
  }
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  return sorted;
}

std::vector<FaceHandle> live_faces(const Mesh& mesh) {
  std::vector<FaceHandle> faces;
  faces.reserve(mesh.n_faces());
  for (FaceHandle face : mesh.faces()) faces.push_back(face);
  return faces;
}

// Faces as the figures read them (from their smallest corner), the point-triangle distance and
// the bounding-volume hierarchy: geom/metrics/metrics_detail.h, shared with compare.cpp.

// ---- normal jumps -------------------------------------------------------------------------

// The jump across the edge from -> to of face 1 (normal n1; face 2, normal n2, holds to -> from):
// n1 x n2 points along +(to - from) exactly when the edge is convex (face 2 folds away below
// face 1's plane). Both normals are orthogonal to the edge, so (n1 x n2) . e is +-|n1 x n2|
// with the rounding of the perpendicular part projected away. Asked from face 2's side, the
// cross product and the direction both change sign exactly, so both faces get the same bits.
double jump_across(const Vec3& n1, const Vec3& n2, const Vec3& from, const Vec3& to) {
  if (is_zero(n1) || is_zero(n2)) return 0;
  const Vec3 direction = to - from;
  const double length = direction.norm();
  if (length == 0) return 0;
  const double sine = OpenMesh::dot(OpenMesh::cross(n1, n2), direction) / length;
  return std::atan2(sine, OpenMesh::dot(n1, n2));
}

// A face as the face-set figures see it: canonical corners and, per edge k, the position of the
// face across it in the view (-1: none, a boundary).
struct ViewFace {
  std::array<Vec3, 3> corners;
  std::array<long, 3> across;
};

// The view of a mesh's face set F: positions [0, members) are F's faces ascending by index (the
// order of the sums), then every face across an edge of F that is not in F. Face positions are
// looked up in an array over the mesh's faces when F is a good part of the mesh, else in a
// hash map, so a small region of a big mesh costs O(|F|).
class MeshView {
 public:
  MeshView(const Mesh& mesh, std::vector<FaceHandle> faces)
      : mesh_(mesh), handles_(std::move(faces)), members_(handles_.size()) {
    dense_ = mesh.n_faces() <= 8 * members_ + 1024;
    if (dense_)
      dense_positions_.assign(mesh.n_faces(), -1);
    else
      sparse_positions_.reserve(2 * members_);
    for (std::size_t p = 0; p < members_; ++p) set_position(handles_[p], static_cast<long>(p));
    for (std::size_t p = 0; p < members_; ++p)
      for (HalfedgeHandle h : mesh.fh_range(handles_[p])) {
        const FaceHandle other = mesh.opposite_face_handle(h);
        if (!other.is_valid() || position(other) >= 0) continue;
        set_position(other, static_cast<long>(handles_.size()));
        handles_.push_back(other);
      }
  }

  std::size_t members() const { return members_; }
  std::size_t size() const { return handles_.size(); }
  FaceHandle handle(std::size_t p) const { return handles_[p]; }

  ViewFace face(std::size_t p) const {
    const MeshFace f = mesh_face(mesh_, handles_[p]);
    ViewFace v{f.corners, {-1, -1, -1}};
    if (p < members_)
      for (std::size_t k = 0; k < 3; ++k) {
        const FaceHandle other = mesh_.opposite_face_handle(f.halfedges[k]);
        if (other.is_valid()) v.across[k] = position(other);
      }
    return v;
  }

 private:
  long position(FaceHandle f) const {
    if (dense_) return dense_positions_[static_cast<std::size_t>(f.idx())];
    const auto it = sparse_positions_.find(f.idx());
    return it == sparse_positions_.end() ? -1 : it->second;
  }
  void set_position(FaceHandle f, long p) {
    if (dense_)
      dense_positions_[static_cast<std::size_t>(f.idx())] = p;
    else
      sparse_positions_[f.idx()] = p;
  }

  const Mesh& mesh_;
  std::vector<FaceHandle> handles_;
  std::size_t members_;
  bool dense_ = false;
  std::vector<long> dense_positions_;
  std::unordered_map<int, long> sparse_positions_;  // lookup only
};

// The view of an explicit neighbourhood (FaceNeighbourhood).
class NeighbourhoodView {
 public:
  explicit NeighbourhoodView(const FaceNeighbourhood& n) : n_(n) {}
  std::size_t members() const { return n_.members; }
  std::size_t size() const { return n_.faces.size(); }
  ViewFace face(std::size_t p) const {
    const FaceNeighbourhood::Face& f = n_.faces[p];
    ViewFace v{f.corners, {-1, -1, -1}};
    if (p < n_.members)
      for (std::size_t k = 0; k < 3; ++k) v.across[k] = f.across[k];
    canonicalize(v.corners, v.across);
    return v;
  }

 private:
  const FaceNeighbourhood& n_;
};

// Unit normal per view position, computed once so that an edge's jump is the same bits
// whichever of its faces asks.
template <typename View>
std::vector<Vec3> normals_of(const View& view) {
  std::vector<Vec3> normals(view.size());
  for (std::size_t p = 0; p < view.size(); ++p) normals[p] = unit_normal(view.face(p).corners);
  return normals;
}

double jump_at(const ViewFace& f, const std::vector<Vec3>& normals, std::size_t p, std::size_t k) {
  if (f.across[k] < 0) return 0;
  return jump_across(normals[p], normals[static_cast<std::size_t>(f.across[k])], f.corners[k],
                     f.corners[(k + 1) % 3]);
}

// H of the face at position p < members: its three jumps in canonical edge order.
double curvature_at(const ViewFace& f, const std::vector<Vec3>& normals, std::size_t p) {
  if (is_zero(normals[p])) return 0;
  double sum = 0;
  for (std::size_t k = 0; k < 3; ++k) sum += jump_at(f, normals, p, k);
  return sum;
}

// ---- statistics ---------------------------------------------------------------------------

double median_of(std::vector<double> values) {
  const std::size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle),
                   values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1) return upper;
  const double lower =
      *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle));
  return 0.5 * (lower + upper);
}

// ---- triangle shape -----------------------------------------------------------------------

double min_angle_degrees(const std::array<Vec3, 3>& p) {
  double smallest = std::numbers::pi;
  for (int i = 0; i < 3; ++i) {
    const Vec3& corner = p[static_cast<std::size_t>(i)];
    const Vec3& next = p[static_cast<std::size_t>((i + 1) % 3)];
    const Vec3& previous = p[static_cast<std::size_t>((i + 2) % 3)];
    smallest = std::min(smallest, angle_between(next - corner, previous - corner));
  }
  return smallest * degrees_per_radian;
}

// sqrt(3)/2 * l_max / h_min with h_min = 2 area / l_max: equilateral triangles give 1.
double aspect_ratio(const std::array<Vec3, 3>& p, double twice_area) {
  const double longest =
      std::max({(p[1] - p[0]).sqrnorm(), (p[2] - p[1]).sqrnorm(), (p[0] - p[2]).sqrnorm()});
  return std::sqrt(3.0) * longest / (2.0 * twice_area);
}

// Barycentric (u, v) of the centroids of the k*k triangles of the regular k-subdivision:
// "upward" sub-triangles at ((i + 1/3) / k, (j + 1/3) / k), "downward" ones at
// ((i + 2/3) / k, (j + 2/3) / k). All have the same area, so the plain mean over them is the
// face's mean.
std::vector<std::array<double, 2>> subdivision_centroids(int k) {
  std::vector<std::array<double, 2>> points;
  const double scale = 1.0 / (3.0 * k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; i + j < k; ++j) {
      points.push_back({(3 * i + 1) * scale, (3 * j + 1) * scale});
      if (i + j < k - 1) points.push_back({(3 * i + 2) * scale, (3 * j + 2) * scale});
    }
  return points;
}

}  // namespace

// ---- public functions -----------------------------------------------------------------------

Statistics statistics(std::span<const double> values) {
  Statistics result;
  if (values.empty()) return result;
  result.count = values.size();
  const double n = static_cast<double>(values.size());
  double sum = 0, squares = 0;
  result.min = result.max = values.front();
  for (double x : values) {
    sum += x;
    squares += x * x;
    result.min = std::min(result.min, x);
    result.max = std::max(result.max, x);
  }
  result.mean = sum / n;
  result.rms = std::sqrt(squares / n);
  // Second pass around the mean: no cancellation when the spread is tiny next to the mean
  // (the aligned cylinder's H is 2 pi / n everywhere, its spread must come out 0).
  double deviations = 0;
  for (double x : values) deviations += (x - result.mean) * (x - result.mean);
  result.std_dev = std::sqrt(deviations / n);
  result.median = median_of(std::vector<double>(values.begin(), values.end()));
  return result;
}

Histogram histogram(std::span<const double> values, double lower, double upper, std::size_t bins) {
  if (bins < 1 || !(lower < upper))
    throw ArgumentError(
        "bins",
        fmt::format(
            "a histogram needs at least one bin and lower < upper (got {} bins over [{}, {}])",
            bins, lower, upper));
  Histogram result{lower, upper, std::vector<std::size_t>(bins, 0)};
  const double width = (upper - lower) / static_cast<double>(bins);
  for (double x : values) {
    const double position = std::floor((x - lower) / width);
    const double last = static_cast<double>(bins - 1);
    result.counts[static_cast<std::size_t>(std::clamp(position, 0.0, last))] += 1;
  }
  return result;
}

double normal_jump(const Mesh& mesh, EdgeHandle edge) {
  const HalfedgeHandle h = mesh.halfedge_handle(edge, 0);
  const FaceHandle first = mesh.face_handle(h), second = mesh.opposite_face_handle(h);
  if (!first.is_valid() || !second.is_valid()) return 0;
  return jump_across(unit_normal(corners(mesh, first)), unit_normal(corners(mesh, second)),
                     mesh.point(mesh.from_vertex_handle(h)), mesh.point(mesh.to_vertex_handle(h)));
}

double mean_curvature(const Mesh& mesh, FaceHandle face) {
  const MeshFace f = mesh_face(mesh, face);
  const Vec3 normal = unit_normal(f.corners);
  if (is_zero(normal)) return 0;
  double sum = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const FaceHandle other = mesh.opposite_face_handle(f.halfedges[k]);
    if (other.is_valid())
      sum += jump_across(normal, unit_normal(corners(mesh, other)), f.corners[k],
                         f.corners[(k + 1) % 3]);
  }
  return sum;
}

std::vector<double> mean_curvatures(const Mesh& mesh) {
  const MeshView view(mesh, live_faces(mesh));
  const std::vector<Vec3> normals = normals_of(view);
  std::vector<double> curvature(mesh.n_faces(), 0.0);
  for (std::size_t p = 0; p < view.members(); ++p)
    curvature[static_cast<std::size_t>(view.handle(p).idx())] =
        curvature_at(view.face(p), normals, p);
  return curvature;
}

namespace {

template <typename View>
NoiseMetrics noise_of(const View& view, const NoiseOptions& options) {
  const std::size_t members = view.members();
  const std::vector<Vec3> normals = normals_of(view);
  const auto degenerate = [&](std::size_t p) { return is_zero(normals[p]); };

  NoiseMetrics result;
  result.faces = members;
  std::vector<double> curvature(members, 0.0);
  std::vector<double> curvatures;
  curvatures.reserve(members);
  for (std::size_t p = 0; p < members; ++p) {
    if (degenerate(p)) {
      ++result.degenerate_faces;
      continue;
    }
    curvature[p] = curvature_at(view.face(p), normals, p);
    curvatures.push_back(curvature[p]);
  }

  // Interior edges of F, each once (from its face that comes first), in the order of F.
  std::vector<double> jumps, differences;
  for (std::size_t p = 0; p < members; ++p) {
    if (degenerate(p)) continue;
    const ViewFace f = view.face(p);
    for (std::size_t k = 0; k < 3; ++k) {
      const long q = f.across[k];
      if (q < 0 || static_cast<std::size_t>(q) >= members || static_cast<std::size_t>(q) < p ||
          degenerate(static_cast<std::size_t>(q)))
        continue;
      jumps.push_back(jump_at(f, normals, p, k));
      differences.push_back(std::abs(curvature[p] - curvature[static_cast<std::size_t>(q)]));
    }
  }

  result.normal_jump = statistics(jumps);
  result.normal_jump_histogram =
      histogram(jumps, -options.histogram_range, options.histogram_range, options.histogram_bins);
  result.mean_curvature = statistics(curvatures);
  result.normal_noise = result.mean_curvature.std_dev;
  result.roughness = statistics(differences).mean;
  return result;
}

template <typename View>
QualityMetrics quality_of(const View& view) {
  QualityMetrics result;
  std::vector<double> angles, ratios;
  angles.reserve(view.members());
  ratios.reserve(view.members());
  for (std::size_t p = 0; p < view.members(); ++p) {
    const auto p3 = view.face(p).corners;
    const double twice_area = OpenMesh::cross(p3[1] - p3[0], p3[2] - p3[0]).norm();
    if (twice_area == 0) {
      ++result.degenerate_faces;
      continue;
    }
    angles.push_back(min_angle_degrees(p3));
    ratios.push_back(aspect_ratio(p3, twice_area));
  }
  result.min_angle_degrees = statistics(angles);
  result.aspect_ratio = statistics(ratios);
  return result;
}

// Quality reads only F: a view without neighbours.
class MemberView {
 public:
  MemberView(const Mesh& mesh, std::vector<FaceHandle> faces)
      : mesh_(mesh), faces_(std::move(faces)) {}
  std::size_t members() const { return faces_.size(); }
  ViewFace face(std::size_t p) const { return {corners(mesh_, faces_[p]), {-1, -1, -1}}; }

 private:
  const Mesh& mesh_;
  std::vector<FaceHandle> faces_;
};

void check_neighbourhood(const FaceNeighbourhood& n) {
  if (n.members > n.faces.size())
    throw ArgumentError("neighbourhood", "a face neighbourhood has more members than faces");
  for (std::size_t p = 0; p < n.members; ++p)
    for (const int q : n.faces[p].across)
      if (q < -1 || q >= static_cast<int>(n.faces.size()) || q == static_cast<int>(p))
        throw ArgumentError(
            "neighbourhood",
            fmt::format(
                "a face neighbourhood's face {} names face {} across an edge (it has {} faces)", p,
                q, n.faces.size()));
}

}  // namespace

NoiseMetrics normal_noise(const Mesh& mesh, std::span<const FaceHandle> faces,
                          const NoiseOptions& options) {
  return noise_of(MeshView(mesh, canonical_faces(mesh, faces)), options);
}

NoiseMetrics normal_noise(const Mesh& mesh, const NoiseOptions& options) {
  return noise_of(MeshView(mesh, live_faces(mesh)), options);
}

NoiseMetrics normal_noise(const FaceNeighbourhood& neighbourhood, const NoiseOptions& options) {
  check_neighbourhood(neighbourhood);
  return noise_of(NeighbourhoodView(neighbourhood), options);
}

FaceNeighbourhood face_neighbourhood(const Mesh& mesh, std::span<const FaceHandle> faces) {
  const MeshView view(mesh, canonical_faces(mesh, faces));
  FaceNeighbourhood n;
  n.members = view.members();
  n.faces.reserve(view.size());
  for (std::size_t p = 0; p < view.size(); ++p) {
    const ViewFace f = view.face(p);
    n.faces.push_back({f.corners,
                       {static_cast<int>(f.across[0]), static_cast<int>(f.across[1]),
                        static_cast<int>(f.across[2])}});
  }
  return n;
}

ReferenceMetrics reference_metrics(const Mesh& mesh, const ReferenceSurface& reference,
                                   std::span<const FaceHandle> faces) {
  const std::vector<FaceHandle> set = canonical_faces(mesh, faces);
  std::vector<double> deviations;
  deviations.reserve(set.size());
  std::vector<int> touched;  // the vertices of F, ascending
  touched.reserve(3 * set.size());
  for (FaceHandle face : set) {
    for (VertexHandle vertex : mesh.fv_range(face)) touched.push_back(vertex.idx());
    const auto p = corners(mesh, face);
    const Vec3 normal = unit_normal(p);
    if (is_zero(normal)) continue;
    const ClosestPoint closest = reference.closest((p[0] + p[1] + p[2]) / 3.0);
    deviations.push_back(angle_between(normal, closest.normal) * degrees_per_radian);
  }
  // Ascending and distinct: by a mark per vertex when F is a good part of the mesh (a sort of
  // 3 |F| indices costs more then), else by sorting.
  if (mesh.n_vertices() <= 8 * touched.size() + 1024) {
    std::vector<char> mark(mesh.n_vertices(), 0);
    for (const int v : touched) mark[static_cast<std::size_t>(v)] = 1;
    touched.clear();
    for (std::size_t v = 0; v < mark.size(); ++v)
      if (mark[v]) touched.push_back(static_cast<int>(v));
  } else {
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  }
  std::vector<double> distances;
  distances.reserve(touched.size());
  for (const int v : touched)
    distances.push_back(reference.closest(mesh.point(VertexHandle(v))).distance);

  ReferenceMetrics result;
  result.normal_deviation_degrees = statistics(deviations);
  result.vertex_distance = statistics(distances);
  const double diagonal = bounds(mesh).diagonal();
  if (diagonal > 0) {
    result.relative_mean_distance = result.vertex_distance.mean / diagonal;
    result.relative_max_distance = result.vertex_distance.max / diagonal;
  }
  return result;
}

ReferenceMetrics reference_metrics(const Mesh& mesh, const ReferenceSurface& reference) {
  return reference_metrics(mesh, reference, live_faces(mesh));
}

QualityMetrics triangle_quality(const Mesh& mesh, std::span<const FaceHandle> faces) {
  return quality_of(MemberView(mesh, canonical_faces(mesh, faces)));
}

QualityMetrics triangle_quality(const Mesh& mesh) {
  return quality_of(MemberView(mesh, live_faces(mesh)));
}

QualityMetrics triangle_quality(const FaceNeighbourhood& neighbourhood) {
  check_neighbourhood(neighbourhood);
  return quality_of(NeighbourhoodView(neighbourhood));
}

MeshCounts count_elements(const Mesh& mesh) {
  MeshCounts counts;
  for ([[maybe_unused]] VertexHandle vertex : mesh.vertices()) ++counts.vertices;
  for (FaceHandle face : mesh.faces()) {
    ++counts.faces;
    if (is_zero(unit_normal(corners(mesh, face)))) ++counts.degenerate_faces;
  }
  for (EdgeHandle edge : mesh.edges()) {
    ++counts.edges;
    if (mesh.is_boundary(edge)) ++counts.boundary_edges;
  }
  return counts;
}

HausdorffResult hausdorff_one_sided(const Mesh& from, const Mesh& to,
                                    const HausdorffOptions& options) {
  if (options.face_subdivision < 1 || options.face_subdivision > 16)
    throw ArgumentError(
        "face_subdivision",
        fmt::format("face_subdivision must be in [1, 16] (got {})", options.face_subdivision));
  HausdorffResult result;
  std::size_t vertex_count = 0;
  for ([[maybe_unused]] VertexHandle vertex : from.vertices()) ++vertex_count;
  if (vertex_count == 0) return result;
  const TriangleTree tree = triangle_tree(to);
  if (tree.empty()) throw GeometryError("cannot measure the distance to a mesh without faces");

  std::size_t hint = 0;
  auto distance = [&](const Vec3& p) {
    const TriangleTree::Nearest nearest = tree.nearest(p, hint);
    hint = nearest.triangle;
    return std::sqrt(nearest.squared_distance);
  };
  double vertex_sum = 0;
  for (VertexHandle vertex : from.vertices()) {
    const double d = distance(from.point(vertex));
    vertex_sum += d;
    result.max = std::max(result.max, d);
  }
  const auto pattern = subdivision_centroids(options.face_subdivision);
  double weighted_sum = 0, total_area = 0;
  std::size_t face_samples = 0;
  for (FaceHandle face : from.faces()) {
    const auto p = corners(from, face);
    const Vec3 ab = p[1] - p[0], ac = p[2] - p[0];
    double face_sum = 0;
    for (const auto& [u, v] : pattern) {
      const double d = distance(p[0] + u * ab + v * ac);
      face_sum += d;
      result.max = std::max(result.max, d);
    }
    const double area = 0.5 * OpenMesh::cross(ab, ac).norm();
    weighted_sum += area * face_sum / static_cast<double>(pattern.size());
    total_area += area;
    face_samples += pattern.size();
  }
  result.samples = vertex_count + face_samples;
  result.mean =
      total_area > 0 ? weighted_sum / total_area : vertex_sum / static_cast<double>(vertex_count);
  return result;
}

HausdorffDistance hausdorff(const Mesh& a, const Mesh& b, const HausdorffOptions& options) {
  HausdorffDistance result;
  result.a_to_b = hausdorff_one_sided(a, b, options);
  result.b_to_a = hausdorff_one_sided(b, a, options);
  result.max = std::max(result.a_to_b.max, result.b_to_a.max);
  return result;
}

MeshMetrics measure(const Mesh& mesh, const MetricsOptions& options) {
  const std::vector<FaceHandle> faces = options.faces ? *options.faces : live_faces(mesh);
  MeshMetrics result;
  if (options.counts) result.counts = count_elements(mesh);
  result.noise = normal_noise(mesh, faces, options.noise);
  result.quality = triangle_quality(mesh, faces);
  if (options.reference) result.reference = reference_metrics(mesh, *options.reference, faces);
  if (options.input) result.hausdorff = hausdorff(mesh, *options.input, options.sampling);
  return result;
}

}  // namespace fishbone::geom
