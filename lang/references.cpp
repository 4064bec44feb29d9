#include "lang/references.h"

#include <algorithm>

namespace fishbone::lang {
namespace {

class Collector {
 public:
  explicit Collector(std::vector<std::string> locals) : scope_(std::move(locals)) {}

  void walk(const Expr& expr, NameRole role = NameRole::value) {
    std::visit([&](const auto& node) { visit(node, expr, role); }, expr.node);
  }

  std::vector<Reference> references;

 private:
  bool is_local(const std::string& name) const {
    return std::find(scope_.begin(), scope_.end(), name) != scope_.end();
  }

  void visit(const NumberLiteral&, const Expr&, NameRole) {}
  void visit(const StringLiteral&, const Expr&, NameRole) {}
  void visit(const BoolLiteral&, const Expr&, NameRole) {}
  void visit(const NameRef& name, const Expr& expr, NameRole role) {
    if (!is_local(name.name)) references.push_back({name.name, role, expr.range});
  }
  void visit(const VectorExpr& vector, const Expr&, NameRole) {
    for (const auto& component : vector.components) walk(*component);
  }
  void visit(const ListExpr& list, const Expr&, NameRole) {
    for (const auto& element : list.elements) walk(*element);
  }
  void visit(const RecordExpr& record, const Expr&, NameRole) {
    for (const auto& field : record.fields) walk(*field.value);
  }
  void visit(const UnaryExpr& unary, const Expr&, NameRole) { walk(*unary.operand); }
  void visit(const BinaryExpr& binary, const Expr&, NameRole) {
    walk(*binary.left);
    walk(*binary.right);
  }
  void visit(const IfExpr& conditional, const Expr&, NameRole) {
    walk(*conditional.condition);
    walk(*conditional.then_branch);
    walk(*conditional.else_branch);
  }
  void visit(const CallExpr& call, const Expr&, NameRole) {
    walk(*call.callee, NameRole::call);
    for (const auto& argument : call.arguments) walk(*argument.value);
  }
  void visit(const IndexExpr& index, const Expr&, NameRole) {
    walk(*index.target);
    walk(*index.index);
  }
  void visit(const FieldExpr& field, const Expr&, NameRole) { walk(*field.target); }
  void visit(const LambdaExpr& lambda, const Expr&, NameRole) {
    const std::size_t outer = scope_.size();
    for (const auto& parameter : lambda.parameters) {
      if (parameter.default_value) walk(*parameter.default_value);
      scope_.push_back(parameter.name.name);
    }
    walk(*lambda.body);
    scope_.resize(outer);
  }
  void visit(const LetExpr& let, const Expr&, NameRole) {
    const std::size_t outer = scope_.size();
    for (const auto& binding : let.bindings) {
      walk(*binding.value);
      scope_.push_back(binding.name.name);
    }
    walk(*let.body);
    scope_.resize(outer);
  }

  std::vector<std::string> scope_;
};

}  // namespace

std::vector<Reference> free_references(const Expr& expr, const std::vector<std::string>& locals) {
  Collector collector(locals);
  collector.walk(expr);
  return std::move(collector.references);
}

}  // namespace fishbone::lang
