// fishbone render MESH -o PICTURE.png: the mesh under specular shading, the view in which normal
// noise shows (paper, Figure 1).
#include <CLI/CLI.hpp>
#include <ostream>

#include "cli/app.h"
#include "geom/mesh/io.h"
#include "geom/render/render.h"

namespace fishbone::cli {
namespace {

struct RenderArguments {
  std::string mesh;
  std::string output;
  bool strict = false;
  int width = 1024;
  int height = 768;
  std::vector<double> view;
  std::vector<double> frame;
  std::vector<double> up;
  std::string projection = "perspective";
  std::string color = "material";
  double curvature_range = 0;
  double field_of_view = 30;
  int supersampling = 2;
  bool wireframe = false;
};

geom::Vec3 to_vec3(const std::vector<double>& values) {
  return geom::Vec3(values[0], values[1], values[2]);
}

}  // namespace

Subcommand add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* command = app.add_subcommand(
      "render", "Render a mesh to a PNG picture under specular shading (software rasterizer)");
  command->add_option("mesh", args->mesh, "Mesh file (.obj .off .ply .stl)")->required();
  command->add_option("-o,--output", args->output, "PNG file to write")->required();
  command->add_flag("--strict", args->strict, "Treat every mesh defect as an error");
  command->add_option("--width", args->width, "Image width in pixels")
      ->capture_default_str()
      ->check(CLI::Range(1, 16384));
  command->add_option("--height", args->height, "Image height in pixels")
      ->capture_default_str()
      ->check(CLI::Range(1, 16384));
  command->add_option("--view", args->view,
                      "Direction from the mesh towards the camera, X Y Z (default 1 -1.5 1)")
      ->expected(3);
  command->add_option("--up", args->up, "Image up direction, X Y Z (default 0 0 1)")->expected(3);
  command
      ->add_option("--frame", args->frame,
                   "Frame a region (a close-up): the box X0 Y0 Z0 X1 Y1 Z1 fills the picture")
      ->expected(6);
  command->add_option("--projection", args->projection, "perspective | orthographic")
      ->capture_default_str()
      ->check(CLI::IsMember({"perspective", "orthographic"}));
  command->add_option("--fov", args->field_of_view, "Perspective field of view in degrees")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 170.0));
  command->add_option("--color", args->color,
                      "material | curvature (faces coloured by discrete mean curvature)")
      ->capture_default_str()
      ->check(CLI::IsMember({"material", "curvature"}));
  command->add_option("--curvature-range", args->curvature_range,
                      "|H| in radians shown at full colour (0: automatic)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--supersampling", args->supersampling, "Samples per pixel per axis")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  command->add_flag("--wireframe", args->wireframe, "Draw the mesh edges");

  Action action = [args](Console& console) -> int {
    const std::filesystem::path output(args->output);
    if (output.extension() != ".png" && output.extension() != ".PNG")
      throw InputError{"the picture must be a .png file: " + args->output};
    geom::ReadOptions read_options;
    read_options.strict = args->strict;
    const geom::LoadedMesh loaded = geom::read_mesh(args->mesh, read_options);
    for (const auto& warning : loaded.warnings)
      console.err << "fishbone: warning: " << args->mesh << ": " << warning << '\n';

    geom::RenderOptions options;
    options.width = args->width;
    options.height = args->height;
    if (!args->view.empty()) options.view_direction = to_vec3(args->view);
    if (!args->up.empty()) options.up = to_vec3(args->up);
    if (!args->frame.empty())
      options.frame = geom::Bounds{geom::Vec3(args->frame[0], args->frame[1], args->frame[2]),
                                   geom::Vec3(args->frame[3], args->frame[4], args->frame[5])};
    options.projection = geom::parse_projection(args->projection);
    options.field_of_view_degrees = args->field_of_view;
    options.color_by = geom::parse_color_by(args->color);
    options.curvature_range = args->curvature_range;
    options.supersampling = args->supersampling;
    options.wireframe = args->wireframe;

    const geom::Image image = geom::render(loaded.mesh, options);
    const std::vector<std::uint8_t> png = geom::encode_png(image);
    geom::write_file_atomically(
        output, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    console.out << "wrote " << args->output << " (" << image.width << " x " << image.height
                << ")\n";
    return exit_done;
  };
  return {command, action};
}

}  // namespace fishbone::cli
