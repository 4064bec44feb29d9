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
  Vec3 center = bounds(mesh).center();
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
// Sample centres at (i + 0.5, j + 0.5). A sample on a shared edge belongs to both triangles
// (inclusive test), so there are no cracks; the depth test keeps the first of equal depths,
// and faces are drawn in index order, so ties resolve the same way every time.
void rasterize(SampleBuffer& buffer, const std::array<ScreenPoint, 3>& p, std::int32_t face,
               double edge_band) {
  const double area = edge_function(p[0], p[1], p[2].x, p[2].y);
  if (area == 0 || !std::isfinite(area)) return;
  const double sign = area > 0 ? 1 : -1;
  // Sample range, clamped as doubles first so that the conversion to int is always defined.
  auto first = [](double low, int size) {
    return static_cast<int>(std::ceil(std::clamp(low - 0.5, -1.0, static_cast<double>(size))));
  };
  auto last = [](double high, int size) {
    return static_cast<int>(std::floor(std::clamp(high - 0.5, -1.0, static_cast<double>(size))));
  };
  const int x0 = std::max(0, first(std::min({p[0].x, p[1].x, p[2].x}), buffer.width));
  const int x1 = std::min(buffer.width - 1, last(std::max({p[0].x, p[1].x, p[2].x}), buffer.width));
  const int y0 = std::max(0, first(std::min({p[0].y, p[1].y, p[2].y}), buffer.height));
  const int y1 =
      std::min(buffer.height - 1, last(std::max({p[0].y, p[1].y, p[2].y}), buffer.height));
  if (x0 > x1 || y0 > y1) return;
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

void draw_faces(const Mesh& mesh, const Camera& camera, const RenderOptions& options, int samples_x,
                int samples_y, Scratch& scratch) {
  SampleBuffer& buffer = scratch.buffer;
  buffer.width = samples_x;
  buffer.height = samples_y;
  const std::size_t count =
      static_cast<std::size_t>(samples_x) * static_cast<std::size_t>(samples_y);
  buffer.samples.assign(count, Sample{-std::numeric_limits<double>::infinity(), -1, 0});
  if (options.overlays.empty())
    buffer.overlay.clear();
  else
    buffer.overlay.assign(count, -1);

  std::vector<ScreenPoint>& screen = scratch.screen;
  std::vector<std::uint8_t>& hidden = scratch.hidden;  // before the framed region
  screen.resize(mesh.n_vertices());  // every live vertex's entry is assigned below, and only
  hidden.resize(mesh.n_vertices());  // those of live vertices (the faces' corners) are read
  for (VertexHandle vertex : mesh.vertices()) {
    const auto i = static_cast<std::size_t>(vertex.idx());
    const Vec3 c = to_camera(camera, mesh.point(vertex));
    screen[i] = project_camera(camera, c);
    hidden[i] = c[2] < camera.near;
  }
  // Half the line width on each side of an edge: about one output pixel in all.
  const double edge_band = options.wireframe ? 0.5 * options.supersampling : 0;
  for (FaceHandle face : mesh.faces()) {
    std::array<ScreenPoint, 3> corners{};
    bool skipped = false;
    // The corners in the order of the face-vertex circulator, from the halfedges directly.
    HalfedgeHandle halfedge = mesh.halfedge_handle(face);
    for (std::size_t i = 0; i < 3; ++i, halfedge = mesh.next_halfedge_handle(halfedge)) {
      const auto vertex = static_cast<std::size_t>(mesh.to_vertex_handle(halfedge).idx());
      corners[i] = screen[vertex];
      skipped = skipped || hidden[vertex];
    }
    if (!skipped) rasterize(buffer, corners, face.idx(), edge_band);
  }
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
  OverlayPainter(SampleBuffer& buffer, const Camera& camera, const RenderOptions& options)
      : buffer_(buffer),
        camera_(camera),
        scale_(options.supersampling),
        width_(options.line_width) {}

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
        if (dx * dx + dy * dy > radius * radius) continue;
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
        buffer_.overlay[static_cast<std::size_t>(y) * static_cast<std::size_t>(buffer_.width) +
                        static_cast<std::size_t>(x)] = index_;
  }

  SampleBuffer& buffer_;
  const Camera& camera_;
  int scale_;
  double width_;
  std::int32_t index_ = -1;
};

// Box filter over each pixel's samples, in linear light, then sRGB-encoded.
Image resolve(const SampleBuffer& buffer, const std::vector<Rgb>& colors,
              const RenderOptions& options) {
  const int s = options.supersampling;
  Image image;
  image.width = options.width;
  image.height = options.height;
  image.rgb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                   3);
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
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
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

Image render(const Mesh& mesh, const RenderOptions& options) {
  check_options(options);
  if (mesh.faces().begin() == mesh.faces().end())
    throw GeometryError("cannot render a mesh without faces: there is nothing to look at");
  const int samples_x = options.width * options.supersampling;
  const int samples_y = options.height * options.supersampling;
  const Camera camera = frame_mesh(mesh, options, samples_x, samples_y);
  thread_local Scratch scratch;
  draw_faces(mesh, camera, options, samples_x, samples_y, scratch);
  SampleBuffer& buffer = scratch.buffer;
  scratch.seen.assign(mesh.n_faces(), 0);
  for (const Sample& sample : buffer.samples)
    if (const std::int32_t face = sample.face; face >= 0)
      scratch.seen[static_cast<std::size_t>(face)] = 1;
  face_colors(mesh, camera, options, scratch.seen, scratch.colors);
  const std::vector<Rgb>& colors = scratch.colors;
  OverlayPainter painter(buffer, camera, options);
  for (std::size_t i = 0; i < options.overlays.size(); ++i)
    painter.paint(options.overlays[i], static_cast<std::int32_t>(i));
  return resolve(buffer, colors, options);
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
