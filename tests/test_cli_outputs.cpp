// How `fishbone run` writes its outputs: two runs into one folder at once leave every file whole
// and no temporary behind; a run killed by SIGTERM or SIGINT leaves no temporary either.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "geom/mesh/io.h"
#include "tests/cli_support.h"

using fishbone::test::read_file;
using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;
using fishbone::test::write_file;
namespace fs = std::filesystem;

namespace {

// Names in `folder` (recursively) that start with '.': temporaries and `.old` links.
std::vector<std::string> hidden_files(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.path().filename().string().starts_with(".")) names.push_back(entry.path());
  return names;
}

// Starts `fishbone ARGS...` in `folder` with its output discarded; the child's pid.
pid_t start_fishbone(const std::vector<std::string>& args, const fs::path& folder) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (::chdir(folder.c_str()) != 0) ::_exit(127);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    std::vector<char*> argv{const_cast<char*>(FISHBONE_BINARY)};
    for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    ::execv(FISHBONE_BINARY, argv.data());
    ::_exit(127);
  }
  return child;
}

int wait_for(pid_t child) {
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

}  // namespace

TEST_CASE("outputs: two runs into one --out, 20 times: every output whole, no temporary left") {
  ScratchFolder folder("cli-concurrent");
  // Two scripts writing the same names with different contents.
  for (const char* k : {"0", "1"}) {
    std::string script = "part = blend_box(size = (2, 2, 2), blend = 0.3, faces = ";
    script += k[0] == '0' ? "3000" : "5000";
    script += ")\nsave part to \"m.obj\"\nsave {faces = ";
    script += k;
    script += "} to \"m.json\"\n";
    write_file(folder / (std::string("s") + k + ".fish"), script);
  }
  for (int round = 0; round < 20; ++round) {
    const pid_t a = start_fishbone({"run", "s0.fish", "--out", "out", "-q"}, folder.path());
    const pid_t b = start_fishbone({"run", "s1.fish", "--out", "out", "-q"}, folder.path());
    const int status_a = wait_for(a), status_b = wait_for(b);
    REQUIRE(WIFEXITED(status_a));
    REQUIRE(WIFEXITED(status_b));
    CHECK(WEXITSTATUS(status_a) == 0);
    CHECK(WEXITSTATUS(status_b) == 0);
    const auto loaded = fishbone::geom::read_mesh(folder / "out/m.obj");
    CHECK((loaded.mesh.n_faces() > 2500 && loaded.warnings.empty()));
    const std::string json = read_file(folder / "out/m.json");
    CHECK((json == "{\n  \"faces\": 0\n}\n" || json == "{\n  \"faces\": 1\n}\n"));
    CHECK(hidden_files(folder / "out").empty());
  }
}

TEST_CASE("outputs: a run stopped by SIGTERM or SIGINT leaves no temporary file") {
  ScratchFolder folder("cli-signal");
  write_file(folder / "big.fish",
             "part = blend_box(size = (2, 2, 2), blend = 0.3, faces = 300000)\n"
             "save part to \"a.obj\"\nsave part to \"b.ply\"\nsave part to \"c.off\"\n");
  fs::create_directory(folder / "out");
  write_file(folder / "out/a.obj", "old bytes");
  int killed = 0;
  for (int delay_ms : {100, 300, 500, 700, 900, 1100, 1400, 1700}) {
    const pid_t child = start_fishbone({"run", "big.fish", "--out", "out", "-q"}, folder.path());
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    const int signal_number = delay_ms % 200 == 100 ? SIGTERM : SIGINT;
    ::kill(child, signal_number);
    const int status = wait_for(child);
    if (WIFSIGNALED(status)) {
      CHECK(WTERMSIG(status) == signal_number);  // it still dies of the signal
      ++killed;
    }
    CHECK(hidden_files(folder / "out").empty());
    // Whatever the moment, a.obj holds either its old bytes or a whole mesh.
    const std::string a = read_file(folder / "out/a.obj");
    if (a != "old bytes") CHECK(fishbone::geom::read_mesh(folder / "out/a.obj").warnings.empty());
  }
  CHECK(killed > 0);
}

TEST_CASE("outputs: variant folders are sanitised and unique, never outside --out") {
  ScratchFolder folder("cli-variant-names");
  write_file(folder / "p.fish", "param r = 1\nsave {r = r} to \"r.json\"\n");
  write_file(folder / "sets.json",
             "{\"parameterSets\": {\"..\": {\"r\": \"2\"}, \"a/b\": {\"r\": \"3\"}, "
             "\"a_b\": {\"r\": \"4\"}, \"\\u00e9\": {\"r\": \"5\"}}}");
  auto sets = run_fishbone("run p.fish -p sets.json --out out -q", folder.path());
  INFO(sets.err);
  REQUIRE(sets.status == 0);
  CHECK(read_file(folder / "out/_../r.json") == "{\n  \"r\": 2\n}\n");
  CHECK(read_file(folder / "out/a_b/r.json") == "{\n  \"r\": 3\n}\n");
  CHECK(read_file(folder / "out/a_b_2/r.json") == "{\n  \"r\": 4\n}\n");
  CHECK(read_file(folder / "out/__/r.json") == "{\n  \"r\": 5\n}\n");  // the 2 bytes of U+00E9
  CHECK(!fs::exists(folder / "r.json"));
  // Three sweep values that sanitise alike: three folders.
  auto sweep =
      run_fishbone("run p.fish --sweep 'r=\"a/b\",\"a_b\",\"a b\"' --out swept -q", folder.path());
  INFO(sweep.err);
  REQUIRE(sweep.status == 0);
  for (const char* name : {"r=_a_b_", "r=_a_b__2", "r=_a_b__3"})
    CHECK(fs::exists(folder / "swept" / name / "r.json"));
}

TEST_CASE("outputs: a script writes and reads only in its folders unless --allow-path says more") {
  ScratchFolder folder("cli-confined");
  fs::create_directories(folder / "script");
  fs::create_directories(folder / "elsewhere");
  write_file(folder / "script/w.fish", "save {a = 1} to \"../elsewhere/a.json\"\n");
  auto refused = run_fishbone("run script/w.fish", folder.path());
  CHECK(refused.status == 1);
  CHECK(refused.err.find("script/w.fish:1:1: error: a script writes only inside its folder "
                         "script: '../elsewhere/a.json' is outside it (allow another folder "
                         "with --allow-path DIR)") == 0);
  CHECK(!fs::exists(folder / "elsewhere/a.json"));
  auto allowed = run_fishbone("run script/w.fish -q --allow-path elsewhere", folder.path());
  INFO(allowed.err);
  CHECK(allowed.status == 0);
  CHECK(fs::exists(folder / "elsewhere/a.json"));
  // Reading: a mesh beside the script's folder needs --allow-path too.
  write_file(folder / "elsewhere/t.off",
             "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  write_file(folder / "script/r.fish", "save load(\"../elsewhere/t.off\") to \"t.obj\"\n");
  CHECK(run_fishbone("run script/r.fish -q", folder.path()).status == 1);
  CHECK(run_fishbone("run script/r.fish -q --allow-path elsewhere", folder.path()).status == 0);
  CHECK(fs::exists(folder / "script/t.obj"));
  // A symlink in the folder that leads out of it does not get out either.
  fs::create_directory_symlink(folder / "elsewhere", folder / "script/link");
  write_file(folder / "script/l.fish", "save {a = 1} to \"link/b.json\"\n");
  CHECK(run_fishbone("run script/l.fish -q", folder.path()).status == 1);
  CHECK(!fs::exists(folder / "elsewhere/b.json"));
}

TEST_CASE("outputs: --sweep -q labels each variant's report with its name") {
  ScratchFolder folder("cli-sweep-labels");
  write_file(folder / "p.fish", "param r = 1\nreport r * 2\n");
  auto sweep = run_fishbone("run p.fish --sweep r=1,2 --out swept -q", folder.path());
  INFO(sweep.err);
  REQUIRE(sweep.status == 0);
  CHECK(sweep.out == "variant r=1\nr * 2  2\nvariant r=2\nr * 2  4\n");
}
