// Tests of backbone snapping (geom/method/snap.h): onto a crease that is a line of mesh edges
// (exact), an aliased crease (within the staircase), a blend's middle line; the re-cut ribs, the
// iteration cap and flag, the station spec, and the errors.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/io.h"
#include "geom/mesh/mesh.h"
#include "geom/method/backbone.h"
#include "geom/method/ribs.h"
#include "geom/method/snap.h"
#include "geom/method/trajectory.h"
#include "geom/shapes/shapes.h"
#include "tests/geometry_fixtures.h"

using namespace fishbone::geom;
using namespace fishbone::test;

namespace {

constexpr std::size_t kStations = 40;

double worst_station_distance(const Backbone& backbone, std::size_t count) {
  double worst = 0;
  for (const Station& station : place_stations(backbone, StationSpec::by_count(count)))
    worst = std::max(worst, distance_to_x_axis(station.position));
  return worst;
}

}  // namespace

TEST_CASE("snap: onto a crease that is a line of mesh edges, the stations lie on it") {
  for (const Sampling sampling : samplings)
    for (const std::uint64_t seed : seeds) {
      const Shape shape = crease({}, {20000, sampling, seed});
      const double size = bounds(shape.mesh).diagonal();
      const Backbone backbone = make_backbone(off_crease, {});
      const Ribs ribs = cut_along(shape.mesh, backbone, kStations, 0.5);
      REQUIRE(worst_station_distance(backbone, kStations) > 0.01);  // really off the crease
      const SnapResult snapped = snap(shape.mesh, backbone, ribs, {});
      INFO(sampling_name(sampling) << " seed " << seed << ": " << snapped.iterations
                                   << " rounds, movement " << snapped.movement);
      CHECK(snapped.converged);
      // The first round puts the crest points on the line; the second confirms it.
      CHECK(snapped.iterations == 2);
      CHECK(snapped.movement <= 1e-9 * size);
      CHECK(worst_station_distance(snapped.backbone, kStations) <= 1e-9 * size);
      CHECK_FALSE(snapped.ribs.has_value());
    }
}

TEST_CASE("snap: onto an aliased crease, the stations stay within the staircase") {
  for (const Sampling sampling : samplings)
    for (const std::uint64_t seed : seeds) {
      CreaseParams params;
      params.aliased = true;
      const Shape shape = crease(params, {20000, sampling, seed});
      const double staircase = staircase_width(shape.mesh);
      const Backbone backbone = make_backbone(off_crease, {});
      const SnapResult snapped =
          snap(shape.mesh, backbone, cut_along(shape.mesh, backbone, kStations, 0.5), {});
      const double worst = worst_station_distance(snapped.backbone, kStations);
      // The smoothing keeps the snapped backbone nearly straight along the staircase.
      double tangent_deviation = 0;
      for (int k = 0; k <= 100; ++k) {
        const Vec3 t = snapped.backbone.tangent(snapped.backbone.length() * k / 100.0);
        tangent_deviation = std::max(tangent_deviation, std::acos(std::min(1.0, std::abs(t[0]))));
      }
      INFO(sampling_name(sampling)
           << " seed " << seed << ": stations " << worst << ", staircase " << staircase
           << ", tangent deviation " << tangent_deviation * 180 / M_PI << " degrees, "
           << snapped.iterations << " rounds");
      CHECK(snapped.converged);
      CHECK(worst < staircase);
      CHECK(tangent_deviation * 180 / M_PI < 5);
    }
}

TEST_CASE("snap: onto a blend_box edge, the stations lie near the blend's middle line") {
  // Blend centre line (x, 0.7, 0.7), radius 0.3; the middle line is at 45 degrees around it.
  const double radius = 0.3;
  const std::vector<Vec3> picked{{-1.5, 0.99, 0.9}, {0, 1.0, 0.88}, {1.5, 0.98, 0.92}};
  for (const Sampling sampling : samplings)
    for (const std::uint64_t seed : seeds) {
      const Shape shape = blend_box({}, {20000, sampling, seed});
      const Backbone backbone = make_backbone(picked, {});
      const SnapResult snapped =
          snap(shape.mesh, backbone, cut_along(shape.mesh, backbone, 60, 0.8), {});
      double worst = 0;
      for (const Station& station : place_stations(snapped.backbone, StationSpec::by_count(60))) {
        const Vec3 p = station.position;
        const double off_surface = std::hypot(p[1] - 0.7, p[2] - 0.7) - radius;
        const double along_arc = radius * (std::atan2(p[2] - 0.7, p[1] - 0.7) - M_PI / 4);
        worst = std::max(worst, std::hypot(off_surface, along_arc));
      }
      INFO(sampling_name(sampling) << " seed " << seed << ": worst " << worst << " after "
                                   << snapped.iterations << " rounds");
      CHECK(snapped.converged);
      CHECK(worst <= (sampling == Sampling::aligned ? 1e-4 : 0.05) * radius);
    }
}

TEST_CASE("snap: the re-cut ribs have their crest at the origin") {
  const Shape shape = crease({}, {20000, Sampling::random, 5});
  const double size = bounds(shape.mesh).diagonal();
  const Backbone backbone = make_backbone(off_crease, {});
  SnapOptions options;
  options.cut_snapped = true;
  const SnapResult snapped =
      snap(shape.mesh, backbone, cut_along(shape.mesh, backbone, kStations, 0.5), options);
  REQUIRE(snapped.ribs.has_value());
  REQUIRE(snapped.ribs->ribs.size() == kStations);
  CHECK(snapped.ribs->reach == 0.5);
  for (const double u : crest_trajectory(*snapped.ribs, {}).u) CHECK(std::abs(u) <= 1e-9 * size);
}

TEST_CASE("snap: keeps the given station spec and stops at the iteration cap") {
  CreaseParams params;
  params.aliased = true;
  const Shape shape = crease(params, {20000, Sampling::random, 1});
  const Backbone backbone = make_backbone(off_crease, {});
  CutOptions cut_options;
  cut_options.stations = StationSpec::by_step(0.1);
  cut_options.reach = 0.5;
  const Ribs ribs = cut(shape.mesh, backbone, cut_options);
  SnapOptions options;
  options.stations = cut_options.stations;
  options.tolerance = 1e-15;  // unreachable on a staircase
  options.max_iterations = 3;
  options.cut_snapped = true;
  const SnapResult snapped = snap(shape.mesh, backbone, ribs, options);
  CHECK_FALSE(snapped.converged);
  CHECK(snapped.iterations == 3);
  CHECK(snapped.movement > 0);
  REQUIRE(snapped.ribs.has_value());
  const std::size_t intervals =
      static_cast<std::size_t>(std::ceil(snapped.backbone.length() / 0.1 - 1e-9));
  CHECK(snapped.ribs->ribs.size() == intervals + 1);
}

TEST_CASE("snap: errors say which round and which rib") {
  const Shape shape = crease({}, {20000, Sampling::aligned, 1});
  const Backbone leaving = make_backbone({{-0.9, 0.02, 0.0}, {0.9, 0.9, -0.9}}, {});
  const Ribs ribs = cut_along(shape.mesh, leaving, 20, 0.5);
  try {
    snap(shape.mesh, leaving, ribs, {});
    FAIL("no error");
  } catch (const GeometryError& error) {
    CHECK(std::string(error.what()) ==
          "snap (round 1): crest: rib 6: no bend within the search window u in [0.1714, "
          "0.5022]; the backbone is not near a feature there (the rib turns by 0 degrees in the "
          "window, less than min_turning 1); the backbone strays from the feature between the "
          "picks there: station 6 (t = 0.3158, at (-0.3316, 0.2979, -0.2842)) is 0.4371 from the "
          "last crest found, on rib 5 at (-0.1849, 0, 0) (the feature's line runs there); add a "
          "pick on the feature near t = 0.3158, or use a larger reach");
  }
  SnapOptions bad;
  bad.tolerance = 0;
  CHECK_THROWS_AS(snap(shape.mesh, leaving, ribs, bad), ArgumentError);
  bad = {};
  bad.max_iterations = 0;
  CHECK_THROWS_AS(snap(shape.mesh, leaving, ribs, bad), ArgumentError);
}

TEST_CASE("snap: onto the curved rim of a curved_blend, the stations lie near its middle") {
  // Radius 2, height 1, blend 0.3: the rim's middle is the circle of radius 1.912 at z = 0.412.
  // The backbone starts 0.04 outside it and a little below, wavy in height.
  const double rho = 2 - 0.3 + 0.3 / std::sqrt(2.0);
  const double z = 0.2 + 0.3 / std::sqrt(2.0);
  std::vector<Vec3> picked;
  for (int k = 0; k <= 8; ++k) {
    const double a = -M_PI / 2 + k * M_PI / 8;
    picked.emplace_back((rho + 0.04) * std::cos(a), (rho + 0.04) * std::sin(a),
                        z - 0.03 + 0.01 * std::sin(3 * a));
  }
  const Backbone backbone = make_backbone(picked, {});
  for (const Sampling sampling : samplings) {
    const Shape shape = curved_blend({2.0, 1.0, 0.3}, {20000, sampling, 3});
    const SnapResult snapped =
        snap(shape.mesh, backbone, cut_along(shape.mesh, backbone, 60, 0.6), {});
    double worst = 0;
    for (const Station& station : place_stations(snapped.backbone, StationSpec::by_count(60))) {
      const Vec3 p = station.position;
      worst = std::max(worst, std::hypot(std::hypot(p[0], p[1]) - rho, p[2] - z));
    }
    INFO(sampling_name(sampling) << ": worst " << worst << " after " << snapped.iterations
                                 << " rounds");
    CHECK(snapped.converged);
    // Measured <= 0.0031 (the smoothing's pull at the natural ends dominates on aligned).
    CHECK(worst <= 0.01);
  }
}

TEST_CASE("snap: onto a sharp edge with a second sharp edge a narrow face away") {
  // The end of a thin slab along the x axis: top face z = 0 (y in [0, 1]), end face y = 0 only
  // 0.04 high, bottom face z = -0.04; quads of 0.025 along and across, every node line a line of
  // mesh edges. The crest window (0.15) holds both edges: the crest used to fall on the end
  // face, and snapping wandered off the edge without converging (fandisk's straight edge).
  const std::vector<double> ys{1, 0.75, 0.5, 0.25, 0.1, 0.075, 0.05, 0.025, 0};
  std::vector<std::array<double, 2>> profile;
  for (const double y : ys) profile.push_back({y, 0});
  profile.push_back({0, -0.02});
  for (auto it = ys.rbegin(); it != ys.rend(); ++it) profile.push_back({*it, -0.04});
  const Mesh mesh = extruded_profile(profile, 80);
  const Backbone backbone =
      make_backbone({{-0.8, 0.03, 0.02}, {0, 0.01, 0.03}, {0.8, 0.02, 0.01}}, {});
  SnapOptions options;
  options.cut_snapped = true;
  const SnapResult snapped = snap(mesh, backbone, cut_along(mesh, backbone, 30, 0.3), options);
  CHECK(snapped.converged);
  CHECK(snapped.iterations <= 3);
  CHECK(worst_station_distance(snapped.backbone, 30) <= 1e-9);
  REQUIRE(snapped.ribs.has_value());
  for (const double u : crest_trajectory(*snapped.ribs, {}).u) CHECK(std::abs(u) <= 1e-9);
}

TEST_CASE("snap: on fandisk_remeshed's aliased edges, converges in a few rounds at any reach") {
  // data/fandisk_remeshed.off: the edge x = 0.4603, y = 0.25555 beside the narrow end face
  // (issue 10: the backbone still moved 3%, 1.7%, 1.6%, 1.7% of the edge's length in rounds
  // 1-4, then a rib "had no bend"), and the edge x = -0.4603 between the back plane and the
  // curved face (it stalled at 1.2e-4 a round: the ends slid along the edge, which the
  // movement counted). Reach from 1.5 to 4 times a grid half-width of 0.04.
  const Mesh mesh = read_mesh(FISHBONE_DATA_DIR "/fandisk_remeshed.off").mesh;
  struct Edge {
    std::vector<Vec3> picks;
    Vec3 a, b;  // the ground truth's edge line through a and b
    std::size_t ribs;
  };
  const std::vector<Edge> edges{
      {{{0.4603, 0.2555, 0.2781}, {0.4603, 0.2555, -0.0960}, {0.4603, 0.2555, -0.4700}},
       {0.46025, 0.25555, 0},
       {0.46025, 0.25555, 1},
       74},
      {{{-0.4603, -0.2011, 0.1410}, {-0.4603, 0.0115, 0.1142}, {-0.4603, 0.2256, 0.1036}},
       {-0.46025, -0.2011, 0.1410},
       {-0.46025, 0.2256, 0.1036},
       42}};
  for (const Edge& edge : edges)
    for (const double factor : {1.5, 2.0, 3.0, 4.0}) {
      const double reach = factor * 0.04;
      const Backbone backbone = make_backbone(edge.picks, {});
      SnapOptions options;
      options.stations = StationSpec::by_count(edge.ribs);
      const SnapResult snapped =
          snap(mesh, backbone, cut_along(mesh, backbone, edge.ribs, reach), options);
      const Vec3 direction = (edge.b - edge.a).normalized();
      double worst = 0;
      for (const Station& station : place_stations(snapped.backbone, *options.stations)) {
        const Vec3 d = station.position - edge.a;
        worst = std::max(worst, (d - OpenMesh::dot(d, direction) * direction).norm());
      }
      INFO("edge from " << edge.picks.front() << ", reach " << reach << ": " << snapped.iterations
                        << " rounds, movement " << snapped.movement << ", worst " << worst);
      CHECK(snapped.converged);
      CHECK(snapped.iterations <= 6);  // measured 2-6 (6: reach 0.06, tolerance 6e-5)
      // Measured 0.0031 (edge x = 0.4603: the crest lies on the staircase, which cuts the
      // corner) and up to 0.0100 (x = -0.4603, against the line through its end picks);
      // before: no convergence on the first edge, a stall at 1.2e-4 a round on the second.
      CHECK(worst <= 0.0116);  // the remeshing's edge length
    }
}

TEST_CASE("snap: on an exact crease no crest point is an outlier, one round converges") {
  const Shape shape = crease({}, {20000, Sampling::aligned, 1});
  const Backbone backbone = make_backbone({{-0.9, 0.0, 0.0}, {0.9, 0.0, 0.0}}, {});
  SnapOptions options;
  options.max_iterations = 1;
  const SnapResult clean =
      snap(shape.mesh, backbone, cut_along(shape.mesh, backbone, 21, 0.5), options);
  CHECK(clean.outliers.empty());
  CHECK(clean.disagreeing.empty());
  CHECK(clean.converged);
}

TEST_CASE("snap: the warning names the ribs that disagree and the outliers") {
  SnapResult result{make_backbone({{0, 0, 0}, {1, 0, 0}}, {}),
                    std::nullopt,
                    10,
                    0.003,
                    false,
                    {4, 5, 9},
                    {{19, 0.001}, {20, 0.003}, {21, 0.002}, {30, 0.0011}},
                    {0.003}};
  CHECK(snap_warning(result) ==
        "snap did not converge in 10 rounds (the backbone still moved 0.003): the crest points of "
        "ribs 19-21, 30 disagree with the last backbone by up to 0.003 (rib 20); the crest points "
        "of ribs 4-5, 9 were outliers (replaced by their neighbours' fit); the last backbone is "
        "used");
}

TEST_CASE("snap: the remark of a converged snap gives every round's movement") {
  SnapResult result{make_backbone({{0, 0, 0}, {1, 0, 0}}, {}),
                    std::nullopt,
                    3,
                    2.5e-6,
                    true,
                    {7},
                    {},
                    {0.00412, 0.000131, 2.5e-6}};
  CHECK(snap_remark(result) ==
        "snap converged in 3 rounds (the backbone moved 0.00412, 0.000131, 2.5e-06); the crest "
        "points of ribs 7 were outliers (replaced by their neighbours' fit)");
  result.iterations = 1;
  result.outliers.clear();
  result.movements = {1e-9};
  CHECK(snap_remark(result) == "snap converged in 1 round (the backbone moved 1e-09)");
}

TEST_CASE("snap: a backbone that strays from the feature between picks is reported as such") {
  // anchor_remeshed's concave edge where the lug meets the plate, picked by three points only
  // (it curves where the cone meets the plate): in round 2 rib 16 finds no bend. The error says
  // the backbone strays from the feature there, how far, and where a pick would help.
  const Mesh mesh = read_mesh(FISHBONE_DATA_DIR "/anchor_remeshed.off").mesh;
  const Backbone backbone =
      make_backbone({{0.47, -0.2, 0.0217}, {0.1292, -0.2, 0.0217}, {-0.2045, -0.157, 0.0217}}, {});
  SnapOptions options;
  options.stations = StationSpec::by_count(67);
  std::string message;
  try {
    snap(mesh, backbone, cut_along(mesh, backbone, 67, 0.08), options);
  } catch (const GeometryError& error) {
    message = error.what();
  }
  INFO(message);
  CHECK(message.find("snap (round 2): crest: rib 16: no bend within the search window") == 0);
  CHECK(message.find("the backbone strays from the feature between the picks there: station 16 "
                     "(t = 0.2424") != std::string::npos);
  CHECK(message.find("add a pick on the feature near t = 0.2424") != std::string::npos);
}
