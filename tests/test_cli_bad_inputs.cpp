// The bad-input corpus (tests/bad_inputs/cases.txt): hand-made meshes, scripts and parameter
// files, and the big or special files made here, each run through the fishbone binary with its
// exit status and the first line of its message pinned, and every file left as it was (an
// existing output keeps its old bytes, no temporary is left, nothing new appears).
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdint>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "tests/cli_support.h"

using fishbone::test::read_file;
using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;
using fishbone::test::write_file;
namespace fs = std::filesystem;

namespace {

struct Case {
  std::string args;
  int status = 0;
  std::string error;
};

std::vector<Case> read_cases(const fs::path& file) {
  std::vector<Case> cases;
  std::istringstream in(read_file(file));
  std::string line;
  while (std::getline(in, line)) {
    if (line.starts_with("args: ")) cases.push_back({line.substr(6), -1, {}});
    if (line.starts_with("status: ")) cases.back().status = std::stoi(line.substr(8));
    if (line.starts_with("error: ")) cases.back().error = line.substr(7);
  }
  return cases;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at))
    text.replace(at, from.size(), to), at += to.size();
  return text;
}

// The files too big, too binary or too special to keep in the repository.
void make_generated_files(const fs::path& root) {
  for (const char* fifo :
       {"meshes/pipe.off", "scripts/pipe.off", "scripts/pipe.fish", "params/pipe.json"})
    REQUIRE(::mkfifo((root / fifo).c_str(), 0600) == 0);
  fs::create_symlink("/dev/zero", root / "meshes/zero.stl");
  // A binary STL whose header promises 10 triangles but holds one.
  std::string stl(80, '\0');
  const std::uint32_t count = 10;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  stl.append(50, '\0');
  write_file(root / "meshes/binary_size.stl", stl);
  write_file(root / "meshes/binary_truncated.ply",
             "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
             "property float y\nproperty float z\nend_header\n" +
                 std::string(20, '\0'));
  // 50,000 nested objects (a stack overflow in the old reader) and 2000 parameter sets.
  std::string deep = "{\"parameterSets\": ";
  for (int i = 0; i < 50000; ++i) deep += "{\"a\": ";
  deep += '1';
  deep.append(50001, '}');
  write_file(root / "params/deep.json", deep);
  std::string many = "{\"parameterSets\": {";
  for (int i = 0; i < 2000; ++i) {
    if (i > 0) many += ", ";
    many += fmt::format("\"s{}\": {{\"r\": \"{}\"}}", i, i);
  }
  write_file(root / "params/many.json", many + "}}");
  // The outputs that must keep their bytes.
  fs::create_directories(root / "out/dir.json");
  write_file(root / "out/m.obj", "old m\n");
  write_file(root / "out/r.json", "old r\n");
}

// Every path below `root` with its bytes (regular files) or its kind.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const auto status = fs::symlink_status(entry.path());
    files[entry.path().string()] = fs::is_regular_file(status) ? read_file(entry.path())
                                   : fs::is_directory(status)  ? std::string("<folder>")
                                                               : std::string("<special>");
  }
  return files;
}

}  // namespace

TEST_CASE("bad inputs: every case a clear message and status, every file untouched") {
  const fs::path corpus = fs::path(FISHBONE_SOURCE_DIR) / "tests/bad_inputs";
  const std::vector<Case> cases = read_cases(corpus / "cases.txt");
  REQUIRE(cases.size() >= 60);
  ScratchFolder folder("bad-inputs");
  const fs::path root = folder / "corpus";
  fs::copy(corpus, root, fs::copy_options::recursive);
  make_generated_files(root);
  const auto before = snapshot(root);
  std::string list;
  for (int i = 0; i < 1000; ++i) {
    if (i > 0) list += ',';
    list += std::to_string(i);
  }
  for (const Case& c : cases) {
    const std::string args =
        replace_all(replace_all(c.args, "LIST1000", list), "LONG300", std::string(300, 'n'));
    INFO(c.args);
    const auto result = run_fishbone(args, root);
    std::string first = result.err.substr(0, result.err.find('\n'));
    first = replace_all(first, std::string(300, 'n'), "LONG300");
    CHECK(result.status == c.status);
    CHECK(first == c.error);
    CHECK(result.out.find("wrote") == std::string::npos);
    CHECK(snapshot(root) == before);
  }
  // Nothing escaped the folder either.
  CHECK(!fs::exists(folder.path() / "escaped.json"));
  CHECK(!fs::exists(fs::temp_directory_path() / "fishbone-escaped.json"));
}
