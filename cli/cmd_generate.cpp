// fishbone generate SHAPE -o MESH: writes one of the test shapes with known answers
// (geom/shapes/shapes.h), e.g. to look at a sampling pattern or to feed another tool.
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <cmath>
#include <optional>
#include <ostream>

#include "cli/app.h"
#include "geom/mesh/io.h"
#include "geom/shapes/shapes.h"

namespace fishbone::cli {
namespace {

struct GenerateArguments {
  std::string shape;
  std::string output;
  std::size_t faces = 20000;
  std::string sampling = "aligned";
  std::uint64_t seed = 1;
  std::optional<double> radius;  // absent: the shape's default
  double length = 4;
  int segments = 0;
  std::vector<double> size;
  double blend = 0.3;
  double height = 1;
  double angle = 90;
  bool aliased = false;
};

// A given --radius must be a positive finite number (0, -1 and nan are errors, not the default).
double radius_or(const GenerateArguments& args, double fallback) {
  if (!args.radius) return fallback;
  if (!(*args.radius > 0) || !std::isfinite(*args.radius))
    throw InputError{
        fmt::format("--radius must be a positive finite number, not {}", *args.radius)};
  return *args.radius;
}

geom::Shape generate(const GenerateArguments& args) {
  const geom::ShapeOptions options{args.faces, geom::parse_sampling(args.sampling), args.seed};
  if (args.shape == "cylinder")
    return geom::cylinder({radius_or(args, 1.0), args.length, args.segments}, options);
  if (args.shape == "blend_box") {
    geom::BlendBoxParams params;
    if (args.size.size() == 3) params.size = geom::Vec3(args.size[0], args.size[1], args.size[2]);
    params.blend = args.blend;
    return geom::blend_box(params, options);
  }
  if (args.shape == "curved_blend")
    return geom::curved_blend({radius_or(args, 2.0), args.height, args.blend}, options);
  geom::CreaseParams params;
  params.angle_degrees = args.angle;
  if (args.size.size() == 1) params.size = args.size[0];
  params.aliased = args.aliased;
  return geom::crease(params, options);
}

}  // namespace

Subcommand add_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArguments>();
  CLI::App* command =
      app.add_subcommand("generate",
                         "Write a test shape with a known exact surface (cylinder, blend_box, "
                         "curved_blend, crease) to a mesh file");
  command->add_option("shape", args->shape, "cylinder | blend_box | curved_blend | crease")
      ->required()
      ->check(CLI::IsMember({"cylinder", "blend_box", "curved_blend", "crease"}));
  command->add_option("-o,--output", args->output, "Mesh file to write (.obj .off .ply .stl)")
      ->required();
  command->add_option("--faces", args->faces, "Face budget")->capture_default_str();
  command->add_option("--sampling", args->sampling, "aligned | random | decimated")
      ->capture_default_str()
      ->check(CLI::IsMember({"aligned", "random", "decimated"}));
  command->add_option("--seed", args->seed, "Seed of the random sampling")->capture_default_str();
  command->add_option("--radius", args->radius,
                      "cylinder radius (default 1); curved_blend radius (default 2)");
  command->add_option("--length", args->length, "cylinder length")->capture_default_str();
  command
      ->add_option("--segments", args->segments,
                   "cylinder strips around the axis (0: from the face budget)")
      ->capture_default_str();
  command
      ->add_option("--size", args->size,
                   "blend_box side lengths X Y Z (default 4 2 2); crease square side (default 2)")
      ->expected(1, 3);
  command->add_option("--blend", args->blend, "blend radius of blend_box and curved_blend")
      ->capture_default_str();
  command->add_option("--height", args->height, "curved_blend height")->capture_default_str();
  command->add_option("--angle", args->angle, "crease dihedral angle in degrees")
      ->capture_default_str();
  command->add_flag("--aliased", args->aliased, "crease: let the jitter cross the crease");

  Action action = [args](Console& console) -> int {
    geom::Shape shape = generate(*args);
    geom::write_mesh(shape.mesh, args->output);
    console.out << "wrote " << args->output << ": " << shape.mesh.n_vertices() << " vertices, "
                << shape.mesh.n_faces() << " faces (" << shape.reference->describe() << ")\n";
    return exit_done;
  };
  return {command, action};
}

}  // namespace fishbone::cli
