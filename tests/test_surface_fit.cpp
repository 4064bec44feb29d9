// Sampling a smooth reconstruction (geom/method/surface_fit.h; make_grid / make_ring_grid with
// GridSurface::smooth): on a random cylinder the along-feature tilt of the patch falls far
// below the faces' (h^4 against h^2), every sample stays on its rib plane, the fit never
// crosses a crease, and a poor fit falls back to the faces and is counted.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/method/grid.h"
#include "geom/method/grid_metrics.h"
#include "geom/method/ribs.h"
#include "geom/method/surface_fit.h"
#include "geom/shapes/shapes.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using fishbone::test::cylinder_ribs;

namespace {

// On every rib, the u where the rib polyline crosses the half-plane y = 0, x > 0: a trajectory
// whose face points lie exactly at angle 0 (the ribs' origins, nearest to the stations, are off
// it by O(h^3) along the rib, which would rotate every ring by its own small angle).
std::vector<double> angle_zero(const Ribs& ribs) {
  std::vector<double> u;
  for (const Rib& rib : ribs.ribs)
    for (std::size_t k = 0; k + 1 < rib.points.size(); ++k) {
      const Vec3 &p = rib.points[k].position, &q = rib.points[k + 1].position;
      if (p[0] > 0 && (p[1] < 0) != (q[1] < 0)) {
        u.push_back(rib.points[k].u +
                    (0 - p[1]) / (q[1] - p[1]) * (rib.points[k + 1].u - rib.points[k].u));
        break;
      }
    }
  return u;
}

GridOptions with_surface(std::size_t samples, GridSurface surface) {
  GridOptions options;
  options.samples = samples;
  options.surface = surface;
  return options;
}

// The input faces the grid covers: |z| < 1.5.
std::vector<FaceHandle> region(const Mesh& mesh) {
  std::vector<FaceHandle> faces;
  for (const FaceHandle f : mesh.faces())
    if (std::abs(face_centroid(mesh, f)[2]) < 1.5) faces.push_back(f);
  return faces;
}

struct CylinderFigures {
  double input = 0, faces = 0, smooth = 0;  // mean along-feature tilt (degrees)
  double distance = 0;                      // largest distance of a smooth sample to the circle
  double plane = 0;                         // largest distance of a sample to its rib plane
  std::size_t fallbacks = 0;
};

CylinderFigures cylinder_figures(std::size_t faces, std::uint64_t seed) {
  const Shape shape = cylinder({1, 4, 0}, {faces, Sampling::random, seed});
  const Ribs ribs = cylinder_ribs(shape.mesh, 16);
  const std::vector<double> start = angle_zero(ribs);
  REQUIRE(start.size() == ribs.ribs.size());
  const Grid on_faces =
      make_ring_grid(shape.mesh, ribs, start, with_surface(17, GridSurface::faces));
  const Grid smooth =
      make_ring_grid(shape.mesh, ribs, start, with_surface(17, GridSurface::smooth));
  CylinderFigures figures;
  figures.input = along_feature_tilt(shape.mesh, region(shape.mesh), on_faces).mean;
  figures.faces = along_feature_tilt(on_faces).mean;
  figures.smooth = along_feature_tilt(smooth).mean;
  for (std::size_t i = 0; i < smooth.rib_count; ++i)
    for (std::size_t j = 0; j < smooth.sample_count; ++j) {
      const Vec3& p = smooth.at(i, j).position;
      figures.distance = std::max(figures.distance, std::abs(std::hypot(p[0], p[1]) - 1));
      figures.plane = std::max(figures.plane, std::abs(smooth.planes[i].signed_distance(p)));
    }
  figures.fallbacks = smooth.fit.fallback_count();
  return figures;
}

}  // namespace

TEST_CASE("smooth surface: the along-feature tilt on a random cylinder falls as h^3 or better") {
  double previous = 0;
  for (const std::size_t faces : {12500, 50000}) {
    CylinderFigures mean;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const CylinderFigures f = cylinder_figures(faces, seed);
      mean.input += f.input / 3;
      mean.faces += f.faces / 3;
      mean.smooth += f.smooth / 3;
      mean.distance = std::max(mean.distance, f.distance);
      mean.plane = std::max(mean.plane, f.plane);
      mean.fallbacks += f.fallbacks;
    }
    std::printf(
        "random cylinder %zu faces: along-feature tilt input %.4g deg, faces %.4g (%.3gx), smooth "
        "%.4g (%.3gx); smooth samples <= %.3g off the circle, <= %.3g off their planes, %zu "
        "fallbacks\n",
        faces, mean.input, mean.faces, mean.faces / mean.input, mean.smooth,
        mean.smooth / mean.input, mean.distance, mean.plane, mean.fallbacks);
    CHECK(mean.fallbacks == 0);
    CHECK(mean.plane <= 1e-12);
    if (faces == 50000) {
      CHECK(mean.smooth <= 0.02 * mean.input);
      CHECK(mean.smooth * 8 <= previous);
    }
    previous = mean.smooth;
  }
}

namespace {

// A crease (100 degrees unless told) along the x axis (geom/shapes/shapes.h): ribs across it, a
// grid over s in [-0.5, 0.5] on both squares.
struct CreaseGrids {
  Shape shape;
  Ribs ribs;
  Grid faces, smooth;
};

CreaseGrids crease_grids(bool aliased, std::uint64_t seed, double angle = 100,
                         Sampling sampling = Sampling::random) {
  CreaseGrids c{crease({angle, 2, aliased}, {8000, sampling, seed}), {}, {}, {}};
  CutOptions options;
  options.stations = StationSpec::by_count(20);
  options.reach = 0.8;
  c.ribs = cut(c.shape.mesh, make_backbone({Vec3(-0.8, 0, 0), Vec3(0.8, 0, 0)}, {}), options);
  const std::vector<double> a(c.ribs.ribs.size(), -0.5), b(c.ribs.ribs.size(), 0.5);
  c.faces = make_grid(c.shape.mesh, c.ribs, a, b, with_surface(17, GridSurface::faces));
  c.smooth = make_grid(c.shape.mesh, c.ribs, a, b, with_surface(17, GridSurface::smooth));
  return c;
}

// Distance of p to the plane of the square on its side of the crease (y < 0 or y >= 0); a
// point on the crease line is on both.
double off_own_plane(const Vec3& p, double angle = 100) {
  const double a = angle / 2 * std::numbers::pi / 180;
  const Vec3 normal(0, p[1] < 0 ? -std::cos(a) : std::cos(a), std::sin(a));
  return std::abs(OpenMesh::dot(p, normal));
}

}  // namespace

TEST_CASE("smooth surface: on a crease kept as edges no sample leaves its plane or its side") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const CreaseGrids c = crease_grids(false, seed);
    double plane = 0, side = 0, moved = 0;
    for (std::size_t k = 0; k < c.smooth.samples.size(); ++k) {
      const Vec3& p = c.smooth.samples[k].position;
      plane =
          std::max(plane, std::abs(c.smooth.planes[k / c.smooth.sample_count].signed_distance(p)));
      side = std::max(side, off_own_plane(p));
      moved = std::max(moved, (p - c.faces.samples[k].position).norm());
    }
    std::printf(
        "crease seed %llu: smooth samples <= %.3g off their rib planes, <= %.3g off their "
        "side's plane, moved <= %.3g, %zu fallbacks\n",
        static_cast<unsigned long long>(seed), plane, side, moved, c.smooth.fit.fallback_count());
    CHECK(plane <= 1e-12);
    CHECK(side <= 1e-9);
    CHECK(moved <= 1e-9);
    CHECK(c.smooth.fit.fallback_count() == 0);
    // The grid's structure is kept exactly: the along-feature variation stays 0.
    CHECK(along_feature_variation(c.smooth).column_spread_max <= 1e-9);
  }
}

TEST_CASE("smooth surface: on an aliased crease every sample lies on its own side's plane") {
  // Staircase triangles straddle the crease: the faces' samples there lie between the planes
  // (up to 0.009 off). The crease is located on each rib (the sides' fitted lines meet at the
  // crease point), and each side is fitted from its own support only: every sample lies on its
  // side's plane and on its rib plane, none falls back.
  const char* names[] = {"aligned", "random", "decimated"};
  for (const double angle : {90.0, 100.0, 120.0})
    for (const Sampling sampling : {Sampling::random, Sampling::decimated}) {
      double faces_off = 0, fitted_off = 0, plane = 0;
      std::size_t fallbacks = 0, samples = 0;
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const CreaseGrids c = crease_grids(true, seed, angle, sampling);
        const GridFitRecord& fit = c.smooth.fit;
        REQUIRE(fit.reasons.size() == c.smooth.samples.size());
        for (std::size_t k = 0; k < c.smooth.samples.size(); ++k) {
          const Vec3& p = c.smooth.samples[k].position;
          const std::size_t i = k / c.smooth.sample_count;
          plane = std::max(plane, std::abs(c.smooth.planes[i].signed_distance(p)));
          faces_off = std::max(faces_off, off_own_plane(c.faces.samples[k].position, angle));
          fitted_off = std::max(fitted_off, off_own_plane(p, angle));
        }
        fallbacks += fit.fallback_count();
        samples += c.smooth.samples.size();
      }
      std::printf(
          "aliased crease %g deg %s, seeds 1-3: faces' samples <= %.3g off their side's plane, "
          "smooth ones <= %.3g, <= %.3g off their rib planes; %zu of %zu fall back\n",
          angle, names[static_cast<int>(sampling)], faces_off, fitted_off, plane, fallbacks,
          samples);
      CHECK(faces_off > 1e-3);  // the case is not trivial
      CHECK(fitted_off <= 1e-12);
      CHECK(plane <= 1e-12);
      CHECK(fallbacks == 0);
    }
}

TEST_CASE("smooth surface: a crease that cannot be located stays on the faces and is counted") {
  // Short ribs (reach 0.25) and a large support (radius about 0.2): the anchors 1.5 radii from
  // the turn lie beyond the ribs' ends, so no crease is located; the crease's stretch of every
  // rib stays on the faces (on the rib polyline), counted as "crease not located".
  const Shape shape = crease({100, 2, true}, {8000, Sampling::random, 1});
  CutOptions cut_options;
  cut_options.stations = StationSpec::by_count(10);
  cut_options.reach = 0.25;
  const Ribs ribs =
      cut(shape.mesh, make_backbone({Vec3(-0.8, 0, 0), Vec3(0.8, 0, 0)}, {}), cut_options);
  const std::vector<double> a(ribs.ribs.size(), -0.2), b(ribs.ribs.size(), 0.2);
  Grid grid = make_grid(shape.mesh, ribs, a, b, with_surface(9, GridSurface::faces));
  SurfaceFitOptions options;
  options.support = 6;
  place_on_fit(shape.mesh, ribs, grid, options);
  const GridFitRecord& fit = grid.fit;
  std::size_t fallbacks = 0;
  for (std::size_t k = 0; k < grid.samples.size(); ++k)
    if (fit.reasons[k] != FitFallback::none) {
      ++fallbacks;
      const GridSample& sample = grid.samples[k];  // left on the faces, at its u
      CHECK((sample.position - ribs.ribs[k / grid.sample_count].position_at(sample.u)).norm() <=
            1e-12);
    }
  const std::size_t crease_count = fit.why[static_cast<std::size_t>(FitFallback::crease)];
  std::printf("short ribs across an aliased crease: %zu of %zu samples fall back (%zu crease)\n",
              fallbacks, grid.samples.size(), crease_count);
  CHECK(crease_count > 0);
  CHECK(fallbacks == fit.fallback_count());
  const std::string warning = fit_fallback_warning(fit, grid.samples.size());
  CHECK(warning.find("crease not located") != std::string::npos);
}
