#include "lang/ast_builder.h"

#include <algorithm>
#include <charconv>
#include <set>

#include <fmt/format.h>

namespace fishbone::lang {
namespace {

using parse_tree::Kind;

BinaryOp binary_op(Kind kind) {
  switch (kind) {
    case Kind::add:
      return BinaryOp::add;
    case Kind::subtract:
      return BinaryOp::subtract;
    case Kind::multiply:
      return BinaryOp::multiply;
    case Kind::divide:
      return BinaryOp::divide;
    case Kind::remainder:
      return BinaryOp::remainder;
    case Kind::equal:
      return BinaryOp::equal;
    case Kind::not_equal:
      return BinaryOp::not_equal;
    case Kind::less:
      return BinaryOp::less;
    case Kind::less_equal:
      return BinaryOp::less_equal;
    case Kind::greater:
      return BinaryOp::greater;
    case Kind::greater_equal:
      return BinaryOp::greater_equal;
    default:
      return BinaryOp::add;
  }
}

void append_utf8(std::string& out, std::uint32_t code_point) {
  if (code_point < 0x80) {
    out += static_cast<char>(code_point);
  } else if (code_point < 0x800) {
    out += static_cast<char>(0xC0 | (code_point >> 6));
    out += static_cast<char>(0x80 | (code_point & 0x3F));
  } else if (code_point < 0x10000) {
    out += static_cast<char>(0xE0 | (code_point >> 12));
    out += static_cast<char>(0x80 | ((code_point >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code_point & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code_point >> 18));
    out += static_cast<char>(0x80 | ((code_point >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code_point >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code_point & 0x3F));
  }
}

char simple_escape(char code) {
  switch (code) {
    case 'n':
      return '\n';
    case 't':
      return '\t';
    case 'r':
      return '\r';
    case '0':
      return '\0';
    default:
      return code;  // '\\' and '"'
  }
}

}  // namespace

SourceRange AstBuilder::range(const Node& node) const {
  return SourceRange{file_,
                     {node.m_begin.byte, node.m_begin.line, node.m_begin.column},
                     {node.m_end.byte, node.m_end.line, node.m_end.column}};
}

Identifier AstBuilder::identifier(const Node& node) const {
  return Identifier{node.string(), range(node)};
}

AstBuilder::Built AstBuilder::make(ExprNode node, SourceRange where,
                                   std::size_t child_depth) const {
  if (child_depth + 1 > max_depth_) {
    throw BuildError{where,
                     fmt::format("expression too complex (more than {} levels deep)", max_depth_)};
  }
  return Built{make_expr(std::move(node), std::move(where)), child_depth + 1};
}

ExprPtr AstBuilder::expression(const Node& node) const {
  return build(node).expr;
}

AstBuilder::Built AstBuilder::build(const Node& node) const {
  switch (node.kind) {
    case Kind::number:
      return number(node);
    case Kind::string_literal:
      return string(node);
    case Kind::true_literal:
      return make(BoolLiteral{true}, range(node), 0);
    case Kind::false_literal:
      return make(BoolLiteral{false}, range(node), 0);
    case Kind::name:
      return make(NameRef{node.string()}, range(node), 0);
    case Kind::parenthesized:
      return parenthesized(node);
    case Kind::list_literal:
      return list(node);
    case Kind::record_literal:
      return record(node);
    case Kind::postfix:
      return postfix(node);
    case Kind::unary:
      return prefix_chain(node, UnaryOp::negate);
    case Kind::negation:
      return prefix_chain(node, UnaryOp::logical_not);
    case Kind::product:
    case Kind::sum:
      return binary_chain(node);
    case Kind::comparison:
      return comparison(node);
    case Kind::conjunction:
      return uniform_chain(node, BinaryOp::logical_and);
    case Kind::disjunction:
      return uniform_chain(node, BinaryOp::logical_or);
    case Kind::lambda:
      return lambda(node);
    case Kind::if_expression:
      return conditional(node);
    case Kind::let_expression:
      return let(node);
    default:
      throw BuildError{range(node), "internal error: unexpected parse-tree node"};
  }
}

AstBuilder::Built AstBuilder::number(const Node& node) const {
  const std::string_view text = node.string_view();
  double value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    throw BuildError{range(node), fmt::format("number '{}' is out of range", text)};
  }
  return make(NumberLiteral{value}, range(node), 0);
}

std::string AstBuilder::string_value(const Node& node) const {
  const std::string_view quoted = node.string_view();
  std::string out;
  for (std::size_t i = 1; i + 1 < quoted.size(); ++i) {
    if (quoted[i] != '\\') {
      out += quoted[i];
      continue;
    }
    const std::size_t escape = i++;
    if (quoted[i] != 'u') {
      out += simple_escape(quoted[i]);
      continue;
    }
    const std::size_t close = quoted.find('}', i);
    std::uint32_t code_point = 0;
    std::from_chars(quoted.data() + i + 2, quoted.data() + close, code_point, 16);
    if (code_point > 0x10FFFF || (code_point >= 0xD800 && code_point <= 0xDFFF)) {
      const std::size_t base = node.m_begin.byte;
      throw BuildError{range_of(file_, base + escape, base + close + 1),
                       fmt::format("\\u{{{:X}}} is not a Unicode code point", code_point)};
    }
    append_utf8(out, code_point);
    i = close;
  }
  return out;
}

AstBuilder::Built AstBuilder::string(const Node& node) const {
  return make(StringLiteral{string_value(node)}, range(node), 0);
}

AstBuilder::Built AstBuilder::parenthesized(const Node& node) const {
  if (node.children.size() == 1) return build(*node.children.front());  // (e) is grouping
  std::vector<ExprPtr> components;
  std::size_t depth = 0;
  Built first = build(*node.children[0]);
  components.push_back(first.expr);
  depth = first.depth;
  for (const auto& child : node.children[1]->children) {
    Built component = build(*child);
    depth = std::max(depth, component.depth);
    components.push_back(component.expr);
  }
  if (components.size() < 2) {
    throw BuildError{range(node), "a vector needs at least 2 components; write (x) for grouping"};
  }
  return make(VectorExpr{std::move(components)}, range(node), depth);
}

AstBuilder::Built AstBuilder::list(const Node& node) const {
  std::vector<ExprPtr> elements;
  std::size_t depth = 0;
  for (const auto& child : node.children) {
    Built element = build(*child);
    depth = std::max(depth, element.depth);
    elements.push_back(element.expr);
  }
  return make(ListExpr{std::move(elements)}, range(node), depth);
}

AstBuilder::Built AstBuilder::record(const Node& node) const {
  std::vector<RecordField> fields;
  std::set<std::string> seen;
  std::size_t depth = 0;
  for (const auto& field : node.children) {
    Identifier name = identifier(*field->children[0]);
    if (!seen.insert(name.name).second) {
      throw BuildError{name.range,
                       fmt::format("field '{}' appears twice in the record", name.name)};
    }
    Built value = build(*field->children[1]);
    depth = std::max(depth, value.depth);
    fields.push_back(RecordField{std::move(name), value.expr});
  }
  return make(RecordExpr{std::move(fields)}, range(node), depth);
}

std::vector<Argument> AstBuilder::arguments(const Node& node, std::size_t& depth) const {
  std::vector<Argument> arguments;
  for (const auto& child : node.children) {
    const bool named = child->kind == Kind::named_argument;
    Built value = build(named ? *child->children[1] : *child);
    depth = std::max(depth, value.depth);
    Argument argument{std::nullopt, value.expr};
    if (named) argument.name = identifier(*child->children[0]);
    arguments.push_back(std::move(argument));
  }
  return arguments;
}

AstBuilder::Built AstBuilder::postfix(const Node& node) const {
  Built current = build(*node.children.front());
  for (std::size_t i = 1; i < node.children.size(); ++i) {
    const Node& suffix = *node.children[i];
    const SourceRange where = span(range(node), range(suffix));
    std::size_t depth = current.depth;
    if (suffix.kind == Kind::call_arguments) {
      std::vector<Argument> arguments = this->arguments(suffix, depth);
      current = make(CallExpr{current.expr, std::move(arguments)}, where, depth);
    } else if (suffix.kind == Kind::index_suffix) {
      Built index = build(*suffix.children.front());
      current = make(IndexExpr{current.expr, index.expr}, where, std::max(depth, index.depth));
    } else {
      current = make(FieldExpr{current.expr, identifier(suffix)}, where, depth);
    }
  }
  return current;
}

AstBuilder::Built AstBuilder::prefix_chain(const Node& node, UnaryOp op) const {
  Built current = build(*node.children.back());
  for (std::size_t i = node.children.size() - 1; i-- > 0;) {
    const SourceRange where = span(range(*node.children[i]), current.expr->range);
    current = make(UnaryExpr{op, current.expr}, where, current.depth);
  }
  return current;
}

AstBuilder::Built AstBuilder::binary_chain(const Node& node) const {
  Built current = build(*node.children.front());
  for (std::size_t i = 1; i + 1 < node.children.size(); i += 2) {
    Built right = build(*node.children[i + 1]);
    const SourceRange where = span(current.expr->range, right.expr->range);
    current = make(BinaryExpr{binary_op(node.children[i]->kind), current.expr, right.expr}, where,
                   std::max(current.depth, right.depth));
  }
  return current;
}

AstBuilder::Built AstBuilder::uniform_chain(const Node& node, BinaryOp op) const {
  Built current = build(*node.children.front());
  for (std::size_t i = 1; i < node.children.size(); ++i) {
    Built right = build(*node.children[i]);
    const SourceRange where = span(current.expr->range, right.expr->range);
    current =
        make(BinaryExpr{op, current.expr, right.expr}, where, std::max(current.depth, right.depth));
  }
  return current;
}

AstBuilder::Built AstBuilder::comparison(const Node& node) const {
  Built left = build(*node.children[0]);
  Built right = build(*node.children[2]);
  return make(BinaryExpr{binary_op(node.children[1]->kind), left.expr, right.expr}, range(node),
              std::max(left.depth, right.depth));
}

AstBuilder::Built AstBuilder::lambda(const Node& node) const {
  std::vector<Parameter> parameters;
  for (std::size_t i = 0; i + 1 < node.children.size(); ++i) {
    parameters.push_back(Parameter{identifier(*node.children[i]), nullptr});
  }
  Built body = build(*node.children.back());
  return make(LambdaExpr{std::move(parameters), body.expr}, range(node), body.depth);
}

AstBuilder::Built AstBuilder::conditional(const Node& node) const {
  Built condition = build(*node.children[0]);
  Built then_branch = build(*node.children[1]);
  Built else_branch = build(*node.children[2]);
  const std::size_t depth = std::max({condition.depth, then_branch.depth, else_branch.depth});
  return make(IfExpr{condition.expr, then_branch.expr, else_branch.expr}, range(node), depth);
}

AstBuilder::Built AstBuilder::let(const Node& node) const {
  std::vector<LetBinding> bindings;
  std::size_t depth = 0;
  for (std::size_t i = 0; i + 1 < node.children.size(); ++i) {
    const Node& binding = *node.children[i];
    Built value = build(*binding.children[1]);
    depth = std::max(depth, value.depth);
    bindings.push_back(LetBinding{identifier(*binding.children[0]), value.expr});
  }
  Built body = build(*node.children.back());
  return make(LetExpr{std::move(bindings), body.expr}, range(node), std::max(depth, body.depth));
}

StatementPtr AstBuilder::fn_statement(const Node& node) const {
  std::vector<Parameter> parameters;
  std::size_t depth = 0;
  for (std::size_t i = 1; i + 1 < node.children.size(); ++i) {
    const Node& parameter = *node.children[i];
    Parameter declared{identifier(*parameter.children[0]), nullptr};
    if (parameter.children.size() > 1) {
      Built default_value = build(*parameter.children[1]);
      depth = std::max(depth, default_value.depth);
      declared.default_value = default_value.expr;
    }
    parameters.push_back(std::move(declared));
  }
  Built body = build(*node.children.back());
  Built function =
      make(LambdaExpr{std::move(parameters), body.expr}, range(node), std::max(depth, body.depth));
  FnStatement fn{identifier(*node.children[0]), function.expr};
  return std::make_shared<const Statement>(Statement{std::move(fn), range(node)});
}

StatementPtr AstBuilder::statement(const Node& node) const {
  const auto& children = node.children;
  auto make_statement = [&](StatementNode statement) {
    return std::make_shared<const Statement>(Statement{std::move(statement), range(node)});
  };
  switch (node.kind) {
    case Kind::use_statement:
      return make_statement(UseStatement{string_value(*children[0]), range(*children[0])});
    case Kind::param_statement:
    case Kind::binding:
      return make_statement(BindingStatement{identifier(*children[0]), expression(*children[1]),
                                             node.kind == Kind::param_statement});
    case Kind::fn_statement:
      return fn_statement(node);
    case Kind::save_statement:
      return make_statement(SaveStatement{expression(*children[0]), expression(*children[1])});
    case Kind::render_statement:
      return make_statement(RenderStatement{expression(*children[0]), expression(*children[1])});
    case Kind::report_statement: {
      ReportStatement report;
      for (const auto& child : children) report.values.push_back(expression(*child));
      return make_statement(std::move(report));
    }
    default:
      throw BuildError{range(node), "internal error: unexpected statement node"};
  }
}

}  // namespace fishbone::lang
