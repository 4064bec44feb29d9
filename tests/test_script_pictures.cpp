// Seeing what the method does: picture(...) in scripts (overlays of every kind, framing, before
// and after side by side) and `fishbone render --features --around --beside`, checked in the
// pictures they write.
#include <catch2/catch.hpp>

#include <stb/stb_image.h>

#include <string>

#include "tests/cli_support.h"

using fishbone::test::read_file;
using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;
using fishbone::test::write_file;

namespace {

const std::string data = FISHBONE_DATA_DIR;

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

Png load_png(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  Png png;
  int channels = 0;
  unsigned char* pixels =
      stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                            static_cast<int>(bytes.size()), &png.width, &png.height, &channels, 3);
  REQUIRE(pixels);
  png.rgb.assign(pixels, pixels + static_cast<std::size_t>(png.width) * png.height * 3);
  stbi_image_free(pixels);
  return png;
}

// Pixels close to the palette's first colours (red, blue: picture.cpp) anywhere in the picture.
int count_near(const Png& png, int r, int g, int b) {
  int count = 0;
  for (std::size_t i = 0; i + 2 < png.rgb.size(); i += 3)
    count += std::abs(png.rgb[i] - r) <= 10 && std::abs(png.rgb[i + 1] - g) <= 10 &&
             std::abs(png.rgb[i + 2] - b) <= 10;
  return count;
}

int reds(const Png& png) {
  return count_near(png, 217, 38, 26);
}  // (0.85, 0.15, 0.10)
int blues(const Png& png) {
  return count_near(png, 26, 89, 217);
}  // (0.10, 0.35, 0.85)
int greens(const Png& png) {
  return count_near(png, 26, 153, 51);
}  // (0.10, 0.60, 0.20)

}  // namespace

TEST_CASE("picture: overlays of the method's values over a mesh, framing, before and after") {
  ScratchFolder folder("pictures");
  write_file(
      folder / "see.fish",
      R"(part  = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
spine = backbone(part, through = [(-1.5, 0.95, 0.95), (0, 0.96, 0.95), (1.5, 0.95, 0.95)])
ribs  = cut(part, spine, count = 30, reach = 0.8)
crest = trajectory(ribs, crest())
left  = trajectory(ribs, offset(-0.5, from = crest))
right = trajectory(ribs, offset(0.5, from = crest))
grid  = resample(ribs, left, right, samples = 9)
fixed = stitch(part, grid)
render part to "plain.png"
render picture(part, show = [spine]) to "spine.png"
render picture(part, show = [ribs, grid, crest, [(0, 1, 1)]]) to "all.png"
render picture(part, show = features(part)) to "features.png"
render picture(part, show = [spine], around = (0, 0.95, 0.95), radius = 0.4) to "close.png"
render picture(part, beside = fixed, around = (0, 0.95, 0.95), radius = 0.4, width = 300, height = 200) to "pair.png"
)");
  const auto result = run_fishbone("run see.fish --out out -q", folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  const Png plain = load_png(folder / "out/plain.png");
  CHECK(reds(plain) == 0);  // the mesh alone has none of the overlay colour
  CHECK(reds(load_png(folder / "out/spine.png")) > 200);  // the backbone, about 700 pixels long
  const Png all = load_png(folder / "out/all.png");
  CHECK(reds(all) > 1000);   // ribs (the first overlay)
  CHECK(blues(all) > 1000);  // the grid's rows and columns (the second)
  CHECK(greens(all) > 100);  // the crest, drawn over the grid's middle column (the third)
  CHECK(reds(load_png(folder / "out/features.png")) >
        50);  // the first feature (each has its colour)
  const Png close = load_png(folder / "out/close.png");
  CHECK(reds(close) > reds(load_png(folder / "out/spine.png")));  // framed: the backbone is larger
  const Png pair = load_png(folder / "out/pair.png");
  CHECK(pair.width == 300 + 8 + 300);
  CHECK(pair.height == 200);
}

TEST_CASE("picture: what cannot be drawn is an error at its argument") {
  ScratchFolder folder("pictures-errors");
  write_file(folder / "bad.fish",
             "part = crease(faces = 2000)\nrender picture(part, show = [part]) to \"x.png\"\n");
  auto result = run_fishbone("run bad.fish --out out", folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.find("bad.fish:2:29: error: picture cannot draw a mesh over a mesh") !=
        std::string::npos);
  write_file(
      folder / "frame.fish",
      "part = crease(faces = 2000)\nrender picture(part, around = (0, 0, 0)) to \"x.png\"\n");
  result = run_fishbone("run frame.fish --out out", folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.find("a framed region needs both around and radius") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(folder / "out/x.png"));
}

TEST_CASE("picture: fishbone render frames a region, draws the features, and pairs two meshes") {
  ScratchFolder folder("pictures-cli");
  const std::string mesh = "'" + data + "/fandisk_remeshed.off'";
  auto result = run_fishbone(
      "render " + mesh + " -o features.png --features --min-angle 60 --width 400 --height 300",
      folder.path());
  INFO(result.err);
  REQUIRE(result.status == 0);
  CHECK(reds(load_png(folder / "features.png")) > 50);
  result = run_fishbone("render " + mesh + " -o pair.png --beside '" + data +
                            "/fandisk.off' --around 0 0 0.4 --radius 0.1 --width 200 --height 150",
                        folder.path());
  REQUIRE(result.status == 0);
  const Png pair = load_png(folder / "pair.png");
  CHECK(pair.width == 408);
  result = run_fishbone("render " + mesh + " -o x.png --around 0 0 0", folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.find("--around and --radius frame a region together") != std::string::npos);
}
