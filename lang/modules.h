#pragma once
// Where `use "name"` finds a module's text. The host decides: stdlib embeds its .fish modules
// (MapModuleProvider), and FolderModuleProvider looks in the script's folder first.
//
// `use "profiles"` and `use "profiles.fish"` name the same module; a name may contain '/'
// ("lib/shapes") for a file below the script's folder.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fishbone::lang {

struct ModuleSource {
  std::string name;  // as shown in diagnostics: "profiles.fish"
  std::string text;
  std::string folder;    // the module's own `use`s and relative paths resolve from here
  std::string identity;  // loaded once per identity: "file:/abs/path.fish", "embedded:profiles"
};

class ModuleProvider {
 public:
  virtual ~ModuleProvider() = default;
  // The module `name` as seen from a script in `from_folder`, or nothing when there is none.
  virtual std::optional<ModuleSource> find(std::string_view name,
                                           const std::string& from_folder) = 0;
  // Module names worth suggesting when `use` names a missing one.
  virtual std::vector<std::string> available(const std::string& from_folder) const = 0;
};

// "profiles.fish" -> "profiles"; other names unchanged.
std::string module_stem(std::string_view name);

// Modules given as text by name (embedded modules, tests).
class MapModuleProvider : public ModuleProvider {
 public:
  void add(std::string name, std::string text);
  std::optional<ModuleSource> find(std::string_view name, const std::string& from_folder) override;
  std::vector<std::string> available(const std::string& from_folder) const override;

 private:
  std::map<std::string, std::string, std::less<>> modules_;
};

// `<from_folder>/<name>.fish` when that file exists, otherwise what `fallback` (if any) finds.
class FolderModuleProvider : public ModuleProvider {
 public:
  explicit FolderModuleProvider(ModuleProvider* fallback = nullptr) : fallback_(fallback) {}
  std::optional<ModuleSource> find(std::string_view name, const std::string& from_folder) override;
  std::vector<std::string> available(const std::string& from_folder) const override;

 private:
  ModuleProvider* fallback_;
};

}  // namespace fishbone::lang
