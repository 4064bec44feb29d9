#pragma once
// Source text of a script or module, and positions/ranges inside it. Every AST node, diagnostic and
// runtime error carries a SourceRange, so a message can print the line and a caret under the span.

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fishbone::lang {

// A position in a source file. `line` and `column` are 1-based; `column` counts bytes, as GCC and
// PEGTL do. `byte` is the 0-based offset into the file's text.
struct SourcePosition {
  std::size_t byte = 0;
  std::size_t line = 1;
  std::size_t column = 1;
};

// The text of one script, module or command-line snippet, with its name as shown in diagnostics
// ("box.fish", "<command line>", "<input>"). Immutable once made.
class SourceFile {
 public:
  SourceFile(std::string name, std::string text);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  std::size_t line_count() const { return line_starts_.size(); }
  // The text of line `line` (1-based) without its end-of-line characters; empty when out of range.
  std::string_view line(std::size_t line) const;
  // The position of byte offset `byte` (clamped to the end of the text).
  SourcePosition position_at(std::size_t byte) const;

 private:
  std::string name_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
};

using SourceFilePtr = std::shared_ptr<const SourceFile>;

SourceFilePtr make_source(std::string name, std::string text);

// A half-open span [begin, end) of one source file. A default range (no file) means "no position".
struct SourceRange {
  SourceFilePtr file;
  SourcePosition begin;
  SourcePosition end;

  bool valid() const { return file != nullptr; }
  // The covered text (empty for an invalid range).
  std::string_view text() const;
};

// The range covering both `first` and `last` (which must be in the same file, first before last).
SourceRange span(const SourceRange& first, const SourceRange& last);

// `text` on one line: every run of blanks and newlines becomes one space (labels of expressions
// that span lines, in records and report tables).
std::string one_line(std::string_view text);

// The range of bytes [begin, end) of `file`.
SourceRange range_of(const SourceFilePtr& file, std::size_t begin, std::size_t end);

}  // namespace fishbone::lang
