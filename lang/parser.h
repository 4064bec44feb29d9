#pragma once
// Parsing .fish text into the AST (ast.h). The grammar is grammar.h; this runs it statement by
// statement and turns each parse tree into AST nodes.
//
// Errors never stop the parse: a statement with a syntax error is reported (`file:line:col:
// error: ...`) and skipped, and parsing resumes at the next statement (the next newline outside
// brackets), so one run reports every recoverable error.

#include <cstddef>
#include <optional>

#include "lang/ast.h"
#include "lang/diagnostics.h"
#include "lang/source.h"

namespace fishbone::lang {

struct ParseLimits {
  // Brackets, calls and branches nested deeper than this are an error (the parser recurses).
  std::size_t max_nesting = 64;
  // An AST deeper than this (long operator chains included) is an error: every later pass
  // recurses over the tree, and none of them may overflow the stack.
  std::size_t max_depth = 256;
};

// Every statement of `file` that parses; each syntax error is added to `diagnostics`.
Script parse_script(const SourceFilePtr& file, Diagnostics& diagnostics,
                    const ParseLimits& limits = {});

// The expression in bytes [begin, end) of `file` (to its end by default): a -D value or a REPL
// query. Null (with diagnostics) when it does not parse.
ExprPtr parse_expression(const SourceFilePtr& file, Diagnostics& diagnostics, std::size_t begin = 0,
                         std::optional<std::size_t> end = std::nullopt,
                         const ParseLimits& limits = {});

}  // namespace fishbone::lang
