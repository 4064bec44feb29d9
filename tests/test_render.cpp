#include <catch2/catch.hpp>

#include <stb/stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/render/render.h"
#include "tests/mesh_fixtures.h"

using namespace fishbone::geom;
using fishbone::test::cube;
using fishbone::test::flat_square;

namespace {

using Pixel = std::array<int, 3>;

Pixel pixel(const Image& image, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                         static_cast<std::size_t>(x)) *
                        3;
  return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}

Pixel center(const Image& image) {
  return pixel(image, image.width / 2, image.height / 2);
}

RenderOptions small() {
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  return options;
}

std::uint32_t big_endian(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
         (std::uint32_t{bytes[at + 2]} << 8) | std::uint32_t{bytes[at + 3]};
}

bool is_background(const Pixel& p) {
  return p[0] > 235 && p[1] > 235 && p[2] > 235;
}

}  // namespace

TEST_CASE("srgb_byte: the table gives the bytes of the pow definition, at and between steps") {
  const auto by_pow = [](double linear) {
    return static_cast<std::uint8_t>(
        std::lround(std::pow(std::clamp(linear, 0.0, 1.0), 1.0 / 2.2) * 255.0));
  };
  // Random values, and for every step the doubles around the midpoint between two bytes.
  std::uint64_t state = 12345;
  for (int i = 0; i < 200000; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double x = static_cast<double>(state >> 11) * 0x1.0p-53;
    REQUIRE(static_cast<int>(srgb_byte(x)) == static_cast<int>(by_pow(x)));
    REQUIRE(static_cast<int>(srgb_byte(x * x * x)) == static_cast<int>(by_pow(x * x * x)));
  }
  for (int k = 0; k < 255; ++k) {
    const double step = std::pow((k + 0.5) / 255.0, 2.2);
    double x = step;
    for (int n = 0; n < 64; ++n) x = std::nextafter(x, 0.0);
    for (int n = 0; n < 128; ++n, x = std::nextafter(x, 1.0))
      REQUIRE(static_cast<int>(srgb_byte(x)) == static_cast<int>(by_pow(x)));
  }
  for (double x : {-1.0, 0.0, 1e-300, 1.0, 2.0, std::nan("")})
    CHECK(static_cast<int>(srgb_byte(x)) == static_cast<int>(by_pow(x)));
}

TEST_CASE("render: the same mesh twice gives the same pixels and the same PNG bytes") {
  const Mesh mesh = cube();
  RenderOptions options = small();
  options.wireframe = true;
  const Image first = render(mesh, options), second = render(mesh, options);
  CHECK(first.rgb == second.rgb);
  CHECK(encode_png(first) == encode_png(second));
  options.color_by = ColorBy::curvature;
  CHECK(encode_png(render(mesh, options)) == encode_png(render(mesh, options)));
}

TEST_CASE("render: PNG signature, IHDR size, and the pixels read back") {
  const Image image = render(cube(), small());
  REQUIRE(image.width == 160);
  REQUIRE(image.height == 120);
  REQUIRE(image.rgb.size() == 160u * 120u * 3u);
  const std::vector<std::uint8_t> png = encode_png(image);
  REQUIRE(png.size() > 33);
  const std::vector<std::uint8_t> signature{137, 80, 78, 71, 13, 10, 26, 10};
  CHECK(std::vector<std::uint8_t>(png.begin(), png.begin() + 8) == signature);
  CHECK(big_endian(png, 8) == 13);  // IHDR chunk length
  CHECK(std::string(png.begin() + 12, png.begin() + 16) == "IHDR");
  CHECK(big_endian(png, 16) == 160);
  CHECK(big_endian(png, 20) == 120);
  CHECK(png[24] == 8);  // bit depth
  CHECK(png[25] == 2);  // colour type: RGB

  int width = 0, height = 0, channels = 0;
  unsigned char* decoded = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &width,
                                                 &height, &channels, 3);
  REQUIRE(decoded != nullptr);
  CHECK(width == 160);
  CHECK(height == 120);
  CHECK(std::vector<std::uint8_t>(decoded, decoded + image.rgb.size()) == image.rgb);
  stbi_image_free(decoded);
}

TEST_CASE("render: the mesh is drawn in the middle, the corners are background") {
  for (Projection projection : {Projection::perspective, Projection::orthographic}) {
    RenderOptions options = small();
    options.projection = projection;
    const Image image = render(cube(), options);
    const Pixel corner = pixel(image, 0, 0);
    CHECK(is_background(corner));
    CHECK(pixel(image, image.width - 1, 0) == corner);
    CHECK(pixel(image, 0, image.height - 1) == corner);
    CHECK(pixel(image, image.width - 1, image.height - 1) == corner);
    CHECK(center(image) != corner);
    CHECK_FALSE(is_background(center(image)));
  }
}

TEST_CASE("render: the mesh fills the frame less the margin") {
  // Seen straight from above, the square's projection is a square: it spans the image height
  // less 5% on either side, and is centred.
  RenderOptions options = small();
  options.view_direction = Vec3(0, 0, 1);
  options.up = Vec3(0, 1, 0);
  options.projection = Projection::orthographic;
  options.supersampling = 1;
  const Image image = render(flat_square(4, 1), options);
  const Pixel background = pixel(image, 0, 0);
  auto drawn = [&](int x, int y) { return pixel(image, x, y) != background; };
  int top = -1, bottom = -1;
  for (int y = 0; y < image.height; ++y)
    if (drawn(image.width / 2, y)) {
      if (top < 0) top = y;
      bottom = y;
    }
  // 90% of the height: 108 pixels from 6 to 113; 108 of the width centred: 26 to 133.
  CHECK(top == 6);
  CHECK(bottom == 113);
  CHECK_FALSE(drawn(25, image.height / 2));
  CHECK(drawn(26, image.height / 2));
  CHECK(drawn(133, image.height / 2));
  CHECK_FALSE(drawn(134, image.height / 2));
}

TEST_CASE("render: colour by curvature: convex is red, concave blue, flat white") {
  RenderOptions options = small();
  options.color_by = ColorBy::curvature;
  const Pixel convex = center(render(cube(), options));
  CHECK(convex[0] > convex[2] + 60);
  CHECK(convex[0] > convex[1] + 60);
  const Pixel concave = center(render(cube(1, true), options));
  CHECK(concave[2] > concave[0] + 60);
  options.view_direction = Vec3(0, 0, 1);
  options.up = Vec3(0, 1, 0);
  const Pixel flat = center(render(flat_square(3, 1), options));
  CHECK(std::abs(flat[0] - flat[2]) < 8);
  CHECK(std::abs(flat[0] - flat[1]) < 8);
}

TEST_CASE("render: back faces are drawn with a warm tint") {
  RenderOptions options = small();
  options.up = Vec3(0, 1, 0);
  options.view_direction = Vec3(0.2, 0.1, 1);
  const Pixel front = center(render(flat_square(2, 1), options));
  options.view_direction = Vec3(0.2, 0.1, -1);
  const Pixel back = center(render(flat_square(2, 1), options));
  CHECK(front[2] > front[0]);     // the blue-grey material
  CHECK(back[0] > back[2] + 40);  // orange
}

TEST_CASE("render: the wireframe draws dark edges over the faces") {
  RenderOptions options = small();
  options.view_direction = Vec3(0, 0, 1);
  options.up = Vec3(0, 1, 0);
  options.supersampling = 1;
  const Image plain = render(flat_square(4, 1), options);
  options.wireframe = true;
  const Image wired = render(flat_square(4, 1), options);
  CHECK(plain.rgb != wired.rgb);
  int dark_plain = 0, dark_wired = 0;
  for (std::size_t i = 0; i < plain.rgb.size(); ++i) {
    dark_plain += plain.rgb[i] < 60;
    dark_wired += wired.rgb[i] < 60;
  }
  CHECK(dark_plain == 0);
  CHECK(dark_wired > 500);
}

TEST_CASE("render: a noisy surface shows more distinct shades than an aligned one") {
  // A flat square whose vertices are pushed up and down: its faces tilt, so flat shading gives
  // many different colours; the flat one has one.
  Mesh noisy = flat_square(8, 1);
  std::uint64_t state = 12345;
  for (auto vertex : noisy.vertices()) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double offset = (static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5) * 0.1;
    Vec3 p = noisy.point(vertex);
    p[2] += offset;
    noisy.set_point(vertex, p);
  }
  RenderOptions options = small();
  options.supersampling = 1;
  options.view_direction = Vec3(0.3, -0.4, 1);
  auto distinct = [](const Image& image) {
    std::vector<std::uint32_t> colours;
    for (std::size_t i = 0; i < image.rgb.size(); i += 3)
      colours.push_back((std::uint32_t{image.rgb[i]} << 16) |
                        (std::uint32_t{image.rgb[i + 1]} << 8) | image.rgb[i + 2]);
    std::sort(colours.begin(), colours.end());
    return std::unique(colours.begin(), colours.end()) - colours.begin();
  };
  CHECK(distinct(render(flat_square(8, 1), options)) <=
        3);  // background, the plane, its edge pixels
  CHECK(distinct(render(noisy, options)) > 50);
}

TEST_CASE("render: an up vector along the view is replaced, not an error") {
  RenderOptions options = small();
  options.view_direction = Vec3(0, 0, 2);
  options.up = Vec3(0, 0, 1);
  const Image image = render(cube(), options);
  CHECK_FALSE(is_background(center(image)));
}

TEST_CASE("render: errors") {
  CHECK_THROWS_AS(render(Mesh{}), GeometryError);
  Mesh points;
  points.add_vertex(Vec3(0, 0, 0));
  CHECK_THROWS_AS(render(points), GeometryError);
  const Mesh mesh = cube();
  auto with = [](auto change) {
    RenderOptions options;
    change(options);
    return options;
  };
  CHECK_THROWS_AS(render(mesh, with([](RenderOptions& o) { o.width = 0; })), ArgumentError);
  CHECK_THROWS_AS(render(mesh, with([](RenderOptions& o) { o.height = 20000; })), ArgumentError);
  CHECK_THROWS_AS(render(mesh, with([](RenderOptions& o) { o.supersampling = 0; })), ArgumentError);
  CHECK_THROWS_AS(render(mesh, with([](RenderOptions& o) { o.view_direction = Vec3(0, 0, 0); })),
                  ArgumentError);
  CHECK_THROWS_AS(render(mesh, with([](RenderOptions& o) { o.field_of_view_degrees = 0; })),
                  ArgumentError);
  CHECK_THROWS_AS(render(mesh, with([](RenderOptions& o) { o.margin = -0.1; })), ArgumentError);
  CHECK_THROWS_AS(render(mesh, with([](RenderOptions& o) { o.curvature_range = -1; })),
                  ArgumentError);
  CHECK_THROWS_AS(render(mesh, with([](RenderOptions& o) {
                           o.width = 16384;
                           o.height = 16384;
                         })),
                  ArgumentError);
  CHECK_THROWS_AS(encode_png(Image{2, 2, std::vector<std::uint8_t>(11)}), ArgumentError);
  CHECK(parse_color_by("curvature") == ColorBy::curvature);
  CHECK(parse_projection("orthographic") == Projection::orthographic);
  CHECK_THROWS_AS(parse_color_by("rainbow"), ArgumentError);
  CHECK_THROWS_AS(parse_projection("fisheye"), ArgumentError);
}

namespace {

bool near_color(const Pixel& p, const std::array<double, 3>& srgb, int tolerance = 8) {
  for (std::size_t k = 0; k < 3; ++k)
    if (std::abs(p[k] - static_cast<int>(std::lround(srgb[k] * 255))) > tolerance) return false;
  return true;
}

// Pixels of the image within `tolerance` of an sRGB colour.
int count_color(const Image& image, const std::array<double, 3>& srgb) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) count += near_color(pixel(image, x, y), srgb);
  return count;
}

constexpr std::array<double, 3> red{1, 0, 0};
constexpr std::array<double, 3> green{0, 1, 0};

}  // namespace

TEST_CASE(
    "render: an overlay curve shows where it projects, in its colour, hidden behind the surface") {
  const Mesh mesh = flat_square(8, 1);
  RenderOptions options;
  options.width = 200;
  options.height = 200;
  options.view_direction = Vec3(0, 0, 1);  // from above: the square fills the picture
  options.up = Vec3(0, 1, 0);              // x to the right, y up
  options.projection = Projection::orthographic;
  Overlay above;
  above.lines = {{Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0)}};  // on the surface, across the middle
  above.color = red;
  Overlay below;
  below.lines = {{Vec3(0, -0.5, -0.2), Vec3(0, 0.5, -0.2)}};  // under the square: hidden
  below.color = green;
  options.overlays = {above, below};
  const Image image = render(mesh, options);
  CHECK(near_color(center(image), red));                // the curve's middle projects there
  CHECK(near_color(pixel(image, 100 + 30, 100), red));  // along it
  CHECK_FALSE(near_color(pixel(image, 100, 60), red));  // off it
  CHECK(count_color(image, green) == 0);                // behind the surface
  const int line = count_color(image, red);
  CHECK(line > 80);      // the square spans 180 pixels: the curve about 90 long ...
  CHECK(line < 90 * 4);  // ... and about 2 pixels wide
}

TEST_CASE("render: overlay points are dots, labels are digits beside their point") {
  const Mesh mesh = flat_square(4, 1);
  RenderOptions options;
  options.width = 200;
  options.height = 200;
  options.view_direction = Vec3(0, 0, 1);
  options.projection = Projection::orthographic;
  Overlay dot;
  dot.points = {Vec3(0, 0, 0)};
  dot.color = red;
  Overlay label;
  label.label = "12";
  label.label_at = Vec3(-0.5, -0.5, 0);
  label.color = green;
  options.overlays = {dot, label};
  const Image image = render(mesh, options);
  CHECK(near_color(center(image), red));
  const int dot_pixels = count_color(image, red);
  CHECK(dot_pixels >= 9);  // three line widths across: about 6 pixels
  CHECK(dot_pixels <= 60);
  const int digits = count_color(image, green);
  CHECK(digits >= 2 * 4 * 10);  // two glyphs of 2x2-pixel cells
  CHECK(digits <= 2 * 4 * 35);
}

TEST_CASE("render: a framed region fills the picture around its centre") {
  const Mesh mesh = flat_square(16, 1);
  RenderOptions options;
  options.width = 200;
  options.height = 200;
  options.view_direction = Vec3(0, 0, 1);
  options.up = Vec3(0, 1, 0);
  options.projection = Projection::orthographic;
  options.margin = 0;
  options.frame = Frame{Vec3(0.5, 0.5, 0), 0.25};
  Overlay corner;
  corner.points = {Vec3(0.5, 0.5, 0)};
  corner.color = red;
  Overlay edge;
  edge.points = {Vec3(0.5 + 0.2, 0.5, 0)};  // 0.2 of the 0.25 radius to the right
  edge.color = green;
  options.overlays = {corner, edge};
  const Image image = render(mesh, options);
  CHECK(near_color(center(image), red));  // the region's centre is the picture's
  // 0.2 / 0.25 of the half width to the right: pixel 100 + 80.
  CHECK(near_color(pixel(image, 180, 100), green));
  // The whole square's render puts (0.7, 0.5) elsewhere.
  options.frame.reset();
  CHECK_FALSE(near_color(pixel(render(mesh, options), 180, 100), green));
}

TEST_CASE("render: a framed close-up leaves out what lies before the region") {
  // Two parallel squares seen from above; framing a region on the lower one removes the upper,
  // which lies between the camera (1.93 above, for a radius of 0.5) and the region, more than two
  // radii in front of it.
  Mesh mesh = flat_square(4, 1);
  const Mesh upper = flat_square(4, 1);
  std::vector<VertexHandle> map;
  for (const auto v : upper.vertices())
    map.push_back(mesh.add_vertex(upper.point(v) + Vec3(0, 0, 1.6)));
  for (const auto f : upper.faces()) {
    std::vector<VertexHandle> corners;
    for (const auto v : upper.fv_range(f))
      corners.push_back(map[static_cast<std::size_t>(v.idx())]);
    mesh.add_face(corners);
  }
  RenderOptions options;
  options.width = 100;
  options.height = 100;
  options.view_direction = Vec3(0, 0, 1);
  options.frame = Frame{Vec3(0, 0, 0), 0.5};
  Overlay mark;
  mark.points = {Vec3(0, 0, 0)};  // on the lower square: visible only if the upper one is gone
  mark.color = red;
  options.overlays = {mark};
  CHECK(near_color(center(render(mesh, options)), red));
}

TEST_CASE("render: pictures side by side") {
  const Mesh mesh = cube();
  RenderOptions options;
  options.width = 120;
  options.height = 80;
  const Image one = render(mesh, options);
  options.height = 100;
  const Image two = render(mesh, options);
  const Image both = side_by_side({one, two}, 10);
  CHECK(both.width == 120 + 10 + 120);
  CHECK(both.height == 100);
  CHECK(pixel(both, 60, 50) == pixel(one, 60, 40));  // the first, centred vertically
  CHECK(pixel(both, 130 + 60, 50) == pixel(two, 60, 50));
  CHECK_THROWS_AS(side_by_side({}), ArgumentError);
  CHECK_THROWS_AS(side_by_side({one}, -1), ArgumentError);
}

TEST_CASE("render: overlay and frame options out of range are refused") {
  const Mesh mesh = cube();
  RenderOptions options;
  options.line_width = 0;
  CHECK_THROWS_WITH(render(mesh, options), Catch::Contains("line_width 0 is outside (0, 32]"));
  options = {};
  options.frame = Frame{Vec3(0, 0, 0), 0};
  CHECK_THROWS_WITH(render(mesh, options), Catch::Contains("a radius > 0"));
  options = {};
  Overlay bad;
  bad.color = {2, 0, 0};
  options.overlays = {bad};
  CHECK_THROWS_WITH(render(mesh, options), Catch::Contains("sRGB values in [0, 1]"));
}

TEST_CASE("render: a frame is a close-up: its region fills the picture") {
  // The square [-1, 1]^2 (square(4)) seen straight from above; framing the circle of radius 0.5
  // round the centre of its quarter [0, 1] x [0, 1]: the quarter spans the picture's height less
  // the margin, the square goes on to its left (x < 0) and nothing lies right of it or above it.
  RenderOptions options = small();
  options.view_direction = Vec3(0, 0, 1);
  options.up = Vec3(0, 1, 0);
  options.projection = Projection::orthographic;
  options.supersampling = 1;
  const Image whole = render(flat_square(4, 1), options);
  options.frame = Frame{Vec3(0.5, 0.5, 0), 0.5};
  const Image close = render(flat_square(4, 1), options);
  CHECK(close.rgb != whole.rgb);
  CHECK_FALSE(is_background(center(close)));
  CHECK_FALSE(is_background(pixel(close, 5, close.height / 2)));
  CHECK(is_background(pixel(close, close.width - 5, close.height / 2)));
  CHECK(is_background(pixel(close, close.width / 2, 2)));
  CHECK_FALSE(is_background(pixel(close, close.width / 2, 8)));
  options.frame = Frame{Vec3(0.5, 0.5, 0), -1};
  CHECK_THROWS_AS(render(flat_square(4, 1), options), ArgumentError);
}
