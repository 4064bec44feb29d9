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
// ColorBy::curvature colours each face by its discrete mean curvature H (geom/metrics/metrics.h) with a
// diverging map: blue concave, white flat, red convex, symmetric range [-range, range].
//
// The camera looks at the centre of the mesh's bounding box from `view_direction`, from where
// the bounding sphere (radius = largest vertex distance from that centre) just fills the field
// of view; the picture is then zoomed and shifted so that the mesh's projected bounding
// rectangle fills the image less the margin. docs/metrics.md, "Pictures", has the details.

#include <cstdint>
#include <optional>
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

enum class Projection { perspective, orthographic };
enum class ColorBy { material, curvature };

// "perspective" | "orthographic", "material" | "curvature"; std::invalid_argument otherwise
// (the message names the accepted values).
Projection parse_projection(std::string_view name);
ColorBy parse_color_by(std::string_view name);

struct RenderOptions {
  int width = 1024;                 // pixels, 1 .. 16384
  int height = 768;                 // pixels, 1 .. 16384
  Vec3 view_direction{1, -1.5, 1};  // from the centre towards the camera (any length > 0)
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
  bool wireframe = false;  // dark edges about one pixel wide over the faces
  // A region to frame (a close-up): the camera looks at this box's centre and zooms so that its
  // projected corners fill the image less the margin; the eye stays beyond the whole mesh's
  // bounding sphere, so every vertex is in front of it. Unset: the whole mesh. Its min must not
  // exceed its max on any axis.
  std::optional<Bounds> frame;
};

// Throws GeometryError for a mesh without faces (there is nothing to frame), and
// std::invalid_argument for options outside the ranges above or more than 2^28 samples.
Image render(const Mesh& mesh, const RenderOptions& options = {});

// PNG file bytes of the image (stb_image_write, deterministic). Throws std::invalid_argument if
// the image's size and pixel count disagree, std::runtime_error if the encoder fails.
std::vector<std::uint8_t> encode_png(const Image& image);

}  // namespace fishbone::geom
