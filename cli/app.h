#pragma once
// The fishbone command line: subcommands registered on one CLI11 app, exit statuses as in
// LANGUAGE.md (0 done, 1 an error in the script, its inputs or the geometry, 2 a usage error).

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace fishbone::cli {

enum ExitStatus : int { exit_done = 0, exit_error = 1, exit_usage = 2 };

// An error the user caused in their input (bad file, bad geometry, bad script); exit status 1.
// The message is complete; main prints it as "fishbone: error: <message>".
struct InputError {
  std::string message;
};

// Streams the commands write to, so tests can capture them.
struct Console {
  std::ostream& out;
  std::ostream& err;
};

// Each subcommand adds itself to the app and returns the action to run when it was chosen.
using Action = std::function<int(Console&)>;
struct Subcommand {
  CLI::App* app = nullptr;
  Action action;
};

Subcommand add_run_command(CLI::App& app);
Subcommand add_check_command(CLI::App& app);
Subcommand add_metrics_command(CLI::App& app);
Subcommand add_render_command(CLI::App& app);
Subcommand add_generate_command(CLI::App& app);
Subcommand add_builtins_command(CLI::App& app);
Subcommand add_features_command(CLI::App& app);
Subcommand add_repl_command(CLI::App& app);
Subcommand add_watch_command(CLI::App& app);

// Parses argv, runs the chosen subcommand and returns the exit status. Never throws.
int run(int argc, const char* const* argv, Console& console);

}  // namespace fishbone::cli
