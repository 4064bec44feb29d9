#pragma once
// The exceptions of the language library.
//
// - ValueError: a Value was used as a kind it is not (Value::as_number on a string, a function
//   written as JSON). Thrown by value.h/json.h; inside a builtin it becomes an error at the call.
// - BuiltinError: thrown by a builtin to reject its arguments. With a parameter (by name or by
//   index) the error points at that argument in the script, otherwise at the call.
// - EvaluationError: an error of a running script, with its position and a call trace (notes).
//   A builtin that calls a fish function back (CallContext::call) lets it pass through.

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lang/diagnostics.h"
#include "lang/source.h"

namespace fishbone::lang {

class ValueError : public std::runtime_error {
 public:
  explicit ValueError(const std::string& message) : std::runtime_error(message) {}
};

class BuiltinError : public std::runtime_error {
 public:
  // An error at the call.
  explicit BuiltinError(const std::string& message) : std::runtime_error(message) {}
  // An error at the argument bound to the parameter `parameter`.
  BuiltinError(std::string parameter, const std::string& message)
      : std::runtime_error(message), parameter_(std::move(parameter)) {}
  // An error at the argument bound to the parameter with index `parameter_index` (0-based).
  BuiltinError(std::size_t parameter_index, const std::string& message)
      : std::runtime_error(message), parameter_index_(parameter_index) {}

  const std::optional<std::string>& parameter() const { return parameter_; }
  std::optional<std::size_t> parameter_index() const { return parameter_index_; }

 private:
  std::optional<std::string> parameter_;
  std::optional<std::size_t> parameter_index_;
};

class EvaluationError : public std::runtime_error {
 public:
  EvaluationError(SourceRange range, const std::string& message)
      : std::runtime_error(message), range_(std::move(range)) {}

  const SourceRange& range() const { return range_; }
  // Call-trace notes, innermost call first ("in fn 'f' called from here").
  const std::vector<Diagnostic>& notes() const { return notes_; }
  void add_note(SourceRange range, std::string message) {
    notes_.push_back({Severity::note, std::move(range), std::move(message), {}, {}});
  }
  // The error and its notes, appended to `diagnostics`.
  void report(Diagnostics& diagnostics) const {
    diagnostics.error(range_, what());
    for (const auto& note : notes_) diagnostics.add(note);
  }

 private:
  SourceRange range_;
  std::vector<Diagnostic> notes_;
};

}  // namespace fishbone::lang
