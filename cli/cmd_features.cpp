// fishbone features MESH [--json] [--fish FILE]: the creases and blends of a mesh, found at the
// scale of a band (geom/features/features.h; docs/features.md), and an editable repair script.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <map>
#include <ostream>

#include <fmt/format.h>

#include "cli/app.h"
#include "cli/script_session.h"
#include "geom/features/features.h"
#include "geom/mesh/io.h"
#include "geom/mesh/number_format.h"
#include "lang/json.h"
#include "stdlib/feature_record.h"

namespace fishbone::cli {
namespace {

namespace fs = std::filesystem;

struct FeaturesArguments {
  std::string mesh;
  bool json = false;
  std::string fish;
  double min_angle = 30;
  double max_angle = 180;
  double min_length = 0;
  bool no_blends = false;
  bool no_trial = false;
};

// The options as `features(...)` arguments, for the script to find the same list.
std::string call_arguments(const FeaturesArguments& args) {
  std::string text;
  if (args.min_angle != 30) text += ", min_angle = " + geom::format_number(args.min_angle);
  if (args.max_angle != 180) text += ", max_angle = " + geom::format_number(args.max_angle);
  if (args.min_length != 0) text += ", min_length = " + geom::format_number(args.min_length);
  if (args.no_blends) text += ", blends = false";
  return text;
}

// The first error of a failed evaluation, on one line.
std::string first_error(const lang::Diagnostics& diagnostics) {
  for (const lang::Diagnostic& entry : diagnostics.entries()) {
    if (entry.severity != lang::Severity::error) continue;
    std::string message = entry.message;
    std::replace(message.begin(), message.end(), '\n', ' ');
    return message;
  }
  return "no message";
}

// Tries the written script as `fishbone run` would run it, one repair after the other, so that
// the script written runs unchanged: a repair up to the feature's free ends that fails is tried
// again stopping a half-width short of them, a crease's repair that fails with the tangents read
// farther out (inner = 0.75), then, with mitred corner ends, on a narrower grid
// (0.7, then 0.5 x its half-width), then short of the corners, and one that fails every way is
// written commented out and passes its input on (stdlib::Fallback).
// Last, the corners' rebuild (`repaired`): where it fails, `corners_error` says why.
std::map<std::size_t, stdlib::FallbackRepair> try_repairs(
    const std::string& script, const std::string& mesh_in_script, const std::string& mesh_path,
    const std::string& arguments, const std::vector<geom::Feature>& features,
    std::string& corners_error) {
  lang::InterpreterOptions options;
  options.evaluation.resources.files.allowed.push_back(
      fs::absolute(mesh_path).parent_path().string());
  ScriptSession session(options);
  const fs::path folder = fs::absolute(script).parent_path();
  std::map<std::size_t, stdlib::FallbackRepair> fallbacks;
  const auto load = [&] {
    lang::Diagnostics diagnostics;
    if (!session.interpreter().load(
            script, stdlib::repair_script(mesh_in_script, arguments, features, fallbacks),
            folder.string(), diagnostics))
      throw InputError("--fish: the written script does not parse:\n" +
                       format_diagnostics(diagnostics));
  };
  load();
  lang::Diagnostics found;
  if (!session.interpreter().evaluate("found", found))
    throw InputError("--fish: the written script cannot find the features:\n" +
                     format_diagnostics(found));
  for (std::size_t i = 0; i < features.size(); ++i) {
    const std::string name = fmt::format("repaired_{}", i);
    lang::Diagnostics diagnostics;
    if (session.interpreter().evaluate(name, diagnostics)) continue;
    const std::string why = first_error(diagnostics);
    std::string last = why;
    std::vector<stdlib::Fallback> tries;
    if (stdlib::free_ended(features[i])) tries.push_back(stdlib::Fallback::free_ends_trimmed);
    if (features[i].kind == geom::FeatureKind::crease)
      tries.push_back(stdlib::Fallback::tangents_outside);
    if (stdlib::mitred(features[i])) {
      tries.push_back(stdlib::Fallback::narrower);
      // Never narrower than the detector's own least half-width, 1.5 spacings (features.h).
      if (stdlib::narrowest_width * features[i].width >= 1.5 * features[i].spacing)
        tries.push_back(stdlib::Fallback::narrowest);
      tries.push_back(stdlib::Fallback::short_of_corners);
    }
    bool repaired = false;
    for (const stdlib::Fallback how : tries) {
      fallbacks[i] = {how, why};
      load();
      lang::Diagnostics again;
      if (session.interpreter().evaluate(name, again)) {
        repaired = true;
        break;
      }
      last = first_error(again);
    }
    if (repaired) continue;
    fallbacks[i] = {stdlib::Fallback::skipped, last};
    load();
  }
  const std::string text = stdlib::repair_script(mesh_in_script, arguments, features, fallbacks);
  if (text.find("repaired = sharpen_corners(") != std::string::npos) {
    lang::Diagnostics diagnostics;
    if (!session.interpreter().evaluate("repaired", diagnostics))
      corners_error = first_error(diagnostics);
  }
  return fallbacks;
}

}  // namespace

Subcommand add_features_command(CLI::App& app) {
  auto args = std::make_shared<FeaturesArguments>();
  CLI::App* command = app.add_subcommand(
      "features",
      "List the creases and blends of a mesh; optionally write a script that repairs them");
  command->add_option("mesh", args->mesh, "Mesh file (.obj .off .ply .stl)")->required();
  command->add_flag("--json", args->json, "Print JSON (one record per feature; docs/features.md)");
  command->add_option("--fish", args->fish,
                      "Write an editable .fish script that repairs every feature found");
  command->add_option("--min-angle", args->min_angle, "Leave out features that turn less (degrees)")
      ->check(CLI::Range(0.0, 180.0));
  command->add_option("--max-angle", args->max_angle, "Leave out features that turn more (degrees)")
      ->check(CLI::Range(0.0, 180.0));
  command
      ->add_option("--min-length", args->min_length,
                   "Leave out shorter features (0: 8 mean edge lengths)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--no-blends", args->no_blends, "Look for creases only");
  command->add_flag("--no-trial", args->no_trial,
                    "Write the --fish script without trying each repair first (a repair that "
                    "fails then stops the script)");

  Action action = [args](Console& console) -> int {
    if (args->min_angle > args->max_angle)
      throw InputError(fmt::format("--min-angle {} is larger than --max-angle {}", args->min_angle,
                                   args->max_angle));
    if (!args->fish.empty() && fs::path(args->fish).extension() != ".fish")
      throw InputError("--fish: the script's name must end in .fish: " + args->fish);
    if (!args->fish.empty() && fs::path(args->fish).stem() == "repair")
      throw InputError(
          "--fish: a script named repair.fish would load itself for `use \"repair\"` (a module "
          "in the script's folder comes first): choose another name");
    const geom::LoadedMesh loaded = geom::read_mesh(args->mesh);
    for (const auto& warning : loaded.warnings)
      console.err << "fishbone: warning: " << args->mesh << ": " << warning << '\n';
    geom::FeatureOptions options;
    options.min_angle = args->min_angle;
    options.max_angle = args->max_angle;
    options.min_length = args->min_length;
    options.blends = !args->no_blends;
    const std::vector<geom::Feature> features = geom::find_features(loaded.mesh, options);
    if (args->json)
      console.out << lang::to_json(
                         stdlib::features_value(features, geom::bounds(loaded.mesh).diagonal()))
                  << '\n';
    else
      console.out << args->mesh << ": " << stdlib::features_text(features);
    if (!args->fish.empty()) {
      // The mesh as the script will name it: relative to the script's folder.
      const fs::path folder = fs::absolute(args->fish).parent_path();
      const std::string mesh = fs::relative(fs::absolute(args->mesh), folder).generic_string();
      const std::string arguments = call_arguments(*args);
      std::map<std::size_t, stdlib::FallbackRepair> fallbacks;
      std::string corners_error;
      if (!args->no_trial)
        fallbacks = try_repairs(args->fish, mesh, args->mesh, arguments, features, corners_error);
      for (const auto& [index, fallback] : fallbacks)
        console.err << fmt::format(
            "fishbone: warning: {}: the repair of feature {} {} ({}); {}\n", args->fish, index,
            fallback.how == stdlib::Fallback::skipped             ? "fails"
            : fallback.how == stdlib::Fallback::free_ends_trimmed ? "up to its free ends fails"
            : fallback.how == stdlib::Fallback::tangents_outside
                ? "with its default inner fraction fails"
            : stdlib::free_ended(features[index])
                ? "with mitred corner ends (and up to its free ends) fails"
                : "with mitred corner ends fails",
            fallback.why,
            fallback.how == stdlib::Fallback::free_ends_trimmed
                ? std::string("the script repairs it stopping a half-width short of them")
            : fallback.how == stdlib::Fallback::tangents_outside
                ? fmt::format("the script repairs it with inner = {}",
                              geom::format_number(stdlib::outer_inner))
            : fallback.how == stdlib::Fallback::narrower ||
                    fallback.how == stdlib::Fallback::narrowest
                ? fmt::format("the script repairs it on a grid of {} x its half-width",
                              geom::format_number(fallback.how == stdlib::Fallback::narrower
                                                      ? stdlib::narrower_width
                                                      : stdlib::narrowest_width))
            : fallback.how == stdlib::Fallback::short_of_corners
                ? std::string("the script repairs it short of its corners (without mitred = true)")
                : std::string("the script skips it (commented out, with the reason)"));
      if (!corners_error.empty())
        console.err << fmt::format(
            "fishbone: warning: {}: rebuilding the corner points fails ({}); the script skips it "
            "(commented out, with the reason)\n",
            args->fish, corners_error);
      geom::write_file_atomically(
          args->fish, stdlib::repair_script(mesh, arguments, features, fallbacks, corners_error));
      console.err << "wrote " << args->fish << '\n';
    }
    return exit_done;
  };
  return {command, action};
}

}  // namespace fishbone::cli
