// fishbone watch SCRIPT.fish [-D name=value]... [--out DIR] [--timings] [--quiet] [--view X Y Z]
//                [--interval SECONDS] [--max-runs N]
//
// Runs the script as `fishbone run` does, then again on every save of the script, of a module
// file it uses or of a mesh file it loads (polled: modification time and size), in one session,
// so each run takes from the cache what the change does not reach. Every run prints what it
// recomputed; a run that fails writes nothing, so the outputs of the last good run stay.
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <ostream>
#include <thread>

#include "cli/app.h"
#include "cli/run_support.h"
#include "cli/script_session.h"
#include "stdlib/file_host.h"

namespace fishbone::cli {
namespace {

std::atomic<bool> stop_requested{false};
extern "C" void on_stop(int) {
  stop_requested.store(true);
}

struct WatchArguments : ScriptOptions {
  double interval = 0.25;
  int max_runs = 0;
  LimitArguments limits;  // --limit, --allow-path
};

// What a poll compares: whether the file exists, its modification time and size.
struct FileState {
  bool exists = false;
  std::filesystem::file_time_type time{};
  std::uintmax_t size = 0;
  bool operator==(const FileState&) const = default;
};

FileState state_of(const std::string& path) {
  std::error_code error;
  FileState state;
  state.time = std::filesystem::last_write_time(path, error);
  if (error) return {};
  state.size = std::filesystem::file_size(path, error);
  state.exists = !error;
  return state;
}

using Snapshot = std::map<std::string, FileState>;

Snapshot snapshot(const std::vector<std::string>& files) {
  Snapshot states;
  for (const auto& file : files) states[file] = state_of(file);
  return states;
}

// The mesh files the last run read: `load`'s stamps are "path:size:hash".
std::vector<std::string> loaded_files(const lang::Interpreter& interpreter) {
  std::vector<std::string> files;
  for (const auto& stamp : interpreter.input_stamps()) {
    const auto hash = stamp.rfind(':');
    if (hash == std::string::npos || hash == 0) continue;
    const auto size = stamp.rfind(':', hash - 1);
    if (size == std::string::npos) continue;
    files.push_back(stamp.substr(0, size));
  }
  return files;
}

// One run; true when it succeeded. The files it read go to `files`.
// `caches` holds the last run's formatted chunks, for this run's writes, `pictures` its pictures.
bool run_once(ScriptSession& session, const WatchArguments& args, int number,
              std::vector<std::string>& files, const std::shared_ptr<stdlib::FormatCaches>& caches,
              const std::shared_ptr<stdlib::RenderCaches>& pictures, Console& console) {
  auto& interpreter = session.interpreter();
  lang::Diagnostics diagnostics;
  const auto start = std::chrono::steady_clock::now();
  bool ok = false;
  try {
    ok = session.load_file(args.script, diagnostics);
  } catch (const InputError& error) {
    diagnostics.error({}, error.message);
  }
  if (ok) {
    interpreter.clear_params();
    for (const auto& assignment : args.defines)
      ok = ok && interpreter.set_param(assignment, diagnostics);
  }
  if (ok) {
    stdlib::FileHostOptions options =
        host_options(provenance(args.script, session.text(), args.defines), args.quiet, args.view);
    if (!args.out.empty()) {
      std::error_code error;
      std::filesystem::create_directories(args.out, error);
      if (error) {
        throw InputError{"cannot create the output folder " + args.out + ": " + error.message()};
      }
      options.output_folder = args.out;
    }
    options.format_caches = caches;
    options.render_caches = pictures;
    stdlib::FileEffectHost host(options, console.out);
    try {
      ok = interpreter.run(host, diagnostics);
    } catch (const std::exception& error) {  // a file that cannot be written
      diagnostics.error({}, error.what());
      ok = false;
    }
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  diagnostics = shown_diagnostics(diagnostics, args);
  if (!diagnostics.empty()) console.err << format_diagnostics(diagnostics);
  if (args.timings) print_timings(interpreter, console.err);
  if (ok) {
    const std::string computed = computed_summary(interpreter);
    console.out << fmt::format("run {}: ok in {:.1f} ms; recomputed: {}\n", number, ms,
                               computed.empty() ? "nothing (all from the cache)" : computed);
  } else {
    console.out << fmt::format("run {}: failed; the outputs of the last good run are kept\n",
                               number);
  }
  files = {args.script};
  for (const auto& module : session.module_files()) files.push_back(module);
  for (auto& mesh : loaded_files(interpreter)) files.push_back(std::move(mesh));
  console.out.flush();
  console.err.flush();
  return ok;
}

}  // namespace

Subcommand add_watch_command(CLI::App& app) {
  auto args = std::make_shared<WatchArguments>();
  CLI::App* command = app.add_subcommand(
      "watch", "Run a .fish script again on every save of it, of its modules or of its meshes");
  add_script_options(*command, *args, "Print only reports, errors and one line per run");
  command->add_option("--interval", args->interval, "Seconds between two polls of the files")
      ->check(CLI::Range(0.01, 60.0));
  command->add_option("--max-runs", args->max_runs, "Stop after this many runs (0: never)")
      ->check(CLI::NonNegativeNumber);
  add_limit_options(*command, args->limits);

  Action action = [args](Console& console) -> int {
    stop_requested.store(false);
    struct sigaction handler {
    }, old_int{}, old_term{};
    handler.sa_handler = on_stop;
    sigemptyset(&handler.sa_mask);
    sigaction(SIGINT, &handler, &old_int);
    sigaction(SIGTERM, &handler, &old_term);
    lang::InterpreterOptions options;
    options.evaluation.resources = resource_limits(args->limits);
    ScriptSession session(options);
    std::vector<std::string> files{args->script};
    const auto caches = std::make_shared<stdlib::FormatCaches>();
    const auto pictures = std::make_shared<stdlib::RenderCaches>();
    bool ok = false;
    const auto interval = std::chrono::duration<double>(args->interval);
    for (int run = 1; !stop_requested.load(); ++run) {
      // Taken before the run: a save while it runs starts the next one.
      Snapshot before = snapshot(files);
      ok = run_once(session, *args, run, files, caches, pictures, console);
      if (args->max_runs > 0 && run >= args->max_runs) break;
      for (const auto& file : files)
        if (!before.count(file)) before[file] = state_of(file);
      if (!args->quiet && run == 1) {
        console.out << fmt::format("watching {} file{} (Ctrl-C stops)\n", files.size(),
                                   files.size() == 1 ? "" : "s");
        console.out.flush();
      }
      // Wait for a change, then for the files to stay still for one interval (a save in steps).
      while (!stop_requested.load() && snapshot(files) == before)
        std::this_thread::sleep_for(interval);
      for (Snapshot last = snapshot(files); !stop_requested.load();) {
        std::this_thread::sleep_for(interval);
        Snapshot now = snapshot(files);
        if (now == last) break;
        last = std::move(now);
      }
    }
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
    return ok ? exit_done : exit_error;
  };
  return {command, action};
}

}  // namespace fishbone::cli
