// The curved blend generator (a closed cylinder with rolling-ball rims) and its exact reference
// surface (geom/shapes/shapes.h).
//
// A surface of revolution about z. Profile in the (rho, z) half-plane, from the bottom centre to
// the top centre: bottom disk (z = -height/2), bottom rim (quarter circle of radius `blend`
// about (R', -H')), side wall (rho = radius), top rim (about (R', H')), top disk; R' = radius -
// blend, H' = height/2 - blend. The rims and the wall form a (theta, t) grid: n meridians and
// M = 2k + n_w profile segments (t in lattice units: k per rim, n_w on the wall). Each disk is
// a set of concentric rings joined by zipper strips, with a fan at the centre.

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "geom/mesh/random.h"
#include "geom/shapes/shape_detail.h"
#include "geom/shapes/shapes.h"

namespace fishbone::geom {
namespace {

constexpr double two_pi = 2 * M_PI;

// The disk-cylinder {rho <= R', |z| <= H'} offset by `blend`: in the meridian half-plane of the
// query, the rectangle [0, R'] x [-H', H'] offset by `blend` (the solid is convex and
// rotationally symmetric, so its nearest point lies in that half-plane).
class CurvedBlendSurface final : public ReferenceSurface {
 public:
  CurvedBlendSurface(double radius, double height, double blend)
      : radius_(radius),
        height_(height),
        inner_radius_(radius - blend),
        inner_half_height_(height / 2 - blend),
        blend_(blend) {}

  ClosestPoint closest(const Vec3& query) const override {
    const double rho = std::hypot(query[0], query[1]);
    const double cosine = rho > 0 ? query[0] / rho : 1;
    const double sine = rho > 0 ? query[1] / rho : 0;
    const double clamped_rho = std::min(rho, inner_radius_);
    const double clamped_z = std::clamp(query[2], -inner_half_height_, inner_half_height_);
    double normal_rho = rho - clamped_rho;
    double normal_z = query[2] - clamped_z;
    const double length = std::hypot(normal_rho, normal_z);
    double point_rho = 0;
    double point_z = 0;
    if (length > 0) {
      normal_rho /= length;
      normal_z /= length;
      point_rho = clamped_rho + blend_ * normal_rho;
      point_z = clamped_z + blend_ * normal_z;
    } else {
      // Inside the disk-cylinder: the nearest of the wall, the top and the bottom.
      const double to_wall = inner_radius_ - rho;
      const double to_top = inner_half_height_ - query[2];
      const double to_bottom = query[2] + inner_half_height_;
      point_rho = rho;
      point_z = query[2];
      if (to_wall <= to_top && to_wall <= to_bottom) {
        normal_rho = 1;
        point_rho = radius_;
      } else {
        normal_z = to_top <= to_bottom ? 1 : -1;
        point_z = normal_z * (height_ / 2);
      }
    }
    const Vec3 point(point_rho * cosine, point_rho * sine, point_z);
    const Vec3 normal(normal_rho * cosine, normal_rho * sine, normal_z);
    return {point, normal, (query - point).norm()};
  }

  std::string describe() const override {
    return fmt::format("curved blend radius {} height {} blend {}", radius_, height_, blend_);
  }

 private:
  double radius_;
  double height_;
  double inner_radius_;
  double inner_half_height_;
  double blend_;
};

void check(const CurvedBlendParams& params, const ShapeOptions& options) {
  detail::require_positive("curved_blend", "radius", params.radius);
  detail::require_positive("curved_blend", "height", params.height);
  detail::require_positive("curved_blend", "blend", params.blend);
  const double largest = std::min(params.radius, params.height / 2);
  if (!(params.blend < largest)) {
    throw ArgumentError(
        "blend", fmt::format("curved_blend: blend must be < min(radius, height/2) = {} (got {})",
                             largest, params.blend));
  }
  detail::require_budget("curved_blend", options);
}

struct CurvedCounts {
  int meridians = 6;  // n
  int rim = 2;        // k: segments per rim arc
  int wall = 1;       // n_w
  int rings = 1;      // n_d: rings per disk (the last is the disk's seam with the rim)
  int profile() const { return 2 * rim + wall; }
  // Points on disk ring r (1 .. rings): about n r / n_d, at least 5 (so that the jittered
  // centre fan's angular gaps stay below pi); the seam ring has n.
  int ring_points(int ring) const {
    if (ring == rings) return meridians;
    return std::max(5,
                    static_cast<int>(std::lround(static_cast<double>(meridians) * ring / rings)));
  }
  std::size_t faces() const {
    std::size_t disk = static_cast<std::size_t>(ring_points(1));
    for (int ring = 1; ring < rings; ++ring) {
      disk += static_cast<std::size_t>(ring_points(ring) + ring_points(ring + 1));
    }
    return 2 * static_cast<std::size_t>(meridians) * static_cast<std::size_t>(profile()) + 2 * disk;
  }
};

// Rim arcs of k segments; spacing h on the wall (along the profile) and, times the stretch
// for decimated, around the axis.
CurvedCounts curved_counts(const CurvedBlendParams& params, Sampling sampling, int rim_segments,
                           double h) {
  const double around = detail::along_stretch(sampling) * h;
  auto count = [](double wanted, double minimum) {
    return static_cast<int>(std::min(std::max(minimum, std::round(wanted)), 1e6));
  };
  CurvedCounts counts;
  counts.meridians = count(two_pi * params.radius / around, 6);
  counts.rim = rim_segments;
  counts.wall = count((params.height - 2 * params.blend) / h, 1);
  // Ring spacing = the seam ring's point spacing 2 pi R' / n, so ring r has about 2 pi r
  // points and the disk's triangles are near equilateral even where R' is small.
  counts.rings = count(counts.meridians / two_pi, 1);
  return counts;
}

// Each rim arc (arc length pi blend / 2) has k >= 4 segments (>= 2 below 1000 faces).
CurvedCounts fit_curved(const CurvedBlendParams& params, const ShapeOptions& options) {
  const int min_rim = options.faces >= 1000 ? 4 : 2;
  // An isotropic mesh of the budget: spacing sqrt(2 area / faces); disks, wall and the two
  // quarter tori (Pappus: arc length times the path of the arc's centroid).
  const double r = params.radius - params.blend;
  const double half_wall = params.height / 2 - params.blend;
  const double b = params.blend;
  const double area = 2 * M_PI * r * r + two_pi * params.radius * 2 * half_wall +
                      2 * (M_PI * b / 2) * two_pi * (r + 2 * b / M_PI);
  const double spacing = std::sqrt(2 * area / static_cast<double>(options.faces));
  const double arc = M_PI * b / 2;
  const detail::BlendFit fit = detail::fit_blend(
      options.faces, min_rim, arc / spacing, arc, 1.0,
      [&](int k, double h) { return curved_counts(params, options.sampling, k, h).faces(); });
  return curved_counts(params, options.sampling, fit.segments, fit.spacing);
}

struct SurfacePoint {
  Vec3 point;
  Vec3 normal;
};

class CurvedBuilder {
 public:
  CurvedBuilder(const CurvedBlendParams& params, const CurvedCounts& counts,
                const ShapeOptions& options)
      : radius_(params.radius),
        inner_radius_(params.radius - params.blend),
        inner_half_height_(params.height / 2 - params.blend),
        blend_(params.blend),
        counts_(counts),
        sampling_(options.sampling),
        engine_(options.seed) {}

  Mesh build() {
    const std::size_t faces = counts_.faces();
    mesh_.reserve(faces / 2 + 2, 3 * faces / 2, faces);  // closed genus 0: V = F/2 + 2
    create_profile_grid();
    const Disk bottom = create_disk(-1);
    const Disk top = create_disk(1);
    if (sampling_ == Sampling::decimated) {
      zip_meridians();
    } else {
      create_cells();
    }
    connect_disk(bottom);
    connect_disk(top);
    if (sampling_ == Sampling::random) {
      jitter_disk(bottom);
      jitter_disk(top);
    }
    return std::move(mesh_);
  }

 private:
  int n() const { return counts_.meridians; }
  int rows() const { return counts_.profile() + 1; }
  bool is_seam(int row) const {
    return row == 0 || row == counts_.rim || row == counts_.rim + counts_.wall ||
           row == counts_.profile();
  }
  std::size_t index(int meridian, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(n()) +
           static_cast<std::size_t>(meridian % n());
  }

  // Profile point at lattice coordinate t in [0, M] and angle theta.
  SurfacePoint profile_point(double t, double theta) const {
    const int k = counts_.rim;
    const double quarter = M_PI / 2 / k;
    double rho = 0;
    double z = 0;
    double normal_rho = 0;
    double normal_z = 0;
    if (t < k) {
      const double beta = t * quarter;
      normal_rho = std::sin(beta);
      normal_z = -std::cos(beta);
      rho = inner_radius_ + blend_ * normal_rho;
      z = -inner_half_height_ + blend_ * normal_z;
    } else if (t < k + counts_.wall) {
      normal_rho = 1;
      rho = radius_;
      z = -inner_half_height_ + (t - k) * (2 * inner_half_height_ / counts_.wall);
    } else if (t < counts_.profile()) {
      const double beta = (t - k - counts_.wall) * quarter;
      normal_rho = std::cos(beta);
      normal_z = std::sin(beta);
      rho = inner_radius_ + blend_ * normal_rho;
      z = inner_half_height_ + blend_ * normal_z;
    } else {  // the top disk's seam, exactly
      normal_z = 1;
      rho = inner_radius_ + blend_ * normal_rho;
      z = inner_half_height_ + blend_ * normal_z;
    }
    const double cosine = std::cos(theta);
    const double sine = std::sin(theta);
    return {Vec3(rho * cosine, rho * sine, z),
            Vec3(normal_rho * cosine, normal_rho * sine, normal_z)};
  }

  // Random: theta jitters everywhere, t off the seams; decimated: one phase per meridian.
  void create_profile_grid() {
    const double step = two_pi / n();
    std::vector<double> phases;
    if (sampling_ == Sampling::decimated) {
      for (int meridian = 0; meridian < n(); ++meridian) phases.push_back(uniform01(engine_));
    }
    for (int row = 0; row < rows(); ++row) {
      for (int meridian = 0; meridian < n(); ++meridian) {
        double theta = meridian * step;
        double t = row;
        if (sampling_ == Sampling::random) {
          theta += detail::jitter(engine_) * step;
          if (!is_seam(row)) t += detail::jitter(engine_);
        } else if (sampling_ == Sampling::decimated && row > 0 && row < counts_.profile()) {
          t = detail::shifted_index(row, phases[static_cast<std::size_t>(meridian)]);
        }
        const SurfacePoint surface = profile_point(t, theta);
        grid_.push_back(mesh_.add_vertex(surface.point));
        domain_.push_back({theta, t});
        normals_.push_back(surface.normal);
      }
    }
  }

  void create_cells() {
    for (int row = 0; row + 1 < rows(); ++row) {
      for (int meridian = 0; meridian < n(); ++meridian) {
        const std::array<std::size_t, 4> cell{index(meridian, row), index(meridian + 1, row),
                                              index(meridian + 1, row + 1),
                                              index(meridian, row + 1)};
        std::array<VertexHandle, 4> corners;
        std::array<detail::Point2, 4> domain{};
        std::array<Vec3, 4> normals;
        for (std::size_t c = 0; c < 4; ++c) {
          corners[c] = grid_[cell[c]];
          domain[c] = domain_[cell[c]];
          normals[c] = normals_[cell[c]];
        }
        if (meridian + 1 == n()) {  // meridian n is meridian 0 one turn later
          domain[1].u += two_pi;
          domain[2].u += two_pi;
        }
        const bool other_diagonal = sampling_ == Sampling::random && coin_flip(engine_);
        // Counter-clockwise in (theta, t) is outward along the whole profile.
        detail::add_jittered_quad(mesh_, corners, domain, other_diagonal, false, normals);
      }
    }
  }

  // Decimated: meridians are rows (t along the profile) at levels theta; counter-clockwise in
  // (t, theta) is inward, so flip.
  void zip_meridians() {
    auto meridian_row = [&](int meridian) {
      detail::Row row;
      for (int r = 0; r < rows(); ++r) {
        row.push_back({grid_[index(meridian, r)], domain_[index(meridian, r)].v});
      }
      return row;
    };
    for (int meridian = 0; meridian < n(); ++meridian) {
      detail::zip_open(mesh_, meridian_row(meridian), meridian_row(meridian + 1), true);
    }
  }

  struct DiskVertex {
    VertexHandle vertex;
    int ring;
    double rho;
    double theta;
  };
  struct Disk {
    int side;  // -1 bottom (seam = grid row 0), +1 top (seam = grid row M)
    VertexHandle centre;
    std::vector<detail::Row> rings;    // rings 1 .. n_d (the last is the seam row of the grid)
    std::vector<DiskVertex> interior;  // the vertices of rings 1 .. n_d - 1
  };

  // The disk's vertices at their regular places: ring r at radius r R' / n_d with its points
  // at angle 2 pi i / c_r.
  Disk create_disk(int side) {
    const double z = side * (inner_half_height_ + blend_);
    const int rings = counts_.rings;
    Disk disk;
    disk.side = side;
    disk.centre = mesh_.add_vertex(Vec3(0, 0, z));
    for (int ring = 1; ring < rings; ++ring) {
      const int points = counts_.ring_points(ring);
      const double rho = ring * (inner_radius_ / rings);
      detail::Row row;
      for (int point = 0; point < points; ++point) {
        const double theta = point * (two_pi / points);
        const VertexHandle vertex =
            mesh_.add_vertex(Vec3(rho * std::cos(theta), rho * std::sin(theta), z));
        row.push_back({vertex, theta});
        disk.interior.push_back({vertex, ring, rho, theta});
      }
      disk.rings.push_back(row);
    }
    const int seam = side < 0 ? 0 : counts_.profile();
    detail::Row row;
    for (int meridian = 0; meridian < n(); ++meridian) {
      row.push_back({grid_[index(meridian, seam)], domain_[index(meridian, seam)].u});
    }
    disk.rings.push_back(row);
    return disk;
  }

  // Rings are rows (t = theta) at levels rho; counter-clockwise in (theta, rho) is the -z side,
  // outward for the bottom disk; the top disk flips. The connectivity comes from the regular
  // rings (and the seam ring, jittered only in theta), so every triangle is valid.
  void connect_disk(const Disk& disk) {
    const bool flip = disk.side > 0;
    detail::fan(mesh_, disk.centre, disk.rings.front(), flip);
    for (std::size_t ring = 0; ring + 1 < disk.rings.size(); ++ring) {
      detail::zip_closed(mesh_, disk.rings[ring], disk.rings[ring + 1], two_pi, flip);
    }
  }

  // Random: each interior ring vertex moves by uniform [-0.4, 0.4] x the ring spacing in rho
  // and x its ring's angular spacing in theta; a move that would fold one of its triangles
  // (normal not on the disk's outward side) is halved, up to 8 times, else the vertex stays.
  void jitter_disk(const Disk& disk) {
    const double z = disk.side * (inner_half_height_ + blend_);
    const double ring_spacing = inner_radius_ / counts_.rings;
    for (const DiskVertex& point : disk.interior) {
      const double rho_step = detail::jitter(engine_) * ring_spacing;
      const double theta_step =
          detail::jitter(engine_) * (two_pi / counts_.ring_points(point.ring));
      double scale = 1;
      for (int attempt = 0; attempt <= 8; ++attempt, scale /= 2) {
        const double rho = point.rho + scale * rho_step;
        const double theta = point.theta + scale * theta_step;
        mesh_.set_point(point.vertex, Vec3(rho * std::cos(theta), rho * std::sin(theta), z));
        if (faces_outward(point.vertex, disk.side)) break;
        if (attempt == 8) {
          mesh_.set_point(point.vertex, Vec3(point.rho * std::cos(point.theta),
                                             point.rho * std::sin(point.theta), z));
        }
      }
    }
  }

  bool faces_outward(VertexHandle vertex, int side) const {
    for (auto face : mesh_.vf_range(vertex)) {
      if (!(face_normal(mesh_, face)[2] * side > 0)) return false;
    }
    return true;
  }

  double radius_;
  double inner_radius_;
  double inner_half_height_;
  double blend_;
  CurvedCounts counts_;
  Sampling sampling_;
  RandomEngine engine_;
  Mesh mesh_;
  std::vector<VertexHandle> grid_;      // row-major: row * n + meridian
  std::vector<detail::Point2> domain_;  // (theta, t) of each grid vertex
  std::vector<Vec3> normals_;           // exact normal of each grid vertex
};

}  // namespace

Shape curved_blend(const CurvedBlendParams& params, const ShapeOptions& options) {
  check(params, options);
  const CurvedCounts counts = fit_curved(params, options);
  Shape shape;
  shape.mesh = CurvedBuilder(params, counts, options).build();
  shape.reference =
      std::make_shared<CurvedBlendSurface>(params.radius, params.height, params.blend);
  return shape;
}

}  // namespace fishbone::geom
