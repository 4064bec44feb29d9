#include "lang/modules.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fishbone::lang {

std::string module_stem(std::string_view name) {
  if (name.ends_with(".fish")) name.remove_suffix(5);
  return std::string(name);
}

void MapModuleProvider::add(std::string name, std::string text) {
  modules_[module_stem(name)] = std::move(text);
}

std::optional<ModuleSource> MapModuleProvider::find(std::string_view name, const std::string&) {
  const auto found = modules_.find(module_stem(name));
  if (found == modules_.end()) return std::nullopt;
  return ModuleSource{found->first + ".fish", found->second, "", "embedded:" + found->first};
}

std::vector<std::string> MapModuleProvider::available(const std::string&) const {
  std::vector<std::string> names;
  for (const auto& [name, text] : modules_) names.push_back(name);
  return names;
}

std::optional<ModuleSource> FolderModuleProvider::find(std::string_view name,
                                                       const std::string& from_folder) {
  namespace fs = std::filesystem;
  // Only files below the using script's folder: no absolute name, no "..".
  const fs::path relative(module_stem(name));
  const bool confined =
      relative.is_relative() && std::none_of(relative.begin(), relative.end(),
                                             [](const fs::path& part) { return part == ".."; });
  const fs::path path =
      fs::path(from_folder.empty() ? "." : from_folder) / (module_stem(name) + ".fish");
  std::error_code error;
  if (confined && fs::is_regular_file(path, error)) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    if (file) {
      const fs::path absolute = fs::weakly_canonical(path, error);
      return ModuleSource{path.filename().string(), text.str(), path.parent_path().string(),
                          "file:" + absolute.string()};
    }
  }
  return fallback_ ? fallback_->find(name, from_folder) : std::nullopt;
}

std::vector<std::string> FolderModuleProvider::available(const std::string& from_folder) const {
  namespace fs = std::filesystem;
  std::vector<std::string> names =
      fallback_ ? fallback_->available(from_folder) : std::vector<std::string>{};
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(from_folder.empty() ? "." : from_folder, error)) {
    if (entry.path().extension() == ".fish") names.push_back(entry.path().stem().string());
  }
  return names;
}

}  // namespace fishbone::lang
