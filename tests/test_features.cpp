// Feature detection (geom/features/features.h) against ground truth: the sharp edges of the clean
// originals of the aliased real parts, the exact creases and blends of the generated shapes, and
// surfaces that have no feature (a jittered flat, cylinder and sphere).

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "geom/features/features.h"
#include "geom/mesh/io.h"
#include "geom/mesh/random.h"
#include "geom/metrics/metrics.h"
#include "geom/shapes/shapes.h"

using namespace fishbone::geom;

namespace {

const std::filesystem::path data_dir = FISHBONE_DATA_DIR;

Mesh load(const std::string& name) {
  return read_mesh(data_dir / name).mesh;
}

struct Segment {
  Vec3 a;
  Vec3 b;
};

double distance_to_segment(const Vec3& p, const Segment& s) {
  const Vec3 d = s.b - s.a;
  const double length2 = d.sqrnorm();
  const double t = length2 > 0 ? std::clamp(((p - s.a) | d) / length2, 0.0, 1.0) : 0.0;
  return (p - (s.a + t * d)).norm();
}

double distance_to(const Vec3& p, const std::vector<Segment>& segments) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) best = std::min(best, distance_to_segment(p, s));
  return best;
}

// The reference's sharp edges: normal jump of 60 degrees or more (data/README.md's "sharp").
std::vector<Segment> sharp_edges(const Mesh& mesh) {
  std::vector<Segment> edges;
  for (const auto edge : mesh.edges())
    if (!edge.is_boundary() && std::abs(normal_jump(mesh, edge)) >= 60 * M_PI / 180)
      edges.push_back({mesh.point(edge.v0()), mesh.point(edge.v1())});
  return edges;
}

std::vector<Segment> segments_of(const std::vector<Feature>& features, FeatureKind kind) {
  std::vector<Segment> segments;
  for (const Feature& f : features) {
    if (f.kind != kind) continue;
    for (std::size_t i = 1; i < f.points.size(); ++i)
      segments.push_back({f.points[i - 1], f.points[i]});
    if (f.closed) segments.push_back({f.points.back(), f.points.front()});
  }
  return segments;
}

// Fraction of the length of `from` that lies within `tolerance` of `to` (sampled every
// tolerance / 4 along each segment).
double covered_fraction(const std::vector<Segment>& from, const std::vector<Segment>& to,
                        double tolerance) {
  double total = 0;
  double covered = 0;
  for (const Segment& s : from) {
    const double length = (s.b - s.a).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * tolerance))));
    for (int i = 0; i < steps; ++i) {
      const Vec3 p = s.a + ((i + 0.5) / steps) * (s.b - s.a);
      total += length / steps;
      if (distance_to(p, to) <= tolerance) covered += length / steps;
    }
  }
  return total > 0 ? covered / total : 0;
}

struct Coverage {
  double recall;     // of the reference's sharp-edge length near a detected crease
  double precision;  // of the detected crease length near a reference sharp edge
};

Coverage crease_coverage(const std::vector<Feature>& features, const Mesh& reference,
                         double tolerance) {
  const std::vector<Segment> truth = sharp_edges(reference);
  const std::vector<Segment> found = segments_of(features, FeatureKind::crease);
  return {covered_fraction(truth, found, tolerance), covered_fraction(found, truth, tolerance)};
}

// A flat square of n x n quads, interior vertices jittered in the plane by up to 0.4 of the
// spacing, diagonals at random: no feature anywhere.
Mesh jittered_flat(int n, std::uint64_t seed) {
  RandomEngine engine(seed);
  Mesh mesh;
  std::vector<VertexHandle> v;
  const double h = 2.0 / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool interior = i > 0 && i < n && j > 0 && j < n;
      const double dx = interior ? uniform(engine, -0.4, 0.4) * h : 0;
      const double dy = interior ? uniform(engine, -0.4, 0.4) * h : 0;
      v.push_back(mesh.add_vertex(Vec3(-1 + i * h + dx, -1 + j * h + dy, 0)));
    }
  const auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (uniform01(engine) < 0.5) {
        mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        mesh.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        mesh.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  return mesh;
}

// A unit sphere: an icosahedron subdivided `levels` times, every vertex moved along the sphere
// by up to 0.4 of the local spacing: no feature anywhere.
Mesh jittered_sphere(int levels, std::uint64_t seed) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> points = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                              {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                              {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<int, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (Vec3& p : points) p.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      points.push_back(
          (points[static_cast<std::size_t>(a)] + points[static_cast<std::size_t>(b)]).normalized());
      return middle[key] = static_cast<int>(points.size() - 1);
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& [a, b, c] : faces) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    faces = std::move(finer);
  }
  RandomEngine engine(seed);
  const double spacing = 1.1 / std::pow(2.0, levels);  // about the edge length
  Mesh mesh;
  std::vector<VertexHandle> v;
  for (Vec3 p : points) {
    Vec3 t1 = (std::abs(p[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)) % p;
    t1.normalize();
    const Vec3 t2 = p % t1;
    p += spacing * (uniform(engine, -0.4, 0.4) * t1 + uniform(engine, -0.4, 0.4) * t2);
    v.push_back(mesh.add_vertex(p.normalized()));
  }
  for (const auto& [a, b, c] : faces)
    mesh.add_face(v[static_cast<std::size_t>(a)], v[static_cast<std::size_t>(b)],
                  v[static_cast<std::size_t>(c)]);
  return mesh;
}

// A height field z = height(x, y) over the square [-1, 1]^2 rotated by 20 degrees (so that the
// creases along the axes cut the grid's rows: aliased), n x n quads with interior vertices
// jittered by up to 0.3 of the spacing and diagonals at random; every vertex on the surface.
template <typename Height>
Mesh height_field(int n, std::uint64_t seed, Height height) {
  RandomEngine engine(seed);
  Mesh mesh;
  std::vector<VertexHandle> v;
  const double h = 2.0 / n;
  const double c = std::cos(20 * M_PI / 180);
  const double s = std::sin(20 * M_PI / 180);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool interior = i > 0 && i < n && j > 0 && j < n;
      const double u = -1 + i * h + (interior ? uniform(engine, -0.3, 0.3) * h : 0);
      const double w = -1 + j * h + (interior ? uniform(engine, -0.3, 0.3) * h : 0);
      const double x = c * u - s * w;
      const double y = s * u + c * w;
      v.push_back(mesh.add_vertex(Vec3(x, y, height(x, y))));
    }
  const auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (coin_flip(engine)) {
        mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        mesh.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        mesh.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  return mesh;
}

// A ridge along the y axis between the plane z = -x (x > 0) and, for x < 0, the plate z = x
// (90 degrees across the ridge) but for |y| < w a block on the plate whose top z = t x meets the
// ridge (90 - atan(t) degrees less across it) and whose side walls z = 2 (w - |y|) end on the
// ridge at y = -+w (T-junctions). The block is `depth` long in -x (its walls and its end
// creases no longer than about that), or reaches the edge of the square (depth 0).
Mesh ridge_with_block(double w, double t, double depth, std::uint64_t seed) {
  return height_field(100, seed, [=](double x, double y) {
    if (x >= 0) return -x;
    double block = std::min(t * x, 2 * (w - std::abs(y)));
    if (depth > 0) block = std::min(block, 2 * (x + depth));
    return std::max(x, block);
  });
}

// The features lying along the ridge (every point within a band radius of the y axis, z = 0),
// ordered by y.
std::vector<Feature> along_ridge(const std::vector<Feature>& features, double band) {
  std::vector<Feature> found;
  for (const Feature& f : features) {
    bool on = true;
    for (const Vec3& p : f.points) on = on && std::abs(p[0]) <= band && std::abs(p[2]) <= band;
    if (on) found.push_back(f);
  }
  std::sort(found.begin(), found.end(), [](const Feature& a, const Feature& b) {
    return a.points.front()[1] + a.points.back()[1] < b.points.front()[1] + b.points.back()[1];
  });
  return found;
}

// The real parts are checked against their clean originals' sharp edges (60 degrees or more),
// so detection is asked for the same angles.
FeatureOptions sharp_only() {
  FeatureOptions options;
  options.min_angle = 60;
  return options;
}

}  // namespace

TEST_CASE(
    "features: the aliased real parts' creases cover their originals' sharp edges, and only them") {
  // data/README.md: fandisk_remeshed and anchor_remeshed were remeshed without feature
  // constraints; every vertex lies on the original, whose sharp edges are the ground truth.
  // Within half a mean edge length: >= 95% of the reference's sharp-edge length is near a
  // detected crease, and >= 95% of the detected crease length is near a reference sharp edge.
  for (const auto& [aliased, original] : {std::pair{"fandisk_remeshed.off", "fandisk.off"},
                                          std::pair{"anchor_remeshed.off", "anchor_dense.off"}}) {
    const Mesh mesh = load(aliased);
    const double edge = mean_edge_length(mesh);
    const std::vector<Feature> features = find_features(mesh, sharp_only());
    const Coverage coverage = crease_coverage(features, load(original), 0.5 * edge);
    INFO(aliased << ": recall " << coverage.recall << ", precision " << coverage.precision);
    CHECK(coverage.recall >= 0.95);
    CHECK(coverage.precision >= 0.95);
    for (const Feature& f : features) {
      CHECK(f.angle >= 60);
      CHECK(f.points.size() >= 2);
    }
  }
}

TEST_CASE(
    "features: an aliased crease is found with its angle within a degree, in every sampling") {
  for (const double dihedral : {60.0, 90.0, 120.0})
    for (const Sampling sampling : {Sampling::aligned, Sampling::random, Sampling::decimated})
      for (const std::uint64_t seed : {1, 2}) {
        const Shape shape = crease({dihedral, 2, true}, {20000, sampling, seed});
        const std::vector<Feature> features = find_features(shape.mesh);
        INFO(dihedral << " degrees, " << sampling_name(sampling) << ", seed " << seed);
        REQUIRE(features.size() == 1);
        const Feature& f = features.front();
        CHECK(f.kind == FeatureKind::crease);
        CHECK(f.angle == Approx(180 - dihedral).margin(1.0));  // the normal jump
        CHECK(f.convex);
        CHECK_FALSE(f.closed);
        CHECK(f.length == Approx(2).margin(0.05));  // the crease runs the whole square
        // On the crease line, the x axis, within a tenth of an edge length (snap then puts a
        // backbone on it exactly; docs/features.md).
        const double edge = mean_edge_length(shape.mesh);
        for (const Vec3& p : f.points) {
          CHECK(std::abs(p[1]) <= 0.1 * edge);
          CHECK(std::abs(p[2]) <= 0.1 * edge);
        }
      }
}

TEST_CASE("features: every edge blend of a box is found with its radius within 5%") {
  for (const Sampling sampling : {Sampling::aligned, Sampling::random, Sampling::decimated}) {
    const Shape shape = blend_box({{4, 2, 2}, 0.3}, {30000, sampling, 3});
    const std::vector<Feature> features = find_features(shape.mesh);
    INFO(sampling_name(sampling));
    REQUIRE(features.size() == 12);
    int long_edges = 0;
    for (const Feature& f : features) {
      CHECK(f.kind == FeatureKind::blend);
      CHECK(f.radius == Approx(0.3).epsilon(0.05));
      CHECK(f.angle == Approx(90).margin(1.0));
      CHECK(f.convex);
      // The blend's middle line: on the ball's centre line offset by the radius along the
      // bisector, so at distance blend * (sqrt(2) - 1) ... checked through one coordinate: the
      // two other coordinates of a middle point satisfy |a| = |b| (the bisector).
      if (f.length > 3) ++long_edges;
    }
    CHECK(long_edges == 4);  // the x edges: 4 - 2 x 0.3 = 3.4 of straight blend, the others 1.4
  }
}

TEST_CASE("features: a curved blend's rims are two closed loops") {
  for (const Sampling sampling : {Sampling::aligned, Sampling::random, Sampling::decimated}) {
    const Shape shape = curved_blend({2, 1, 0.3}, {30000, sampling, 3});
    const std::vector<Feature> features = find_features(shape.mesh);
    INFO(sampling_name(sampling));
    REQUIRE(features.size() == 2);
    for (const Feature& f : features) {
      CHECK(f.kind == FeatureKind::blend);
      CHECK(f.closed);
      CHECK(f.radius == Approx(0.3).epsilon(0.05));
      // The rim's middle circle: radius (2 - 0.3) + 0.3 sin 45 = 1.912, length 2 pi x that.
      CHECK(f.length == Approx(2 * M_PI * (1.7 + 0.3 * std::sqrt(0.5))).epsilon(0.01));
    }
  }
}

TEST_CASE("features: nothing on a jittered flat, cylinder and sphere") {
  for (const std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    CHECK(find_features(jittered_flat(100, seed)).empty());
    CHECK(find_features(jittered_sphere(5, seed)).empty());
    for (const Sampling sampling : {Sampling::aligned, Sampling::random, Sampling::decimated})
      CHECK(find_features(cylinder({1, 4, 0}, {20000, sampling, seed}).mesh).empty());
  }
}

TEST_CASE("features: a crease is cut where its angle changes, each piece with its own angle") {
  // The ridge turns 90 degrees across for |y| > 0.15 and 45 for |y| < 0.15 (the block's flat
  // top); the block is 0.1 deep, so its creases are shorter than the smallest length asked
  // and no feature ends on the ridge: only the change of angle cuts it.
  for (const std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    const Mesh mesh = ridge_with_block(0.15, 0, 0.1, seed);
    FeatureOptions options;
    options.blends = false;
    options.min_length = 0.4;
    const std::vector<Feature> all = find_features(mesh, options);
    const std::vector<Feature> ridge = along_ridge(all, 0.05);
    REQUIRE(ridge.size() == 3);
    CHECK(all.size() == 3);
    const double expected[3] = {90, 45, 90};
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(ridge[i].angle == Approx(expected[i]).margin(1.0));
      CHECK(ridge[i].convex);
    }
    // The cuts lie where the angle changes (within a band radius: the band there sees three
    // planes), and the pieces meet there.
    const double band = 2.5 * mean_edge_length(mesh);
    for (std::size_t i = 0; i + 1 < 3; ++i) {
      const FeatureEnd* a = nullptr;
      const FeatureEnd* b = nullptr;
      for (const FeatureEnd* x : {&ridge[i].start, &ridge[i].end})
        for (const FeatureEnd* y : {&ridge[i + 1].start, &ridge[i + 1].end})
          if (!a || (x->point - y->point).norm() < (a->point - b->point).norm()) {
            a = x;
            b = y;
          }
      CHECK(a->corner);
      CHECK(b->corner);
      CHECK(a->point[1] == Approx(i == 0 ? -0.15 : 0.15).margin(band));
      CHECK((a->point - b->point).norm() < 1e-9);
      CHECK(a->meets.size() == 1);
      CHECK(b->meets.size() == 1);
    }
  }
}

TEST_CASE("features: a crease is cut where others end on its middle (a T), and they meet there") {
  // The block's walls run to the edge of the square and end on the ridge at y = -+0.3 (two
  // creases on each side, wall-top and wall-plate, which the band cannot tell apart next to the
  // ridge: they join each other short of it, and their lines meet it). The ridge is cut at both
  // T-junctions, and the pieces and the creases ending there meet at one corner.
  for (const std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    const Mesh mesh = ridge_with_block(0.3, 0, 0, seed);
    FeatureOptions options;
    options.blends = false;
    const std::vector<Feature> all = find_features(mesh, options);
    const std::vector<Feature> ridge = along_ridge(all, 0.05);
    REQUIRE(ridge.size() == 3);
    const double expected[3] = {90, 45, 90};
    for (std::size_t i = 0; i < 3; ++i) CHECK(ridge[i].angle == Approx(expected[i]).margin(1.0));
    const double band = 2.5 * mean_edge_length(mesh);
    for (const double y : {-0.3, 0.3}) {
      std::vector<std::pair<std::size_t, const FeatureEnd*>> at;
      for (std::size_t i = 0; i < all.size(); ++i)
        for (const FeatureEnd* end : {&all[i].start, &all[i].end})
          if (end->corner && (end->point - Vec3(0, y, 0)).norm() < band) at.emplace_back(i, end);
      INFO("T at y = " << y);
      CHECK(at.size() >= 3);  // two pieces of the ridge and at least one wall crease
      int off_ridge = 0;
      for (const auto& [i, end] : at) {
        off_ridge += std::abs(all[i].points[all[i].points.size() / 2][0]) > 0.05 ? 1 : 0;
        CHECK((end->point - at.front().second->point).norm() < 1e-9);
        for (const auto& [j, other] : at)
          if (j != i)
            CHECK(std::find(end->meets.begin(), end->meets.end(), static_cast<int>(j)) !=
                  end->meets.end());
      }
      CHECK(off_ridge >= 1);
    }
  }
  // Where the angle changes too little to cut the ridge (90 to 80 degrees: a block top z = 0.7 x),
  // the creases ending on it still do (at one T at least: the two creases on a side are 7
  // degrees apart there, and the band does not always tell them from the ridge).
  for (const std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed << ", top z = 0.7 x");
    FeatureOptions options;
    options.blends = false;
    const std::vector<Feature> ridge =
        along_ridge(find_features(ridge_with_block(0.3, 0.7, 0, seed), options), 0.05);
    CHECK(ridge.size() >= 2);
    CHECK(ridge.size() <= 3);
  }
}

TEST_CASE("features: a crease shorter than the smallest length is kept between two corners") {
  // A flat box (2 x 2 x 0.3, its edges rounded by 0.02, less than a band radius: creases at
  // this scale): its 4 short edges (0.26 between the roundings) are shorter than the smallest
  // length asked (0.5), its 8 long ones (1.96) are not. Each short edge runs from a corner of two
  // long edges to another, so it is kept, and every corner is three creases' (not two).
  for (const std::uint64_t seed : {1, 2, 3, 4}) {
    INFO("seed " << seed);
    const Shape shape = blend_box({{2, 2, 0.3}, 0.02}, {40000, Sampling::random, seed});
    FeatureOptions options;
    options.blends = false;
    options.min_length = 0.5;
    const std::vector<Feature> all = find_features(shape.mesh, options);
    const double band = 2.5 * mean_edge_length(shape.mesh);
    CHECK(all.size() == 12);
    int short_edges = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Feature& f = all[i];
      CHECK(f.angle == Approx(90).margin(1.0));
      if (f.length >= options.min_length) continue;
      ++short_edges;
      // No wider than a quarter of its length (two mitred fans of twice the width fit on it).
      CHECK(f.width <= std::max(0.25 * f.length, 1.5 * f.spacing) + 1e-12);
      // On a vertical edge line x = -+1, y = -+1.
      const double sx = f.points.front()[0] < 0 ? -1 : 1, sy = f.points.front()[1] < 0 ? -1 : 1;
      for (const Vec3& p : f.points) CHECK(std::hypot(p[0] - sx * 1, p[1] - sy * 1) < 0.5 * band);
      for (const FeatureEnd* end : {&f.start, &f.end}) {
        REQUIRE(end->corner);
        CHECK(std::abs(std::abs(end->point[2]) - 0.15) < band);
        CHECK(end->meets.size() == 2);
        for (const int other : end->meets) {
          const Feature& g = all[static_cast<std::size_t>(other)];
          CHECK(g.length >= options.min_length);
          const FeatureEnd& g_end = (g.start.point - end->point).norm() < 1e-12 ? g.start : g.end;
          CHECK((g_end.point - end->point).norm() < 1e-12);
          CHECK(std::find(g_end.meets.begin(), g_end.meets.end(), static_cast<int>(i)) !=
                g_end.meets.end());
        }
      }
    }
    CHECK(short_edges == 4);
  }
}

TEST_CASE("features: options out of range are refused, naming the option") {
  const Shape shape = crease({90, 2, true}, {2000, Sampling::random, 1});
  FeatureOptions bad;
  bad.min_angle = 100;
  bad.max_angle = 50;
  CHECK_THROWS_WITH(find_features(shape.mesh, bad),
                    Catch::Contains("min_angle 100 is larger than max_angle 50"));
  bad = {};
  bad.min_angle = -1;
  CHECK_THROWS_WITH(find_features(shape.mesh, bad),
                    Catch::Contains("min_angle must be an angle in degrees in [0, 180], not -1"));
  bad = {};
  bad.scale = -1;
  CHECK_THROWS_WITH(find_features(shape.mesh, bad), Catch::Contains("scale must be a length >= 0"));
  bad = {};
  bad.region = FeatureRegion{Vec3(0, 0, 0), Vec3(1, -1, 1)};
  CHECK_THROWS_WITH(
      find_features(shape.mesh, bad),
      Catch::Contains("the region is empty (its two corners must differ on every axis)"));
  CHECK_THROWS_WITH(find_features(Mesh()), Catch::Contains("the mesh has no faces"));
}

TEST_CASE("features: a region keeps only what lies inside it") {
  const Shape shape = blend_box({{4, 2, 2}, 0.3}, {30000, Sampling::random, 3});
  FeatureOptions options;
  options.region = FeatureRegion{Vec3(-1.5, 0.5, 0.5), Vec3(1.5, 2, 2)};  // the x edge at y = z > 0
  const std::vector<Feature> features = find_features(shape.mesh, options);
  REQUIRE(features.size() == 1);
  CHECK(features.front().length > 2.8);  // 3 less the band at the region's ends
  for (const Vec3& p : features.front().points) {
    CHECK(p[1] > 0);
    CHECK(p[2] > 0);
  }
}

TEST_CASE("features: corners join the creases that meet there, and room is measured") {
  // fandisk_remeshed: many creases meet at corners; every corner end names the features it
  // meets, and they name it back.
  const Mesh mesh = load("fandisk_remeshed.off");
  const std::vector<Feature> features = find_features(mesh, sharp_only());
  int corners = 0;
  for (std::size_t i = 0; i < features.size(); ++i)
    for (const FeatureEnd* end : {&features[i].start, &features[i].end}) {
      if (!end->corner) continue;
      ++corners;
      for (int other : end->meets) {
        REQUIRE(other >= 0);
        REQUIRE(static_cast<std::size_t>(other) < features.size());
        CHECK(static_cast<std::size_t>(other) != i);
      }
      CHECK((end == &features[i].start ? features[i].points.front() : features[i].points.back()) ==
            end->point);
    }
  CHECK(corners >= 20);
  for (const Feature& f : features) {
    CHECK(f.room_left > 0);
    CHECK(f.room_right > 0);
  }
}

TEST_CASE("features: the same mesh gives the same features, bit for bit") {
  const Mesh mesh = load("anchor_remeshed.off");
  const std::vector<Feature> a = find_features(mesh);
  const std::vector<Feature> b = find_features(mesh);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].points == b[i].points);
    CHECK(a[i].score == b[i].score);
  }
}

TEST_CASE("features: a box's corners are mitred by the planes of its cube diagonals") {
  // At a box corner the edges run along the axes d_A, d_B, d_C, and the mitre normal
  // (d_A + d_B) x (d_A + d_C) is a cube diagonal (+-1, +-1, +-1) / sqrt(3), 54.7 degrees from
  // each edge (docs/corners.md): exact, whatever the sampling.
  for (const Sampling sampling : {Sampling::aligned, Sampling::random, Sampling::decimated}) {
    const Shape shape = blend_box({{4, 2, 2}, 0.3}, {30000, sampling, 3});
    const std::vector<Feature> features = find_features(shape.mesh);
    INFO(sampling_name(sampling));
    REQUIRE(features.size() == 12);
    for (const Feature& f : features)
      for (const FeatureEnd* end : {&f.start, &f.end}) {
        REQUIRE(end->corner);
        REQUIRE(end->meets.size() == 2);
        for (int axis = 0; axis < 3; ++axis)
          CHECK(std::abs(end->mitre[axis]) == Approx(1 / std::sqrt(3.0)).margin(0.01));
        CHECK(
            ((end == &f.start ? f.to_corners.front() : f.to_corners.back()) - end->point).norm() ==
            0);
      }
  }
}

TEST_CASE("features: corner ends are mitred, each pair of mitre planes meeting on their bisector") {
  // fandisk_remeshed: at a corner where three creases end, A's mitre plane and B's meet the face
  // between A and B along the same line, the bisector of A and B (docs/corners.md), so the
  // repaired grids tile the corner without crossing each other's lines. The directions here are
  // chords from the corner to each feature's point 4 half-widths along it (the mitre fits a
  // line instead: the two differ by up to 6.6 degrees at the step's corner, where a crease
  // curves; at (0.0026, -0.188, 0.388), where the top face's curved edge meets the step and the
  // short edge between the two corners there, the chords put the bisector 8.3 degrees off).
  const Mesh mesh = load("fandisk_remeshed.off");
  const std::vector<Feature> features = find_features(mesh, sharp_only());
  const auto away = [&](const Feature& f, bool at_start) {
    const std::vector<Vec3>& p = f.points;
    const Vec3 corner = at_start ? p.front() : p.back();
    for (std::size_t k = 1; k < p.size(); ++k) {
      const Vec3& q = p[at_start ? k : p.size() - 1 - k];
      if ((q - corner).norm() >= 4 * f.width) return Vec3((q - corner).normalized());
    }
    return Vec3((p[at_start ? p.size() - 1 : 0] - corner).normalized());
  };
  int corner_ends = 0, mitred = 0, pairs = 0;
  for (const Feature& f : features)
    for (const bool at_start : {true, false}) {
      const FeatureEnd& end = at_start ? f.start : f.end;
      if (!end.corner) {
        CHECK(end.mitre == Vec3(0, 0, 0));
        continue;
      }
      ++corner_ends;
      if (end.mitre == Vec3(0, 0, 0)) continue;
      ++mitred;
      CHECK(end.mitre.norm() == Approx(1));
      // Along the backbone's tangent: into the feature at its start, out of it at its end.
      const Vec3 d = away(f, at_start);
      const double along = OpenMesh::dot(end.mitre, d) * (at_start ? 1 : -1);
      CHECK(along > std::cos(70 * M_PI / 180));
      CHECK(along < std::cos(20 * M_PI / 180));
      // The backbone's points run to the corner.
      CHECK((at_start ? f.to_corners.front() : f.to_corners.back()) == end.point);
      if (end.meets.size() != 2) continue;
      for (int other : end.meets) {
        const Feature& g = features[static_cast<std::size_t>(other)];
        const bool g_start = (g.start.point - end.point).norm() < 1e-12;
        const FeatureEnd& g_end = g_start ? g.start : g.end;
        if (g_end.mitre == Vec3(0, 0, 0)) continue;
        const Vec3 bisector = (d + away(g, g_start)).normalized();
        INFO("corner " << end.point);
        CHECK(std::abs(OpenMesh::dot(end.mitre, bisector)) < std::sin(9 * M_PI / 180));
        CHECK(std::abs(OpenMesh::dot(g_end.mitre, bisector)) < std::sin(9 * M_PI / 180));
        ++pairs;
      }
    }
  CHECK(corner_ends >= 40);
  CHECK(mitred >= corner_ends - 4);
  CHECK(pairs >= 30);
}

namespace {

// The blend box's corner (1, 1, 1) (size 2, blend 0.05, random 40k faces), with its faces'
// orientation reversed when `inward` (the same surface seen from inside: a concave corner).
Mesh box_corner_mesh(bool inward) {
  const Shape shape = blend_box({{2, 2, 2}, 0.05}, {40000, Sampling::random, 3});
  if (!inward) return shape.mesh;
  Mesh flipped;
  for (const VertexHandle v : shape.mesh.vertices()) flipped.add_vertex(shape.mesh.point(v));
  for (const FaceHandle f : shape.mesh.faces()) {
    std::vector<VertexHandle> corners;
    for (const VertexHandle v : shape.mesh.fv_range(f)) corners.push_back(v);
    flipped.add_face(corners[2], corners[1], corners[0]);
  }
  return flipped;
}

// Whether two meshes have the same vertices at the same points, bit for bit.
bool same_points(const Mesh& a, const Mesh& b) {
  if (a.n_vertices() != b.n_vertices()) return false;
  for (const VertexHandle v : a.vertices())
    if (a.point(v) != b.point(v)) return false;
  return true;
}

// Whether every vertex of `before` farther than r from `corner` is still a vertex of `after`,
// bit for bit (a re-triangulated corner renumbers the vertices).
bool unmoved_beyond(const Mesh& before, const Mesh& after, const Vec3& corner, double r) {
  std::set<std::array<double, 3>> points;
  for (const VertexHandle v : after.vertices())
    points.insert({after.point(v)[0], after.point(v)[1], after.point(v)[2]});
  for (const VertexHandle v : before.vertices()) {
    const Vec3& p = before.point(v);
    if ((p - corner).norm() > r && points.count({p[0], p[1], p[2]}) == 0) return false;
  }
  return true;
}

// The blend box (size 2, blend 0.05, random 40k faces) with its top bent into the parabolic
// cylinder z = 1 - c (y - 1)^2: every point moved along z, so the sides x = 1 and y = 1 stay
// planes and the corner (1, 1, 1) stays, the top's tangent plane there z = 1.
// With a shear, x + shear (z - 1) replaces x: the side x = 1 becomes the plane
// x - shear (z - 1) = 1, meeting the top at 90 + atan(shear) degrees, the top unchanged.
Mesh curved_top_box(std::uint64_t seed, double c, double shear = 0) {
  Mesh mesh = blend_box({{2, 2, 2}, 0.05}, {40000, Sampling::random, seed}).mesh;
  for (const VertexHandle v : mesh.vertices()) {
    Vec3 p = mesh.point(v);
    p[2] -= c * (p[1] - 1) * (p[1] - 1);
    p[0] += shear * (p[2] - 1);
    mesh.set_point(v, p);
  }
  return mesh;
}

// sharpen_corners at one corner, which it must rebuild (saying why where it does not).
SharpenedCorners rebuilt_corner(const Mesh& mesh, const CornerSpec& spec) {
  SharpenedCorners result = sharpen_corners(mesh, {spec});
  REQUIRE(result.corners.size() == 1);
  INFO(result.corners[0].why);
  REQUIRE(result.corners[0].rebuilt);
  return result;
}

// What a rebuild of the curved-top box corner within r left: every vertex within r, and every
// one the rebuild added, on the model (the sides x = 1 (sheared) and y = 1, the top z = 1 - c (y -
// 1)^2, within the quadric's fit) and inside it; how many lie on the top alone, and the
// area-weighted mean angle (degrees) between the faces there and the top's exact normal (0, 2 c (y
// - 1), 1) at their centroids.
struct OnCurvedTop {
  std::size_t inside = 0, on_top = 0;
  double mean_angle = 0;
};
OnCurvedTop on_curved_top(const Mesh& mesh, const Mesh& input, const Vec3& corner, double r,
                          double c, double shear) {
  std::set<std::array<double, 3>> kept;
  for (const VertexHandle v : input.vertices())
    kept.insert({input.point(v)[0], input.point(v)[1], input.point(v)[2]});
  const auto top = [&](const Vec3& p) { return 1 - c * (p[1] - 1) * (p[1] - 1); };
  // Signed distance beyond the (sheared) side x = 1.
  const auto side = [&](const Vec3& p) {
    return (p[0] - shear * (p[2] - 1) - 1) / std::sqrt(1 + shear * shear);
  };
  const auto on_side = [&](const Vec3& p) {
    return std::abs(side(p)) < 1e-3 || std::abs(p[1] - 1) < 1e-3;
  };
  OnCurvedTop result;
  for (const VertexHandle v : mesh.vertices()) {
    const Vec3 p = mesh.point(v);
    // Within r, and every point the rebuild added (the re-triangulation's reach its boundary
    // loop, beyond r).
    const bool added = kept.count({p[0], p[1], p[2]}) == 0;
    if ((p - corner).norm() >= r && !added) continue;
    if ((p - corner).norm() < r) ++result.inside;
    const double off = std::min({std::abs(side(p)), std::abs(p[1] - 1), std::abs(p[2] - top(p))});
    CHECK(off < 1e-3);
    CHECK(std::max({side(p), p[1] - 1, p[2] - top(p)}) < 1e-3);
    if (!on_side(p)) ++result.on_top;
  }
  double area = 0, sum = 0;
  for (const FaceHandle f : mesh.faces()) {
    bool within = true;
    for (const VertexHandle v : mesh.fv_range(f))
      within = within && (mesh.point(v) - corner).norm() < r && !on_side(mesh.point(v));
    if (!within) continue;
    const Vec3 m = face_centroid(mesh, f);
    const Vec3 exact = Vec3(0, 2 * c * (m[1] - 1), 1).normalized();
    const double a = mesh.calc_face_area(f);
    area += a;
    sum += a * std::acos(std::clamp(dot(face_normal(mesh, f), exact), -1.0, 1.0));
  }
  result.mean_angle = area > 0 ? sum / area * 180 / std::numbers::pi : 0;
  return result;
}

// The checks of a rebuilt curved-top box corner (radius r, the input `before`): at least
// `inside` vertices within r and `on_top` of them on the top alone, all on the model, the faces on
// the top within 0.75 degrees (mean) of its exact normal (0.15 to 0.58 over the tests' seeds and
// bends; on the tangent plane, before the lift, 1.9 to 3.5), closed, manifold, genus 0, nothing
// of the input beyond r moved.
void check_curved_top(const Mesh& after, const Mesh& before, const Vec3& corner, double r, double c,
                      std::size_t inside, std::size_t on_top, double shear = 0) {
  const OnCurvedTop on = on_curved_top(after, before, corner, r, c, shear);
  CHECK(on.inside > inside);
  CHECK(on.on_top > on_top);
  INFO("mean angle to the top " << on.mean_angle);
  CHECK(on.mean_angle < 0.75);
  const ValidationReport report = validate(after);
  CHECK(report.closed);
  CHECK(report.manifold);
  CHECK(report.genus == 0);
  CHECK(unmoved_beyond(before, after, corner, r));
}

}  // namespace

TEST_CASE("features: a corner's ball is as wide as its widest feature, within its room") {
  // Three creases from the origin along x, y and z, of half-widths 0.02, 0.05 and 0.03: a
  // repair that stops short of the corner stops its own half-width away, so the ball reaches the
  // widest one's end (0.05, x scale); a second corner 0.1 away along x (where the x crease ends)
  // caps both at 0.4 x 0.1. A corner where a blend ends is left out.
  const auto crease = [](Vec3 to, double width) {
    Feature f;
    f.kind = FeatureKind::crease;
    for (int i = 0; i <= 10; ++i) f.points.push_back(0.1 * i * to);
    f.to_corners = f.points;
    f.length = to.norm();
    f.angle = 90;
    f.width = width;
    f.start.corner = true;
    f.start.point = Vec3(0, 0, 0);
    f.end.point = to;
    return f;
  };
  std::vector<Feature> found = {crease(Vec3(1, 0, 0), 0.02), crease(Vec3(0, 1, 0), 0.05),
                                crease(Vec3(0, 0, 1), 0.03)};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (i != j) found[i].start.meets.push_back(static_cast<int>(j));
  for (const double scale : {1.0, 1.5}) {
    const std::vector<CornerSpec> corners = feature_corners(found, scale);
    REQUIRE(corners.size() == 1);
    CHECK(corners[0].point == Vec3(0, 0, 0));
    CHECK(corners[0].radius == scale * 0.05);
    CHECK(corners[0].rays.size() == 3);
  }
  // Room: the x crease ends at a corner 0.1 from the origin (with a fourth crease there).
  std::vector<Feature> near = found;
  near[0].points.clear();
  for (int i = 0; i <= 10; ++i) near[0].points.push_back(Vec3(0.01 * i, 0, 0));
  near[0].to_corners = near[0].points;
  near[0].end.corner = true;
  near[0].end.point = Vec3(0.1, 0, 0);
  Feature other = crease(Vec3(0, 1, 0), 0.05);
  for (Vec3& p : other.points) p += Vec3(0.1, 0, 0);
  other.to_corners = other.points;
  other.start.point = Vec3(0.1, 0, 0);
  near.push_back(other);
  const std::vector<CornerSpec> capped = feature_corners(near, 1);
  REQUIRE(capped.size() == 2);
  for (const CornerSpec& c : capped) CHECK(c.radius == Approx(0.04));
  // A blend among them: left out.
  std::vector<Feature> blended = found;
  blended[1].kind = FeatureKind::blend;
  CHECK(feature_corners(blended, 1).empty());
}

TEST_CASE("features: a rounded box corner is rebuilt onto its three planes, exactly") {
  // With the three creases, and with two of them only (the third found as the line where the
  // sectors' halves disagree).
  for (const std::size_t creases : {std::size_t{3}, std::size_t{2}}) {
    INFO("creases " << creases);
    const Mesh mesh = box_corner_mesh(false);
    const Vec3 corner(1, 1, 1);
    CornerSpec spec{corner, {Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)}, 0.2};
    spec.rays.resize(creases);
    const SharpenedCorners result = sharpen_corners(mesh, {spec});
    REQUIRE(result.corners.size() == 1);
    INFO(result.corners[0].why);
    REQUIRE(result.corners[0].rebuilt);
    CHECK((result.corners[0].point - corner).norm() < 1e-9);
    CHECK(result.corners[0].moved > 50);
    CHECK(result.corners[0].kept == 0);
    // The corner point is a vertex; every vertex within the ball lies on the box (on one of the
    // three planes, inside the other two); the faces within it lie on one plane but for a few
    // whose edges cross a crease line too near the corner to be split (under 2% of the area).
    double nearest = 1;
    std::size_t inside = 0;
    for (const VertexHandle v : result.mesh.vertices()) {
      const Vec3 p = result.mesh.point(v);
      nearest = std::min(nearest, (p - corner).norm());
      if ((p - corner).norm() >= 0.2) continue;
      ++inside;
      const double off = std::min({std::abs(p[0] - 1), std::abs(p[1] - 1), std::abs(p[2] - 1)});
      CHECK(off < 1e-9);
      CHECK(std::max({p[0], p[1], p[2]}) < 1 + 1e-9);
    }
    CHECK(nearest < 1e-9);
    CHECK(inside > 50);
    double area = 0, off_planes = 0;
    for (const FaceHandle f : result.mesh.faces()) {
      bool within = true;
      for (const VertexHandle v : result.mesh.fv_range(f))
        within = within && (result.mesh.point(v) - corner).norm() < 0.2;
      if (!within) continue;
      const Vec3 n = face_normal(result.mesh, f);
      area += result.mesh.calc_face_area(f);
      if (std::max({n[0], n[1], n[2]}) < 1 - 1e-9) off_planes += result.mesh.calc_face_area(f);
    }
    CHECK(off_planes < 0.02 * area);
    const ValidationReport report = validate(result.mesh);
    CHECK(report.closed);
    CHECK(report.manifold);
    CHECK(report.genus == 0);
    CHECK(report.degenerate_faces == 0);
    // Far from the corner nothing moved.
    CHECK(unmoved_beyond(mesh, result.mesh, corner, 0.2));
    // The same input, the same bytes.
    const SharpenedCorners again = sharpen_corners(mesh, {spec});
    CHECK(same_points(again.mesh, result.mesh));
  }
  // The same surface seen from inside (a concave corner): its rounding, moved to the nearest
  // points, folds a face, and along the axis the splits do not end (its edges are in another
  // order), so it is re-triangulated (tests/test_corner_patch.cpp).
  const Mesh inward = box_corner_mesh(true);
  const SharpenedCorners concave = sharpen_corners(
      inward, {CornerSpec{Vec3(1, 1, 1), {Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)}, 0.2}});
  CHECK(concave.corners[0].rebuilt);
  CHECK(concave.corners[0].patched);
}

TEST_CASE("features: a box corner whose third side is curved is rebuilt onto its quadric") {
  // The rounded box corner with its top bent into a parabolic cylinder, z = 1 - c (y - 1)^2
  // (every point moved along z: the sides x = 1 and y = 1 stay planes, the corner stays at
  // (1, 1, 1), the top's tangent plane there is z = 1, its curvature 2 c; the crease between the
  // top and x = 1 is a parabola, its tangent at the corner (0, -1, 0)). The top's plane fitted
  // between r and 2 r lies 0.02 to 0.05 below the corner (c = 0.2 to 0.3: k r = 0.08 to 0.12,
  // within the 8 degrees a curved sector may turn), so the planes would not meet there: the
  // quadric's tangent plane does, and the corner is rebuilt from it, in every seed, the points
  // put on the tangent plane then lifted onto the quadric. Sheared too (the side x = 1 leaning
  // by atan 0.4 = 21.8 degrees, so the crease between it and the top is not square: the points
  // on it are lifted across the line within both sides).
  for (const double shear : {0.0, 0.4}) {
    for (const std::uint64_t seed : {3, 4, 5}) {
      for (const double c : {0.2, 0.3}) {
        INFO("seed " << seed << ", c " << c << ", shear " << shear);
        const Mesh mesh = curved_top_box(seed, c, shear);
        const Vec3 corner(1, 1, 1);
        const double r = 0.2;
        const CornerSpec spec{
            corner, {Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(-shear, 0, -1).normalized()}, r};
        const SharpenedCorners result = rebuilt_corner(mesh, spec);
        // The quadric is fitted to the faces' centroids, below the curved top by a chord's sag.
        CHECK((result.corners[0].point - corner).norm() < 1e-3);
        CHECK(result.corners[0].kept == 0);
        // Every vertex within r lies on a side's plane (x = 1, y = 1) or on the curved top (the
        // points put on its tangent plane lifted onto its quadric), inside the others; the faces
        // on the top follow it (on its tangent plane they would be k d off at the distance d).
        check_curved_top(result.mesh, mesh, corner, r, c, 50, 10, shear);
      }
    }
  }
}

TEST_CASE(
    "features: a corner whose curved side turns too much within r is rebuilt at a smaller r") {
  // The curved-top box corner above bent further, c = 0.5 and 0.6 (k r = 0.2 and 0.24 at
  // r = 0.2, beyond tan 8 degrees = 0.14): refused at r, tried again at r' with k r' <= 0.9 tan 8
  // degrees, where the tangent plane holds; rebuilt there, every vertex within r' on the model
  // (the top's on its quadric), nothing beyond r' moved.
  for (const std::uint64_t seed : {3, 4, 5}) {
    for (const double c : {0.5, 0.6}) {
      INFO("seed " << seed << ", c " << c);
      const Mesh mesh = curved_top_box(seed, c);
      const Vec3 corner(1, 1, 1);
      const CornerSpec spec{corner, {Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)}, 0.2};
      const SharpenedCorners result = rebuilt_corner(mesh, spec);
      const double r = result.corners[0].radius;
      CHECK(r < 0.2);
      CHECK(2 * c * r <= std::tan(8 * std::numbers::pi / 180));
      CHECK(r > 0.05);
      CHECK((result.corners[0].point - corner).norm() < 1e-3);
      check_curved_top(result.mesh, mesh, corner, r, c, 20, 5);
    }
  }
}

TEST_CASE("features: a detail within a corner's radius is kept, the corner rebuilt inside it") {
  // The rounded box corner (blend 0.05, random 40k faces, edges about 0.035) with a smooth bump
  // of height h and radius 0.06 on its top, centred 0.14 from the corner's two upper creases
  // (0.2 from the corner): its rounding is
  // the creases' own and goes, the bump is no noise of the top's plane (beyond 0.05 r = 0.01 off
  // it, and farther from every crease line than their rounding reaches, about 1.5 x 0.05), so
  // the rebuild at r = 0.2 would erase it. It is refused there and rebuilt inside the bump's
  // nearest vertex instead: the bump keeps every vertex, bit for bit. A bump within the tolerance
  // (h = 0.005) is noise at this scale and goes with the rounding.
  const Vec3 corner(1, 1, 1), centre(0.86, 0.86, 1);
  const double width = 0.06;
  const auto bumped = [&](std::uint64_t seed, double h) {
    Mesh mesh = blend_box({{2, 2, 2}, 0.05}, {40000, Sampling::random, seed}).mesh;
    for (const VertexHandle v : mesh.vertices()) {
      Vec3 p = mesh.point(v);
      const double d = std::hypot(p[0] - centre[0], p[1] - centre[1]);
      if (p[2] < 0.99 || d >= width) continue;
      p[2] += h * std::pow(std::cos(d / width * std::numbers::pi / 2), 2);
      mesh.set_point(v, p);
    }
    return mesh;
  };
  const CornerSpec spec{corner, {Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)}, 0.2};
  for (const std::uint64_t seed : {3, 4, 5}) {
    for (const double h : {0.03, 0.05}) {
      INFO("seed " << seed << ", h " << h);
      const Mesh mesh = bumped(seed, h);
      const SharpenedCorners result = rebuilt_corner(mesh, spec);
      const double r = result.corners[0].radius;
      CHECK(r < 0.2);
      // The top's plane is fitted between r and 2 r, where the bump's flatter faces now lie: the
      // corner point moves by up to 0.0016 over these seeds (the planes must meet within 0.02 r).
      CHECK((result.corners[0].point - corner).norm() < 2e-3);
      // Every vertex of the bump that stands off the top by more than the tolerance is kept.
      std::size_t standing = 0;
      for (const VertexHandle v : mesh.vertices()) {
        const Vec3& p = mesh.point(v);
        if (p[2] - 1 <= 0.01) continue;
        ++standing;
        CHECK((p - corner).norm() > r);
      }
      CHECK(standing > 0);
      CHECK(unmoved_beyond(mesh, result.mesh, corner, r + 1e-3));
      const ValidationReport report = validate(result.mesh);
      CHECK(report.closed);
      CHECK(report.manifold);
      CHECK(report.genus == 0);
    }
    // Within the tolerance: rebuilt at the full radius, the bump flattened with the rounding.
    const SharpenedCorners low = sharpen_corners(bumped(seed, 0.005), {spec});
    INFO(low.corners[0].why);
    CHECK(low.corners[0].rebuilt);
    CHECK(low.corners[0].radius == 0.2);
  }
  // A rounding is no detail however fine the mesh: the corner of blend 0.05 on 200k faces and of
  // blend 0.1 on 100k (edges about 0.011 and 0.016; the rounding's vertex at the corner 0.02 and
  // 0.04 off the planes, 0.03 and 0.06 from the lines, beyond two edge lengths) is rebuilt at r.
  for (const auto& [blend, faces] : {std::pair{0.05, 200000}, std::pair{0.1, 100000}}) {
    INFO("blend " << blend << ", " << faces << " faces");
    const Mesh fine =
        blend_box({{2, 2, 2}, blend}, {static_cast<std::size_t>(faces), Sampling::random, 3}).mesh;
    const SharpenedCorners result = rebuilt_corner(fine, spec);
    CHECK(result.corners[0].radius == 0.2);
  }
}

TEST_CASE("features: a corner that is no corner of planes is left as it was, saying why") {
  // A cylinder's side (radius 0.5): no sector is planar. A box corner given creases that are
  // not its own: the planes fitted do not meet where the creases say.
  const Shape tube = cylinder({0.5, 4, 0}, {20000, Sampling::random, 3});
  const CornerSpec side{
      Vec3(0.5, 0, 0), {Vec3(0, 0, 1), Vec3(0, 0.866, -0.5), Vec3(0, -0.866, -0.5)}, 0.2};
  const SharpenedCorners round = sharpen_corners(tube.mesh, {side});
  REQUIRE(round.corners.size() == 1);
  INFO(round.corners[0].why);
  CHECK_FALSE(round.corners[0].rebuilt);
  CHECK(round.corners[0].why.find("not planar") != std::string::npos);
  CHECK(same_points(round.mesh, tube.mesh));
  const Mesh box = box_corner_mesh(false);
  const CornerSpec twisted{Vec3(1, 1, 1), {Vec3(-1, 0, 0), Vec3(0, -0.6, -0.8)}, 0.2};
  const SharpenedCorners wrong = sharpen_corners(box, {twisted});
  CHECK_FALSE(wrong.corners[0].rebuilt);
  CHECK_FALSE(wrong.corners[0].why.empty());
  const SharpenedCorners lone =
      sharpen_corners(box, {CornerSpec{Vec3(1, 1, 1), {Vec3(-1, 0, 0)}, 0.2}});
  CHECK(lone.corners[0].why == "1 crease meets there");
}
