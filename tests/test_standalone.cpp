// The project stands alone: a clone builds, tests and runs its examples with nothing beside it.
// Every file the tests, examples and docs read is in the tree; no source, script or document
// names a path outside it, and the real meshes of data/ are the bytes their checksums name.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path source_dir = FISHBONE_SOURCE_DIR;

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The project's own files: everything under the source folder but version control and build
// folders (build*, out*, any folder holding a CMakeCache.txt).
std::vector<fs::path> project_files() {
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(source_dir);
       it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory()) {
      const bool skipped = name == ".git" || name.rfind("build", 0) == 0 ||
                           name.rfind("out", 0) == 0 || fs::exists(it->path() / "CMakeCache.txt");
      if (skipped) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("standalone: no file of the project reads or links a folder beside the checkout") {
  const std::string beside =
      std::string("..") + "/shared";  // spelt apart: this file is checked too
  const std::vector<fs::path> files = project_files();
  REQUIRE(files.size() > 100);
  for (const fs::path& file : files) {
    if (file.parent_path().filename() == "data" && file.extension() == ".off") continue;
    const std::string text = read_all(file);
    INFO(fs::relative(file, source_dir).string());
    CHECK(text.find(beside) == std::string::npos);
  }
}

TEST_CASE("standalone: the real meshes of data/ are the files data/SHA256SUMS lists") {
  std::istringstream sums(read_all(source_dir / "data" / "SHA256SUMS"));
  std::string digest;
  std::string name;
  int listed = 0;
  while (sums >> digest >> name) {
    INFO(name);
    CHECK(digest.size() == 64);
    CHECK(fs::is_regular_file(source_dir / "data" / name));
    ++listed;
  }
  CHECK(listed == 6);
  // The digests themselves, by coreutils' sha256sum (present wherever the tests build).
  const std::string command =
      "cd '" + (source_dir / "data").string() + "' && sha256sum --check --quiet SHA256SUMS";
  CHECK(std::system(command.c_str()) == 0);
}
