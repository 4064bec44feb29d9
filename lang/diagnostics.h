#pragma once
// Diagnostics are API: `file:line:col: error: message`, then the source line, then a caret under
// the span (`^~~~`), exactly as GCC and Clang print them. Tests pin the texts.
//
// A Diagnostics collector gathers every error, warning and note of one parse, check or run, in the
// order they were found; a note belongs to the error or warning before it. A remark stands alone:
// what a builtin did, when it is worth saying but nothing is wrong (clang's `remark:`; `snap`
// converged in 3 rounds); `--quiet` leaves remarks out.

#include <cstddef>
#include <string>
#include <vector>

#include "lang/source.h"

namespace fishbone::lang {

enum class Severity { error, warning, note, remark };

struct Diagnostic {
  Severity severity = Severity::error;
  SourceRange range;  // may be invalid: then the header has no position and no source line
  std::string message;
  // A warning raised by a call written in a module (a library's own snap inside `sharpen`): the
  // script's own call that led there, and the name of the function it called. Invalid otherwise.
  SourceRange call_site;
  std::string callee;
};

class Diagnostics {
 public:
  void error(SourceRange range, std::string message);
  void warning(SourceRange range, std::string message);
  void note(SourceRange range, std::string message);
  void remark(SourceRange range, std::string message);
  void add(Diagnostic diagnostic);
  void append(const Diagnostics& other);
  void clear() { entries_.clear(); }

  const std::vector<Diagnostic>& entries() const { return entries_; }
  bool empty() const { return entries_.empty(); }
  std::size_t error_count() const;
  std::size_t warning_count() const;
  bool has_errors() const { return error_count() > 0; }

  // Every entry formatted by format_diagnostic, in order.
  std::string format() const;

 private:
  std::vector<Diagnostic> entries_;
};

// "error", "warning", "note" or "remark".
const char* severity_name(Severity severity);

// `diagnostics` less its remarks (what `--quiet` prints).
Diagnostics without_remarks(const Diagnostics& diagnostics);

// `diagnostics` with the warnings raised inside modules summarised: the warnings (and their notes)
// that share a script call site become one warning there, "N warnings inside 'sharpen'
// (repair.fish): K from snap, ...; the first: ...", where the first of them stood; a call site
// with one warning keeps it as it is. As a compiler keeps its system headers' warnings to
// itself, the user sees what the call they wrote did, once (`fishbone run --all-warnings`
// prints each).
Diagnostics summarised(const Diagnostics& diagnostics);

// The first line of a diagnostic: "file:line:col: error: message" (no newline).
std::string diagnostic_header(const Diagnostic& diagnostic);

// The header, the source line and the caret line, each ending in '\n'. The caret line keeps the
// tabs of the source line so the caret lines up; a span that runs past its line is underlined to
// the end of that line.
std::string format_diagnostic(const Diagnostic& diagnostic);

}  // namespace fishbone::lang
