#pragma once
// The checker: everything that can be known about a script without evaluating it (`fishbone
// check` runs it; no geometry is touched). It reports, all in one pass:
//   - undefined names, with "did you mean" suggestions by edit distance;
//   - calls against builtin signatures and fn definitions: too many arguments, unknown or
//     duplicate named arguments, missing required ones, positional after named;
//   - argument types where a builtin declares one and the argument's type is known (literals,
//     builtin results, bindings of those): `cut(part, spine, count = "60")`;
//   - calls of what is not a function; duplicate or misplaced fn parameters;
//   - cycles among bindings, named: "cycle among bindings: a -> b -> a";
//   - paths of save/render that are not strings;
//   - warnings for definitions of the script that nothing uses (optional; only when there is no
//     error in `diagnostics`, where a misspelt name would make them noise).
// The program's shape (modules, duplicates, -D names) is checked by link_program (program.h).

#include <optional>

#include "lang/diagnostics.h"
#include "lang/program.h"
#include "lang/types.h"

namespace fishbone::lang {

struct CheckOptions {
  bool warn_unused = true;
};

void check_program(const Program& program, Diagnostics& diagnostics,
                   const CheckOptions& options = {});

}  // namespace fishbone::lang
