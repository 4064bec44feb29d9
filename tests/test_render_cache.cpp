// geom::RenderCache: a picture drawn from the cache has the bytes of a fresh picture, over random
// edits of a generated mesh (vertices moved, faces split, faces deleted and the indices
// compacted, the whole mesh moved so the camera moves) and every kind of option (wireframe,
// overlays, a framed region, orthographic, other sample counts), and the cache does draw only a
// part of the picture when a few faces changed.

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/mesh.h"
#include "geom/render/render.h"
#include "geom/shapes/shapes.h"
#include "tests/mesh_fixtures.h"

using namespace fishbone::geom;

namespace {

RenderOptions small_options() {
  RenderOptions options;
  options.width = 200;
  options.height = 150;
  return options;
}

Overlay some_overlay(const Mesh& mesh) {
  const Bounds box = bounds(mesh);
  Overlay overlay;
  overlay.lines.push_back({box.min, box.center(), Vec3(box.max[0], box.min[1], box.max[2])});
  overlay.points = {box.center(), box.max};
  overlay.label = "12.5";
  overlay.label_at = box.center();
  return overlay;
}

// A random live vertex / face.
VertexHandle any_vertex(const Mesh& mesh, std::mt19937_64& random) {
  std::uniform_int_distribution<int> pick(0, static_cast<int>(mesh.n_vertices()) - 1);
  return mesh.vertex_handle(static_cast<unsigned>(pick(random)));
}
FaceHandle any_face(const Mesh& mesh, std::mt19937_64& random) {
  std::uniform_int_distribution<int> pick(0, static_cast<int>(mesh.n_faces()) - 1);
  return mesh.face_handle(static_cast<unsigned>(pick(random)));
}

// One random edit; the mesh keeps no deleted elements.
void edit(Mesh& mesh, std::mt19937_64& random, int kind) {
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  switch (kind) {
    case 0: {  // a few vertices moved a little
      const int count = 1 + static_cast<int>(random() % 4);
      for (int i = 0; i < count; ++i) {
        const VertexHandle v = any_vertex(mesh, random);
        mesh.set_point(v, mesh.point(v) + Vec3(offset(random), offset(random), offset(random)));
      }
      break;
    }
    case 1: {  // a patch: a vertex and its ring moved
      const VertexHandle v = any_vertex(mesh, random);
      const Vec3 shift(offset(random), offset(random), offset(random));
      std::vector<VertexHandle> ring{v};
      for (VertexHandle w : mesh.vv_range(v)) ring.push_back(w);
      for (VertexHandle w : ring) mesh.set_point(w, mesh.point(w) + shift);
      break;
    }
    case 2: {  // faces split at their centroids: new faces at the end, the split ones changed
      const int count = 1 + static_cast<int>(random() % 3);
      for (int i = 0; i < count; ++i) {
        const FaceHandle f = any_face(mesh, random);
        mesh.split(f, face_centroid(mesh, f));
      }
      break;
    }
    case 3: {  // faces deleted, then the indices compacted (later faces move)
      const int count = 1 + static_cast<int>(random() % 3);
      mesh.request_face_status();
      mesh.request_edge_status();
      mesh.request_vertex_status();
      for (int i = 0; i < count; ++i) {
        const FaceHandle f = any_face(mesh, random);
        if (!mesh.status(f).deleted()) mesh.delete_face(f, true);
      }
      mesh.garbage_collection();
      break;
    }
    case 4: {  // the whole mesh moved: the camera moves with it
      const Vec3 shift(offset(random), offset(random), offset(random));
      for (VertexHandle v : mesh.vertices()) mesh.set_point(v, mesh.point(v) + shift);
      break;
    }
    default: {  // nothing
      break;
    }
  }
}

}  // namespace

TEST_CASE(
    "RenderCache: pictures from the cache have the bytes of fresh pictures, over random "
    "edits") {
  std::size_t incremental = 0, partial = 0, pictures = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    ShapeOptions shape;
    shape.faces = 3000;
    shape.sampling = Sampling::random;
    shape.seed = seed;
    Mesh mesh = blend_box(BlendBoxParams{}, shape).mesh;
    std::mt19937_64 random(seed);
    RenderOptions options = small_options();
    switch (seed % 4) {
      case 1:
        options.wireframe = true;
        break;
      case 2:
        options.overlays = {some_overlay(mesh)};
        break;
      case 3:
        options.projection = Projection::orthographic;
        options.supersampling = 3;
        break;
      default:
        options.frame = Frame{Vec3(1, 0.8, 0.8), 1.2};
        break;
    }
    if (seed > 4) options.supersampling = seed == 5 ? 1 : 2;
    RenderCache cache;
    for (int step = 0; step < 14; ++step) {
      CAPTURE(seed, step);
      if (step > 0) edit(mesh, random, static_cast<int>(random() % 6));
      if (step == 9 && !options.overlays.empty())  // other overlays: a full picture
        options.overlays.push_back(some_overlay(mesh));
      const Image cached = render(mesh, options, cache);
      const Image fresh = render(mesh, options);
      REQUIRE(cached.width == fresh.width);
      REQUIRE(cached.height == fresh.height);
      REQUIRE(cached.rgb == fresh.rgb);
      REQUIRE(encode_png(cached) == encode_png(fresh));
      ++pictures;
      if (cache.last().incremental) {
        ++incremental;
        if (cache.last().tiles_drawn < cache.last().tiles) ++partial;
      }
    }
  }
  // The cache is used, and draws less than the picture: otherwise this test shows nothing.
  CHECK(incremental > pictures / 2);
  CHECK(partial > pictures / 3);
}

TEST_CASE("RenderCache: a vertex moved redraws only the tiles its faces reach") {
  Mesh mesh = fishbone::test::flat_square(40, 1);
  RenderOptions options = small_options();
  options.view_direction = Vec3(0, 0, 1);
  options.up = Vec3(0, 1, 0);
  options.wireframe = true;  // a vertex moved within the plane shows by its edges
  RenderCache cache;
  render(mesh, options, cache);
  CHECK_FALSE(cache.last().incremental);
  CHECK(cache.last().tiles == 13 * 10);
  // Nothing changed: nothing drawn, the same picture.
  const Image again = render(mesh, options, cache);
  CHECK(cache.last().incremental);
  CHECK(cache.last().tiles_drawn == 0);
  CHECK(cache.last().faces_changed == 0);
  CHECK(again.rgb == render(mesh, options).rgb);
  // An inner vertex moved within the plane (the bounding box, so the camera, stays): its six
  // faces changed, a tile or four drawn.
  const VertexHandle v = mesh.vertex_handle(20 * 41 + 20);
  mesh.set_point(v, mesh.point(v) + Vec3(0.02, 0.01, 0));
  const Image lifted = render(mesh, options, cache);
  CHECK(cache.last().incremental);
  CHECK(cache.last().faces_changed == 12);  // six removed, six added
  CHECK(cache.last().tiles_drawn >= 1);
  CHECK(cache.last().tiles_drawn <= 4);
  CHECK(lifted.rgb == render(mesh, options).rgb);
  CHECK(lifted.rgb != again.rgb);
  // Other options: a full picture.
  options.wireframe = false;
  CHECK(render(mesh, options, cache).rgb == render(mesh, options).rgb);
  CHECK_FALSE(cache.last().incremental);
}

TEST_CASE("RenderCache: coplanar faces keep the first face's samples, as a fresh picture") {
  // Two squares in one plane with different triangulations, wireframe on: which face wins a
  // tie decides where the dark edges are. The first square's vertices move within the plane.
  Mesh mesh = fishbone::test::flat_square(6, 1);
  const Mesh second = fishbone::test::flat_square(7, 1);
  const auto offset = static_cast<int>(mesh.n_vertices());
  for (VertexHandle v : second.vertices()) mesh.add_vertex(second.point(v));
  for (FaceHandle f : second.faces()) {
    std::vector<VertexHandle> corners;
    for (VertexHandle v : second.fv_range(f))
      corners.push_back(mesh.vertex_handle(static_cast<unsigned>(v.idx() + offset)));
    mesh.add_face(corners);
  }
  RenderOptions options = small_options();
  options.wireframe = true;
  options.view_direction = Vec3(0.2, 0.3, 1);
  RenderCache cache;
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> offset_in_plane(-0.04, 0.04);
  std::size_t partial = 0;
  for (int step = 0; step < 10; ++step) {
    CAPTURE(step);
    if (step > 0) {  // an inner vertex of the first square, within its plane
      const int i = 1 + static_cast<int>(random() % 5), j = 1 + static_cast<int>(random() % 5);
      const VertexHandle v = mesh.vertex_handle(static_cast<unsigned>(j * 7 + i));
      mesh.set_point(v, mesh.point(v) + Vec3(offset_in_plane(random), offset_in_plane(random), 0));
    }
    const Image cached = render(mesh, options, cache);
    REQUIRE(cached.rgb == render(mesh, options).rgb);
    if (cache.last().incremental && cache.last().tiles_drawn < cache.last().tiles) ++partial;
  }
  CHECK(partial >= 5);
}

TEST_CASE("RenderCache: errors as render's, and the cache still works after one") {
  RenderCache cache;
  Mesh empty;
  CHECK_THROWS_AS(render(empty, small_options(), cache), GeometryError);
  RenderOptions bad = small_options();
  bad.width = 0;
  Mesh mesh = fishbone::test::cube();
  CHECK_THROWS_AS(render(mesh, bad, cache), ArgumentError);
  CHECK(render(mesh, small_options(), cache).rgb == render(mesh, small_options()).rgb);
  CHECK(render(mesh, small_options(), cache).rgb == render(mesh, small_options()).rgb);
  CHECK(cache.last().incremental);
}

namespace {

// A picture-like image: flat areas, gradients, a few noisy patches.
Image synthetic_image(int width, int height, std::mt19937_64& random) {
  Image image{width, height,
              std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3)};
  const int split = width / 3;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
      std::array<int, 3> c{242, 243, 245};
      if (x > split && y > height / 4) c = {(x * 7 + y) % 256, 120 + y % 50, 180};
      if (x + y < width / 4) c = {int(random() % 256), int(random() % 256), int(random() % 256)};
      for (std::size_t k = 0; k < 3; ++k) image.rgb[i + k] = static_cast<std::uint8_t>(c[k]);
    }
  return image;
}

// A rectangle of the image changed: a flat colour, noise, or a shifted copy of itself.
void edit_image(Image& image, std::mt19937_64& random) {
  const int w = 1 + static_cast<int>(random() % 40), h = 1 + static_cast<int>(random() % 30);
  const int x0 = static_cast<int>(random() % static_cast<unsigned>(image.width - w + 1));
  const int y0 = static_cast<int>(random() % static_cast<unsigned>(image.height - h + 1));
  const int kind = static_cast<int>(random() % 3);
  const auto colour = static_cast<std::uint8_t>(random() % 256);
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x)
      for (std::size_t k = 0; k < 3; ++k) {
        std::uint8_t& byte = image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3 + k];
        byte = kind == 0 ? colour : kind == 1 ? static_cast<std::uint8_t>(random()) : byte ^ 1;
      }
}

}  // namespace

TEST_CASE("PngCache: the bytes of encode_png over random images and random edits") {
  std::size_t partial = 0, encodes = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    std::mt19937_64 random(seed);
    const int width = 300 + static_cast<int>(random() % 200);
    const int height = 150 + static_cast<int>(random() % 150);
    Image image = synthetic_image(width, height, random);
    PngCache cache;
    for (int step = 0; step < 12; ++step) {
      CAPTURE(seed, step, width, height);
      if (step > 0 && step % 5 != 0) {
        const int edits = 1 + static_cast<int>(random() % 3);
        for (int e = 0; e < edits; ++e) edit_image(image, random);
      }
      if (step == 7) image = synthetic_image(width, height, random);  // every row new
      REQUIRE(encode_png(image, cache) == encode_png(image));
      ++encodes;
      if (cache.last().incremental && cache.last().bytes_compressed < cache.last().bytes) ++partial;
    }
    // Another size: from the start.
    Image other = synthetic_image(width + 1, height, random);
    REQUIRE(encode_png(other, cache) == encode_png(other));
    CHECK_FALSE(cache.last().incremental);
  }
  CHECK(partial > encodes / 2);
}

TEST_CASE("PngCache: noise (stored blocks), one-pixel and one-row images, rendered pictures") {
  std::mt19937_64 random(11);
  PngCache cache;
  Image noise{300, 200, std::vector<std::uint8_t>(300 * 200 * 3)};
  for (auto& byte : noise.rgb) byte = static_cast<std::uint8_t>(random());
  for (int step = 0; step < 3; ++step) {
    REQUIRE(encode_png(noise, cache) == encode_png(noise));
    edit_image(noise, random);
  }
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {1, 40}, {500, 1}, {2, 2}}) {
    Image tiny{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, 7)};
    REQUIRE(encode_png(tiny, cache) == encode_png(tiny));
    tiny.rgb[0] = 200;
    REQUIRE(encode_png(tiny, cache) == encode_png(tiny));
  }
  // A picture with its mesh edited, through both caches, as the file host does.
  ShapeOptions shape;
  shape.faces = 20000;
  shape.sampling = Sampling::random;
  Mesh mesh = blend_box(BlendBoxParams{}, shape).mesh;
  RenderCache pictures;
  PngCache bytes;
  for (int step = 0; step < 4; ++step) {
    for (int k = 0; k < 20;) {  // away from the ends, so that the camera stays
      const VertexHandle v = any_vertex(mesh, random);
      if (std::abs(mesh.point(v)[0]) > 1) continue;
      mesh.set_point(v, mesh.point(v) * 0.999);
      ++k;
    }
    const Image picture = render(mesh, RenderOptions{}, pictures);
    REQUIRE(encode_png(picture, bytes) == encode_png(render(mesh, RenderOptions{})));
  }
  CHECK(pictures.last().incremental);
  CHECK(bytes.last().bytes_compressed < bytes.last().bytes);
  Image wrong{4, 4, std::vector<std::uint8_t>(5)};
  CHECK_THROWS_AS(encode_png(wrong, cache), ArgumentError);
}
