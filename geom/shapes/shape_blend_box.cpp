// The rolling-ball blend box generator and its exact reference surface (geom/shapes/shapes.h).
//
// Construction ("rounded cube"): a lattice on the surface of a parameter cube. Along axis i the
// lattice has k blend segments, n_i flat segments and k blend segments (N_i = n_i + 2k). A
// lattice point maps to the inner box point c (clamped) plus blend * normalize(t) with
// t_i = tan(angle_i): angle_i = 0 in the flat zone, +-(blend segments past the seam) * pi/(4k)
// in a blend zone, and +-1 exactly on the parameter cube's face of that axis. So each face of
// the parameter cube carries its flat box face, half of each of its four edge blends (the
// quarter arc is split at its middle, the cube edge, into k + k arc-uniform segments), and a
// third of each of its four corner octants (a gnomonic k x k patch: the octant is the central
// projection of the cube corner's three k x k squares). Neighbouring faces share the lattice
// points of the cube edges, so the mesh is one watertight closed 2-manifold, genus 0.
// Every mapped point is c + blend * (unit vector) with c the nearest inner-box point, so it
// lies exactly on the offset surface whatever the jitter.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "geom/mesh/random.h"
#include "geom/shapes/shape_detail.h"
#include "geom/shapes/shapes.h"

namespace fishbone::geom {
namespace {

// Boundary of the inner box [-a, a] offset by `blend`.
class BlendBoxSurface final : public ReferenceSurface {
 public:
  BlendBoxSurface(const Vec3& size, double blend)
      : size_(size), half_(size / 2 - Vec3(blend, blend, blend)), blend_(blend) {}

  // Outside the inner box: clamp to it, then go `blend` along the direction to the query.
  // Inside (or on) the inner box: the nearest flat face (smallest a_i - |q_i|).
  ClosestPoint closest(const Vec3& query) const override {
    Vec3 clamped;
    for (int i = 0; i < 3; ++i) clamped[i] = std::clamp(query[i], -half_[i], half_[i]);
    const Vec3 offset = query - clamped;
    const double length = offset.norm();
    if (length > 0) {
      const Vec3 normal = offset / length;
      const Vec3 point = clamped + blend_ * normal;
      return {point, normal, (query - point).norm()};
    }
    int axis = 0;
    for (int i = 1; i < 3; ++i) {
      if (half_[i] - std::abs(query[i]) < half_[axis] - std::abs(query[axis])) axis = i;
    }
    Vec3 normal(0, 0, 0);
    normal[axis] = query[axis] < 0 ? -1 : 1;
    Vec3 point = query;
    point[axis] = normal[axis] * (half_[axis] + blend_);
    return {point, normal, (query - point).norm()};
  }

  std::string describe() const override {
    return fmt::format("blend box size {} {} {} blend {}", size_[0], size_[1], size_[2], blend_);
  }

 private:
  Vec3 size_;
  Vec3 half_;
  double blend_;
};

void check(const BlendBoxParams& params, const ShapeOptions& options) {
  for (int i = 0; i < 3; ++i) {
    detail::require_positive("blend_box", fmt::format("size[{}]", i), params.size[i]);
  }
  detail::require_positive("blend_box", "blend", params.blend);
  const double smallest = std::min({params.size[0], params.size[1], params.size[2]});
  if (!(params.blend < smallest / 2)) {
    throw ArgumentError("blend", fmt::format("blend_box: blend must be < min(size)/2 = {} (got {})",
                                             smallest / 2, params.blend));
  }
  detail::require_budget("blend_box", options);
}

struct BoxCounts {
  std::array<int, 3> flat{1, 1, 1};  // n_i
  int blend = 1;                     // k: segments per half quarter-arc
  std::size_t faces() const {
    std::array<std::size_t, 3> n{};
    for (std::size_t i = 0; i < 3; ++i) n[i] = static_cast<std::size_t>(flat[i] + 2 * blend);
    return 4 * (n[0] * n[1] + n[1] * n[2] + n[2] * n[0]);
  }
};

// Flat spacing h on the box faces and along the edges (decimated: the stretch times the arc
// spacing), k segments per half quarter-arc.
BoxCounts box_counts(const BlendBoxParams& params, int blend_segments, double h) {
  BoxCounts counts;
  for (std::size_t i = 0; i < 3; ++i) {
    const double wanted = (params.size[static_cast<int>(i)] - 2 * params.blend) / h;
    counts.flat[i] = static_cast<int>(std::min(std::max(1.0, std::round(wanted)), 1e6));
  }
  counts.blend = blend_segments;
  return counts;
}

// Each half quarter-arc (arc length pi blend / 4) has k >= 2 segments (>= 1 below 1000 faces).
BoxCounts fit_box(const BlendBoxParams& params, const ShapeOptions& options) {
  const int min_blend = options.faces >= 1000 ? 2 : 1;
  // An isotropic mesh of the budget: spacing sqrt(2 area / faces) everywhere.
  const Vec3 a = params.size / 2 - Vec3(params.blend, params.blend, params.blend);
  const double b = params.blend;
  const double area = 8 * (a[0] * a[1] + a[1] * a[2] + a[2] * a[0]) +
                      4 * M_PI * b * (a[0] + a[1] + a[2]) + 4 * M_PI * b * b;
  const double spacing = std::sqrt(2 * area / static_cast<double>(options.faces));
  const double arc = M_PI * b / 4;
  const detail::BlendFit fit = detail::fit_blend(
      options.faces, min_blend, arc / spacing, arc, detail::along_stretch(options.sampling),
      [&](int k, double h) { return box_counts(params, k, h).faces(); });
  return box_counts(params, fit.segments, fit.spacing);
}

// One lattice vertex: its integer lattice point, the jitter of its non-extreme axes (lattice
// units), and for a vertex on a cube edge its jitter across the edge (lattice units; > 0
// moves it onto the face of the larger axis).
struct LatticeVertex {
  std::array<int, 3> base{};
  std::array<double, 3> offset{};
  double across = 0;
};

class BoxBuilder {
 public:
  BoxBuilder(const BlendBoxParams& params, const BoxCounts& counts, const ShapeOptions& options)
      : sampling_(options.sampling), engine_(options.seed), blend_(params.blend), k_(counts.blend) {
    for (std::size_t i = 0; i < 3; ++i) {
      half_[i] = params.size[static_cast<int>(i)] / 2 - params.blend;
      flat_[i] = counts.flat[i];
      size_[i] = flat_[i] + 2 * k_;
    }
    step_angle_ = M_PI / (4 * k_);
  }

  Mesh build(std::size_t faces) {
    mesh_.reserve(faces / 2 + 2, 3 * faces / 2, faces);  // closed genus 0: V = F/2 + 2
    if (sampling_ == Sampling::decimated) draw_phases();
    for (int face = 0; face < 6; ++face) create_vertices(face);
    for (int face = 0; face < 6; ++face) create_cells(face);
    if (sampling_ == Sampling::decimated) {
      for (int edge = 0; edge < 12; ++edge) zip_edge(edge);
    }
    return std::move(mesh_);
  }

 private:
  using Lattice = std::array<int, 3>;

  // Faces of the parameter cube: 2 * axis + (positive side). Frame axes (a1, a2) are the next
  // two axes cyclically, so e_a1 x e_a2 = e_axis.
  static int face_axis(int face) { return face / 2; }
  static int face_sign(int face) { return face % 2 == 1 ? 1 : -1; }
  static int frame_axis(int face, int which) { return (face_axis(face) + 1 + which) % 3; }

  int extreme(int axis, int sign) const {
    return sign > 0 ? size_[static_cast<std::size_t>(axis)] : 0;
  }
  bool is_extreme(int axis, int value) const {
    return value == 0 || value == size_[static_cast<std::size_t>(axis)];
  }
  bool is_pinned(int axis, int value) const {
    return value == k_ || value == k_ + flat_[static_cast<std::size_t>(axis)];
  }
  // +1 on the positive extreme of an axis, -1 on the negative one.
  static int outward(int value) { return value == 0 ? -1 : 1; }

  int canonical_face(const Lattice& point) const {
    for (int axis = 0; axis < 3; ++axis) {
      if (is_extreme(axis, point[static_cast<std::size_t>(axis)])) {
        return 2 * axis + (point[static_cast<std::size_t>(axis)] == 0 ? 0 : 1);
      }
    }
    throw InternalError("blend box lattice point inside the cube");
  }

  Lattice on_face(int face, int i, int j) const {
    Lattice point{};
    point[static_cast<std::size_t>(face_axis(face))] = extreme(face_axis(face), face_sign(face));
    point[static_cast<std::size_t>(frame_axis(face, 0))] = i;
    point[static_cast<std::size_t>(frame_axis(face, 1))] = j;
    return point;
  }

  std::size_t slot(const Lattice& point) const {
    const int face = canonical_face(point);
    const auto width =
        static_cast<std::size_t>(size_[static_cast<std::size_t>(frame_axis(face, 1))] + 1);
    return offsets_[static_cast<std::size_t>(face)] +
           static_cast<std::size_t>(point[static_cast<std::size_t>(frame_axis(face, 0))]) * width +
           static_cast<std::size_t>(point[static_cast<std::size_t>(frame_axis(face, 1))]);
  }

  VertexHandle handle(const Lattice& point) const { return handles_[slot(point)]; }

  struct SurfacePoint {
    Vec3 point;
    Vec3 normal;  // exact unit outward normal
  };

  // The position of a (fractional) lattice point on the parameter cube's surface.
  SurfacePoint map(const std::array<double, 3>& lattice) const {
    Vec3 centre;
    Vec3 direction;
    for (std::size_t i = 0; i < 3; ++i) {
      const double value = lattice[i];
      const double low = k_;
      const double high = k_ + flat_[i];
      const int axis = static_cast<int>(i);
      if (value == 0 || value == size_[i]) {
        centre[axis] = value == 0 ? -half_[i] : half_[i];
        direction[axis] = value == 0 ? -1 : 1;
      } else if (value < low) {
        centre[axis] = -half_[i];
        direction[axis] = -std::tan((low - value) * step_angle_);
      } else if (value > high) {
        centre[axis] = half_[i];
        direction[axis] = std::tan((value - high) * step_angle_);
      } else {
        centre[axis] =
            value == high ? half_[i] : -half_[i] + (value - low) * (2 * half_[i] / flat_[i]);
        direction[axis] = 0;
      }
    }
    const Vec3 normal = direction / direction.norm();
    return {centre + blend_ * normal, normal};
  }

  // Where a vertex really is in lattice coordinates (its across-edge jitter applied).
  std::array<double, 3> actual(const LatticeVertex& vertex) const {
    std::array<double, 3> lattice{};
    std::array<int, 3> extremes{};
    int count = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      lattice[i] = vertex.base[i] + vertex.offset[i];
      if (is_extreme(static_cast<int>(i), vertex.base[i]))
        extremes[static_cast<std::size_t>(count++)] = static_cast<int>(i);
    }
    if (count == 2 && vertex.across != 0) {
      const auto i = static_cast<std::size_t>(extremes[0]);
      const auto j = static_cast<std::size_t>(extremes[1]);
      if (vertex.across > 0) {
        lattice[i] -= outward(vertex.base[i]) * vertex.across;
      } else {
        lattice[j] += outward(vertex.base[j]) * vertex.across;
      }
    }
    return lattice;
  }

  // A vertex's position in the frame of `face`, unfolded across the cube edges of that face.
  detail::Point2 unfolded(const LatticeVertex& vertex, int face) const {
    std::array<double, 2> uv{};
    for (int which = 0; which < 2; ++which) {
      const int axis = frame_axis(face, which);
      const auto a = static_cast<std::size_t>(axis);
      double value = vertex.base[a] + vertex.offset[a];
      if (is_extreme(axis, vertex.base[a])) {
        // On the cube edge between `face` and the face of `axis`: across > 0 moves onto the face
        // of the larger axis.
        const double onto_axis_face = axis > face_axis(face) ? vertex.across : -vertex.across;
        value += outward(vertex.base[a]) * onto_axis_face;
      }
      uv[static_cast<std::size_t>(which)] = value;
    }
    return {uv[0], uv[1]};
  }

  void create_vertices(int face) {
    if (face == 0) {
      std::size_t total = 0;
      for (int f = 0; f < 6; ++f) {
        offsets_[static_cast<std::size_t>(f)] = total;
        total += static_cast<std::size_t>(size_[static_cast<std::size_t>(frame_axis(f, 0))] + 1) *
                 static_cast<std::size_t>(size_[static_cast<std::size_t>(frame_axis(f, 1))] + 1);
      }
      handles_.assign(total, VertexHandle());
    }
    const int width = size_[static_cast<std::size_t>(frame_axis(face, 0))];
    const int height = size_[static_cast<std::size_t>(frame_axis(face, 1))];
    for (int i = 0; i <= width; ++i) {
      for (int j = 0; j <= height; ++j) {
        const Lattice point = on_face(face, i, j);
        if (canonical_face(point) != face) continue;
        LatticeVertex vertex{point, {}, 0};
        if (sampling_ == Sampling::random) vertex = jittered(vertex);
        const SurfacePoint surface = position(vertex);
        handles_[slot(point)] = mesh_.add_vertex(surface.point);
        vertices_.push_back(vertex);
        normals_.push_back(surface.normal);
      }
    }
  }

  // Random: tangential axes off the seams jitter; a cube-edge vertex also jitters across the
  // edge (the middle of an edge blend or a line inside a corner octant, never a seam).
  LatticeVertex jittered(LatticeVertex vertex) {
    int extremes = 0;
    for (int axis = 0; axis < 3; ++axis) {
      extremes += is_extreme(axis, vertex.base[static_cast<std::size_t>(axis)]) ? 1 : 0;
    }
    if (extremes == 3) return vertex;  // a cube corner: the centre of a corner octant stays
    for (int axis = 0; axis < 3; ++axis) {
      const int value = vertex.base[static_cast<std::size_t>(axis)];
      if (is_extreme(axis, value) || is_pinned(axis, value)) continue;
      vertex.offset[static_cast<std::size_t>(axis)] = detail::jitter(engine_);
    }
    if (extremes == 2) vertex.across = detail::jitter(engine_);
    return vertex;
  }

  SurfacePoint position(const LatticeVertex& vertex) const {
    if (sampling_ == Sampling::decimated) {
      if (const auto arc = arc_position(vertex.base)) return arc_point(*arc);
    }
    return map(actual(vertex));
  }

  // --- Decimated edge blends -----------------------------------------------------------------
  // Edge e joins faces A = (axis i, sign si) and B = (axis j, sign sj), i < j; m is the third
  // axis (along the edge). Rows across the edge sit at lattice m in [k, k + n_m]; a row has
  // 2k + 1 points, arc index alpha from A's flat seam (0) over the cube edge (k) to B's (2k),
  // at angle alpha * pi/(4k) on the rolling ball's circle.
  struct Edge {
    int i, j, m, si, sj;
  };
  static Edge edge(int index) {
    static constexpr std::array<std::array<int, 3>, 3> pairs{{{0, 1, 2}, {0, 2, 1}, {1, 2, 0}}};
    const auto& pair = pairs[static_cast<std::size_t>(index / 4)];
    return {pair[0], pair[1], pair[2], (index / 2) % 2 == 1 ? 1 : -1, index % 2 == 1 ? 1 : -1};
  }
  static int edge_index(int i, int si, int j, int sj) {
    const int pair = i == 0 ? (j == 1 ? 0 : 1) : 2;
    return 4 * pair + 2 * (si > 0 ? 1 : 0) + (sj > 0 ? 1 : 0);
  }

  struct ArcPosition {
    int edge;
    int row;    // lattice coordinate along the edge
    int alpha;  // arc index 0 .. 2k
  };

  int seam(int axis, int sign) const {
    return sign > 0 ? k_ + flat_[static_cast<std::size_t>(axis)] : k_;
  }
  // Blend segments from the flat seam of `axis` (0 .. k), or -1 in the flat zone.
  int blend_depth(int axis, int value) const {
    if (value < k_) return k_ - value;
    if (value > k_ + flat_[static_cast<std::size_t>(axis)])
      return value - k_ - flat_[static_cast<std::size_t>(axis)];
    return -1;
  }

  // The interior-row edge-blend point at this lattice point, if it is one (0 < alpha < 2k).
  std::optional<ArcPosition> arc_position(const Lattice& point) const {
    std::array<int, 3> depth{};
    int blends = 0;
    int flat_axis = -1;
    for (int axis = 0; axis < 3; ++axis) {
      depth[static_cast<std::size_t>(axis)] =
          blend_depth(axis, point[static_cast<std::size_t>(axis)]);
      if (depth[static_cast<std::size_t>(axis)] > 0) ++blends;
      if (depth[static_cast<std::size_t>(axis)] < 0) flat_axis = axis;
    }
    if (blends != 2 || flat_axis < 0) return std::nullopt;
    const int row = point[static_cast<std::size_t>(flat_axis)];
    if (is_pinned(flat_axis, row)) return std::nullopt;  // end rows stay (corner seams)
    const int i =
        (flat_axis + 1) % 3 < (flat_axis + 2) % 3 ? (flat_axis + 1) % 3 : (flat_axis + 2) % 3;
    const int j = 3 - flat_axis - i;
    const int si = point[static_cast<std::size_t>(i)] < k_ ? -1 : 1;
    const int sj = point[static_cast<std::size_t>(j)] < k_ ? -1 : 1;
    // On face A (i extreme) alpha is the depth along j; on face B, 2k minus the depth along i.
    const int alpha = is_extreme(i, point[static_cast<std::size_t>(i)])
                          ? depth[static_cast<std::size_t>(j)]
                          : 2 * k_ - depth[static_cast<std::size_t>(i)];
    return ArcPosition{edge_index(i, si, j, sj), row, alpha};
  }

  double row_phase(int edge_number, int row) const {
    return phases_[static_cast<std::size_t>(edge_number)][static_cast<std::size_t>(row - k_ - 1)];
  }

  double arc_parameter(const ArcPosition& arc) const {
    if (arc.alpha == 0 || arc.alpha == 2 * k_ || is_pinned(edge(arc.edge).m, arc.row)) {
      return arc.alpha;
    }
    return detail::shifted_index(arc.alpha, row_phase(arc.edge, arc.row));
  }

  SurfacePoint arc_point(const ArcPosition& arc) const {
    const Edge e = edge(arc.edge);
    const double psi = arc_parameter(arc) * step_angle_;
    Vec3 centre;
    Vec3 normal(0, 0, 0);
    centre[e.i] = e.si * half_[static_cast<std::size_t>(e.i)];
    centre[e.j] = e.sj * half_[static_cast<std::size_t>(e.j)];
    const auto m = static_cast<std::size_t>(e.m);
    centre[e.m] = -half_[m] + (arc.row - k_) * (2 * half_[m] / flat_[m]);
    normal[e.i] = e.si * std::cos(psi);
    normal[e.j] = e.sj * std::sin(psi);
    return {centre + blend_ * normal, normal};
  }

  Lattice arc_lattice(const Edge& e, int row, int alpha) const {
    Lattice point{};
    point[static_cast<std::size_t>(e.m)] = row;
    if (alpha <= k_) {
      point[static_cast<std::size_t>(e.i)] = extreme(e.i, e.si);
      point[static_cast<std::size_t>(e.j)] = seam(e.j, e.sj) + e.sj * alpha;
    } else {
      point[static_cast<std::size_t>(e.j)] = extreme(e.j, e.sj);
      point[static_cast<std::size_t>(e.i)] = seam(e.i, e.si) + e.si * (2 * k_ - alpha);
    }
    return point;
  }

  void draw_phases() {
    for (int number = 0; number < 12; ++number) {
      const int rows = flat_[static_cast<std::size_t>(edge(number).m)] - 1;
      std::vector<double> phases;
      for (int row = 0; row < rows; ++row) phases.push_back(uniform01(engine_));
      phases_[static_cast<std::size_t>(number)] = phases;
    }
  }

  void zip_edge(int number) {
    const Edge e = edge(number);
    // Rows run along the arc (t = psi) at levels along m (w): (d/dpsi x e_m) . n at psi = 0 is
    // si * sj * epsilon(i, j, m).
    const int epsilon = (e.j - e.i + 3) % 3 == 1 && (e.m - e.j + 3) % 3 == 1 ? 1 : -1;
    const bool flip = e.si * e.sj * epsilon < 0;
    auto row_of = [&](int row) {
      detail::Row points;
      for (int alpha = 0; alpha <= 2 * k_; ++alpha) {
        const ArcPosition arc{number, row, alpha};
        points.push_back({handle(arc_lattice(e, row, alpha)), arc_parameter(arc)});
      }
      return points;
    };
    const int first = k_;
    const int last = k_ + flat_[static_cast<std::size_t>(e.m)];
    detail::Row lower = row_of(first);
    for (int row = first; row < last; ++row) {
      detail::Row upper = row_of(row + 1);
      detail::zip_open(mesh_, lower, upper, flip);
      lower = std::move(upper);
    }
  }

  // --- Cells ---------------------------------------------------------------------------------
  bool in_flat(int axis, int cell) const {
    return cell >= k_ && cell + 1 <= k_ + flat_[static_cast<std::size_t>(axis)];
  }

  void create_cells(int face) {
    const int a1 = frame_axis(face, 0);
    const int a2 = frame_axis(face, 1);
    const bool flip = face_sign(face) < 0;
    for (int i = 0; i < size_[static_cast<std::size_t>(a1)]; ++i) {
      for (int j = 0; j < size_[static_cast<std::size_t>(a2)]; ++j) {
        const bool edge_band = in_flat(a1, i) != in_flat(a2, j);
        if (sampling_ == Sampling::decimated && edge_band) continue;  // zipped per edge
        const std::array<Lattice, 4> corners{on_face(face, i, j), on_face(face, i + 1, j),
                                             on_face(face, i + 1, j + 1), on_face(face, i, j + 1)};
        std::array<VertexHandle, 4> handles;
        std::array<detail::Point2, 4> domain{};
        std::array<Vec3, 4> normals;
        for (std::size_t c = 0; c < 4; ++c) {
          handles[c] = handle(corners[c]);
          const auto index = static_cast<std::size_t>(handles[c].idx());
          domain[c] = unfolded(vertices_[index], face);
          normals[c] = normals_[index];
        }
        const bool other_diagonal = sampling_ == Sampling::random && coin_flip(engine_);
        detail::add_jittered_quad(mesh_, handles, domain, other_diagonal, flip, normals);
      }
    }
  }

  Sampling sampling_;
  RandomEngine engine_;
  double blend_;
  int k_;
  std::array<double, 3> half_{};
  std::array<int, 3> flat_{};
  std::array<int, 3> size_{};
  double step_angle_ = 0;
  Mesh mesh_;
  std::array<std::size_t, 6> offsets_{};
  std::vector<VertexHandle> handles_;
  std::vector<LatticeVertex> vertices_;  // by vertex index
  std::vector<Vec3> normals_;            // exact normals, by vertex index
  std::array<std::vector<double>, 12> phases_;
};

}  // namespace

Shape blend_box(const BlendBoxParams& params, const ShapeOptions& options) {
  check(params, options);
  const BoxCounts counts = fit_box(params, options);
  Shape shape;
  shape.mesh = BoxBuilder(params, counts, options).build(counts.faces());
  shape.reference = std::make_shared<BlendBoxSurface>(params.size, params.blend);
  return shape;
}

}  // namespace fishbone::geom
