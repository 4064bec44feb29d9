// fishbone metrics MESH [--json]: the figures that measure normal noise (docs/metrics.md).
#include <CLI/CLI.hpp>
#include <ostream>

#include "cli/app.h"
#include "geom/mesh/io.h"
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
};

std::string metrics_json(const std::string& path, const geom::LoadedMesh& loaded,
                         const geom::MeshMetrics& metrics) {
  lang::List warnings(loaded.warnings.begin(), loaded.warnings.end());
  const lang::Record document{{"file", path},
                              {"warnings", lang::Value::list(std::move(warnings))},
                              {"validation", lang::Value::record(stdlib::to_record(loaded.report))},
                              {"metrics", lang::Value::record(stdlib::to_record(metrics))}};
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

  Action action = [args](Console& console) -> int {
    geom::ReadOptions read_options;
    read_options.strict = args->strict;
    read_options.weld_tolerance = args->weld;
    const geom::LoadedMesh loaded = geom::read_mesh(args->mesh, read_options);
    const geom::MeshMetrics metrics = geom::measure(loaded.mesh);
    for (const auto& warning : loaded.warnings)
      console.err << "fishbone: warning: " << args->mesh << ": " << warning << '\n';
    if (args->json)
      console.out << metrics_json(args->mesh, loaded, metrics);
    else
      console.out << args->mesh << '\n'
                  << stdlib::validation_text(loaded.report) << stdlib::metrics_text(metrics);
    return exit_done;
  };
  return {command, action};
}

}  // namespace fishbone::cli
