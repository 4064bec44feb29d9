#pragma once
// Cuts a script into statements: a statement ends at a newline outside brackets ( ), [ ], { }, so
// a line continues while a bracket is open. Strings and comments are skipped (a bracket inside
// them does not count). This is the lexical rule that lets the grammar treat every newline inside
// one statement as plain whitespace, and the point where the parser recovers after an error.

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace fishbone::lang {

// A statement's bytes [begin, end) of the text, without the newline that ends it. It starts at the
// beginning of a line. `unterminated_string` is the offset of the opening quote of a string that
// runs into the end of its line, if any (the statement cannot be parsed; the error points there).
// `unclosed_bracket` is the offset of the innermost bracket still open where the text ends.
struct StatementChunk {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::optional<std::size_t> unterminated_string;
  std::optional<std::size_t> unclosed_bracket;
};

// Every chunk of `text`, in order (blank and comment-only lines are chunks too).
std::vector<StatementChunk> split_statements(std::string_view text);

// True when `text` ends inside an open bracket: the REPL then reads another line.
bool needs_continuation(std::string_view text);

}  // namespace fishbone::lang
