#include "lang/ast.h"

#include <fmt/format.h>

namespace fishbone::lang {

const char* operator_text(UnaryOp op) {
  return op == UnaryOp::negate ? "-" : "not";
}

const char* operator_text(BinaryOp op) {
  switch (op) {
    case BinaryOp::add:
      return "+";
    case BinaryOp::subtract:
      return "-";
    case BinaryOp::multiply:
      return "*";
    case BinaryOp::divide:
      return "/";
    case BinaryOp::remainder:
      return "%";
    case BinaryOp::equal:
      return "==";
    case BinaryOp::not_equal:
      return "!=";
    case BinaryOp::less:
      return "<";
    case BinaryOp::less_equal:
      return "<=";
    case BinaryOp::greater:
      return ">";
    case BinaryOp::greater_equal:
      return ">=";
    case BinaryOp::logical_and:
      return "and";
    case BinaryOp::logical_or:
      return "or";
  }
  return "?";
}

ExprPtr make_expr(ExprNode node, SourceRange range) {
  return std::make_shared<const Expr>(Expr{std::move(node), std::move(range)});
}

namespace {

std::string join_dumps(const std::vector<ExprPtr>& exprs) {
  std::string text;
  for (const auto& expr : exprs) {
    text += ' ';
    text += dump(*expr);
  }
  return text;
}

struct Dumper {
  std::string operator()(const NumberLiteral& n) const { return fmt::format("{}", n.value); }
  std::string operator()(const StringLiteral& s) const { return fmt::format("\"{}\"", s.value); }
  std::string operator()(const BoolLiteral& b) const { return b.value ? "true" : "false"; }
  std::string operator()(const NameRef& n) const { return n.name; }
  std::string operator()(const VectorExpr& v) const {
    return fmt::format("(vector{})", join_dumps(v.components));
  }
  std::string operator()(const ListExpr& l) const {
    return fmt::format("(list{})", join_dumps(l.elements));
  }
  std::string operator()(const RecordExpr& r) const {
    std::string text = "(record";
    for (const auto& field : r.fields)
      text += fmt::format(" {}={}", field.name.name, dump(*field.value));
    return text + ")";
  }
  std::string operator()(const UnaryExpr& u) const {
    return fmt::format("({} {})", u.op == UnaryOp::negate ? "neg" : "not", dump(*u.operand));
  }
  std::string operator()(const BinaryExpr& b) const {
    return fmt::format("({} {} {})", operator_text(b.op), dump(*b.left), dump(*b.right));
  }
  std::string operator()(const IfExpr& i) const {
    return fmt::format("(if {} {} {})", dump(*i.condition), dump(*i.then_branch),
                       dump(*i.else_branch));
  }
  std::string operator()(const CallExpr& c) const {
    std::string text = fmt::format("(call {}", dump(*c.callee));
    for (const auto& argument : c.arguments) {
      text += ' ';
      if (argument.name) text += fmt::format("{}=", argument.name->name);
      text += dump(*argument.value);
    }
    return text + ")";
  }
  std::string operator()(const IndexExpr& i) const {
    return fmt::format("(index {} {})", dump(*i.target), dump(*i.index));
  }
  std::string operator()(const FieldExpr& f) const {
    return fmt::format("(. {} {})", dump(*f.target), f.field.name);
  }
  std::string operator()(const LambdaExpr& l) const {
    std::string parameters;
    for (const auto& parameter : l.parameters) {
      if (!parameters.empty()) parameters += " ";
      parameters += parameter.name.name;
      if (parameter.default_value) parameters += fmt::format("={}", dump(*parameter.default_value));
    }
    return fmt::format("(fn ({}) {})", parameters, dump(*l.body));
  }
  std::string operator()(const LetExpr& l) const {
    std::string text = "(let";
    for (const auto& binding : l.bindings)
      text += fmt::format(" ({} {})", binding.name.name, dump(*binding.value));
    return text + fmt::format(" {})", dump(*l.body));
  }
};

}  // namespace

std::string dump(const Expr& expr) {
  return std::visit(Dumper{}, expr.node);
}

bool is_effect(const Statement& statement) {
  return std::holds_alternative<SaveStatement>(statement.node) ||
         std::holds_alternative<RenderStatement>(statement.node) ||
         std::holds_alternative<ReportStatement>(statement.node);
}

const char* statement_keyword(const Statement& statement) {
  struct Keyword {
    const char* operator()(const UseStatement&) const { return "use"; }
    const char* operator()(const BindingStatement& b) const {
      return b.is_param ? "param" : "binding";
    }
    const char* operator()(const FnStatement&) const { return "fn"; }
    const char* operator()(const SaveStatement&) const { return "save"; }
    const char* operator()(const RenderStatement&) const { return "render"; }
    const char* operator()(const ReportStatement&) const { return "report"; }
  };
  return std::visit(Keyword{}, statement.node);
}

}  // namespace fishbone::lang
