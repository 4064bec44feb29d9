#pragma once
// What the stdlib's builtin modules share: the language types of the geometric values, the
// translation of geometry errors into errors at the call, and argument helpers.

#include <stdexcept>
#include <string_view>

#include "geom/errors.h"
#include "lang/builtins.h"
#include "lang/errors.h"
#include "stdlib/objects.h"

namespace fishbone::stdlib {

inline const lang::Type mesh_type = lang::Type::object("mesh");
inline const lang::Type backbone_type = lang::Type::object("backbone");
inline const lang::Type ribs_type = lang::Type::object("ribs");
inline const lang::Type trajectory_type = lang::Type::object("trajectory");
inline const lang::Type criterion_type = lang::Type::object("criterion");
inline const lang::Type grid_type = lang::Type::object("grid");

// Runs `body`; a GeometryError or a rejected value from the geometry core becomes an error at the
// call, carrying the geometry's own explanation.
template <typename Body>
auto geometry(Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const geom::GeometryError& error) {
    throw lang::BuiltinError(error.what());
  } catch (const std::invalid_argument& error) {
    throw lang::BuiltinError(error.what());
  } catch (const std::out_of_range& error) {
    throw lang::BuiltinError(error.what());
  }
}

// The trajectory argument `name`, which must have been marched on `ribs` (an error at it
// otherwise).
inline std::shared_ptr<const TrajectoryObject> trajectory_on(const lang::Arguments& args,
                                                             std::string_view name,
                                                             const RibsObject& ribs) {
  auto trajectory = args.object<TrajectoryObject>(name);
  if (trajectory->ribs().get() != &ribs) args.fail(name, "this trajectory was marched on other ribs");
  return trajectory;
}

}  // namespace fishbone::stdlib
