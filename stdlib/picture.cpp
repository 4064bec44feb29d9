// Pictures with overlays, framing and panels side by side (picture.h).
#include "stdlib/picture.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "geom/method/trajectory.h"
#include "lang/errors.h"
#include "stdlib/builtin_support.h"

namespace fishbone::stdlib {

using lang::Arguments;
using lang::Builtin;
using lang::CallContext;
using lang::Type;
using lang::Value;

namespace {

// sRGB: red, blue, green, orange, purple, teal, magenta, brown.
constexpr std::array<std::array<double, 3>, 8> palette{{{0.85, 0.15, 0.10},
                                                        {0.10, 0.35, 0.85},
                                                        {0.10, 0.60, 0.20},
                                                        {0.95, 0.55, 0.05},
                                                        {0.55, 0.20, 0.70},
                                                        {0.00, 0.60, 0.60},
                                                        {0.85, 0.10, 0.55},
                                                        {0.55, 0.35, 0.15}}};

bool is_point(const Value& value) {
  return value.is_vector() && value.as_vector().size() == 3;
}

struct Collector {
  std::vector<geom::Overlay> overlays;

  geom::Overlay& next() {
    overlays.emplace_back();
    overlays.back().color = palette[(overlays.size() - 1) % palette.size()];
    return overlays.back();
  }

  void add(const Value& value) {
    if (auto backbone = value.as<BackboneObject>()) return add_backbone(backbone->backbone());
    if (auto ribs = value.as<RibsObject>()) return add_ribs(ribs->ribs());
    if (auto trajectory = value.as<TrajectoryObject>()) return add_trajectory(*trajectory);
    if (auto grid = value.as<GridObject>()) return add_grid(grid->grid());
    if (value.is_record() && value.as_record().contains("points"))
      return add_feature(value.as_record());
    if (value.is_list()) {
      const lang::List& list = value.as_list();
      if (!list.empty() && std::all_of(list.begin(), list.end(), is_point)) {
        geom::Overlay& dots = next();
        for (const Value& p : list) dots.points.push_back(to_vec3(p.as_vector()));
        return;
      }
      for (const Value& element : list) add(element);
      return;
    }
    if (is_point(value)) {
      next().points.push_back(to_vec3(value.as_vector()));
      return;
    }
    throw lang::BuiltinError(
        fmt::format("picture cannot draw {} over a mesh (it shows backbones, ribs, "
                    "trajectories, grids, features and points)",
                    lang::with_article(lang::type_name(value))));
  }

  void add_backbone(const geom::Backbone& backbone) {
    geom::Overlay& overlay = next();
    std::vector<geom::Vec3> curve;
    const int steps = 256;
    for (int i = 0; i <= steps; ++i)
      curve.push_back(backbone.position(backbone.length() * i / steps));
    overlay.lines.push_back(std::move(curve));
    overlay.points = backbone.points();
  }

  void add_ribs(const geom::Ribs& ribs) {
    geom::Overlay& overlay = next();
    for (const geom::Rib& rib : ribs.ribs) {
      std::vector<geom::Vec3> line;
      for (const geom::RibPoint& p : rib.points) line.push_back(p.position);
      if (rib.closed && !line.empty()) line.push_back(line.front());
      overlay.lines.push_back(std::move(line));
      overlay.points.push_back(rib.station);
    }
  }

  void add_trajectory(const TrajectoryObject& trajectory) {
    geom::Overlay& overlay = next();
    const geom::Ribs& ribs = trajectory.ribs()->ribs();
    std::vector<geom::Vec3> line;
    for (std::size_t i = 0; i < ribs.ribs.size(); ++i)
      line.push_back(geom::trajectory_point(ribs, trajectory.trajectory(), i));
    overlay.lines.push_back(std::move(line));
  }

  void add_grid(const geom::Grid& grid) {
    geom::Overlay& overlay = next();
    for (std::size_t i = 0; i < grid.rib_count; ++i) {
      std::vector<geom::Vec3> row;
      for (std::size_t j = 0; j < grid.sample_count; ++j) row.push_back(grid.at(i, j).position);
      overlay.lines.push_back(std::move(row));
    }
    for (std::size_t j = 0; j < grid.sample_count; ++j) {
      std::vector<geom::Vec3> column;
      for (std::size_t i = 0; i < grid.rib_count; ++i) column.push_back(grid.at(i, j).position);
      overlay.lines.push_back(std::move(column));
    }
  }

  // A feature record (features(mesh)): its polyline, numbered by its index.
  void add_feature(const lang::Record& record) {
    geom::Overlay& overlay = next();
    const Value& points = record.at("points");
    if (!points.is_list()) throw lang::BuiltinError("a feature's points must be a list of points");
    std::vector<geom::Vec3> line;
    for (const Value& p : points.as_list()) {
      if (!is_point(p)) throw lang::BuiltinError("a feature's points must be a list of points");
      line.push_back(to_vec3(p.as_vector()));
    }
    if (const Value* closed = record.find("closed");
        closed && closed->is_bool() && closed->as_bool() && !line.empty())
      line.push_back(line.front());
    if (const Value* index = record.find("index"); index && index->is_number() && !line.empty()) {
      overlay.label = fmt::format("{}", static_cast<long long>(index->as_number()));
      overlay.label_at = line[line.size() / 2];
    }
    overlay.lines.push_back(std::move(line));
  }
};

}  // namespace

std::vector<geom::Overlay> overlays_of(const Value& value) {
  Collector collector;
  collector.add(value);
  return std::move(collector.overlays);
}

std::string PictureObject::describe() const {
  return fmt::format("<picture: {} mesh{}, {} overlay{}{}>", panels_.size(),
                     panels_.size() == 1 ? "" : "es", overlays_.size(),
                     overlays_.size() == 1 ? "" : "s", settings_.frame ? ", framed" : "");
}

geom::Image PictureObject::draw(const geom::RenderOptions& defaults) const {
  geom::RenderOptions options = defaults;
  if (settings_.view) options.view_direction = *settings_.view;
  if (settings_.width) options.width = *settings_.width;
  if (settings_.height) options.height = *settings_.height;
  if (settings_.color_by) options.color_by = *settings_.color_by;
  options.wireframe = options.wireframe || settings_.wireframe;
  options.overlays = overlays_;
  options.frame = settings_.frame;
  std::vector<const geom::Mesh*> meshes;
  for (const auto& panel : panels_) meshes.push_back(&panel->mesh());
  return draw_panels(meshes, std::move(options));
}

geom::Image draw_panels(const std::vector<const geom::Mesh*>& meshes, geom::RenderOptions options) {
  if (!options.frame && meshes.size() > 1) {
    const geom::Mesh& first = *meshes.front();
    const geom::Vec3 center = geom::bounds(first).center();
    double radius = 0;
    for (const auto v : first.vertices())
      radius = std::max(radius, (first.point(v) - center).norm());
    options.frame = geom::Frame{center, radius > 0 ? radius : 1};
  }
  std::vector<geom::Image> images;
  for (const geom::Mesh* mesh : meshes) images.push_back(geom::render(*mesh, options));
  return images.size() == 1 ? std::move(images.front()) : geom::side_by_side(images);
}

lang::BuiltinModule picture_module() {
  lang::BuiltinModule module("picture");
  module.add(Builtin{
      "picture",
      {lang::required_param("mesh", Type::any(),
                            "a mesh, or a list of meshes drawn side by side with one camera"),
       lang::default_param(
           "show", Type::any(), Value::list({}),
           "what to draw over it: backbones, ribs, trajectories, grids, features, points"),
       lang::optional_param("around", Type::vector(3), "the centre of a region to frame"),
       lang::optional_param("radius", Type::number(),
                            "the radius of the framed region (with around)"),
       lang::optional_param("beside", mesh_type,
                            "a second mesh drawn beside the first (before / after)"),
       lang::optional_param("view", Type::vector(3),
                            "direction from the centre towards the camera"),
       lang::optional_param("width", Type::number(), "pixels of each panel"),
       lang::optional_param("height", Type::number(), "pixels"),
       lang::optional_param("color", Type::string(), "\"material\" | \"curvature\""),
       lang::default_param("wireframe", Type::boolean(), false, "draw the edges")},
      Type::object("picture"),
      [](CallContext&, const Arguments& args) {
        std::vector<std::shared_ptr<const MeshObject>> panels;
        const Value& meshes = args.get("mesh");
        if (auto one = meshes.as<MeshObject>()) {
          panels.push_back(one);
        } else if (meshes.is_list() && !meshes.as_list().empty()) {
          for (const Value& element : meshes.as_list()) {
            auto mesh = element.as<MeshObject>();
            if (!mesh) args.fail("mesh", "every element of the list must be a mesh");
            panels.push_back(mesh);
          }
        } else {
          args.fail("mesh", "picture draws a mesh or a non-empty list of meshes");
        }
        if (args.has("beside")) panels.push_back(args.object<MeshObject>("beside"));
        PictureObject::Settings settings;
        if (args.has("around") != args.has("radius"))
          args.fail(args.has("around") ? "around" : "radius",
                    "a framed region needs both around and radius");
        if (args.has("around")) {
          if (!(args.number("radius") > 0))
            args.fail("radius", "the framed region's radius must be > 0");
          settings.frame = geom::Frame{to_vec3(args.vector("around")), args.number("radius")};
        }
        if (args.has("view")) {
          const geom::Vec3 view = to_vec3(args.vector("view"));
          if (!(view.norm() > 0)) args.fail("view", "the view direction must not be zero");
          settings.view = view;
        }
        for (const char* name : {"width", "height"})
          if (args.has(name)) {
            const std::int64_t pixels = args.integer(name);
            if (pixels < 16 || pixels > 8192)
              args.fail(name, fmt::format("{} must be 16 to 8192 pixels", name));
            (std::string(name) == "width" ? settings.width : settings.height) =
                static_cast<int>(pixels);
          }
        if (args.has("color")) {
          try {
            settings.color_by = geom::parse_color_by(args.string("color"));
          } catch (const geom::ArgumentError& error) {
            args.fail("color", error.what());
          }
        }
        settings.wireframe = args.boolean("wireframe");
        std::vector<geom::Overlay> overlays;
        try {
          overlays = overlays_of(args.get("show"));
        } catch (const lang::BuiltinError& error) {
          args.fail("show", error.what());
        }
        return Value::object(std::make_shared<const PictureObject>(
            std::move(panels), std::move(overlays), std::move(settings)));
      },
      "a picture to render: meshes side by side, with overlays, optionally framing a region"});
  return module;
}

}  // namespace fishbone::stdlib
