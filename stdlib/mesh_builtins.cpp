// Builtins that make and measure meshes: the test shapes (geom/shapes/shapes.h), load
// (geom/mesh/io.h), noise (geom/metrics/metrics.h) and compare (geom/metrics/compare.h).
#include <fmt/format.h>

#include "geom/mesh/io.h"
#include "geom/metrics/compare.h"
#include "geom/shapes/shapes.h"
#include "geom/stitch/stitch.h"
#include "stdlib/builtin_support.h"
#include "stdlib/metrics_record.h"
#include "stdlib/stdlib.h"
#include "stdlib/stitch_steps.h"

namespace fishbone::stdlib {

using lang::Arguments;
using lang::Builtin;
using lang::CallContext;
using lang::Type;
using lang::Value;

namespace {

std::vector<lang::ParameterSpec> shape_parameters(std::vector<lang::ParameterSpec> own) {
  own.push_back(lang::default_param("faces", Type::number(), 20000,
                                    "face budget: the mesh has about this many faces"));
  own.push_back(lang::default_param("sampling", Type::string(), "aligned",
                                    "\"aligned\" | \"random\" | \"decimated\""));
  own.push_back(lang::default_param("seed", Type::number(), 1, "seed of the random sampling"));
  return own;
}

geom::ShapeOptions shape_options(const Arguments& args, const lang::ResourceLimits& limits) {
  geom::ShapeOptions options;
  check_limit(args, "faces", args.number("faces"), "faces", "faces", limits);
  options.faces = count_argument(args, "faces");
  options.sampling = geom::parse_sampling(args.string("sampling"));
  options.seed = count_argument(args, "seed");
  return options;
}

Value shape_value(std::shared_ptr<geom::Shape> shape, std::string origin) {
  geom::ReferencePtr reference = shape->reference;
  return Value::object(std::make_shared<const MeshObject>(shared_mesh_of(std::move(shape)),
                                                          std::move(reference), origin));
}

// Generators reject parameters with a geom::ArgumentError naming the parameter: an error at
// that argument (with_argument_errors).
template <typename Generate>
Value generate(CallContext& context, const Arguments& args, std::string origin, Generate&& make) {
  const geom::ShapeOptions options = shape_options(args, context.limits());
  return shape_value(std::shared_ptr<geom::Shape>(new geom::Shape(make(options))),
                     std::move(origin));
}

void add_generators(lang::BuiltinModule& module) {
  module.add(Builtin{
      "cylinder",
      shape_parameters({lang::default_param("radius", Type::number(), 1.0),
                        lang::default_param("length", Type::number(), 4.0),
                        lang::default_param("segments", Type::number(), 0,
                                            "strips around the axis (0: from the budget)")}),
      mesh_type,
      [](CallContext& context, const Arguments& args) {
        return generate(context, args, "cylinder", [&](const geom::ShapeOptions& options) {
          return geom::cylinder({args.number("radius"), args.number("length"),
                                 static_cast<int>(args.integer("segments"))},
                                options);
        });
      },
      "open cylinder, axis z, centred at the origin"});
  module.add(Builtin{
      "blend_box",
      shape_parameters({lang::default_param("size", Type::vector(3), Value::vector({4, 2, 2})),
                        lang::default_param("blend", Type::number(), 0.3)}),
      mesh_type,
      [](CallContext& context, const Arguments& args) {
        return generate(context, args, "blend_box", [&](const geom::ShapeOptions& options) {
          return geom::blend_box({to_vec3(args.vector("size")), args.number("blend")}, options);
        });
      },
      "axis-aligned box centred at the origin, every edge and corner a rolling-ball blend"});
  module.add(Builtin{
      "curved_blend",
      shape_parameters({lang::default_param("radius", Type::number(), 2.0),
                        lang::default_param("height", Type::number(), 1.0),
                        lang::default_param("blend", Type::number(), 0.3)}),
      mesh_type,
      [](CallContext& context, const Arguments& args) {
        return generate(context, args, "curved_blend", [&](const geom::ShapeOptions& options) {
          return geom::curved_blend(
              {args.number("radius"), args.number("height"), args.number("blend")}, options);
        });
      },
      "closed cylinder (axis z) whose two rims are rolling-ball blends"});
  module.add(Builtin{
      "crease",
      shape_parameters({lang::default_param("angle", Type::number(), 90.0, "degrees"),
                        lang::default_param("size", Type::number(), 2.0),
                        lang::default_param("aliased", Type::boolean(), false)}),
      mesh_type,
      [](CallContext& context, const Arguments& args) {
        return generate(context, args, "crease", [&](const geom::ShapeOptions& options) {
          return geom::crease({args.number("angle"), args.number("size"), args.boolean("aliased")},
                              options);
        });
      },
      "two squares meeting along the x axis at the given dihedral angle"});
}

std::string resolve_input(const CallContext& context, const std::string& path) {
  std::filesystem::path file(path);
  if (file.is_relative() && !context.script_folder().empty())
    file = std::filesystem::path(context.script_folder()) / file;
  return file.lexically_normal().string();
}

// A content stamp for the cache: size and a 64-bit FNV-1a hash of the bytes.
std::string content_stamp(const std::string& path, std::string_view bytes) {
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ull;
  return fmt::format("{}:{}:{:016x}", path, bytes.size(), hash);
}

void add_load(lang::BuiltinModule& module) {
  Builtin load{
      "load",
      {lang::required_param("path", Type::string(), "mesh file: .obj .off .ply .stl"),
       lang::default_param("strict", Type::boolean(), false, "every mesh defect is an error"),
       lang::default_param("weld", Type::number(), 0.0,
                           "STL: merge vertices closer than this distance")},
      mesh_type,
      [](CallContext& context, const Arguments& args) {
        const std::string path = resolve_input(context, args.string("path"));
        if (!lang::path_is_within(path, context.script_folder(), context.limits().files))
          args.fail("path", lang::outside_message("a script reads", "its folder",
                                                  context.script_folder(), args.string("path")));
        const auto format = geom::format_from_extension(path);
        if (!format) args.fail("path", "not a mesh file (.obj .off .ply .stl): " + path);
        std::error_code missing;
        if (!std::filesystem::exists(std::filesystem::symlink_status(path, missing)))
          args.fail("path", "no such mesh file: " + path);
        std::string bytes;
        try {
          bytes = geom::read_input_file(path);  // a folder, a FIFO, a device: a clear error
        } catch (const geom::MeshFileError& error) {
          args.fail("path", error.what());
        }
        context.add_input_stamp(content_stamp(path, bytes));
        geom::ReadOptions options;
        options.strict = args.boolean("strict");
        options.weld_tolerance = args.number("weld");
        std::shared_ptr<geom::LoadedMesh> loaded;
        try {
          loaded.reset(
              new geom::LoadedMesh(geom::read_mesh_from_string(bytes, *format, path, options)));
        } catch (const geom::MeshFileError& error) {
          args.fail("path", error.what());
        } catch (const geom::ArgumentError& error) {  // the weld tolerance, by its C++ name
          args.fail("weld", error.what());
        }
        for (const auto& warning : loaded->warnings) context.warn(path + ": " + warning);
        return Value::object(
            std::make_shared<const MeshObject>(shared_mesh_of(std::move(loaded)), nullptr,
                                               fmt::format("load(\"{}\")", args.string("path"))));
      },
      "a mesh from a file (OBJ, OFF, PLY, STL), validated"};
  load.purity = lang::Purity::reads_inputs;
  module.add(std::move(load));
}

// The faces of `mesh` that `grid` covers: its patch faces if the grid was stitched into this
// mesh, the faces inside the patch boundary if the grid was sampled from it.
std::vector<geom::FaceHandle> grid_region(CallContext& context, const lang::Value& mesh_value,
                                          const MeshObject& mesh, const GridObject& grid) {
  if (const Region* region = mesh.region_of(grid)) return region->faces;
  if (mesh.identity() == grid.grid().source)
    return stitch_region(context, mesh_value, mesh, grid);  // the cut a stitch reuses
  throw lang::BuiltinError(1,
                           "this grid was neither sampled from this mesh nor stitched into "
                           "it, so it names no region of it");
}

void add_noise(lang::BuiltinModule& module) {
  module.add(Builtin{
      "noise",
      {lang::required_param("mesh", mesh_type),
       lang::optional_param("region", grid_type,
                            "a grid: the faces it covers in the mesh (its patch, or the faces "
                            "a stitch would replace)")},
      Type::object("metrics"),
      [](CallContext& context, const Arguments& args) {
        const auto mesh = args.object<MeshObject>("mesh");
        geom::MetricsOptions options;
        options.reference = mesh->reference();
        std::string region = "whole mesh";
        std::optional<geom::AlongFeatureVariation> along;
        if (args.has("region")) {
          const auto grid = args.object<GridObject>("region");
          // A stitched grid's patch: measured from the stitch's plan, without building the
          // stitched mesh (the same bits as measuring the built mesh's patch faces).
          // The region says which faces it is; the headline figure is measured at the grid's
          // own points on both (geom/method/sample_normals.h), so before and after compare.
          if (auto patch = mesh->patch_neighbourhood(*grid); patch && !options.reference) {
            geom::MeshMetrics metrics;
            metrics.noise = geom::normal_noise(*patch, options.noise);
            metrics.quality = geom::triangle_quality(*patch);
            const auto spread = geom::sample_normal_spread(*patch, grid->grid());
            return Value::object(std::make_shared<const MetricsObject>(
                std::move(metrics), fmt::format("the grid's patch ({} faces)", patch->members),
                geom::along_feature_variation(grid->grid()), spread));
          }
          options.faces = grid_region(context, args.get("mesh"), *mesh, *grid);
          options.counts = false;  // the record shows the region's figures only
          const bool stitched = mesh->region_of(*grid) != nullptr;
          region = stitched
                       ? fmt::format("the grid's patch ({} faces)", options.faces->size())
                       : fmt::format("the faces under the grid ({} faces)", options.faces->size());
          // The region is the grid's patch: the jumps along its trajectories are defined.
          if (stitched) along = geom::along_feature_variation(grid->grid());
          const auto spread = geom::sample_normal_spread(
              geom::face_neighbourhood(mesh->mesh(), *options.faces), grid->grid());
          return Value::object(std::make_shared<const MetricsObject>(
              geom::measure(mesh->mesh(), options), region, std::move(along), spread));
        }
        return Value::object(std::make_shared<const MetricsObject>(
            geom::measure(mesh->mesh(), options), region, std::move(along)));
      },
      "normal noise and the other metrics of a mesh, or of the region a grid covers"});
}

void add_compare(lang::BuiltinModule& module) {
  module.add(Builtin{
      "compare",
      {lang::required_param("mesh", mesh_type),
       lang::required_param("reference", mesh_type, "the ground truth (a clean original)"),
       lang::default_param("band", Type::number(), 0.0,
                           "width of the band around the reference's sharp edges (0: 0.01 x its "
                           "bounding-box diagonal)"),
       lang::default_param("near", Type::list_of(Type::vector(3)), Value::list({}),
                           "a polyline: only the sharp edges along it make the band (one "
                           "repaired edge); empty: every sharp edge"),
       lang::default_param("sharp_angle", Type::number(), 60.0,
                           "degrees: a reference edge is sharp from this dihedral angle"),
       lang::default_param("angle_threshold", Type::number(), 1.0,
                           "degrees: within_fraction counts the faces within it"),
       lang::default_param("normals", Type::string(), "faces",
                           "the reference's normal at a closest point: \"faces\" (its "
                           "triangle's) or \"smooth\" (its corners' interpolated)"),
       lang::default_param("smooth_angle", Type::number(), 20.0,
                           "degrees: with normals = \"smooth\", corner normals average the "
                           "faces up to an edge turning more than this")},
      Type::record(),
      [](CallContext&, const Arguments& args) {
        const auto mesh = args.object<MeshObject>("mesh");
        const auto reference = args.object<MeshObject>("reference");
        geom::CompareOptions options;
        options.band_width = args.number("band");  // the core checks the options
        for (const auto& point : args.list("near")) {
          const lang::Vector& v = point.as_vector();
          options.near.emplace_back(v[0], v[1], v[2]);
        }
        options.sharp_angle_degrees = args.number("sharp_angle");
        options.angle_threshold_degrees = args.number("angle_threshold");
        const std::string normals = args.string("normals");
        const auto named = geom::reference_normals_named(normals);
        if (!named)
          throw lang::BuiltinError("normals", fmt::format("compare: normals must be \"faces\" or "
                                                          "\"smooth\", got \"{}\"",
                                                          normals));
        options.reference_normals = *named;
        options.smooth_angle_degrees = args.number("smooth_angle");
        return Value::record(to_record(geom::compare(mesh->mesh(), reference->mesh(), options)));
      },
      "normal and distance errors of a mesh against a reference mesh (its ground truth), whole "
      "and near the reference's sharp edges (docs/metrics.md)"});
}

}  // namespace

lang::BuiltinModule mesh_module() {
  lang::BuiltinModule module("mesh");
  add_generators(module);
  add_load(module);
  add_noise(module);
  add_compare(module);
  return module;
}

}  // namespace fishbone::stdlib
