#include "lang/source.h"

#include <algorithm>

namespace fishbone::lang {

SourceFile::SourceFile(std::string name, std::string text)
    : name_(std::move(name)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
}

std::string_view SourceFile::line(std::size_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  const std::size_t begin = line_starts_[line - 1];
  std::size_t end = line < line_starts_.size() ? line_starts_[line] - 1 : text_.size();
  if (end > begin && text_[end - 1] == '\r') --end;
  return std::string_view(text_).substr(begin, end - begin);
}

SourcePosition SourceFile::position_at(std::size_t byte) const {
  byte = std::min(byte, text_.size());
  // The last line start at or before `byte`.
  const auto next = std::upper_bound(line_starts_.begin(), line_starts_.end(), byte);
  const auto index = static_cast<std::size_t>(next - line_starts_.begin()) - 1;
  return SourcePosition{byte, index + 1, byte - line_starts_[index] + 1};
}

SourceFilePtr make_source(std::string name, std::string text) {
  return std::make_shared<const SourceFile>(std::move(name), std::move(text));
}

std::string_view SourceRange::text() const {
  if (!file || end.byte < begin.byte) return {};
  return std::string_view(file->text()).substr(begin.byte, end.byte - begin.byte);
}

SourceRange span(const SourceRange& first, const SourceRange& last) {
  if (!first.valid()) return last;
  if (!last.valid() || last.file != first.file) return first;
  return SourceRange{first.file, first.begin, last.end};
}

std::string one_line(std::string_view text) {
  std::string line;
  for (const char c : text) {
    const bool blank = c == ' ' || c == '\t' || c == '\n' || c == '\r';
    if (blank && (line.empty() || line.back() == ' ')) continue;
    line += blank ? ' ' : c;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

SourceRange range_of(const SourceFilePtr& file, std::size_t begin, std::size_t end) {
  return SourceRange{file, file->position_at(begin), file->position_at(end)};
}

}  // namespace fishbone::lang
