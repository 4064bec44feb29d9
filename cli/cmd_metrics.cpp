// fishbone metrics MESH [--json] [--reference REF [--band W]]: the figures that measure normal
// noise, and the comparison against a ground-truth mesh (docs/metrics.md).
#include <CLI/CLI.hpp>
#include <ostream>

#include "cli/app.h"
#include "geom/mesh/io.h"
#include "geom/metrics/compare.h"
#include "geom/metrics/metrics.h"
#include "lang/json.h"
#include "stdlib/metrics_record.h"

namespace fishbone::cli {
namespace {

struct MetricsArguments {
  std::string mesh;
  bool json = false;
  bool strict = false;
  double weld = 0;
  std::string reference;
  double band = 0;
  double sharp_angle = 60;
  std::string normals = "faces";
  double smooth_angle = 20;
};

std::string metrics_json(const std::string& path, const geom::LoadedMesh& loaded,
                         const geom::MeshMetrics& metrics,
                         const std::optional<geom::Comparison>& comparison,
                         const std::string& reference) {
  lang::List warnings(loaded.warnings.begin(), loaded.warnings.end());
  lang::Record document{{"file", path},
                        {"warnings", lang::Value::list(std::move(warnings))},
                        {"validation", lang::Value::record(stdlib::to_record(loaded.report))},
                        {"metrics", lang::Value::record(stdlib::to_record(metrics))}};
  if (comparison) {
    lang::Record record = stdlib::to_record(*comparison);
    record.set("file", reference);
    document.set("reference", lang::Value::record(std::move(record)));
  }
  return lang::to_json(lang::Value::record(document)) + "\n";
}

}  // namespace

Subcommand add_metrics_command(CLI::App& app) {
  auto args = std::make_shared<MetricsArguments>();
  CLI::App* command = app.add_subcommand(
      "metrics", "Print the normal noise, normal jumps, triangle quality and topology of a mesh");
  command->add_option("mesh", args->mesh, "Mesh file (.obj .off .ply .stl)")->required();
  command->add_flag("--json", args->json, "Print JSON (field names in docs/metrics.md)");
  command->add_flag("--strict", args->strict, "Treat every mesh defect as an error");
  // Checked by the reader (finite, >= 0), whose message names the value.
  command->add_option("--weld", args->weld, "STL: merge vertices closer than this distance");
  command->add_option(
      "--reference", args->reference,
      "Ground-truth mesh: normal and distance errors against it, whole and near its "
      "sharp edges");
  command
      ->add_option("--band", args->band,
                   "With --reference: width of the band around its sharp edges (default 0.01 x "
                   "its bounding-box diagonal)")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--sharp-angle", args->sharp_angle,
                   "With --reference: a reference edge is sharp from this dihedral angle "
                   "(degrees, default 60)")
      ->check(CLI::Range(0.0, 180.0));
  command
      ->add_option("--normals", args->normals,
                   "With --reference: its normal at a closest point, \"faces\" (its triangle's, "
                   "default) or \"smooth\" (its corners' interpolated: a tessellated curved "
                   "face stands for its smooth surface)")
      ->check(CLI::IsMember({"faces", "smooth"}));
  command
      ->add_option("--smooth-angle", args->smooth_angle,
                   "With --normals smooth: corner normals average the faces up to an edge "
                   "turning more than this (degrees, default 20)")
      ->check(CLI::Range(0.0, 179.999));

  Action action = [args](Console& console) -> int {
    geom::ReadOptions read_options;
    read_options.strict = args->strict;
    read_options.weld_tolerance = args->weld;
    const geom::LoadedMesh loaded = geom::read_mesh(args->mesh, read_options);
    const geom::MeshMetrics metrics = geom::measure(loaded.mesh);
    std::optional<geom::Comparison> comparison;
    if (!args->reference.empty()) {
      const geom::LoadedMesh reference = geom::read_mesh(args->reference, read_options);
      for (const auto& warning : reference.warnings)
        console.err << "fishbone: warning: " << args->reference << ": " << warning << '\n';
      geom::CompareOptions options;
      options.band_width = args->band;
      options.sharp_angle_degrees = args->sharp_angle;
      options.reference_normals = *geom::reference_normals_named(args->normals);
      options.smooth_angle_degrees = args->smooth_angle;
      comparison = geom::compare(loaded.mesh, reference.mesh, options);
    }
    for (const auto& warning : loaded.warnings)
      console.err << "fishbone: warning: " << args->mesh << ": " << warning << '\n';
    if (args->json)
      console.out << metrics_json(args->mesh, loaded, metrics, comparison, args->reference);
    else {
      console.out << args->mesh << '\n'
                  << stdlib::validation_text(loaded.report) << stdlib::metrics_text(metrics);
      if (comparison)
        console.out << "reference " << args->reference << '\n'
                    << stdlib::comparison_text(*comparison);
    }
    return exit_done;
  };
  return {command, action};
}

}  // namespace fishbone::cli
