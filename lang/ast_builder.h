#pragma once
// Internal to the parser: turns a parse tree (parse_tree.h) into AST nodes (ast.h). Literal values
// are decoded here (numbers, string escapes); constructs the grammar accepts but the language
// does not (`(a,)`, a record with a field twice, an AST deeper than the limit) throw BuildError.

#include <cstddef>
#include <string>

#include "lang/ast.h"
#include "lang/parse_tree.h"
#include "lang/source.h"

namespace fishbone::lang {

struct BuildError {
  SourceRange range;
  std::string message;
};

class AstBuilder {
 public:
  AstBuilder(SourceFilePtr file, std::size_t max_depth)
      : file_(std::move(file)), max_depth_(max_depth) {}

  // `node` is the child of a statement_line root. Throws BuildError.
  StatementPtr statement(const parse_tree::Node& node) const;
  // `node` is any expression node. Throws BuildError.
  ExprPtr expression(const parse_tree::Node& node) const;

 private:
  struct Built {
    ExprPtr expr;
    std::size_t depth = 1;
  };
  using Node = parse_tree::Node;

  SourceRange range(const Node& node) const;
  Identifier identifier(const Node& node) const;
  Built make(ExprNode node, SourceRange range, std::size_t child_depth) const;

  Built build(const Node& node) const;
  Built number(const Node& node) const;
  Built string(const Node& node) const;
  Built parenthesized(const Node& node) const;
  Built list(const Node& node) const;
  Built record(const Node& node) const;
  Built postfix(const Node& node) const;
  Built prefix_chain(const Node& node, UnaryOp op) const;
  Built binary_chain(const Node& node) const;
  Built uniform_chain(const Node& node, BinaryOp op) const;
  Built comparison(const Node& node) const;
  Built lambda(const Node& node) const;
  Built conditional(const Node& node) const;
  Built let(const Node& node) const;
  std::vector<Argument> arguments(const Node& node, std::size_t& depth) const;

  StatementPtr fn_statement(const Node& node) const;
  std::string string_value(const Node& node) const;

  SourceFilePtr file_;
  std::size_t max_depth_;
};

}  // namespace fishbone::lang
