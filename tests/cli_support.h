#pragma once
// Running the fishbone binary from tests: exit status, stdout and stderr of one command, and a
// fresh scratch folder per test; the numbers of a script's JSON output.

#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fishbone::test {

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

// Every number that follows `"key": ` in a JSON text (a script's output), in order.
inline std::vector<double> json_numbers(const std::string& json, const std::string& key) {
  std::vector<double> values;
  const std::string needle = "\"" + key + "\": ";
  for (std::size_t at = json.find(needle); at != std::string::npos; at = json.find(needle, at + 1))
    values.push_back(std::stod(json.substr(at + needle.size())));
  return values;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A new empty folder below the system's temporary folder, removed when the object dies.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name) {
    static int counter = 0;
    path_ =
        std::filesystem::temp_directory_path() /
        ("fishbone-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(++counter));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// Runs `fishbone ARGS` (ARGS as shell words) in `folder`, capturing both streams.
inline CommandResult run_fishbone(const std::string& args, const std::filesystem::path& folder) {
  const std::filesystem::path out = folder / ".stdout", err = folder / ".stderr";
  const std::string command = "cd '" + folder.string() + "' && '" FISHBONE_BINARY "' " + args +
                              " > '" + out.string() + "' 2> '" + err.string() + "' < /dev/null";
  const int raw = std::system(command.c_str());
  CommandResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_file(out);
  result.err = read_file(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

// Runs `fishbone ARGS` in `folder` with `input` as its standard input (a piped REPL session).
inline CommandResult run_fishbone_with_input(const std::string& args,
                                             const std::filesystem::path& folder,
                                             const std::string& input) {
  const std::filesystem::path in = folder / ".stdin", out = folder / ".stdout",
                              err = folder / ".stderr";
  write_file(in, input);
  const std::string command = "cd '" + folder.string() + "' && '" FISHBONE_BINARY "' " + args +
                              " > '" + out.string() + "' 2> '" + err.string() + "' < '" +
                              in.string() + "'";
  const int raw = std::system(command.c_str());
  CommandResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_file(out);
  result.err = read_file(err);
  std::filesystem::remove(in);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

}  // namespace fishbone::test
