// The feature detection builtin: features(mesh, ...) (geom/features/features.h; docs/features.md).
#include <fmt/format.h>

#include "geom/features/features.h"
#include "stdlib/builtin_support.h"
#include "stdlib/feature_record.h"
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
  return module;
}

}  // namespace fishbone::stdlib
