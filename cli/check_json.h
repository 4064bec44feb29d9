#pragma once
// `fishbone check --json`: the diagnostics as JSON, for editors (one object on stdout):
//   {"script": "box.fish", "ok": false, "errors": 1, "warnings": 0,
//    "diagnostics": [{"severity": "error", "file": "box.fish", "line": 4, "column": 5,
//                     "end_line": 4, "end_column": 10, "message": "undefined name 'radus'; ...",
//                     "notes": [{"file": ..., "line": ..., ..., "message": ...}]}]}
// Lines and columns are 1-based, columns count bytes, the end is exclusive (as in the text
// form); a diagnostic without a position has "file": "" and zeros. Notes belong to the error or
// warning before them.

#include <iosfwd>
#include <string>
#include <vector>

#include "lang/diagnostics.h"

namespace fishbone::cli {

std::string diagnostics_json(const std::string& script, bool ok,
                             const lang::Diagnostics& diagnostics);

// `fishbone check SCRIPT --json [-D ...]`: loads and checks, prints the JSON on `out` (also
// for a file that cannot be read, as a diagnostic without a position); 0 when it checks, else 1.
int check_as_json(const std::string& script, const std::vector<std::string>& defines,
                  std::ostream& out);

}  // namespace fishbone::cli
