// `fishbone repl`: sessions piped in (no terminal: no prompt, plain reading) and their
// transcripts; one session driven through a terminal (tmux) for line editing.

#include <catch2/catch.hpp>

#include <chrono>
#include <sstream>
#include <thread>
#include <vector>

#include "tests/cli_support.h"

using fishbone::test::read_file;
using fishbone::test::run_fishbone;
using fishbone::test::run_fishbone_with_input;
using fishbone::test::ScratchFolder;
using fishbone::test::write_file;

namespace {

// A script without geometry: fast, exact values.
const std::string sums = R"(param n = 4
xs = range(n)
total = fold(xs, 0, (a, b) => a + b)
double = total * 2
)";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The nodes of every "re-evaluated a 0.1 ms, b 2.0 ms (total ...)" line, in order.
std::vector<std::vector<std::string>> reevaluations(const std::string& out) {
  std::vector<std::vector<std::string>> all;
  for (const auto& line : lines_of(out)) {
    if (line.rfind("re-evaluated ", 0) != 0) continue;
    const std::string list = line.substr(13, line.find(" (total") - 13);
    std::vector<std::string> names;
    std::istringstream items(list);
    for (std::string item; std::getline(items, item, ',');) {
      const auto begin = item.find_first_not_of(' ');
      names.push_back(item.substr(begin, item.find(' ', begin) - begin));
    }
    all.push_back(names);
  }
  return all;
}

bool has_line(const std::string& text, const std::string& wanted) {
  for (const auto& line : lines_of(text))
    if (line == wanted) return true;
  return false;
}

}  // namespace

TEST_CASE("repl: on the LANGUAGE.md example a radius change re-evaluates only what it reaches") {
  ScratchFolder folder("repl-round");
  write_file(folder / "round.fish", read_file(FISHBONE_SOURCE_DIR "/examples/round.fish"));
  const auto session = run_fishbone_with_input("repl round.fish", folder.path(),
                                               "radius\n"
                                               "radius = 0.4\n"
                                               "radius\n"
                                               "samples = 13\n"
                                               ":deps radius\n"
                                               "result\n"
                                               "noise(result, edited)\n");
  INFO(session.out << session.err);
  CHECK(session.status == 0);
  CHECK(session.err.empty());
  const auto lines = lines_of(session.out);
  REQUIRE(lines.size() > 6);
  CHECK(lines[0].rfind("round.fish: evaluated 12 nodes in ", 0) == 0);
  CHECK(lines[1] == "0.25");
  const auto reevaluated = reevaluations(session.out);
  REQUIRE(reevaluated.size() == 2);
  CHECK(reevaluated[0] == std::vector<std::string>{"radius", "edited", "result"});
  CHECK(reevaluated[1] == std::vector<std::string>{"samples", "grid", "edited", "result"});
  CHECK(lines[3] == "0.4");
  CHECK(has_line(session.out, "radius reads: (nothing)"));
  CHECK(has_line(session.out, "read by: edited"));
  CHECK(has_line(session.out, "a change re-evaluates: edited, result"));
  // A mesh is one line with its counts and noise; metrics are a table.
  CHECK(session.out.find("<mesh stitch: ") != std::string::npos);
  CHECK(session.out.find(" faces> normal noise ") != std::string::npos);
  CHECK(session.out.find("noise(result, edited)\n") != std::string::npos);
  CHECK(session.out.find("\nnormal_noise ") != std::string::npos);
}

TEST_CASE("repl: a failing statement leaves the state exactly as it was") {
  ScratchFolder folder("repl-failing");
  write_file(folder / "sums.fish", sums);
  const auto session =
      run_fishbone_with_input("repl sums.fish", folder.path(),
                              "total\n"
                              "xs = range(n) + [nope]\n"                // a check error
                              "xs = map(range(n), i => 1 / (i - 1))\n"  // an evaluation error
                              "fn twice(x) = x *\n"                     // a syntax error
                              ":set m=1\n"                              // not a param
                              ":show xs\n"
                              "total\n"
                              "n = 5\n"
                              "total\n"
                              "double\n"
                              "twice\n");
  INFO(session.out << session.err);
  CHECK(session.status == 1);  // piped: an input failed
  const auto lines = lines_of(session.out);
  REQUIRE(lines.size() == 8);
  CHECK(lines[1] == "6");
  CHECK(lines[2] == "xs = range(n)");
  CHECK(lines[3] == "[0, 1, 2, 3]");
  CHECK(lines[4] == "6");
  CHECK(reevaluations(session.out) ==
        std::vector<std::vector<std::string>>{{"n", "xs", "total", "double"}});
  CHECK(lines[6] == "10");
  CHECK(lines[7] == "20");
  CHECK(session.err.find("undefined name 'nope'") != std::string::npos);
  CHECK(session.err.find("division by zero") != std::string::npos);
  CHECK(session.err.find("the statement failed; the state is as it was") != std::string::npos);
  CHECK(session.err.find("no param named 'm'") != std::string::npos);
  CHECK(session.err.find("undefined name 'twice'") != std::string::npos);
}

TEST_CASE("repl: statements add definitions, effects run when entered, expressions print") {
  ScratchFolder folder("repl-effects");
  write_file(folder / "sums.fish", sums);
  const auto session = run_fishbone_with_input("repl sums.fish --out out", folder.path(),
                                               "fn twice(x) = x * 2\n"
                                               "more = twice(total) + 1\n"
                                               "save {more = more} to \"more.json\"\n"
                                               "report more, let k = 3 in k * more\n"
                                               "[1,\n  2,   # a comment (with a bracket\n  3]\n"
                                               "\"a ( in a string\"\n");
  INFO(session.out << session.err);
  CHECK(session.status == 0);
  CHECK(reevaluations(session.out) == std::vector<std::vector<std::string>>{{"more"}});
  CHECK(has_line(session.out, "nothing to re-evaluate (4 from the cache)"));
  CHECK(read_file(folder / "out/more.json").find("\"more\": 13") != std::string::npos);
  CHECK(session.out.find("wrote out/more.json") != std::string::npos);
  CHECK(session.out.find("k * more") != std::string::npos);
  CHECK(has_line(session.out, "[1, 2, 3]"));
  CHECK(has_line(session.out, "\"a ( in a string\""));
}

TEST_CASE("repl: commands, abbreviations, and :quit") {
  ScratchFolder folder("repl-commands");
  write_file(folder / "sums.fish", sums);
  const auto session = run_fishbone_with_input("repl sums.fish -D n=3", folder.path(),
                                               ":h\n"
                                               ":sh total\n"
                                               ":s\n"
                                               ":zz\n"
                                               ":show range\n"
                                               ":ti\n"
                                               ":deps nothing\n"
                                               ":q\n"
                                               "total\n");
  INFO(session.out << session.err);
  const auto lines = lines_of(session.out);
  CHECK(session.out.find(":reload") != std::string::npos);  // :help lists every command
  CHECK(has_line(session.out, "total = fold(xs, 0, (a, b) => a + b)"));
  CHECK(has_line(session.out, "3"));  // -D n=3: 0 + 1 + 2
  CHECK(session.err.find("':s' is ambiguous: :set, :show, :save") != std::string::npos);
  CHECK(session.err.find("unknown command ':zz'") != std::string::npos);
  CHECK(session.out.find("range(a, b = (absent), step = 1) -> a list of numbers (builtin)") !=
        std::string::npos);
  CHECK(session.out.find("timings:\n") != std::string::npos);
  CHECK(session.err.find(":deps needs a definition of the session, not 'nothing'") !=
        std::string::npos);
  CHECK(std::count(lines.begin(), lines.end(), "3") == 1);  // nothing after :quit
}

TEST_CASE("repl: :reload reads the script again, keeps the overrides, shows what changed") {
  ScratchFolder folder("repl-reload");
  write_file(folder / "sums.fish", sums);
  write_file(folder / "next.fish",
             "param n = 4\nxs = range(n)\ntotal = fold(xs, 0, (a, b) => a + b)\n"
             "double = total * 3\nextra = 1\n");
  // The script changes on disk once the REPL has answered the first input.
  const std::string command =
      "cd '" + folder.path().string() +
      "' && { printf ':set n=5\\n'; i=0; "
      "until grep -q re-evaluated out.txt 2>/dev/null || [ $i -ge 600 ]; do sleep 0.05; "
      "i=$((i+1)); done; cp next.fish sums.fish; printf ':reload\\ndouble\\nn\\n'; } | "
      "'" FISHBONE_BINARY "' repl sums.fish > out.txt 2> err.txt";
  REQUIRE(std::system(command.c_str()) == 0);
  const std::string out = read_file(folder / "out.txt");
  INFO(out << read_file(folder / "err.txt"));
  CHECK(has_line(out, "changed: double; added: extra"));
  CHECK(has_line(out, "kept the overrides: n=5"));
  CHECK(reevaluations(out) ==
        std::vector<std::vector<std::string>>{{"n", "xs", "total", "double"}, {"double", "extra"}});
  CHECK(has_line(out, "30"));  // (0 + 1 + 2 + 3 + 4) * 3
  CHECK(has_line(out, "5"));
}

TEST_CASE("repl: :save writes a script whose run writes the same bytes as the REPL's saves") {
  ScratchFolder folder("repl-save");
  std::filesystem::create_directories(folder / "a");
  std::filesystem::create_directories(folder / "b");
  write_file(folder / "a/round.fish", read_file(FISHBONE_SOURCE_DIR "/examples/round.fish"));
  const auto session =
      run_fishbone_with_input("repl a/round.fish --out repl_out -q", folder.path(),
                              ":set samples=13\n"
                              "radius = 0.3\n"
                              "inner = [trajectory(ribs, offset(-0.35, from = crest)), "
                              "trajectory(ribs, offset(0.35, from = crest))]\n"
                              "save result to \"box_rounded.obj\"\n"
                              "save noise(result, edited) to \"box_rounded.json\"\n"
                              "render result to \"box_rounded.png\"\n"
                              ":save b/round.fish\n");
  INFO(session.out << session.err);
  REQUIRE(session.status == 0);
  const std::string saved = read_file(folder / "b/round.fish");
  CHECK(saved.find("param radius = 0.3\nparam samples = 13\n") != std::string::npos);
  CHECK(saved.find("offset(-0.35, from = crest)") != std::string::npos);
  const auto run = run_fishbone("run b/round.fish --out run_out -q", folder.path());
  INFO(run.err);
  REQUIRE(run.status == 0);
  for (const char* file : {"box_rounded.obj", "box_rounded.json", "box_rounded.png"}) {
    INFO(file);
    const std::string bytes = read_file(folder / "repl_out" / file);
    CHECK(!bytes.empty());
    CHECK(bytes == read_file(folder / "run_out" / file));
  }
}

namespace {

// A tmux server of its own, with one session running `command`; killed at the end.
class Terminal {
 public:
  Terminal(const std::filesystem::path& folder, const std::string& command)
      : socket_("fishbone-test-" + std::to_string(::getpid())) {
    tmux("new-session -d -s repl -x 110 -y 40 \"cd '" + folder.string() + "' && " + command +
         "; sleep 30\"");
  }
  ~Terminal() { tmux("kill-server"); }
  void keys(const std::string& keys) { tmux("send-keys -t repl " + keys); }
  std::string screen() {
    const std::string file = "/tmp/" + socket_ + ".screen";
    tmux("capture-pane -p -S -200 -t repl > " + file);
    std::string text = read_file(file);
    std::filesystem::remove(file);
    return text;
  }
  // Waits (up to 20 s) until the screen holds `wanted` `times` times.
  bool wait_for(const std::string& wanted, std::size_t times = 1) {
    for (int i = 0; i < 400; ++i) {
      const std::string text = screen();
      std::size_t found = 0;
      for (auto at = text.find(wanted); at != std::string::npos; at = text.find(wanted, at + 1))
        ++found;
      if (found >= times) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

 private:
  int tmux(const std::string& arguments) {
    return std::system(("tmux -L " + socket_ + " " + arguments).c_str());
  }
  std::string socket_;
};

}  // namespace

TEST_CASE("repl: in a terminal, completion, continuation lines, Ctrl-C and history recall") {
  REQUIRE(std::system("command -v tmux > /dev/null") == 0);  // .ci/setup.sh installs it
  ScratchFolder folder("repl-terminal");
  write_file(folder / "sums.fish", sums);
  Terminal terminal(folder.path(), "XDG_STATE_HOME=state '" FISHBONE_BINARY "' repl sums.fish");
  REQUIRE(terminal.wait_for("fishbone>"));  // tmux trims blanks at line ends
  // A name completes on Tab.
  terminal.keys("tot Tab");
  REQUIRE(terminal.wait_for("fishbone> total"));
  terminal.keys("Enter");
  REQUIRE(terminal.wait_for("\n6\n"));
  // Inside a builtin's call, its named arguments complete.
  terminal.keys("'range(1, ste' Tab");
  REQUIRE(terminal.wait_for("range(1, step ="));
  // So do a fn's.
  terminal.keys("C-u 'fn scaled(v, factor = 2) = v * factor' Enter");
  REQUIRE(terminal.wait_for("nothing to re-evaluate"));  // a fn alone is no node
  terminal.keys("'scaled(1, fact' Tab");
  REQUIRE(terminal.wait_for("scaled(1, factor ="));
  terminal.keys("C-u");
  // Ctrl-C cancels the line.
  terminal.keys("' + garbage' C-c");
  REQUIRE(terminal.wait_for("fishbone>", 3));
  // An open bracket continues on the next line.
  terminal.keys("'len([1,' Enter");
  REQUIRE(terminal.wait_for("...>"));
  terminal.keys("'2])' Enter");
  REQUIRE(terminal.wait_for("\n2\n"));
  // History: three entries back is `total` (then the fn, then the len).
  terminal.keys("Up Up Up Enter");
  REQUIRE(terminal.wait_for("\n6\n", 2));
  // Ctrl-C stops a long evaluation (90 million calls) and keeps the state.
  terminal.keys(
      "'slow = fold(range(30000), 0, (a, i) => a + fold(range(3000), 0, (b, j) => b + j))' "
      "Enter");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  terminal.keys("C-c");
  REQUIRE(terminal.wait_for("error: interrupted"));
  REQUIRE(terminal.wait_for("the statement failed; the state is as it was"));
  terminal.keys("total Enter");
  REQUIRE(terminal.wait_for("\n6\n", 3));
  // :commands complete too.
  terminal.keys("':rel' Tab");
  REQUIRE(terminal.wait_for("fishbone> :reload"));
  terminal.keys("C-u C-d");
  // The history is in the XDG state folder.
  for (int i = 0;
       i < 100 && read_file(folder / "state/fishbone/history").find("total") == std::string::npos;
       ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const std::string history = read_file(folder / "state/fishbone/history");
  CHECK(history.find("total") != std::string::npos);
  CHECK(history.find("len([1,") != std::string::npos);
  const std::string screen = terminal.screen();
  INFO(screen);
  CHECK(screen.find("undefined name") == std::string::npos);  // the cancelled line never ran
}
