#include "lang/limits.h"

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

namespace fishbone::lang {
namespace {

constexpr std::array<LimitInfo, 10> limits{{
    {"elements", &ResourceLimits::elements, "elements of one list or vector"},
    {"string_bytes", &ResourceLimits::string_bytes,
     "bytes of one string, printed value or JSON text"},
    {"steps", &ResourceLimits::steps, "expression evaluations in one run"},
    {"iterations", &ResourceLimits::iterations, "rounds of smooth and snap"},
    {"ribs", &ResourceLimits::ribs, "ribs of one cut"},
    {"samples", &ResourceLimits::samples, "samples on every rib of one grid"},
    {"grid_points", &ResourceLimits::grid_points, "ribs times samples of one grid"},
    {"faces", &ResourceLimits::faces, "faces of a generated shape"},
    {"variants", &ResourceLimits::variants, "variants of one run (--sweep product, -p sets)"},
    {"json_depth", &ResourceLimits::json_depth, "nesting of a JSON file read (-p)"},
}};

const LimitInfo* find_limit(std::string_view name) {
  for (const auto& limit : limits)
    if (limit.name == name) return &limit;
  return nullptr;
}

}  // namespace

std::span<const LimitInfo> limit_table() {
  return limits;
}

std::string limit_message(std::string_view what, std::string_view name, std::uint64_t limit) {
  return fmt::format("{}; the limit is {} (raise it with --limit {}=N)", what, limit, name);
}

std::string limit_message(std::string_view what, std::string_view name,
                          const ResourceLimits& values) {
  const LimitInfo* limit = find_limit(name);
  return limit_message(what, name, limit ? values.*(limit->field) : 0);
}

std::optional<std::string> set_limit(ResourceLimits& values, std::string_view assignment) {
  const auto equals = assignment.find('=');
  const std::string_view name = assignment.substr(0, equals);
  const LimitInfo* limit = find_limit(name);
  if (!limit) {
    std::string known;
    for (const auto& entry : limits) known += (known.empty() ? "" : ", ") + std::string(entry.name);
    return fmt::format("--limit {}: no such limit (the limits are {})", assignment, known);
  }
  if (equals == std::string_view::npos)
    return fmt::format("--limit takes name=N, not '{}'", assignment);
  const std::string_view text = assignment.substr(equals + 1);
  double number = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !(number >= 1) ||
      number > 1e18 || number != std::floor(number))
    return fmt::format("--limit {}: the limit must be a whole number from 1 to 1e18, not '{}'",
                       name, text);
  values.*(limit->field) = static_cast<std::uint64_t>(number);
  return std::nullopt;
}

namespace {

std::filesystem::path resolved(const std::string& path) {
  std::error_code error;
  std::filesystem::path absolute = std::filesystem::absolute(path.empty() ? "." : path, error);
  if (error) return {};
  std::filesystem::path canonical = std::filesystem::weakly_canonical(absolute, error);
  return error ? absolute.lexically_normal() : canonical;
}

bool inside(const std::filesystem::path& path, const std::filesystem::path& folder) {
  if (path.empty() || folder.empty()) return false;
  auto f = folder.begin();
  auto p = path.begin();
  for (; f != folder.end(); ++f, ++p) {
    if (f->empty()) continue;  // a trailing separator
    if (p == path.end() || *f != *p) return false;
  }
  return true;
}

}  // namespace

bool path_is_within(const std::string& path, const std::string& folder, const FileAccess& access) {
  const std::filesystem::path target = resolved(path);
  if (inside(target, resolved(folder))) return true;
  for (const auto& allowed : access.allowed)
    if (inside(target, resolved(allowed))) return true;
  return false;
}

std::string outside_message(std::string_view action, std::string_view folder_role,
                            std::string_view folder, std::string_view path) {
  return fmt::format(
      "{} only inside {} {}: '{}' is outside it (allow another folder with --allow-path DIR)",
      action, folder_role, folder.empty() ? std::string_view(".") : folder, path);
}

const ResourceLimits& default_limits() {
  static const ResourceLimits defaults;
  return defaults;
}

}  // namespace fishbone::lang
