#include "lang/parser.h"

#include <fmt/format.h>
#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/parse_tree.hpp>

#include "lang/ast_builder.h"
#include "lang/grammar.h"
#include "lang/parse_tree.h"
#include "lang/splitter.h"

namespace fishbone::lang {
namespace {

namespace pegtl = tao::pegtl;

SourceRange point(const SourceFilePtr& file, std::size_t byte) {
  return range_of(file, byte, byte);
}

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// An error found after trailing blank lines (at the end of the text inside an open bracket) is
// shown at the end of the last line with text instead, where the missing piece belongs.
std::size_t after_last_text(const std::string& text, std::size_t begin, std::size_t end,
                            std::size_t byte) {
  for (std::size_t i = byte; i < end; ++i) {
    if (!is_blank(text[i])) return byte;
  }
  std::size_t back = byte;
  bool newline = false;
  while (back > begin && is_blank(text[back - 1])) newline |= text[--back] == '\n';
  return newline ? back : byte;
}

// Parses bytes [begin, end) of `file` with `Rule`; the root of the parse tree, or null with a
// diagnostic on a syntax error.
template <typename Rule>
std::unique_ptr<parse_tree::Node> parse_tree_of(const SourceFilePtr& file, std::size_t begin,
                                                std::size_t end, Diagnostics& diagnostics,
                                                const ParseLimits& limits) {
  const std::string& text = file->text();
  const SourcePosition start = file->position_at(begin);
  pegtl::memory_input<pegtl::tracking_mode::eager, pegtl::eol::lf_crlf> in(
      text.data() + begin, text.data() + end, file->name(), start.byte, start.line, start.column);
  parse_tree::ParserState state{limits.max_nesting, 0};
  try {
    return pegtl::parse_tree::parse<Rule, parse_tree::Node, parse_tree::selector, pegtl::nothing,
                                    parse_tree::control>(in, state);
  } catch (const pegtl::parse_error& error) {
    const std::size_t byte = error.positions().empty() ? begin : error.positions().front().byte;
    diagnostics.error(point(file, after_last_text(text, begin, end, byte)),
                      std::string(error.message()));
    return nullptr;
  }
}

StatementPtr parse_chunk(const SourceFilePtr& file, const StatementChunk& chunk,
                         Diagnostics& diagnostics, const ParseLimits& limits) {
  if (chunk.unterminated_string) {
    diagnostics.error(range_of(file, *chunk.unterminated_string, *chunk.unterminated_string + 1),
                      "unterminated string");
    return nullptr;
  }
  auto root =
      parse_tree_of<grammar::statement_line>(file, chunk.begin, chunk.end, diagnostics, limits);
  if (!root && chunk.unclosed_bracket) {
    const std::size_t bracket = *chunk.unclosed_bracket;
    diagnostics.note(range_of(file, bracket, bracket + 1),
                     fmt::format("this '{}' is never closed", file->text()[bracket]));
  }
  if (!root || root->children.empty()) return nullptr;
  try {
    return AstBuilder(file, limits.max_depth).statement(*root->children.front());
  } catch (const BuildError& error) {
    diagnostics.error(error.range, error.message);
    return nullptr;
  }
}

}  // namespace

Script parse_script(const SourceFilePtr& file, Diagnostics& diagnostics,
                    const ParseLimits& limits) {
  Script script{file, {}};
  for (const StatementChunk& chunk : split_statements(file->text())) {
    if (StatementPtr statement = parse_chunk(file, chunk, diagnostics, limits)) {
      script.statements.push_back(std::move(statement));
    }
  }
  return script;
}

ExprPtr parse_expression(const SourceFilePtr& file, Diagnostics& diagnostics, std::size_t begin,
                         std::optional<std::size_t> end, const ParseLimits& limits) {
  const std::size_t stop = std::min(end.value_or(file->text().size()), file->text().size());
  auto root = parse_tree_of<grammar::expression_line>(file, std::min(begin, stop), stop,
                                                      diagnostics, limits);
  if (!root || root->children.empty()) return nullptr;
  try {
    return AstBuilder(file, limits.max_depth).expression(*root->children.front());
  } catch (const BuildError& error) {
    diagnostics.error(error.range, error.message);
    return nullptr;
  }
}

}  // namespace fishbone::lang
