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

// Pictures placed side by side, left to right, `gap` pixels of background between them, each
// centred vertically in the tallest one's height. Throws ArgumentError for no pictures or a
// negative gap.
Image side_by_side(const std::vector<Image>& images, int gap = 8);

// PNG file bytes of the image (stb_image_write, deterministic). Throws ArgumentError if
// the image's size and pixel count disagree, InternalError if the encoder fails.
std::vector<std::uint8_t> encode_png(const Image& image);

}  // namespace fishbone::geom
