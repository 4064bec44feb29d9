// The feature detection builtin: features(mesh, ...) (geom/features/features.h; docs/features.md).
#include <cmath>

#include <fmt/format.h>

#include "geom/features/features.h"
#include "stdlib/builtin_support.h"
#include "stdlib/feature_record.h"
#include "stdlib/objects.h"
#include "stdlib/stdlib.h"

namespace fishbone::stdlib {

using lang::Arguments;
using lang::Builtin;
using lang::CallContext;
using lang::Type;
using lang::Value;

namespace {

// The options as written; the geometry core checks them (an ArgumentError names the argument).
geom::FeatureOptions feature_options(const Arguments& args) {
  geom::FeatureOptions options;
  options.min_angle = args.number("min_angle");
  options.max_angle = args.number("max_angle");
  options.min_length = args.number("min_length");
  options.scale = args.number("scale");
  options.max_radius = args.number("max_radius");
  options.blends = args.boolean("blends");
  if (args.has("region")) {
    const lang::List& box = args.list("region");
    if (box.size() != 2 || !box[0].is_vector() || !box[1].is_vector() ||
        box[0].as_vector().size() != 3 || box[1].as_vector().size() != 3)
      args.fail("region", "the region is a box given by two corners: [(x0, y0, z0), (x1, y1, z1)]");
    geom::FeatureRegion region{to_vec3(box[0].as_vector()), to_vec3(box[1].as_vector())};
    for (int axis = 0; axis < 3; ++axis)
      if (region.min[axis] > region.max[axis]) std::swap(region.min[axis], region.max[axis]);
    options.region = region;
  }
  return options;
}

// A feature record of features(...) back as the fields feature_corners reads (kind, points,
// closed, ends, width); anything else is an error naming the argument.
std::vector<geom::Feature> records_features(const Arguments& args, std::string_view name) {
  std::vector<geom::Feature> features;
  const lang::List& list = args.list(name);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto bad = [&](std::string_view what) {
      args.fail(name,
                fmt::format("entry {} is not a feature record of features(...): {}", i, what));
    };
    if (!list[i].is_record()) bad("not a record");
    const lang::Record& record = list[i].as_record();
    const auto field = [&](std::string_view key) -> const Value& {
      const Value* value = record.find(key);
      if (!value) bad(fmt::format("it has no field `{}`", key));
      return *value;
    };
    geom::Feature f;
    const Value& kind = field("kind");
    if (!kind.is_string() || (kind.as_string() != "crease" && kind.as_string() != "blend"))
      bad("its kind is neither \"crease\" nor \"blend\"");
    f.kind = kind.as_string() == "crease" ? geom::FeatureKind::crease : geom::FeatureKind::blend;
    const Value& points = field("points");
    if (!points.is_list()) bad("its points are not a list");
    for (const Value& p : points.as_list()) {
      if (!p.is_vector() || p.as_vector().size() != 3) bad("a point is not a 3-vector");
      f.points.push_back(to_vec3(p.as_vector()));
    }
    const Value& closed = field("closed");
    const Value& width = field("width");
    if (!closed.is_bool() || !width.is_number()) bad("its `closed` or `width` has the wrong type");
    f.closed = closed.as_bool();
    f.width = width.as_number();
    for (const bool start : {true, false}) {
      const Value& end = field(start ? "start" : "end");
      if (!end.is_record()) bad("an end is not a record");
      const lang::Record& e = end.as_record();
      const Value* corner = e.find("corner");
      const Value* point = e.find("point");
      const Value* meets = e.find("meets");
      if (!corner || !point || !meets || !corner->is_bool() || !point->is_vector() ||
          point->as_vector().size() != 3 || !meets->is_list())
        bad("an end lacks its `corner`, `point` or `meets`");
      geom::FeatureEnd& to = start ? f.start : f.end;
      to.corner = corner->as_bool();
      to.point = to_vec3(point->as_vector());
      for (const Value& m : meets->as_list()) {
        if (!m.is_number()) bad("an end's `meets` holds a non-number");
        to.meets.push_back(static_cast<int>(m.as_number()));
      }
    }
    features.push_back(std::move(f));
  }
  return features;
}

}  // namespace

lang::BuiltinModule feature_module() {
  lang::BuiltinModule module("features");
  module.add(Builtin{
      "features",
      {lang::required_param("mesh", mesh_type),
       lang::default_param("min_angle", Type::number(), 30.0,
                           "degrees: features that turn less are left out"),
       lang::default_param("max_angle", Type::number(), 180.0, "degrees"),
       lang::default_param("min_length", Type::number(), 0.0,
                           "shorter features are left out (0: 8 mean edges)"),
       lang::default_param("scale", Type::number(), 0.0,
                           "band radius of the fits (0: 2.5 mean edges)"),
       lang::default_param(
           "max_radius", Type::number(), 0.0,
           "largest blend radius looked for (0: 12 mean edges or a tenth of the mesh's size)"),
       lang::default_param("blends", Type::boolean(), true, "look for blends as well as creases"),
       lang::optional_param("region", Type::list(),
                            "a box [(x0, y0, z0), (x1, y1, z1)]: only what lies inside")},
      Type::list_of(Type::record()),
      [](CallContext&, const Arguments& args) {
        const auto mesh = args.object<MeshObject>("mesh");
        const geom::FeatureOptions options = feature_options(args);
        return features_value(geom::find_features(mesh->mesh(), options),
                              geom::bounds(mesh->mesh()).diagonal());
      },
      "the creases and blends of a mesh, best first: one record per feature (docs/features.md)"});
  module.add(Builtin{
      "sharpen_corners",
      {lang::required_param("mesh", mesh_type),
       lang::required_param("features", Type::list_of(Type::record()),
                            "the records of features(...) on the mesh before its repair"),
       lang::default_param(
           "scale", Type::number(), 1.0,
           "the rebuilt ball's radius, in half-widths of the corner's widest feature")},
      mesh_type,
      [](CallContext& context, const Arguments& args) {
        const auto mesh = args.object<MeshObject>("mesh");
        const double scale = args.number("scale");
        if (!(scale > 0) || !std::isfinite(scale))
          args.fail("scale", fmt::format("scale must be > 0, got {}", scale));
        const std::vector<geom::CornerSpec> corners =
            geom::feature_corners(records_features(args, "features"), scale);
        geom::SharpenedCorners result = geom::sharpen_corners(mesh->mesh(), corners);
        std::size_t rebuilt = 0;
        std::string left;
        for (std::size_t c = 0; c < result.corners.size(); ++c) {
          const geom::CornerRebuild& corner = result.corners[c];
          if (corner.rebuilt) {
            ++rebuilt;
            continue;
          }
          left += fmt::format("\n  corner at ({:.4g}, {:.4g}, {:.4g}): {}", corner.point[0],
                              corner.point[1], corner.point[2], corner.why);
        }
        if (rebuilt < result.corners.size())
          context.warn(fmt::format("sharpen_corners: {} of {} corners left as they were:{}",
                                   result.corners.size() - rebuilt, result.corners.size(), left));
        return Value::object(std::make_shared<const MeshObject>(
            std::make_shared<const geom::Mesh>(std::move(result.mesh)), nullptr,
            "sharpen_corners"));
      },
      "the corner points of repaired creases rebuilt from their sides' planes (docs/corners.md)"});
  return module;
}

}  // namespace fishbone::stdlib
