#include "cli/script_session.h"

#include <fmt/format.h>
#include <algorithm>
#include <filesystem>

#include "cli/app.h"
#include "geom/mesh/io.h"
#include "stdlib/stdlib.h"

namespace fishbone::cli {

std::optional<lang::ModuleSource> TrackingModuleProvider::find(std::string_view name,
                                                               const std::string& from_folder) {
  auto source = next_.find(name, from_folder);
  constexpr std::string_view file_prefix = "file:";
  if (source && source->identity.rfind(file_prefix, 0) == 0) {
    std::string path = source->identity.substr(file_prefix.size());
    const auto at = std::lower_bound(files_.begin(), files_.end(), path);
    if (at == files_.end() || *at != path) files_.insert(at, std::move(path));
  }
  return source;
}

ScriptSession::ScriptSession(lang::InterpreterOptions options)
    : builtins_(stdlib::make_builtins()),
      embedded_(stdlib::embedded_modules()),
      modules_(&embedded_),
      tracked_(modules_),
      interpreter_(std::make_unique<lang::Interpreter>(*builtins_, tracked_, options)) {}

std::string read_text_file(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, error)))
    throw InputError{"cannot read " + path + ": no such file"};
  try {
    return geom::read_input_file(path);  // a regular file only: never a FIFO or a device
  } catch (const geom::MeshFileError& failure) {
    throw InputError{failure.what()};
  }
}

bool ScriptSession::load_file(const std::string& path, lang::Diagnostics& diagnostics) {
  text_ = read_text_file(path);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::string folder = parent.empty() ? std::string(1, '.') : parent.string();
  return interpreter_->load(path, text_, folder, diagnostics);
}

std::string format_diagnostics(const lang::Diagnostics& diagnostics) {
  std::string text = diagnostics.format();
  const std::size_t errors = diagnostics.error_count();
  if (errors > 0) text += fmt::format("{} error{}\n", errors, errors == 1 ? "" : "s");
  return text;
}

std::string text_hash(const std::string& text) {
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", hash);
}

}  // namespace fishbone::cli
