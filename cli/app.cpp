#include "cli/app.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <ostream>

#include "geom/mesh/errors.h"

namespace fishbone::cli {
namespace {

constexpr const char* description =
    "fishbone: resample and edit the feature regions of triangle meshes on a grid aligned to the\n"
    "feature (Botsch & Kobbelt 2001), driven by declarative .fish scripts.";

int report_error(Console& console, const std::string& message) {
  console.err << "fishbone: error: " << message << '\n';
  return exit_error;
}

}  // namespace

int run(int argc, const char* const* argv, Console& console) {
  CLI::App app{description, "fishbone"};
  app.set_version_flag("--version", std::string("fishbone ") + FISHBONE_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  std::vector<Subcommand> subcommands = {
      add_run_command(app),      add_check_command(app),    add_metrics_command(app),
      add_render_command(app),   add_generate_command(app), add_builtins_command(app),
      add_features_command(app), add_repl_command(app),     add_watch_command(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {  // --help, --version
    return app.exit(success, console.out, console.err);
  } catch (const CLI::ParseError& error) {
    app.exit(error, console.out, console.err);
    return exit_usage;
  }

  try {
    for (const auto& subcommand : subcommands)
      if (subcommand.app->parsed()) return subcommand.action(console);
    return exit_usage;
  } catch (const InputError& error) {
    return report_error(console, error.message);
  } catch (const geom::Error& error) {
    // Complete on its own: a bad argument or file, geometry that cannot be solved, or
    // "internal error: ..." (geom/mesh/errors.h).
    return report_error(console, error.what());
  } catch (const std::bad_alloc&) {
    return report_error(console, "out of memory");
  } catch (const std::exception& error) {
    return report_error(console, std::string("internal error: ") + error.what());
  }
}

}  // namespace fishbone::cli
