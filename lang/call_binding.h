#pragma once
// Matching the arguments of a call to the parameters of what is called: positional arguments
// fill parameters in order, named ones by name. Shared by the checker (against builtin
// signatures and fn definitions, before anything runs) and the evaluator (for every call), so
// both report the same errors with the same texts.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/source.h"

namespace fishbone::lang {

struct SignatureParameter {
  std::string name;
  bool required = true;  // no default and not optional
  bool rest = false;     // takes every remaining positional argument
};

struct CallArgument {
  std::optional<std::string> name;  // named argument
  SourceRange name_range;
  SourceRange value_range;
};

struct CallProblem {
  SourceRange range;
  std::string message;
};

struct CallBinding {
  // For each parameter, the indices of the arguments bound to it (several for a rest parameter,
  // none when it is left to its default).
  std::vector<std::vector<std::size_t>> arguments;
  std::vector<CallProblem> problems;  // empty when the call matches
};

// `callee` names what is called in messages ("'cut'"); `callee_range` is where missing
// arguments are reported.
CallBinding bind_call(std::string_view callee, const std::vector<SignatureParameter>& parameters,
                      const std::vector<CallArgument>& arguments, const SourceRange& callee_range);

}  // namespace fishbone::lang
