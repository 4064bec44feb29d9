#pragma once
// The resource limits of a run, in one place (docs/language.md, "Limits"). Each bounds what a
// one-line script or a hostile file could otherwise make take unbounded time or memory; each is
// a clear error that names the limit and the option that raises it:
//
//   the list would have 2000000 elements; the limit is 1000000 (raise it with
//   --limit elements=N)
//
// `fishbone run` and `fishbone check` take `--limit name=N` (several allowed). The limits on the
// depth of expressions, calls and values, which guard the C++ stack rather than time, are fixed
// (ParseLimits, EvaluationLimits::max_call_depth and max_nesting, max_value_depth).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fishbone::lang {

// Where a script may read and write files (docs/language.md, "Files a script may touch"): `save`
// and `render` only inside the output folder (--out, or the script's folder), `load` only inside
// the script's folder, and both also inside any folder of `allowed` (--allow-path DIR).
struct FileAccess {
  std::vector<std::string> allowed;
};

struct ResourceLimits {
  std::uint64_t elements = 1'000'000;      // elements of one list or vector
  std::uint64_t string_bytes = 64 << 20;   // bytes of one string, printed value or JSON text
  std::uint64_t steps = 10'000'000;        // expression evaluations in one run, plus one per
                                           // list element (per 16 string bytes) made
  std::uint64_t iterations = 10'000;       // rounds of an iterative builtin (smooth, snap)
  std::uint64_t ribs = 100'000;            // ribs of one cut
  std::uint64_t samples = 10'000;          // samples on every rib of one grid
  std::uint64_t grid_points = 10'000'000;  // ribs times samples of one grid
  std::uint64_t faces = 50'000'000;        // faces of a generated shape
  std::uint64_t variants = 1'000;          // variants of one run (--sweep product, -p sets)
  std::uint64_t json_depth = 64;
  FileAccess files;  // not a count: the folders besides its own that a script may touch // nesting
                     // of a JSON file read (-p)
};

// Whether `path` lies inside `folder` or inside one of `access.allowed`, symlinks in the part
// that exists resolved (so neither "../x" nor a link out of the folder gets out of it).
bool path_is_within(const std::string& path, const std::string& folder, const FileAccess& access);

// "save writes only inside the output folder out: '../x.json' is outside it (allow another
// folder with --allow-path DIR)"; `action` is "save writes", "load reads", ...
std::string outside_message(std::string_view action, std::string_view folder_role,
                            std::string_view folder, std::string_view path);

// One limit as the command line names it.
struct LimitInfo {
  std::string_view name;  // "elements"
  std::uint64_t ResourceLimits::*field;
  std::string_view what;  // "elements of one list or vector"
};

// Every limit, in the order above.
std::span<const LimitInfo> limit_table();

// The message for a value over a limit: "<what>; the limit is <limit> (raise it with --limit
// <name>=N)". `what` says what was too large ("the list would have 20000000 elements").
std::string limit_message(std::string_view what, std::string_view name, std::uint64_t limit);
// limit_message with the limit `name` of `limits`.
std::string limit_message(std::string_view what, std::string_view name,
                          const ResourceLimits& limits);

// Sets one limit from "name=N" (N a whole number >= 1, digits or 1e6 style). The error message
// when the text is malformed or names no limit.
std::optional<std::string> set_limit(ResourceLimits& limits, std::string_view assignment);

// The defaults, for code that is handed no limits (messages, tests).
const ResourceLimits& default_limits();

}  // namespace fishbone::lang
