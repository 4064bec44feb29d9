#include "geom/render/render.h"

#include <fmt/format.h>
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "geom/mesh/errors.h"
#include "geom/metrics/metrics.h"

namespace fishbone::geom {

namespace {

// A colour, 0..1 per channel: display values (gamma 2.2, names ending in _srgb) or linear light.
using Rgb = std::array<double, 3>;

// ---- colours --------------------------------------------------------------------------------

double to_linear(double srgb) {
  return std::pow(srgb, 2.2);
}
Rgb to_linear(const Rgb& srgb) {
  return {to_linear(std::clamp(srgb[0], 0.0, 1.0)), to_linear(std::clamp(srgb[1], 0.0, 1.0)),
          to_linear(std::clamp(srgb[2], 0.0, 1.0))};
}

// The definition of the 8-bit encoding; srgb_byte gives the same bytes without a pow per call.
std::uint8_t to_byte_by_pow(double linear) {
  const double encoded = std::pow(std::clamp(linear, 0.0, 1.0), 1.0 / 2.2);
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0));
}

// The smallest linear value whose byte is k, for k = 1 .. 255 (entry k - 1): the encoding is
// monotonic, so a value's byte is how many of these it reaches. Found by bisection over the
// ordered bit patterns of the doubles in [0, 1], with the definition itself as the test.
std::array<double, 255> byte_thresholds() {
  std::array<double, 255> thresholds{};
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (int k = 1; k <= 255; ++k) {
    std::uint64_t low = bits(0.0), high = bits(1.0);  // to_byte(low) < k <= to_byte(high)
    while (high - low > 1) {
      const std::uint64_t middle = low + (high - low) / 2;
      (to_byte_by_pow(std::bit_cast<double>(middle)) >= k ? high : low) = middle;
    }
    thresholds[static_cast<std::size_t>(k - 1)] = std::bit_cast<double>(high);
  }
  return thresholds;
}

// The thresholds, and for each of `bins` equal parts of [0, 1] the thresholds below its start.
struct ByteTable {
  static constexpr int bins = 4096;
  std::array<double, 255> thresholds = byte_thresholds();
  std::array<std::uint8_t, bins> first{};
  ByteTable() {
    for (int bin = 0; bin < bins; ++bin)
      first[static_cast<std::size_t>(bin)] = static_cast<std::uint8_t>(
          std::upper_bound(thresholds.begin(), thresholds.end(), static_cast<double>(bin) / bins) -
          thresholds.begin());
  }
};

}  // namespace

std::uint8_t srgb_byte(double linear) {
  static const ByteTable table;
  const auto& thresholds = table.thresholds;
  if (!(linear > 0)) return to_byte_by_pow(linear);  // 0, negative, NaN: as defined
  if (linear >= 1) return 255;
  // From the bin's first step upwards (a few steps at most, near 0 where the curve is steep).
  std::size_t reached = table.first[static_cast<std::size_t>(linear * ByteTable::bins)];
  while (reached < thresholds.size() && thresholds[reached] <= linear) ++reached;
  // pow is exact to an ulp, not necessarily monotonic across a few neighbouring doubles: within
  // a hair of a threshold the definition decides.
  constexpr double hair = 1e-12;
  if ((reached > 0 && linear - thresholds[reached - 1] < hair * linear) ||
      (reached < thresholds.size() && thresholds[reached] - linear < hair * linear))
    return to_byte_by_pow(linear);
  return static_cast<std::uint8_t>(reached);
}

namespace {

std::uint8_t to_byte(double linear) {
  return srgb_byte(linear);
}

Rgb mix(const Rgb& a, const Rgb& b, double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

// sRGB values; blue-white-red ends after Moreland's "cool to warm" diverging map.
constexpr Rgb background_srgb{0.95, 0.955, 0.96};
constexpr Rgb front_srgb{0.60, 0.67, 0.80};
constexpr Rgb back_srgb{0.90, 0.55, 0.30};
constexpr Rgb wire_srgb{0.10, 0.11, 0.13};
constexpr Rgb concave_srgb{0.23, 0.30, 0.75};
constexpr Rgb flat_srgb{0.93, 0.93, 0.93};
constexpr Rgb convex_srgb{0.75, 0.05, 0.12};

Rgb curvature_color(double h, double range) {
  const double t = std::clamp(h / range, -1.0, 1.0);
  return t < 0 ? mix(flat_srgb, concave_srgb, -t) : mix(flat_srgb, convex_srgb, t);
}

// 98th percentile of |H| over the live faces: a few extreme faces (slivers, creases) do not
// wash out the colours of the rest.
double automatic_range(const Mesh& mesh, const std::vector<double>& curvature) {
  std::vector<double> magnitudes;
  magnitudes.reserve(mesh.n_faces());
  for (FaceHandle face : mesh.faces())
    magnitudes.push_back(std::abs(curvature[static_cast<std::size_t>(face.idx())]));
  if (magnitudes.empty()) return 1;
  const auto rank = static_cast<std::size_t>(0.98 * static_cast<double>(magnitudes.size() - 1));
  std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<std::ptrdiff_t>(rank),
                   magnitudes.end());
  const double range = magnitudes[rank];
  return range > 0 ? range : 1;
}

// ---- camera ---------------------------------------------------------------------------------

struct Camera {
  Vec3 eye, right, up, forward;  // orthonormal frame; forward points into the scene
  bool perspective = true;
  // Screen x = center_x + scale * (u - shift_u), y = center_y - scale * (v - shift_v), with
  // (u, v) = (x, y) / z for perspective and (x, y) for orthographic, in camera coordinates.
  double scale = 1;
  double shift_u = 0, shift_v = 0;
  double center_x = 0, center_y = 0;
  double near = -std::numeric_limits<double>::infinity();  // faces nearer than this are left out
};

Vec3 fallback_up(const Vec3& view) {
  const Vec3 axes[3] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  std::size_t best = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(OpenMesh::dot(axes[i], view)) < std::abs(OpenMesh::dot(axes[best], view)))
      best = i;
  return axes[best];
}

// Camera coordinates (x, y, z) of a point, z along the view.
Vec3 to_camera(const Camera& camera, const Vec3& p) {
  const Vec3 q = p - camera.eye;
  return Vec3(OpenMesh::dot(q, camera.right), OpenMesh::dot(q, camera.up),
              OpenMesh::dot(q, camera.forward));
}

std::array<double, 2> image_plane(const Camera& camera, const Vec3& c) {
  if (camera.perspective) return {c[0] / c[2], c[1] / c[2]};
  return {c[0], c[1]};
}

// The eye sits where the bounding sphere (around the box centre, radius = farthest vertex)
// just fills the field of view, so every vertex is in front of it. Then the picture is zoomed
// and shifted (a lens shift, straight lines stay straight) so that the projected vertices'
// bounding rectangle fills the image less the margin on its tighter side.
Camera frame_mesh(const Mesh& mesh, const RenderOptions& options, int samples_x, int samples_y) {
  // The box's corners rounded to single precision: a mesh whose extreme coordinates move by a
  // few ulps (a patch stitched into a face at z = 1 has vertices at 1 + 4e-16 or 1 + 2e-16 from
  // one variant to the next) keeps its camera, so a RenderCache can reuse the last picture.
  Bounds box = bounds(mesh);
  const auto single = [](double x) {
    return std::abs(x) < static_cast<double>(std::numeric_limits<float>::max())
               ? static_cast<double>(static_cast<float>(x))
               : x;
  };
  for (std::size_t k = 0; k < 3; ++k) {
    box.min[k] = single(box.min[k]);
    box.max[k] = single(box.max[k]);
  }
  Vec3 center = box.center();
  double radius = 0;
  if (options.frame) {
    center = options.frame->center;
    radius = options.frame->radius;
  } else {
    for (VertexHandle vertex : mesh.vertices())
      radius = std::max(radius, (mesh.point(vertex) - center).norm());
  }
  if (radius == 0) radius = 1;

  Camera camera;
  const Vec3 back = options.view_direction / options.view_direction.norm();
  Vec3 right = OpenMesh::cross(options.up, back);
  if (options.up.norm() == 0 || right.norm() < 1e-9 * options.up.norm())
    right = OpenMesh::cross(fallback_up(back), back);
  camera.right = right / right.norm();
  camera.up = OpenMesh::cross(back, camera.right);
  camera.forward = -back;
  camera.perspective = options.projection == Projection::perspective;
  const double half_angle = 0.5 * options.field_of_view_degrees * std::numbers::pi / 180.0;
  camera.eye = center + back * (camera.perspective ? radius / std::sin(half_angle) : 2 * radius);
  camera.center_x = 0.5 * samples_x;
  camera.center_y = 0.5 * samples_y;
  const double free = 1 - 2 * options.margin;
  if (options.frame) {
    // The region's sphere fills the picture's shorter side; what lies more than two radii
    // before it is left out (nearer than that it may be the region's own surroundings).
    const double half_extent = camera.perspective ? std::tan(half_angle) : radius;
    camera.scale = free * std::min(samples_x, samples_y) / (2 * half_extent);
    camera.near = (center - camera.eye).norm() - 3 * radius;
    return camera;
  }

  double low_u = std::numeric_limits<double>::infinity(), high_u = -low_u;
  double low_v = low_u, high_v = -low_u;
  const auto extend = [&](const Vec3& p) {
    const auto [u, v] = image_plane(camera, to_camera(camera, p));
    low_u = std::min(low_u, u);
    high_u = std::max(high_u, u);
    low_v = std::min(low_v, v);
    high_v = std::max(high_v, v);
  };
  for (VertexHandle vertex : mesh.vertices()) extend(mesh.point(vertex));
  camera.shift_u = 0.5 * (low_u + high_u);
  camera.shift_v = 0.5 * (low_v + high_v);
  const double width = high_u - low_u, height = high_v - low_v;
  double scale = std::numeric_limits<double>::infinity();
  if (width > 0) scale = std::min(scale, free * samples_x / width);
  if (height > 0) scale = std::min(scale, free * samples_y / height);
  camera.scale = std::isfinite(scale) ? scale : 1;
  return camera;
}

// Screen position in samples (y down) and a depth key that is linear in screen space and
// larger for nearer points: 1/z for perspective, -z for orthographic.
struct ScreenPoint {
  double x, y, key;
};

// A point already in camera coordinates.
ScreenPoint project_camera(const Camera& camera, const Vec3& c) {
  const auto [u, v] = image_plane(camera, c);
  return {camera.center_x + camera.scale * (u - camera.shift_u),
          camera.center_y - camera.scale * (v - camera.shift_v),
          camera.perspective ? 1 / c[2] : -c[2]};
}

ScreenPoint project(const Camera& camera, const Vec3& p) {
  return project_camera(camera, to_camera(camera, p));
}

// ---- lighting -------------------------------------------------------------------------------

struct Light {
  double right, up, back;  // direction towards the light, in camera coordinates
  double diffuse, specular;
};

// Lights move with the camera, so every view is lit the same way. Flat shading with a
// narrow highlight (shininess 40) is what makes a face tilted by a few degrees stand out; the
// lower fill light puts its highlight on upright surfaces seen from the default raised view.
// Lighting runs on display (sRGB) values, as most viewers do: it keeps the contrast between
// facets; only the anti-aliasing average runs in linear light.
constexpr double ambient = 0.12;
constexpr double shininess = 40;
constexpr std::array<Light, 3> lights{{
    {-0.15, 0.20, 1.0, 0.75, 0.35},   // key: just above left of the camera
    {0.70, -0.55, 0.60, 0.25, 0.50},  // fill: below right, its highlight on upright faces
    {0.10, 1.0, -0.50, 0.15, 0.0},    // from above behind: lifts the far sides
}};

// A light in world coordinates, with the Blinn-Phong half vector for the viewer at infinity.
struct WorldLight {
  Vec3 direction, half;
  double diffuse, specular;
};

std::array<WorldLight, lights.size()> place_lights(const Camera& camera) {
  std::array<WorldLight, lights.size()> placed;
  const Vec3 view = -camera.forward;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const Light& light = lights[i];
    Vec3 d = light.right * camera.right + light.up * camera.up + light.back * view;
    d /= d.norm();
    const Vec3 half = (d + view) / (d + view).norm();
    placed[i] = {d, half, light.diffuse, light.specular};
  }
  return placed;
}

Rgb shade(const std::array<WorldLight, lights.size()>& placed, const Vec3& normal, const Rgb& base,
          double specular_scale) {
  double diffuse = ambient;
  double specular = 0;
  for (const WorldLight& light : placed) {
    diffuse += light.diffuse * std::max(0.0, OpenMesh::dot(normal, light.direction));
    const double facing = std::max(0.0, OpenMesh::dot(normal, light.half));
    // Where the term is 0 anyway (no highlight, or facing away), no pow: the same sum.
    if (light.specular != 0 && facing > 0)
      specular += specular_scale * light.specular * std::pow(facing, shininess);
  }
  return {base[0] * diffuse + specular, base[1] * diffuse + specular, base[2] * diffuse + specular};
}

// One colour per face (flat shading), indexed by face index. Lighting uses the viewer at
// infinity (one view vector for the whole picture, as OpenGL's default light model), so a
// colour depends on the face normal alone: coplanar faces look the same, and every change of
// shade is a change of normal. Which side is seen does depend on the real eye position.
// Only the faces marked in `seen` are shaded (the others' entries are left as they were, not even
// cleared): a picture shows a fraction of a large mesh's faces, and a colour no sample shows is
// never read.
void face_colors(const Mesh& mesh, const Camera& camera, const RenderOptions& options,
                 const std::vector<std::uint8_t>& seen, std::vector<Rgb>& colors) {
  colors.resize(mesh.n_faces());  // only the seen faces' colours are assigned, and read
  std::vector<double> curvature;
  double range = options.curvature_range;
  if (options.color_by == ColorBy::curvature) {
    curvature = mean_curvatures(mesh);
    if (range == 0) range = automatic_range(mesh, curvature);
  }
  const Vec3 view = -camera.forward;
  const auto placed = place_lights(camera);
  for (FaceHandle face : mesh.faces()) {
    if (!seen[static_cast<std::size_t>(face.idx())]) continue;
    Vec3 normal = face_normal(mesh, face);
    const Vec3 to_eye = camera.perspective ? Vec3(camera.eye - face_centroid(mesh, face)) : view;
    const bool backside = OpenMesh::dot(normal, to_eye) < 0;
    if (backside) normal = -normal;
    const std::size_t index = static_cast<std::size_t>(face.idx());
    if (options.color_by == ColorBy::curvature)
      colors[index] =
          to_linear(shade(placed, normal, curvature_color(curvature[index], range), 0.15));
    else
      colors[index] = to_linear(shade(placed, normal, backside ? back_srgb : front_srgb, 1.0));
  }
}

// ---- rasterization --------------------------------------------------------------------------

// Per sample: nearest face (-1 = background), its depth key, and whether the sample lies on the
// face's edge band (wireframe); together, so that the depth test and its writes touch one cache
// line (the buffer, 50 MB at the default size, is far larger than the cache).
struct Sample {
  double depth;
  std::int32_t face;
  std::uint8_t edge;
};

struct SampleBuffer {
  int width = 0, height = 0;
  std::vector<Sample> samples;
  // Index into RenderOptions::overlays, -1 = none; empty for a picture without overlays.
  std::vector<std::int32_t> overlay;
};

double edge_function(const ScreenPoint& a, const ScreenPoint& b, double x, double y) {
  return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
}

// Sample centres at (i + 0.5, j + 0.5). A sample on a shared edge belongs to both triangles
// (inclusive test), so there are no cracks; the depth test keeps the first of equal depths,
// and faces are drawn in index order, so ties resolve the same way every time.
// A rectangle of samples, both ends included; empty when x0 > x1 or y0 > y1.
struct SampleBox {
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
};

SampleBox intersection(const SampleBox& a, const SampleBox& b) {
  return {std::max(a.x0, b.x0), std::min(a.x1, b.x1), std::max(a.y0, b.y0), std::min(a.y1, b.y1)};
}

// The samples whose test a triangle can pass: its screen bounding box within the buffer; empty
// for a triangle that draws nothing (zero or non-finite area).
SampleBox triangle_box(const std::array<ScreenPoint, 3>& p, int width, int height) {
  const double area = edge_function(p[0], p[1], p[2].x, p[2].y);
  if (area == 0 || !std::isfinite(area)) return {};
  // Sample range, clamped as doubles first so that the conversion to int is always defined.
  auto first = [](double low, int size) {
    return static_cast<int>(std::ceil(std::clamp(low - 0.5, -1.0, static_cast<double>(size))));
  };
  auto last = [](double high, int size) {
    return static_cast<int>(std::floor(std::clamp(high - 0.5, -1.0, static_cast<double>(size))));
  };
  return {std::max(0, first(std::min({p[0].x, p[1].x, p[2].x}), width)),
          std::min(width - 1, last(std::max({p[0].x, p[1].x, p[2].x}), width)),
          std::max(0, first(std::min({p[0].y, p[1].y, p[2].y}), height)),
          std::min(height - 1, last(std::max({p[0].y, p[1].y, p[2].y}), height))};
}

// Draws the triangle's samples within `clip` (a sample's outcome does not depend on which others
// are drawn with it, so a picture drawn in pieces has the bits of one drawn whole); returns its
// triangle_box.
SampleBox rasterize(SampleBuffer& buffer, const std::array<ScreenPoint, 3>& p, std::int32_t face,
                    double edge_band, const SampleBox& clip) {
  const double area = edge_function(p[0], p[1], p[2].x, p[2].y);
  if (area == 0 || !std::isfinite(area)) return {};
  const double sign = area > 0 ? 1 : -1;
  const SampleBox whole = triangle_box(p, buffer.width, buffer.height);
  const SampleBox box = intersection(whole, clip);
  if (box.empty()) return whole;
  const int x0 = box.x0, x1 = box.x1, y0 = box.y0, y1 = box.y1;
  // Edge i is opposite corner i; its screen length turns the edge function into a distance.
  std::array<double, 3> length{0, 0, 0};
  if (edge_band > 0)
    length = {std::hypot(p[2].x - p[1].x, p[2].y - p[1].y),
              std::hypot(p[0].x - p[2].x, p[0].y - p[2].y),
              std::hypot(p[1].x - p[0].x, p[1].y - p[0].y)};
  // The array through a local pointer: a store to `edge` (a byte) could alias anything, so the
  // compiler would reload the buffer's fields after every sample.
  Sample* const samples = buffer.samples.data();
  const auto width = static_cast<std::size_t>(buffer.width);
  // edge_function(a, b, x, y) = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x), its factors
  // that do not depend on x taken out of the loop: the same operations on the same values, so
  // the same bits.
  const std::array<const ScreenPoint*, 3> from{&p[1], &p[2], &p[0]}, to{&p[2], &p[0], &p[1]};
  std::array<double, 3> along_x{}, along_y{};
  for (std::size_t i = 0; i < 3; ++i) {
    along_x[i] = to[i]->x - from[i]->x;
    along_y[i] = to[i]->y - from[i]->y;
  }
  const double divisor = sign * area;
  for (int y = y0; y <= y1; ++y) {
    const double sy = y + 0.5;
    std::array<double, 3> row{};
    for (std::size_t i = 0; i < 3; ++i) row[i] = along_x[i] * (sy - from[i]->y);
    Sample* const line = samples + static_cast<std::size_t>(y) * width;
    for (int x = x0; x <= x1; ++x) {
      const double sx = x + 0.5;
      const double w0 = sign * (row[0] - along_y[0] * (sx - from[0]->x));
      const double w1 = sign * (row[1] - along_y[1] * (sx - from[1]->x));
      const double w2 = sign * (row[2] - along_y[2] * (sx - from[2]->x));
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      const double key = (w0 * p[0].key + w1 * p[1].key + w2 * p[2].key) / divisor;
      Sample& sample = line[x];
      if (!(key > sample.depth)) continue;
      sample.depth = key;
      sample.face = face;
      sample.edge = edge_band > 0 && (w0 < edge_band * length[0] || w1 < edge_band * length[1] ||
                                      w2 < edge_band * length[2]);
    }
  }
  return whole;
}

// What one picture needs besides the mesh. Kept from one picture to the next on the same thread
// (every element is assigned before it is read): a replay that renders a million faces again
// does not map and fault in fresh memory for them.
struct Scratch {
  SampleBuffer buffer;
  std::vector<ScreenPoint> screen;
  std::vector<std::uint8_t> hidden;
  std::vector<std::uint8_t> seen;
  std::vector<Rgb> colors;
};

// ---- what a cache keeps of a face -----------------------------------------------------------

struct Hash128 {
  std::uint64_t a = 0, b = 0;
  friend bool operator==(const Hash128&, const Hash128&) = default;
};

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finalizer
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Two chains with different constants over the coordinates' bit patterns.
Hash128 hash_point(const Vec3& p) {
  Hash128 h{0x9e3779b97f4a7c15ULL, 0x6a09e667f3bcc909ULL};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto bits = std::bit_cast<std::uint64_t>(p[k]);
    h.a = mix(h.a ^ bits);
    h.b = mix(h.b + bits * 0xff51afd7ed558ccdULL + 0xc4ceb9fe1a85ec53ULL);
  }
  return h;
}

// In corner order: the same corners in another order are another face (another edge order).
Hash128 hash_face(const Hash128& p, const Hash128& q, const Hash128& r) {
  return {mix(mix(mix(p.a) ^ q.a) ^ r.a) ^ (r.b << 1),
          mix(mix(mix(p.b + 0x243f6a8885a308d3ULL) + q.b) + r.b) ^ (p.a >> 1)};
}

// Square tiles of `size` samples (a whole number of pixels), `columns` x `rows` of them.
struct Tiles {
  int size = 1;
  int columns = 0, rows = 0;
  std::vector<std::uint16_t> tile_of;  // sample column or row -> tile column or row
  std::size_t count() const {
    return static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
  }
};

constexpr int tile_pixels = 16;

Tiles make_tiles(int samples_x, int samples_y, int supersampling) {
  Tiles tiles;
  tiles.size = tile_pixels * supersampling;
  tiles.columns = (samples_x + tiles.size - 1) / tiles.size;
  tiles.rows = (samples_y + tiles.size - 1) / tiles.size;
  tiles.tile_of.resize(static_cast<std::size_t>(std::max(samples_x, samples_y)));
  for (std::size_t i = 0; i < tiles.tile_of.size(); ++i)
    tiles.tile_of[i] = static_cast<std::uint16_t>(i / static_cast<std::size_t>(tiles.size));
  return tiles;
}

// A face of a cached picture: its hash and the tiles its samples can reach (x0 > x1: none).
struct FaceRecord {
  Hash128 hash;
  std::uint16_t x0 = 1, x1 = 0, y0 = 1, y1 = 0;
};

FaceRecord face_record(const Hash128& hash, const SampleBox& box, const Tiles& tiles) {
  FaceRecord record{hash};
  if (box.empty()) return record;
  const auto tile = [&](int sample) { return tiles.tile_of[static_cast<std::size_t>(sample)]; };
  record.x0 = tile(box.x0);
  record.x1 = tile(box.x1);
  record.y0 = tile(box.y0);
  record.y1 = tile(box.y1);
  return record;
}

SampleBox tile_box(const Tiles& tiles, int column, int row, int samples_x, int samples_y) {
  return {column * tiles.size, std::min(samples_x, (column + 1) * tiles.size) - 1, row * tiles.size,
          std::min(samples_y, (row + 1) * tiles.size) - 1};
}

// ---- drawing the faces ----------------------------------------------------------------------

// The vertices' screen points and whether they lie before the framed region; with `hashes`,
// each vertex's position hash too.
void project_vertices(const Mesh& mesh, const Camera& camera, Scratch& scratch,
                      std::vector<Hash128>* hashes) {
  std::vector<ScreenPoint>& screen = scratch.screen;
  std::vector<std::uint8_t>& hidden = scratch.hidden;  // before the framed region
  screen.resize(mesh.n_vertices());  // every live vertex's entry is assigned below, and only
  hidden.resize(mesh.n_vertices());  // those of live vertices (the faces' corners) are read
  if (hashes) hashes->resize(mesh.n_vertices());
  for (VertexHandle vertex : mesh.vertices()) {
    const auto i = static_cast<std::size_t>(vertex.idx());
    const Vec3& point = mesh.point(vertex);
    const Vec3 c = to_camera(camera, point);
    screen[i] = project_camera(camera, c);
    hidden[i] = c[2] < camera.near;
    if (hashes) (*hashes)[i] = hash_point(point);
  }
}

// Calls f(face, corners, drawn, corner vertex indices) for every face in index order; `drawn`:
// no corner lies before the framed region.
template <typename F>
void for_each_face(const Mesh& mesh, const Scratch& scratch, F&& f) {
  for (FaceHandle face : mesh.faces()) {
    std::array<ScreenPoint, 3> corners{};
    std::array<std::size_t, 3> vertices{};
    bool skipped = false;
    // The corners in the order of the face-vertex circulator, from the halfedges directly.
    HalfedgeHandle halfedge = mesh.halfedge_handle(face);
    for (std::size_t i = 0; i < 3; ++i, halfedge = mesh.next_halfedge_handle(halfedge)) {
      const auto vertex = static_cast<std::size_t>(mesh.to_vertex_handle(halfedge).idx());
      vertices[i] = vertex;
      corners[i] = scratch.screen[vertex];
      skipped = skipped || scratch.hidden[vertex];
    }
    f(face, corners, !skipped, vertices);
  }
}

// Half the line width on each side of an edge: about one output pixel in all.
double wire_band(const RenderOptions& options) {
  return options.wireframe ? 0.5 * options.supersampling : 0;
}

void reset_buffer(SampleBuffer& buffer, const RenderOptions& options, int samples_x,
                  int samples_y) {
  buffer.width = samples_x;
  buffer.height = samples_y;
  const std::size_t count =
      static_cast<std::size_t>(samples_x) * static_cast<std::size_t>(samples_y);
  buffer.samples.assign(count, Sample{-std::numeric_limits<double>::infinity(), -1, 0});
  if (options.overlays.empty())
    buffer.overlay.clear();
  else
    buffer.overlay.assign(count, -1);
}

// Every face into a cleared buffer; with `records`, the cache's record of every face too.
void draw_faces(const Mesh& mesh, const Camera& camera, const RenderOptions& options, int samples_x,
                int samples_y, Scratch& scratch, std::vector<Hash128>* hashes = nullptr,
                std::vector<FaceRecord>* records = nullptr, const Tiles& tiles = {}) {
  SampleBuffer& buffer = scratch.buffer;
  reset_buffer(buffer, options, samples_x, samples_y);
  project_vertices(mesh, camera, scratch, hashes);
  const double band = wire_band(options);
  const SampleBox whole{0, samples_x - 1, 0, samples_y - 1};
  if (records) {
    records->clear();
    records->reserve(mesh.n_faces());
  }
  for_each_face(mesh, scratch,
                [&](FaceHandle face, const std::array<ScreenPoint, 3>& corners, bool drawn,
                    const std::array<std::size_t, 3>& vertices) {
                  const SampleBox box =
                      drawn ? rasterize(buffer, corners, face.idx(), band, whole) : SampleBox{};
                  if (records) {
                    const auto& h = *hashes;
                    records->push_back(face_record(
                        hash_face(h[vertices[0]], h[vertices[1]], h[vertices[2]]), box, tiles));
                  }
                });
}

// ---- overlays -------------------------------------------------------------------------------

// 5x7 glyphs, one row per byte (bit 4 the leftmost column): digits and a few signs.
const std::array<std::uint8_t, 7>* glyph(char c) {
  static const std::array<std::uint8_t, 7> digits[10] = {
      {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}, {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E},
      {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}, {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E},
      {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}, {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E},
      {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}, {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},
      {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}, {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}};
  static const std::array<std::uint8_t, 7> minus{0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00};
  static const std::array<std::uint8_t, 7> dot{0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C};
  static const std::array<std::uint8_t, 7> hash{0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A};
  if (c >= '0' && c <= '9') return &digits[c - '0'];
  if (c == '-') return &minus;
  if (c == '.') return &dot;
  if (c == '#') return &hash;
  return nullptr;
}

class OverlayPainter {
 public:
  // With `dirty` (a flag per tile), only the samples of the flagged tiles are painted.
  OverlayPainter(SampleBuffer& buffer, const Camera& camera, const RenderOptions& options,
                 const std::vector<std::uint8_t>* dirty = nullptr, const Tiles& tiles = {})
      : buffer_(buffer),
        camera_(camera),
        scale_(options.supersampling),
        width_(options.line_width),
        dirty_(dirty),
        tiles_(tiles) {}

  void paint(const Overlay& overlay, std::int32_t index) {
    index_ = index;
    const double line_radius = 0.5 * width_ * scale_;
    for (const std::vector<Vec3>& line : overlay.lines)
      for (std::size_t k = 1; k < line.size(); ++k) segment(line[k - 1], line[k], line_radius);
    for (const Vec3& p : overlay.points)
      if (in_front(p)) disc(project(camera_, p), 1.5 * width_ * scale_);
    if (!overlay.label.empty() && in_front(overlay.label_at))
      label(overlay.label, project(camera_, overlay.label_at));
  }

 private:
  bool in_front(const Vec3& p) const {
    const double z = to_camera(camera_, p)[2];
    return z > 0 && z >= camera_.near;
  }

  // Marks the samples within `radius` of a screen point that the surface does not hide.
  void disc(const ScreenPoint& p, double radius) {
    const int x0 =
        static_cast<int>(std::floor(std::clamp(p.x - radius, -1.0, double(buffer_.width))));
    const int x1 =
        static_cast<int>(std::ceil(std::clamp(p.x + radius, -1.0, double(buffer_.width))));
    const int y0 =
        static_cast<int>(std::floor(std::clamp(p.y - radius, -1.0, double(buffer_.height))));
    const int y1 =
        static_cast<int>(std::ceil(std::clamp(p.y + radius, -1.0, double(buffer_.height))));
    for (int y = std::max(0, y0); y <= std::min(buffer_.height - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(buffer_.width - 1, x1); ++x) {
        const double dx = x + 0.5 - p.x, dy = y + 0.5 - p.y;
        if (dx * dx + dy * dy > radius * radius || !painted(x, y)) continue;
        const std::size_t i =
            static_cast<std::size_t>(y) * static_cast<std::size_t>(buffer_.width) +
            static_cast<std::size_t>(x);
        const double surface = buffer_.samples[i].depth;
        // A 1% depth bias: a curve lying on the surface stays in view.
        if (std::isfinite(surface) && p.key < surface - 0.01 * std::abs(surface)) continue;
        buffer_.overlay[i] = index_;
      }
  }

  void segment(const Vec3& a, const Vec3& b, double radius) {
    if (!in_front(a) || !in_front(b)) return;
    const ScreenPoint p = project(camera_, a), q = project(camera_, b);
    const double length = std::hypot(q.x - p.x, q.y - p.y);
    if (!std::isfinite(length) || length > 4.0 * (buffer_.width + buffer_.height)) return;
    const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.5)));
    for (int s = 0; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      disc({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.key + t * (q.key - p.key)}, radius);
    }
  }

  // Glyph pixels of 2 x 2 output pixels, drawn over everything, beside (right of, above) the point.
  void label(const std::string& text, const ScreenPoint& at) {
    const int cell = 2 * scale_;
    int left = static_cast<int>(std::lround(at.x)) + 3 * static_cast<int>(width_) * scale_;
    const int top = static_cast<int>(std::lround(at.y)) - 9 * cell;
    for (char c : text) {
      if (const auto* rows = glyph(c))
        for (int row = 0; row < 7; ++row)
          for (int column = 0; column < 5; ++column)
            if ((*rows)[static_cast<std::size_t>(row)] & (0x10 >> column))
              fill(left + column * cell, top + row * cell, cell);
      left += 6 * cell;
    }
  }

  void fill(int x0, int y0, int size) {
    for (int y = std::max(0, y0); y < std::min(buffer_.height, y0 + size); ++y)
      for (int x = std::max(0, x0); x < std::min(buffer_.width, x0 + size); ++x)
        if (painted(x, y))
          buffer_.overlay[static_cast<std::size_t>(y) * static_cast<std::size_t>(buffer_.width) +
                          static_cast<std::size_t>(x)] = index_;
  }

  bool painted(int x, int y) const {
    return dirty_ == nullptr || (*dirty_)[static_cast<std::size_t>(y / tiles_.size) *
                                              static_cast<std::size_t>(tiles_.columns) +
                                          static_cast<std::size_t>(x / tiles_.size)] != 0;
  }

  SampleBuffer& buffer_;
  const Camera& camera_;
  int scale_;
  double width_;
  const std::vector<std::uint8_t>* dirty_;
  Tiles tiles_;
  std::int32_t index_ = -1;
};

// Box filter over each pixel's samples, in linear light, then sRGB-encoded: the pixels of
// columns [x0, x1) and rows [y0, y1) of `image` (of the options' size).
void resolve(const SampleBuffer& buffer, const std::vector<Rgb>& colors,
             const RenderOptions& options, Image& image, int x0, int x1, int y0, int y1) {
  const int s = options.supersampling;
  const Rgb background = to_linear(background_srgb), wire = to_linear(wire_srgb);
  std::vector<Rgb> overlay_colors;
  for (const Overlay& overlay : options.overlays)
    overlay_colors.push_back(to_linear(overlay.color));
  const double weight = 1.0 / (s * s);
  const bool overlaid = !buffer.overlay.empty();
  // A pixel whose sums are those of the one before has its bytes (the background, a large face):
  // the encoding of a sum is a pure function of it.
  Rgb last_sum{-1, -1, -1};
  std::array<std::uint8_t, 3> last_bytes{};
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      Rgb sum{0, 0, 0};
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i) {
          const std::size_t index =
              static_cast<std::size_t>(y * s + j) * static_cast<std::size_t>(buffer.width) +
              static_cast<std::size_t>(x * s + i);
          const Sample& sample = buffer.samples[index];
          const std::int32_t face = sample.face;
          const std::int32_t overlay = overlaid ? buffer.overlay[index] : -1;
          const Rgb& c = overlay >= 0 ? overlay_colors[static_cast<std::size_t>(overlay)]
                         : face < 0   ? background
                                    : (sample.edge ? wire : colors[static_cast<std::size_t>(face)]);
          for (std::size_t k = 0; k < 3; ++k) sum[k] += c[k];
        }
      const std::size_t out = (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                               static_cast<std::size_t>(x)) *
                              3;
      if (sum != last_sum) {
        last_sum = sum;
        for (std::size_t k = 0; k < 3; ++k) last_bytes[k] = to_byte(sum[k] * weight);
      }
      for (std::size_t k = 0; k < 3; ++k) image.rgb[out + k] = last_bytes[k];
    }
}

Image resolve(const SampleBuffer& buffer, const std::vector<Rgb>& colors,
              const RenderOptions& options) {
  Image image;
  image.width = options.width;
  image.height = options.height;
  image.rgb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                   3);
  resolve(buffer, colors, options, image, 0, image.width, 0, image.height);
  return image;
}

void check_options(const RenderOptions& options) {
  auto fail = [](const char* parameter, const std::string& message) {
    throw ArgumentError(parameter, "render: " + message);
  };
  if (options.width < 1 || options.width > 16384 || options.height < 1 || options.height > 16384)
    fail(options.width < 1 || options.width > 16384 ? "width" : "height",
         fmt::format("image size {}x{} is outside 1..16384", options.width, options.height));
  if (options.supersampling < 1 || options.supersampling > 8)
    fail("supersampling", fmt::format("supersampling {} is outside 1..8", options.supersampling));
  const double samples = static_cast<double>(options.width) * options.height *
                         options.supersampling * options.supersampling;
  if (samples > 268435456.0)
    fail("supersampling",
         fmt::format("{}x{} pixels with {}x{} supersampling is more than 2^28 samples",
                     options.width, options.height, options.supersampling, options.supersampling));
  const double length = options.view_direction.norm();
  if (!(length > 0) || !std::isfinite(length))
    fail("view_direction", "view_direction must be a finite non-zero vector");
  if (!std::isfinite(options.up.norm())) fail("up", "up must be a finite vector");
  if (!(options.field_of_view_degrees > 0 && options.field_of_view_degrees <= 170))
    fail("field_of_view_degrees", fmt::format("field_of_view_degrees {} is outside (0, 170]",
                                              options.field_of_view_degrees));
  if (!(options.margin >= 0 && options.margin <= 0.45))
    fail("margin", fmt::format("margin {} is outside [0, 0.45]", options.margin));
  if (!(options.curvature_range >= 0) || !std::isfinite(options.curvature_range))
    fail("curvature_range",
         fmt::format("curvature_range {} must be >= 0", options.curvature_range));
  if (!(options.line_width > 0 && options.line_width <= 32))
    fail("line_width", fmt::format("line_width {} is outside (0, 32]", options.line_width));
  if (options.frame && (!(options.frame->radius > 0) || !std::isfinite(options.frame->radius) ||
                        !std::isfinite(options.frame->center.norm())))
    fail("frame", "a framed region needs a finite centre and a radius > 0");
  for (const Overlay& overlay : options.overlays)
    for (double channel : overlay.color)
      if (!(channel >= 0 && channel <= 1))
        fail("overlays", "overlay colours are sRGB values in [0, 1]");
}

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

Projection parse_projection(std::string_view name) {
  if (name == "perspective") return Projection::perspective;
  if (name == "orthographic") return Projection::orthographic;
  throw ArgumentError(
      "projection",
      fmt::format("unknown projection '{}': expected \"perspective\" or \"orthographic\"", name));
}

ColorBy parse_color_by(std::string_view name) {
  if (name == "material") return ColorBy::material;
  if (name == "curvature") return ColorBy::curvature;
  throw ArgumentError(
      "color_by",
      fmt::format("unknown colouring '{}': expected \"material\" or \"curvature\"", name));
}

namespace {

// Every bit the same (so -0 and 0 differ, and NaN equals itself): what the camera and the
// overlays are computed from.
bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same(const Vec3& a, const Vec3& b) {
  return same(a[0], b[0]) && same(a[1], b[1]) && same(a[2], b[2]);
}

bool same_overlay(const Overlay& a, const Overlay& b) {
  if (a.lines.size() != b.lines.size() || a.points.size() != b.points.size() ||
      a.label != b.label || !same(a.label_at, b.label_at))
    return false;
  for (std::size_t k = 0; k < 3; ++k)
    if (!same(a.color[k], b.color[k])) return false;
  for (std::size_t i = 0; i < a.lines.size(); ++i)
    if (!std::equal(a.lines[i].begin(), a.lines[i].end(), b.lines[i].begin(), b.lines[i].end(),
                    [](const Vec3& p, const Vec3& q) { return same(p, q); }))
      return false;
  return std::equal(a.points.begin(), a.points.end(), b.points.begin(),
                    [](const Vec3& p, const Vec3& q) { return same(p, q); });
}

// Every field of RenderOptions (a field added there must be compared here).
bool same_options(const RenderOptions& a, const RenderOptions& b) {
  if (a.width != b.width || a.height != b.height || !same(a.view_direction, b.view_direction) ||
      !same(a.up, b.up) || a.projection != b.projection ||
      !same(a.field_of_view_degrees, b.field_of_view_degrees) || !same(a.margin, b.margin) ||
      a.supersampling != b.supersampling || a.color_by != b.color_by ||
      !same(a.curvature_range, b.curvature_range) || a.wireframe != b.wireframe ||
      !same(a.line_width, b.line_width) || a.frame.has_value() != b.frame.has_value() ||
      a.overlays.size() != b.overlays.size())
    return false;
  if (a.frame &&
      (!same(a.frame->center, b.frame->center) || !same(a.frame->radius, b.frame->radius)))
    return false;
  for (std::size_t i = 0; i < a.overlays.size(); ++i)
    if (!same_overlay(a.overlays[i], b.overlays[i])) return false;
  return true;
}

bool same_camera(const Camera& a, const Camera& b) {
  return same(a.eye, b.eye) && same(a.right, b.right) && same(a.up, b.up) &&
         same(a.forward, b.forward) && a.perspective == b.perspective && same(a.scale, b.scale) &&
         same(a.shift_u, b.shift_u) && same(a.shift_v, b.shift_v) && same(a.center_x, b.center_x) &&
         same(a.center_y, b.center_y) && same(a.near, b.near);
}

Camera checked_camera(const Mesh& mesh, const RenderOptions& options) {
  check_options(options);
  if (mesh.faces().begin() == mesh.faces().end())
    throw GeometryError("cannot render a mesh without faces: there is nothing to look at");
  return frame_mesh(mesh, options, options.width * options.supersampling,
                    options.height * options.supersampling);
}

// The faces the buffer's samples in `dirty` tiles show (all samples without `dirty`), shaded.
void shade_seen(const Mesh& mesh, const Camera& camera, const RenderOptions& options,
                Scratch& scratch, const std::vector<std::uint8_t>* dirty, const Tiles& tiles) {
  const SampleBuffer& buffer = scratch.buffer;
  scratch.seen.assign(mesh.n_faces(), 0);
  const auto mark = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i)
      if (const std::int32_t face = buffer.samples[i].face; face >= 0)
        scratch.seen[static_cast<std::size_t>(face)] = 1;
  };
  if (dirty == nullptr) {
    mark(0, buffer.samples.size());
  } else {
    for (int row = 0; row < tiles.rows; ++row)
      for (int column = 0; column < tiles.columns; ++column) {
        if (!(*dirty)[static_cast<std::size_t>(row) * static_cast<std::size_t>(tiles.columns) +
                      static_cast<std::size_t>(column)])
          continue;
        const SampleBox box = tile_box(tiles, column, row, buffer.width, buffer.height);
        for (int y = box.y0; y <= box.y1; ++y) {
          const std::size_t line =
              static_cast<std::size_t>(y) * static_cast<std::size_t>(buffer.width);
          mark(line + static_cast<std::size_t>(box.x0),
               line + static_cast<std::size_t>(box.x1) + 1);
        }
      }
  }
  face_colors(mesh, camera, options, scratch.seen, scratch.colors);
}

void paint_overlays(SampleBuffer& buffer, const Camera& camera, const RenderOptions& options,
                    const std::vector<std::uint8_t>* dirty, const Tiles& tiles) {
  OverlayPainter painter(buffer, camera, options, dirty, tiles);
  for (std::size_t i = 0; i < options.overlays.size(); ++i)
    painter.paint(options.overlays[i], static_cast<std::int32_t>(i));
}

}  // namespace

Image render(const Mesh& mesh, const RenderOptions& options) {
  const Camera camera = checked_camera(mesh, options);
  thread_local Scratch scratch;
  draw_faces(mesh, camera, options, options.width * options.supersampling,
             options.height * options.supersampling, scratch);
  shade_seen(mesh, camera, options, scratch, nullptr, {});
  paint_overlays(scratch.buffer, camera, options, nullptr, {});
  return resolve(scratch.buffer, scratch.colors, options);
}

// Outside the tiles a picture drew again, a sample's face is its index in the mesh that last
// drew that tile: only its depth is read there (by the overlays), never its face.
struct RenderCache::State {
  bool valid = false;  // the fields below are those of the last picture
  RenderOptions options;
  Camera camera;
  Scratch scratch;
  std::vector<Hash128> vertex_hashes;
  std::vector<FaceRecord> faces, new_faces;  // the last picture's, this one's
  std::vector<std::uint8_t> dirty;           // per tile
  Image image;
};

RenderCache::RenderCache() = default;
RenderCache::~RenderCache() = default;
RenderCache::RenderCache(RenderCache&&) noexcept = default;
RenderCache& RenderCache::operator=(RenderCache&&) noexcept = default;

namespace {

// Flags the tiles of the faces that are not in both sequences (in order; see RenderCache) and
// returns how many faces that is. A face in both takes the old one's tiles (the same triangle on
// the same camera); `tiles_of(k)` gives new face k's otherwise.
template <typename TilesOf>
std::size_t mark_changed(const std::vector<FaceRecord>& old_faces,
                         std::vector<FaceRecord>& new_faces, const Tiles& tiles,
                         std::vector<std::uint8_t>& dirty, TilesOf&& tiles_of) {
  const auto flag = [&](const FaceRecord& face) {
    for (int row = face.y0; row <= face.y1; ++row)
      for (int column = face.x0; column <= face.x1; ++column)
        dirty[static_cast<std::size_t>(row) * static_cast<std::size_t>(tiles.columns) +
              static_cast<std::size_t>(column)] = 1;
  };
  const auto same_face = [&](std::size_t i, std::size_t k) { new_faces[k] = old_faces[i]; };
  const auto added = [&](std::size_t k) {
    new_faces[k] = tiles_of(k);
    flag(new_faces[k]);
  };
  const std::size_t n = old_faces.size(), m = new_faces.size(), shorter = std::min(n, m);
  std::size_t prefix = 0;
  while (prefix < shorter && old_faces[prefix].hash == new_faces[prefix].hash) ++prefix;
  std::size_t suffix = 0;
  while (suffix < shorter - prefix &&
         old_faces[n - 1 - suffix].hash == new_faces[m - 1 - suffix].hash)
    ++suffix;
  for (std::size_t k = 0; k < prefix; ++k) same_face(k, k);
  for (std::size_t q = 0; q < suffix; ++q) same_face(n - 1 - q, m - 1 - q);
  std::size_t changed = 0;
  if (n == m) {  // position by position
    for (std::size_t i = prefix; i < n - suffix; ++i)
      if (old_faces[i].hash == new_faces[i].hash) {
        same_face(i, i);
      } else {
        flag(old_faces[i]);
        added(i);
        changed += 2;
      }
    return changed;
  }
  for (std::size_t i = prefix; i < n - suffix; ++i) flag(old_faces[i]);
  for (std::size_t k = prefix; k < m - suffix; ++k) added(k);
  return (n - suffix - prefix) + (m - suffix - prefix);
}

}  // namespace

Image render(const Mesh& mesh, const RenderOptions& options, RenderCache& cache) {
  const Camera camera = checked_camera(mesh, options);
  if (!cache.state_) cache.state_ = std::make_unique<RenderCache::State>();
  RenderCache::State& state = *cache.state_;
  const int samples_x = options.width * options.supersampling;
  const int samples_y = options.height * options.supersampling;
  const Tiles tiles = make_tiles(samples_x, samples_y, options.supersampling);
  Scratch& scratch = state.scratch;
  SampleBuffer& buffer = scratch.buffer;
  cache.stats_ = {false, tiles.count(), tiles.count(), 0};

  // Colours by curvature depend on the neighbours and on every face's curvature: not cached.
  const bool reuse = state.valid && options.color_by == ColorBy::material &&
                     same_options(state.options, options) && same_camera(state.camera, camera);
  state.valid = false;  // until this picture is whole
  if (!reuse) {
    draw_faces(mesh, camera, options, samples_x, samples_y, scratch, &state.vertex_hashes,
               &state.faces, tiles);
    shade_seen(mesh, camera, options, scratch, nullptr, tiles);
    paint_overlays(buffer, camera, options, nullptr, tiles);
    state.image = resolve(buffer, scratch.colors, options);
  } else {
    project_vertices(mesh, camera, scratch, &state.vertex_hashes);
    const auto& h = state.vertex_hashes;
    // The faces' hashes; their tiles once matched (a face in both sequences keeps its tiles).
    // Face k of the sequence is face k of the mesh unless the mesh holds deleted faces.
    state.new_faces.resize(mesh.n_faces());
    std::size_t k = 0;
    bool compact = true;
    for (FaceHandle face : mesh.faces()) {
      HalfedgeHandle halfedge = mesh.halfedge_handle(face);
      const auto a = static_cast<std::size_t>(mesh.to_vertex_handle(halfedge).idx());
      halfedge = mesh.next_halfedge_handle(halfedge);
      const auto b = static_cast<std::size_t>(mesh.to_vertex_handle(halfedge).idx());
      halfedge = mesh.next_halfedge_handle(halfedge);
      const auto c = static_cast<std::size_t>(mesh.to_vertex_handle(halfedge).idx());
      compact = compact && face.idx() == static_cast<int>(k);
      state.new_faces[k++].hash = hash_face(h[a], h[b], h[c]);
    }
    state.new_faces.resize(k);
    std::vector<FaceHandle> handles;  // of the sequence's faces, for a mesh with deleted faces
    if (!compact) {
      handles.reserve(k);
      for (FaceHandle face : mesh.faces()) handles.push_back(face);
    }
    const auto handle = [&](std::size_t i) {
      return compact ? mesh.face_handle(static_cast<unsigned>(i)) : handles[i];
    };
    // Face i's screen corners, and whether it is drawn (no corner before the framed region).
    const auto corners_of = [&](std::size_t i, std::array<ScreenPoint, 3>& corners) {
      bool skipped = false;
      HalfedgeHandle halfedge = mesh.halfedge_handle(handle(i));
      for (std::size_t j = 0; j < 3; ++j, halfedge = mesh.next_halfedge_handle(halfedge)) {
        const auto vertex = static_cast<std::size_t>(mesh.to_vertex_handle(halfedge).idx());
        corners[j] = scratch.screen[vertex];
        skipped = skipped || scratch.hidden[vertex];
      }
      return !skipped;
    };
    state.dirty.assign(tiles.count(), 0);
    cache.stats_.incremental = true;
    cache.stats_.faces_changed =
        mark_changed(state.faces, state.new_faces, tiles, state.dirty, [&](std::size_t i) {
          std::array<ScreenPoint, 3> corners{};
          const bool drawn = corners_of(i, corners);
          return face_record(state.new_faces[i].hash,
                             drawn ? triangle_box(corners, samples_x, samples_y) : SampleBox{},
                             tiles);
        });
    const auto dirty_at = [&](int column, int row) {
      return state.dirty[static_cast<std::size_t>(row) * static_cast<std::size_t>(tiles.columns) +
                         static_cast<std::size_t>(column)] != 0;
    };
    // The flagged tiles cleared, then every face that reaches one drawn into it, in index order.
    std::size_t drawn_tiles = 0;
    for (int row = 0; row < tiles.rows; ++row)
      for (int column = 0; column < tiles.columns; ++column) {
        if (!dirty_at(column, row)) continue;
        ++drawn_tiles;
        const SampleBox box = tile_box(tiles, column, row, samples_x, samples_y);
        for (int y = box.y0; y <= box.y1; ++y) {
          const std::size_t line =
              static_cast<std::size_t>(y) * static_cast<std::size_t>(samples_x);
          std::fill(buffer.samples.begin() + static_cast<std::ptrdiff_t>(line + box.x0),
                    buffer.samples.begin() + static_cast<std::ptrdiff_t>(line + box.x1 + 1),
                    Sample{-std::numeric_limits<double>::infinity(), -1, 0});
          if (!buffer.overlay.empty())
            std::fill(buffer.overlay.begin() + static_cast<std::ptrdiff_t>(line + box.x0),
                      buffer.overlay.begin() + static_cast<std::ptrdiff_t>(line + box.x1 + 1), -1);
        }
      }
    cache.stats_.tiles_drawn = drawn_tiles;
    if (drawn_tiles > 0) {
      const double band = wire_band(options);
      for (std::size_t i = 0; i < state.new_faces.size(); ++i) {
        const FaceRecord& record = state.new_faces[i];
        bool reaches = false;
        for (int row = record.y0; row <= record.y1 && !reaches; ++row)
          for (int column = record.x0; column <= record.x1 && !reaches; ++column)
            reaches = dirty_at(column, row);
        if (!reaches) continue;
        std::array<ScreenPoint, 3> corners{};
        if (!corners_of(i, corners)) continue;
        const int face = handle(i).idx();
        for (int row = record.y0; row <= record.y1; ++row)
          for (int column = record.x0; column <= record.x1; ++column)
            if (dirty_at(column, row))
              rasterize(buffer, corners, face, band,
                        tile_box(tiles, column, row, samples_x, samples_y));
      }
      shade_seen(mesh, camera, options, scratch, &state.dirty, tiles);
      paint_overlays(buffer, camera, options, &state.dirty, tiles);
      for (int row = 0; row < tiles.rows; ++row)
        for (int column = 0; column < tiles.columns; ++column)
          if (dirty_at(column, row))
            resolve(buffer, scratch.colors, options, state.image, column * tile_pixels,
                    std::min(options.width, (column + 1) * tile_pixels), row * tile_pixels,
                    std::min(options.height, (row + 1) * tile_pixels));
    }
    std::swap(state.faces, state.new_faces);
  }
  state.options = options;
  state.camera = camera;
  state.valid = true;
  return state.image;
}

Image side_by_side(const std::vector<Image>& images, int gap) {
  if (images.empty()) throw ArgumentError("images", "side_by_side: no pictures");
  if (gap < 0) throw ArgumentError("gap", "side_by_side: the gap must be >= 0");
  Image out;
  for (const Image& image : images) {
    out.width += image.width;
    out.height = std::max(out.height, image.height);
  }
  out.width += gap * static_cast<int>(images.size() - 1);
  const Rgb background = to_linear(background_srgb);
  out.rgb.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3);
  for (std::size_t i = 0; i < out.rgb.size(); i += 3)
    for (std::size_t k = 0; k < 3; ++k) out.rgb[i + k] = to_byte(background[k]);
  int left = 0;
  for (const Image& image : images) {
    const int top = (out.height - image.height) / 2;
    for (int y = 0; y < image.height; ++y)
      std::copy_n(image.rgb.begin() + static_cast<std::ptrdiff_t>(y) * image.width * 3,
                  image.width * 3,
                  out.rgb.begin() + (static_cast<std::ptrdiff_t>(top + y) * out.width + left) * 3);
    left += image.width + gap;
  }
  return out;
}

std::vector<std::uint8_t> encode_png(const Image& image) {
  if (image.width < 1 || image.height < 1 ||
      image.rgb.size() !=
          static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
    throw ArgumentError(
        "image", fmt::format("encode_png: a {}x{} image needs {} bytes, it has {}", image.width,
                             image.height, 3 * static_cast<long long>(image.width) * image.height,
                             image.rgb.size()));
  std::vector<std::uint8_t> png;
  if (stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 3, image.rgb.data(),
                             image.width * 3) == 0)
    throw InternalError("encode_png: the PNG encoder failed");
  return png;
}

}  // namespace fishbone::geom
