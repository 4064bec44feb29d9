#pragma once
// Pictures of a mesh for looking at normal noise (paper, Figure 1: "normal noise becomes clearly
// visible under specular shading"). A small deterministic software rasterizer: no GPU, no
// display, no threads; the same mesh and options give the same pixels and the same PNG bytes.
//
// Flat shading: every face is one colour, lit with its own face normal by a Blinn-Phong key
// light (above left of the camera, strong narrow highlight), a weaker fill light from the right
// and a dim light from above behind, so a tilted face shows as a brighter or darker facet.
// Both sides are drawn: a face seen from behind is lit with its flipped normal and tinted warm
// (orange), so holes and inverted faces show. Light grey background.
// ColorBy::curvature colours each face by its discrete mean curvature H (geom/metrics/metrics.h)
// with a diverging map: blue concave, white flat, red convex, symmetric range [-range, range].
//
// The camera looks at the centre of the mesh's bounding box from `view_direction`, from where
// the bounding sphere (radius = largest vertex distance from that centre) just fills the field
// of view; the picture is then zoomed and shifted so that the mesh's projected bounding
// rectangle fills the image less the margin. docs/metrics.md, "Pictures", has the details.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geom/mesh/mesh.h"

namespace fishbone::geom {

// 8-bit sRGB, 3 bytes per pixel (R, G, B), rows from top to bottom.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

// A linear-light channel value's 8-bit display value: round(255 * clamp(linear, 0, 1)^(1/2.2)),
// the encoding of every rendered pixel, read from a table of the 255 steps (no pow per call).
std::uint8_t srgb_byte(double linear);

enum class Projection { perspective, orthographic };
enum class ColorBy { material, curvature };

// "perspective" | "orthographic", "material" | "curvature"; ArgumentError otherwise
// (the message names the accepted values).
Projection parse_projection(std::string_view name);
ColorBy parse_color_by(std::string_view name);

// A region to frame instead of the whole mesh: the camera looks at `center` from where the sphere
// of `radius` around it just fills the picture (less the margin). Faces more than two radii in
// front of the region are left out (a close-up sees past what is in front of it).
struct Frame {
  Vec3 center{0, 0, 0};
  double radius = 1;  // > 0
};

// Curves and points drawn over the mesh (backbone, ribs, trajectories, grid lines, detected
// features, picks): visible where they are not behind the surface (a depth bias of 1% keeps
// curves that lie on the surface in view), `line_width` pixels wide; points as dots three line
// widths across; `label` (digits and a few ASCII signs, 5x7 pixel glyphs doubled) written
// beside `label_at`.
struct Overlay {
  std::vector<std::vector<Vec3>> lines;  // polylines
  std::vector<Vec3> points;
  std::array<double, 3> color{0.85, 0.15, 0.10};  // sRGB, each in [0, 1]
  std::string label;
  Vec3 label_at{0, 0, 0};
};

struct RenderOptions {
  int width = 1024;  // pixels, 1 .. 16384
  int height = 768;  // pixels, 1 .. 16384
  // From the centre towards the camera (any length > 0). The default, from the +y side, is
  // the one of `fishbone render`, of the `render` statement and of `picture`.
  Vec3 view_direction{1, 1.5, 1};
  Vec3 up{0, 0, 1};  // image up; if parallel to view_direction, the coordinate axis least
                     // aligned with view_direction is used instead
  Projection projection = Projection::perspective;
  double field_of_view_degrees = 30;  // perspective: sets the camera distance, (0, 170]
  double margin = 0.05;   // free border on each side, as a fraction of the image size, [0, 0.45]
  int supersampling = 2;  // samples per pixel along each axis (box filter), 1 .. 8
  ColorBy color_by = ColorBy::material;
  // Curvature colouring: |H| (radians) shown at full red or blue. 0 = automatic: the 98th
  // percentile of |H| over the faces (1 if that is 0). Must be >= 0.
  double curvature_range = 0;
  bool wireframe = false;         // dark edges about one pixel wide over the faces
  std::optional<Frame> frame;     // frame a region instead of the whole mesh
  std::vector<Overlay> overlays;  // drawn in order, later ones on top
  double line_width = 2;          // overlay lines, pixels, (0, 32]
};

// Throws GeometryError for a mesh without faces (there is nothing to frame), and
// ArgumentError for options outside the ranges above or more than 2^28 samples.
Image render(const Mesh& mesh, const RenderOptions& options = {});

// What a picture keeps for the next picture of the same view: its samples (depth, face, edge,
// overlay), its pixels and, per face in the mesh's face order, a 128-bit hash of its three corners
// (bit patterns, in corner order) with the screen tiles (16 x 16 pixels) its samples can reach.
// render(mesh, options, cache) gives the bytes render(mesh, options) gives, always; when the
// camera (every bit of it), the options and the overlays are those of the cache's last picture
// and the colouring is by material, it draws again only the tiles that a face added or removed
// since then can reach, and takes the rest from the cache. A face is "the same" when its hash is
// (a false match among a million faces: odds of about 1e-27). Faces are matched in order: the
// longest common prefix and suffix of the two face sequences, and between them position by
// position when both have as many faces (a vertex moved, a patch replaced by one of the same
// size); every other face counts as changed. In a redrawn tile every face that reaches it is
// drawn again in index order, so depth ties resolve as in a full picture; outside, every
// sample's nearest face is the same face with the same colour, so its pixels are the cached ones
// (docs/metrics.md, "Pictures"). About 75 MB for 1M faces at 1024 x 768 with 2 x 2 samples.
class RenderCache {
 public:
  // How the last render with this cache was made.
  struct Stats {
    bool incremental = false;  // from the cache (false: a full picture)
    std::size_t tiles = 0;     // of the picture
    std::size_t tiles_drawn = 0;
    std::size_t faces_changed = 0;  // removed and added (incremental only)
  };
  RenderCache();
  ~RenderCache();
  RenderCache(RenderCache&&) noexcept;
  RenderCache& operator=(RenderCache&&) noexcept;
  const Stats& last() const { return stats_; }

 private:
  friend Image render(const Mesh& mesh, const RenderOptions& options, RenderCache& cache);
  struct State;
  std::unique_ptr<State> state_;
  Stats stats_;
};

Image render(const Mesh& mesh, const RenderOptions& options, RenderCache& cache);

// Pictures placed side by side, left to right, `gap` pixels of background between them, each
// centred vertically in the tallest one's height. Throws ArgumentError for no pictures or a
// negative gap.
Image side_by_side(const std::vector<Image>& images, int gap = 8);

// PNG file bytes of the image (stb_image_write, deterministic). Throws ArgumentError if
// the image's size and pixel count disagree, InternalError if the encoder fails.
std::vector<std::uint8_t> encode_png(const Image& image);

// What encode_png keeps of the last image for the next: the image, its filtered rows, the
// compressed stream and the compressor's state every 64 KiB (geom/render/png.cpp). encode_png(
// image, cache) gives the bytes of encode_png(image), always (the same rows, filters, matches
// and codes as stb_image_write's writer); after an image of the same size it filters again only
// the rows that changed and those below them, and compresses only from just before the first
// changed byte to where the compressor's state is again the last image's (with 32 KiB of
// unchanged data behind it), then copies the rest. About 2.4 MB of filtered rows, the image and
// up to 0.15 MB per kept state at 1024 x 768.
class PngCache {
 public:
  struct Stats {
    bool incremental = false;          // after an image of the same size
    std::size_t rows_filtered = 0;     // of the image's rows
    std::size_t bytes_compressed = 0;  // of the filtered bytes, the rest copied
    std::size_t bytes = 0;             // filtered bytes (rows and filter bytes)
  };
  PngCache();
  ~PngCache();
  PngCache(PngCache&&) noexcept;
  PngCache& operator=(PngCache&&) noexcept;
  const Stats& last() const { return stats_; }

 private:
  friend std::vector<std::uint8_t> encode_png(const Image& image, PngCache& cache);
  struct State;
  std::unique_ptr<State> state_;
  Stats stats_;
};

std::vector<std::uint8_t> encode_png(const Image& image, PngCache& cache);

}  // namespace fishbone::geom
