// `fishbone watch`: a script edited on disk is run again and its outputs replaced; so is one
// whose mesh file or module changes; a broken edit keeps the outputs of the last good run.

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <thread>

#include "tests/cli_support.h"

using fishbone::test::read_file;
using fishbone::test::ScratchFolder;
using fishbone::test::write_file;

namespace {

const std::string triangle = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
const std::string square = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";

std::string script(const std::string& scale) {
  return "param scale = " + scale +
         "\nuse \"factor\"\n"
         "m = load(\"shape.off\")\n"
         "save m to \"copy.obj\"\n"
         "save {scale = scale * factor, faces = m.faces} to \"figures.json\"\n";
}

// Waits (up to 60 s) until `file` holds `wanted`.
bool wait_for(const std::filesystem::path& file, const std::string& wanted) {
  for (int i = 0; i < 1200; ++i) {
    if (read_file(file).find(wanted) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

// Stops the watcher when the test ends early (a failed REQUIRE): it would poll forever.
struct StopWatcher {
  std::filesystem::path pid_file;
  ~StopWatcher() {
    for (int i = 0; i < 100 && read_file(pid_file).empty(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::string pid = read_file(pid_file);
    const bool finished = std::filesystem::exists(pid_file.parent_path() / "status.txt");
    if (!pid.empty() && !finished) ::kill(static_cast<pid_t>(std::stol(pid)), SIGTERM);
  }
};

}  // namespace

TEST_CASE("watch: edits of the script and of its mesh re-run it, a broken edit keeps the outputs") {
  ScratchFolder folder("watch");
  write_file(folder / "shape.off", triangle);
  write_file(folder / "factor.fish", "factor = 1\n");
  write_file(folder / "part.fish", script("1"));
  const std::string command = "cd '" + folder.path().string() +
                              "' && { '" FISHBONE_BINARY
                              "' watch part.fish --out out --interval 0.02 --max-runs 5 -q "
                              "> log.txt 2> err.txt & echo $! > pid.txt; wait $!; "
                              "echo $? > status.txt; } &";
  REQUIRE(std::system(command.c_str()) == 0);
  const StopWatcher stop{folder / "pid.txt"};

  REQUIRE(wait_for(folder / "log.txt", "run 1: ok"));
  const std::string first = read_file(folder / "out/figures.json");
  CHECK(first.find("\"scale\": 1") != std::string::npos);
  CHECK(first.find("\"faces\": 1") != std::string::npos);

  // The script changes: run 2 writes the new value; the mesh came from the cache.
  write_file(folder / "part.fish", script("2.5"));
  REQUIRE(wait_for(folder / "log.txt", "run 2: ok"));
  CHECK(read_file(folder / "out/figures.json").find("\"scale\": 2.5") != std::string::npos);
  const std::string mesh = read_file(folder / "out/copy.obj");

  // The mesh file changes: run 3 reads it again.
  write_file(folder / "shape.off", square);
  REQUIRE(wait_for(folder / "log.txt", "run 3: ok"));
  CHECK(read_file(folder / "out/figures.json").find("\"faces\": 2") != std::string::npos);
  const std::string good_mesh = read_file(folder / "out/copy.obj");
  CHECK(good_mesh != mesh);

  // The module changes: run 4 reads it again.
  write_file(folder / "factor.fish", "factor = 10\n");
  REQUIRE(wait_for(folder / "log.txt", "run 4: ok"));
  const std::string good = read_file(folder / "out/figures.json");
  CHECK(good.find("\"scale\": 25") != std::string::npos);

  // A broken edit: run 5 fails, the outputs stay those of run 4; --max-runs 5 ends the watch.
  write_file(folder / "part.fish", script("2.5 +"));
  REQUIRE(wait_for(folder / "log.txt", "run 5: failed; the outputs of the last good run are kept"));
  REQUIRE(wait_for(folder / "status.txt", "1"));
  CHECK(read_file(folder / "out/figures.json") == good);
  CHECK(read_file(folder / "out/copy.obj") == good_mesh);
  CHECK(read_file(folder / "err.txt").find("part.fish:1:20: error: expected an expression") !=
        std::string::npos);
  INFO(read_file(folder / "log.txt"));
  CHECK(read_file(folder / "log.txt").find("run 2: ok") != std::string::npos);
}
