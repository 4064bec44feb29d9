// fishbone render MESH -o PICTURE.png: the mesh under specular shading, the view in which normal
// noise shows (paper, Figure 1).
#include <CLI/CLI.hpp>
#include <ostream>

#include "cli/app.h"
#include "geom/features/features.h"
#include "geom/mesh/io.h"
#include "geom/render/render.h"
#include "stdlib/feature_record.h"
#include "stdlib/picture.h"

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
  std::vector<double> around;
  double radius = 0;
  std::string beside;
  bool features = false;
  double min_angle = 30;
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
  command
      ->add_option(
          "--view", args->view,
          "Direction from the mesh towards the camera, X Y Z (default 1 1.5 1, as run's renders)")
      ->expected(3);
  command->add_option("--up", args->up, "Image up direction, X Y Z (default 0 0 1)")->expected(3);
  command
      ->add_option("--frame", args->frame,
                   "Frame a region (a close-up): the sphere round the box X0 Y0 Z0 X1 Y1 Z1 fills "
                   "the picture")
      ->expected(6);
  command->add_option("--projection", args->projection, "perspective | orthographic")
      ->capture_default_str()
      ->check(CLI::IsMember({"perspective", "orthographic"}));
  command->add_option("--fov", args->field_of_view, "Perspective field of view in degrees")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 170.0));
  command
      ->add_option("--color", args->color,
                   "material | curvature (faces coloured by discrete mean curvature)")
      ->capture_default_str()
      ->check(CLI::IsMember({"material", "curvature"}));
  command
      ->add_option("--curvature-range", args->curvature_range,
                   "|H| in radians shown at full colour (0: automatic)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--supersampling", args->supersampling, "Samples per pixel per axis")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  command->add_flag("--wireframe", args->wireframe, "Draw the mesh edges");
  command
      ->add_option("--around", args->around,
                   "Frame the region around this point, X Y Z (with --radius)")
      ->expected(3);
  command->add_option("--radius", args->radius, "Radius of the framed region")
      ->check(CLI::PositiveNumber);
  command->add_option("--beside", args->beside,
                      "A second mesh drawn beside the first with the same camera");
  command->add_flag("--features", args->features,
                    "Draw the detected features over the mesh, numbered");
  command
      ->add_option("--min-angle", args->min_angle,
                   "With --features: leave out features that turn less")
      ->check(CLI::Range(0.0, 180.0));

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
    if (!args->frame.empty()) {
      // A box frames as the sphere round it (its centre, half its diagonal).
      const geom::Vec3 low(args->frame[0], args->frame[1], args->frame[2]);
      const geom::Vec3 high(args->frame[3], args->frame[4], args->frame[5]);
      for (int axis = 0; axis < 3; ++axis)
        if (!(low[axis] <= high[axis]))
          throw InputError{"--frame: the box's min must not exceed its max on any axis"};
      options.frame = geom::Frame{0.5 * (low + high), std::max(0.5 * (high - low).norm(), 1e-12)};
    }
    options.projection = geom::parse_projection(args->projection);
    options.field_of_view_degrees = args->field_of_view;
    options.color_by = geom::parse_color_by(args->color);
    options.curvature_range = args->curvature_range;
    options.supersampling = args->supersampling;
    options.wireframe = args->wireframe;

    if (!args->frame.empty() && !args->around.empty())
      throw InputError{"--frame and --around both frame a region: give one of them"};
    if (args->around.empty() != (args->radius == 0))
      throw InputError{"--around and --radius frame a region together: give both"};
    if (!args->around.empty()) options.frame = geom::Frame{to_vec3(args->around), args->radius};
    if (args->features) {
      geom::FeatureOptions detect;
      detect.min_angle = args->min_angle;
      options.overlays = stdlib::overlays_of(stdlib::features_value(
          geom::find_features(loaded.mesh, detect), geom::bounds(loaded.mesh).diagonal()));
    }
    std::vector<const geom::Mesh*> meshes{&loaded.mesh};
    std::optional<geom::LoadedMesh> other;
    if (!args->beside.empty()) {
      other = geom::read_mesh(args->beside, read_options);
      meshes.push_back(&other->mesh);
    }
    const geom::Image image = stdlib::draw_panels(meshes, options);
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
