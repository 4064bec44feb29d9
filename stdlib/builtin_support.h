#pragma once
// What the stdlib's builtin modules share: the language types of the geometric values, the
// translation of geometry errors into errors at the argument or the call, and argument helpers.

#include <cstddef>
#include <memory>
#include <string_view>

#include <fmt/format.h>

#include "geom/mesh/errors.h"
#include "lang/builtins.h"
#include "lang/errors.h"
#include "lang/limits.h"
#include "stdlib/objects.h"

namespace fishbone::stdlib {

// A point as the language writes it (a vector of 3 numbers; the signatures check the size) and
// as the core does.
inline geom::Vec3 to_vec3(const lang::Vector& v) {
  return geom::Vec3(v[0], v[1], v[2]);
}
inline lang::Value point_value(const geom::Vec3& p) {
  return lang::Value::vector({p[0], p[1], p[2]});
}

inline const lang::Type mesh_type = lang::Type::object("mesh");
inline const lang::Type backbone_type = lang::Type::object("backbone");
inline const lang::Type ribs_type = lang::Type::object("ribs");
inline const lang::Type trajectory_type = lang::Type::object("trajectory");
inline const lang::Type criterion_type = lang::Type::object("criterion");
inline const lang::Type grid_type = lang::Type::object("grid");

// Rejects the argument `parameter` when `value` (say, a count of ribs) is over the limit `name`
// of the run: "<value> <what> are more than the limit ... (raise it with --limit name=N)".
inline void check_limit(const lang::Arguments& args, std::string_view parameter, double value,
                        std::string_view what, std::string_view name,
                        const lang::ResourceLimits& limits) {
  std::uint64_t limit = 0;
  for (const auto& entry : lang::limit_table())
    if (entry.name == name) limit = limits.*(entry.field);
  if (!(value <= static_cast<double>(limit)))
    args.fail(
        std::string(parameter),
        lang::limit_message(fmt::format("{} {}", lang::format_number(value), what), name, limit));
}

// `module` with every builtin's geometry errors placed: a geom::ArgumentError becomes an error
// at the argument it names (at the call when the builtin has no parameter of that name), so a
// precondition checked by the geometry core is not checked again here. Every other exception
// (GeometryError, MeshFileError, ...) reaches the evaluator, which reports its message at the
// call. make_builtins applies it to every stdlib module: the one place that translates them.
lang::BuiltinModule with_argument_errors(const lang::BuiltinModule& module);

// The whole-number argument `name` as a count: an error at it when negative (the geometry core
// checks the count's range).
std::size_t count_argument(const lang::Arguments& args, std::string_view name);

// A geometry result's mesh as a shared value, without copying it. OpenMesh meshes have no move
// constructor (`std::move` copies: about 150 ms for a million faces), so the caller puts the
// whole result on the heap, built in place from the call (`new Result(call())` elides the
// copy), and the returned pointer shares its ownership and points at its `mesh`.
template <typename Result>
std::shared_ptr<const geom::Mesh> shared_mesh_of(std::shared_ptr<Result> result) {
  const geom::Mesh* mesh = &result->mesh;
  return std::shared_ptr<const geom::Mesh>(std::move(result), mesh);
}

// The trajectory argument `name`, which must have been marched on `ribs` (an error at it
// otherwise).
inline std::shared_ptr<const TrajectoryObject> trajectory_on(const lang::Arguments& args,
                                                             std::string_view name,
                                                             const RibsObject& ribs) {
  auto trajectory = args.object<TrajectoryObject>(name);
  if (trajectory->ribs().get() != &ribs)
    args.fail(name, "this trajectory was marched on other ribs");
  return trajectory;
}

}  // namespace fishbone::stdlib
