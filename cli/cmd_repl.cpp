// fishbone repl [SCRIPT] [-D name=value]... [--out DIR] [--quiet] [--view X Y Z]
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/app.h"
#include "cli/line_reader.h"
#include "cli/repl.h"
#include "cli/run_support.h"

namespace fishbone::cli {

Subcommand add_repl_command(CLI::App& app) {
  struct Arguments {
    std::string script;
    std::vector<std::string> defines;
    ReplOptions options;
    std::string history;
    LimitArguments limits;  // --limit, --allow-path
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "repl", "Statements and expressions against the live state of a script (or of none)");
  command->add_option("script", args->script, "The .fish script to start from");
  command->add_option("-D,--define", args->defines,
                      "Override a param: -D name=value (the value is a fish expression)");
  command->add_option("--out", args->options.out,
                      "Folder for the outputs of save and render (default: the script's folder)");
  command->add_flag("-q,--quiet", args->options.quiet,
                    "Print no \"wrote ...\" lines and no remarks");
  command
      ->add_option("--view", args->options.view,
                   "render: direction from the mesh towards the camera, X Y Z (default 1 1.5 1)")
      ->expected(3);
  command->add_option("--history", args->history,
                      "History file (default: $XDG_STATE_HOME/fishbone/history, else "
                      "~/.local/state/fishbone/history)");

  add_limit_options(*command, args->limits);

  Action action = [args](Console& console) -> int {
    lang::InterpreterOptions options;
    options.evaluation.resources = resource_limits(args->limits);
    options.evaluation.interrupt = &interrupt_flag();
    options.check.warn_unused = false;  // a binding just typed is always unused
    ScriptSession session(options);
    Repl repl(session, console, args->options);
    if (!args->script.empty() && !repl.load(args->script)) return exit_error;
    for (const auto& assignment : args->defines) {
      if (!repl.define(assignment)) return exit_usage;
    }
    if (!args->script.empty() || !args->defines.empty()) {
      lang::Diagnostics diagnostics;
      if (!session.interpreter().check(diagnostics)) {
        console.err << format_diagnostics(diagnostics);
        return exit_error;
      }
      repl.evaluate();
    }
    const bool terminal = ::isatty(STDIN_FILENO) && ::isatty(STDOUT_FILENO);
    if (!terminal) return repl.loop(*make_plain_reader(std::cin));
    const ReplInterrupts interrupts;
    console.out << "fishbone " FISHBONE_VERSION " repl: :help for the commands, Ctrl-D leaves\n";
    auto reader = make_terminal_reader(
        args->history.empty() ? default_history_file() : std::filesystem::path(args->history),
        [&repl](std::string_view before) { return repl.complete(before); });
    return repl.loop(*reader);
  };
  return {command, action};
}

}  // namespace fishbone::cli
