#include "lang/diagnostics.h"

#include <algorithm>
#include <cctype>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace fishbone::lang {
namespace {

bool is_continuation_byte(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// Blanks that line up with `prefix` on a terminal: tabs stay tabs, one space per UTF-8 character.
std::string blank_like(std::string_view prefix) {
  std::string blank;
  for (const char c : prefix) {
    if (c == '\t') {
      blank += '\t';
    } else if (!is_continuation_byte(c)) {
      blank += ' ';
    }
  }
  return blank;
}

std::size_t character_count(std::string_view text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return !is_continuation_byte(c); }));
}

std::string caret_line(std::string_view line, const SourceRange& range) {
  const std::size_t start = std::min(range.begin.column - 1, line.size());
  std::string caret = blank_like(line.substr(0, start)) + '^';
  std::size_t stop = line.size();
  if (range.end.line == range.begin.line) stop = std::min(range.end.column - 1, line.size());
  if (stop > start + 1) {
    const std::size_t underlined = character_count(line.substr(start, stop - start));
    if (underlined > 1) caret += std::string(underlined - 1, '~');
  }
  return caret;
}

}  // namespace

void Diagnostics::error(SourceRange range, std::string message) {
  add({Severity::error, std::move(range), std::move(message), {}, {}});
}

void Diagnostics::warning(SourceRange range, std::string message) {
  add({Severity::warning, std::move(range), std::move(message), {}, {}});
}

void Diagnostics::note(SourceRange range, std::string message) {
  add({Severity::note, std::move(range), std::move(message), {}, {}});
}

void Diagnostics::remark(SourceRange range, std::string message) {
  add({Severity::remark, std::move(range), std::move(message), {}, {}});
}

void Diagnostics::add(Diagnostic diagnostic) {
  entries_.push_back(std::move(diagnostic));
}

void Diagnostics::append(const Diagnostics& other) {
  entries_.insert(entries_.end(), other.entries_.begin(), other.entries_.end());
}

std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(
      std::count_if(entries_.begin(), entries_.end(),
                    [](const auto& d) { return d.severity == Severity::error; }));
}

std::size_t Diagnostics::warning_count() const {
  return static_cast<std::size_t>(
      std::count_if(entries_.begin(), entries_.end(),
                    [](const auto& d) { return d.severity == Severity::warning; }));
}

std::string Diagnostics::format() const {
  std::string text;
  for (const auto& diagnostic : entries_) text += format_diagnostic(diagnostic);
  return text;
}

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::error:
      return "error";
    case Severity::warning:
      return "warning";
    case Severity::note:
      return "note";
    case Severity::remark:
      return "remark";
  }
  return "error";
}

Diagnostics without_remarks(const Diagnostics& diagnostics) {
  Diagnostics kept;
  for (const auto& entry : diagnostics.entries())
    if (entry.severity != Severity::remark) kept.add(entry);
  return kept;
}

namespace {

bool same_site(const SourceRange& a, const SourceRange& b) {
  return a.file == b.file && a.begin.byte == b.begin.byte && a.end.byte == b.end.byte;
}

// The name a call's text starts with ("snap" of "snap(picked, ...)"), or "a call".
std::string called_name(const SourceRange& range) {
  const std::string_view text = range.text();
  std::size_t length = 0;
  while (length < text.size() &&
         (std::isalnum(static_cast<unsigned char>(text[length])) != 0 || text[length] == '_'))
    ++length;
  return length > 0 ? std::string(text.substr(0, length)) : std::string("a call");
}

}  // namespace

Diagnostics summarised(const Diagnostics& diagnostics) {
  const auto& entries = diagnostics.entries();
  // The warnings of each call site, in the order the sites first appear.
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Diagnostic& entry = entries[i];
    if (entry.severity != Severity::warning || !entry.call_site.valid()) continue;
    const auto group = std::find_if(groups.begin(), groups.end(), [&](const auto& members) {
      return same_site(entries[members.front()].call_site, entry.call_site);
    });
    if (group == groups.end())
      groups.push_back({i});
    else
      group->push_back(i);
  }
  Diagnostics result;
  bool skipping_notes = false;  // the notes of a summarised warning go with it
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Diagnostic& entry = entries[i];
    if (entry.severity == Severity::note && skipping_notes) continue;
    skipping_notes = false;
    const auto group = std::find_if(groups.begin(), groups.end(), [&](const auto& members) {
      return std::find(members.begin(), members.end(), i) != members.end();
    });
    if (group == groups.end() || group->size() == 1) {
      result.add(entry);
      continue;
    }
    skipping_notes = true;
    if (group->front() != i) continue;
    // "3 from snap, 2 from offset", in the order each name first appears.
    std::vector<std::pair<std::string, std::size_t>> counts;
    for (const std::size_t member : *group) {
      const std::string name = called_name(entries[member].range);
      const auto count = std::find_if(counts.begin(), counts.end(),
                                      [&](const auto& c) { return c.first == name; });
      if (count == counts.end())
        counts.emplace_back(name, 1);
      else
        ++count->second;
    }
    std::string tally;
    for (const auto& [name, count] : counts)
      tally += fmt::format("{}{} from {}", tally.empty() ? "" : ", ", count, name);
    const std::string module = entry.range.valid() ? entry.range.file->name() : "a module";
    result.warning(entry.call_site,
                   fmt::format("{} warnings inside '{}' ({}): {}; the first: {}", group->size(),
                               entry.callee, module, tally, entry.message));
    result.note({}, "`fishbone run --all-warnings` lists each where it was raised");
  }
  return result;
}

std::string diagnostic_header(const Diagnostic& diagnostic) {
  if (!diagnostic.range.valid()) {
    return fmt::format("{}: {}", severity_name(diagnostic.severity), diagnostic.message);
  }
  const auto& begin = diagnostic.range.begin;
  return fmt::format("{}:{}:{}: {}: {}", diagnostic.range.file->name(), begin.line, begin.column,
                     severity_name(diagnostic.severity), diagnostic.message);
}

std::string format_diagnostic(const Diagnostic& diagnostic) {
  std::string text = diagnostic_header(diagnostic) + '\n';
  if (!diagnostic.range.valid()) return text;
  const std::string_view line = diagnostic.range.file->line(diagnostic.range.begin.line);
  text += std::string(line) + '\n';
  text += caret_line(line, diagnostic.range) + '\n';
  return text;
}

}  // namespace fishbone::lang
