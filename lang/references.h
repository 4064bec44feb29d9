#pragma once
// The names an expression refers to that are not its own lambda parameters: what it depends on
// at the top level (bindings, params, fns, builtins). A name is looked up in one of two roles:
// as the callee of a call (`crest()`) or as a value (`from = crest`); see program.h.

#include <string>
#include <vector>

#include "lang/ast.h"

namespace fishbone::lang {

enum class NameRole { value, call };

struct Reference {
  std::string name;
  NameRole role = NameRole::value;
  SourceRange range;
};

// Every free name of `expr`, in source order; `locals` are names bound around it (parameters of
// the fn whose body it is). A parameter's default sees the parameters before it.
std::vector<Reference> free_references(const Expr& expr,
                                       const std::vector<std::string>& locals = {});

}  // namespace fishbone::lang
