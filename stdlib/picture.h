#pragma once
// Pictures that show what the method does: `picture(mesh, show = [...], around = p, radius = r,
// beside = other)` (docs/language.md, "Pictures"): overlays of backbones, stations, ribs,
// trajectories, grids, detected features and picked points over one or several meshes drawn
// with one camera, side by side; a framed region instead of the whole mesh. `render` draws a
// mesh or a picture.

#include <memory>
#include <optional>
#include <vector>

#include "geom/render/render.h"
#include "lang/builtins.h"
#include "stdlib/objects.h"

namespace fishbone::stdlib {

class PictureObject : public lang::Object {
 public:
  struct Settings {
    std::optional<geom::Frame> frame;
    std::optional<geom::Vec3> view;
    std::optional<int> width, height;
    std::optional<geom::ColorBy> color_by;
    bool wireframe = false;
  };
  PictureObject(std::vector<std::shared_ptr<const MeshObject>> panels,
                std::vector<geom::Overlay> overlays, Settings settings)
      : panels_(std::move(panels)),
        overlays_(std::move(overlays)),
        settings_(std::move(settings)) {}
  std::string_view type_name() const override { return "picture"; }
  std::string describe() const override;

  // The picture with `defaults` (the run's render options) where it sets nothing itself.
  geom::Image draw(const geom::RenderOptions& defaults) const;

 private:
  std::vector<std::shared_ptr<const MeshObject>> panels_;
  std::vector<geom::Overlay> overlays_;
  Settings settings_;
};

// The overlays of a value: a backbone (its curve and picks), ribs (their polylines and
// stations), a trajectory, a grid (its rows and columns), a feature record or a list of them
// (each its own colour and number), a list of points (dots), a list of any of these. Colours
// follow a fixed palette in order. Throws lang::BuiltinError naming what cannot be drawn.
std::vector<geom::Overlay> overlays_of(const lang::Value& value);

// Meshes drawn side by side with one camera: `options.frame`, or (for more than one mesh) the
// first mesh's bounding sphere, frames every panel. The picture of `fishbone render --beside`
// and of picture(..., beside = ...).
geom::Image draw_panels(const std::vector<const geom::Mesh*>& meshes, geom::RenderOptions options);

lang::BuiltinModule picture_module();

}  // namespace fishbone::stdlib
