#pragma once
// Internal to the parser: which grammar rules become parse-tree nodes (and of which kind), the
// parse-tree node type, and the PEGTL control that adds the nesting limit to the error messages
// of grammar.h. The AST builder (ast_builder.h) turns these nodes into AST nodes.

#include <cstddef>
#include <memory>
#include <type_traits>

#include <fmt/format.h>
#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/parse_tree.hpp>

#include "lang/grammar.h"

namespace fishbone::lang::parse_tree {

enum class Kind {
  none,
  // expressions
  number,
  string_literal,
  true_literal,
  false_literal,
  name,
  parenthesized,
  vector_tail,
  list_literal,
  record_literal,
  record_field,
  record_field_name,
  postfix,
  call_arguments,
  named_argument,
  argument_name,
  index_suffix,
  field_name,
  unary,
  negate,
  product,
  multiply,
  divide,
  remainder,
  sum,
  add,
  subtract,
  comparison,
  equal,
  not_equal,
  less,
  less_equal,
  greater,
  greater_equal,
  negation,
  logical_not,
  conjunction,
  disjunction,
  lambda,
  lambda_parameter,
  if_expression,
  let_expression,
  let_binding,
  let_name,
  expression,
  // statements
  use_statement,
  module_name,
  param_statement,
  param_name,
  fn_statement,
  fn_name,
  fn_parameter,
  parameter_name,
  save_statement,
  render_statement,
  report_statement,
  binding,
  binding_name,
};

// The node kind a rule produces; Kind::none rules leave no node (their children move up).
template <typename Rule>
inline constexpr Kind kind_of = Kind::none;

namespace g = fishbone::lang::grammar;
#define FISHBONE_NODE(rule, kind) \
  template <>                     \
  inline constexpr Kind kind_of<g::rule> = Kind::kind
FISHBONE_NODE(number, number);
FISHBONE_NODE(string_literal, string_literal);
FISHBONE_NODE(true_literal, true_literal);
FISHBONE_NODE(false_literal, false_literal);
FISHBONE_NODE(name, name);
FISHBONE_NODE(parenthesized, parenthesized);
FISHBONE_NODE(vector_tail, vector_tail);
FISHBONE_NODE(list_literal, list_literal);
FISHBONE_NODE(record_literal, record_literal);
FISHBONE_NODE(record_field, record_field);
FISHBONE_NODE(record_field_name, record_field_name);
FISHBONE_NODE(postfix, postfix);
FISHBONE_NODE(call_arguments, call_arguments);
FISHBONE_NODE(named_argument, named_argument);
FISHBONE_NODE(argument_name, argument_name);
FISHBONE_NODE(index_suffix, index_suffix);
FISHBONE_NODE(field_name, field_name);
FISHBONE_NODE(unary, unary);
FISHBONE_NODE(negate_operator, negate);
FISHBONE_NODE(product, product);
FISHBONE_NODE(multiply_operator, multiply);
FISHBONE_NODE(divide_operator, divide);
FISHBONE_NODE(remainder_operator, remainder);
FISHBONE_NODE(sum, sum);
FISHBONE_NODE(add_operator, add);
FISHBONE_NODE(subtract_operator, subtract);
FISHBONE_NODE(comparison, comparison);
FISHBONE_NODE(equal_operator, equal);
FISHBONE_NODE(not_equal_operator, not_equal);
FISHBONE_NODE(less_operator, less);
FISHBONE_NODE(less_equal_operator, less_equal);
FISHBONE_NODE(greater_operator, greater);
FISHBONE_NODE(greater_equal_operator, greater_equal);
FISHBONE_NODE(negation, negation);
FISHBONE_NODE(not_operator, logical_not);
FISHBONE_NODE(conjunction, conjunction);
FISHBONE_NODE(disjunction, disjunction);
FISHBONE_NODE(lambda, lambda);
FISHBONE_NODE(lambda_parameter, lambda_parameter);
FISHBONE_NODE(if_expression, if_expression);
FISHBONE_NODE(let_expression, let_expression);
FISHBONE_NODE(let_binding, let_binding);
FISHBONE_NODE(let_name, let_name);
FISHBONE_NODE(expression, expression);
FISHBONE_NODE(use_statement, use_statement);
FISHBONE_NODE(module_name, module_name);
FISHBONE_NODE(param_statement, param_statement);
FISHBONE_NODE(param_name, param_name);
FISHBONE_NODE(fn_statement, fn_statement);
FISHBONE_NODE(fn_name, fn_name);
FISHBONE_NODE(fn_parameter, fn_parameter);
FISHBONE_NODE(parameter_name, parameter_name);
FISHBONE_NODE(save_statement, save_statement);
FISHBONE_NODE(render_statement, render_statement);
FISHBONE_NODE(report_statement, report_statement);
FISHBONE_NODE(binding, binding);
FISHBONE_NODE(binding_name, binding_name);
#undef FISHBONE_NODE

// Operator chains (`a + b - c` is one sum node with five children) that collapse into their only
// child when no operator was written. `expression` always has one child; it is a node only so
// that the control below sees it (PEGTL's parse tree calls control hooks of selected rules only).
constexpr bool is_chain(Kind kind) {
  return kind == Kind::expression || kind == Kind::postfix || kind == Kind::unary ||
         kind == Kind::product || kind == Kind::sum || kind == Kind::comparison ||
         kind == Kind::negation || kind == Kind::conjunction || kind == Kind::disjunction;
}

struct Node : tao::pegtl::parse_tree::basic_node<Node> {
  Kind kind = Kind::none;

  template <typename Rule, typename ParseInput, typename... States>
  void start(const ParseInput& in, States&&... states) {
    basic_node<Node>::template start<Rule>(in, states...);
    kind = kind_of<Rule>;
  }
};

template <typename Rule>
struct selector : std::bool_constant<kind_of<Rule> != Kind::none> {
  template <typename... States>
  static void transform(std::unique_ptr<Node>& node, States&&...) {
    if (is_chain(node->kind) && node->children.size() == 1)
      node = std::move(node->children.front());
  }
};

struct ParserState {
  std::size_t max_nesting = 0;
  std::size_t nesting = 0;
};

// The error messages of grammar.h, plus the nesting limit: every recursion of the grammar goes
// through `expression`, so counting it bounds the parser's stack.
template <typename Rule>
struct control : tao::pegtl::must_if<g::errors>::control<Rule> {};

template <>
struct control<g::expression> : tao::pegtl::must_if<g::errors>::control<g::expression> {
  template <typename ParseInput>
  static void start(const ParseInput& in, ParserState& state) {
    if (++state.nesting > state.max_nesting) {
      throw tao::pegtl::parse_error(
          fmt::format("expression nested too deeply (the limit is {} levels)", state.max_nesting),
          in);
    }
  }
  template <typename ParseInput>
  static void success(const ParseInput&, ParserState& state) {
    --state.nesting;
  }
  template <typename ParseInput>
  static void failure(const ParseInput&, ParserState& state) {
    --state.nesting;
  }
};

}  // namespace fishbone::lang::parse_tree
