#include "lang/splitter.h"

namespace fishbone::lang {
namespace {

// Scans one statement from `begin`: tracks bracket depth, skips strings and comments, and stops
// at the first newline at depth 0 (or the end of the text).
class ChunkScanner {
 public:
  ChunkScanner(std::string_view text, std::size_t begin) : text_(text), i_(begin) {
    chunk_.begin = begin;
  }

  StatementChunk scan() {
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '\n' && open_.empty()) break;
      if (c == '"') {
        skip_string();
        continue;
      }
      if (c == '#') {
        skip_comment();
        continue;
      }
      if (c == '(' || c == '[' || c == '{') open_.push_back(i_);
      if ((c == ')' || c == ']' || c == '}') && !open_.empty()) open_.pop_back();
      ++i_;
    }
    chunk_.end = i_;
    if (!open_.empty()) chunk_.unclosed_bracket = open_.back();
    return chunk_;
  }

 private:
  void skip_string() {
    const std::size_t quote = i_++;
    while (i_ < text_.size() && text_[i_] != '"' && text_[i_] != '\n') {
      i_ += text_[i_] == '\\' && i_ + 1 < text_.size() && text_[i_ + 1] != '\n' ? 2 : 1;
    }
    if (i_ < text_.size() && text_[i_] == '"') {
      ++i_;
    } else if (!chunk_.unterminated_string) {
      chunk_.unterminated_string = quote;
    }
  }

  void skip_comment() {
    while (i_ < text_.size() && text_[i_] != '\n') ++i_;
  }

  std::string_view text_;
  std::size_t i_;
  std::vector<std::size_t> open_;  // offsets of the open brackets, innermost last
  StatementChunk chunk_;
};

}  // namespace

std::vector<StatementChunk> split_statements(std::string_view text) {
  std::vector<StatementChunk> chunks;
  std::size_t begin = 0;
  while (begin < text.size()) {
    chunks.push_back(ChunkScanner(text, begin).scan());
    begin = chunks.back().end + 1;  // past the newline
  }
  return chunks;
}

bool needs_continuation(std::string_view text) {
  std::size_t begin = 0;
  while (begin < text.size()) {
    const StatementChunk chunk = ChunkScanner(text, begin).scan();
    if (chunk.end >= text.size()) return chunk.unclosed_bracket.has_value();
    begin = chunk.end + 1;
  }
  return false;
}

}  // namespace fishbone::lang
