#pragma once
// The abstract syntax tree of a .fish script: plain data with source ranges. Nodes never evaluate
// themselves; the checker (checker.h) and the evaluator (evaluator.h) are separate passes over it.
// Nodes are immutable once built and shared (closures keep the body they run alive).

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "lang/source.h"

namespace fishbone::lang {

struct Expr;
using ExprPtr = std::shared_ptr<const Expr>;

// A name as written, with its position (binding names, parameter names, argument names, fields).
struct Identifier {
  std::string name;
  SourceRange range;
};

enum class UnaryOp { negate, logical_not };

enum class BinaryOp {
  add,
  subtract,
  multiply,
  divide,
  remainder,
  equal,
  not_equal,
  less,
  less_equal,
  greater,
  greater_equal,
  logical_and,
  logical_or,
};

// The operator as written ("+", "<=", "and").
const char* operator_text(UnaryOp op);
const char* operator_text(BinaryOp op);

struct NumberLiteral {
  double value = 0;
};
struct StringLiteral {
  std::string value;
};  // escapes already resolved
struct BoolLiteral {
  bool value = false;
};
struct NameRef {
  std::string name;
};
struct VectorExpr {
  std::vector<ExprPtr> components;
};  // (x, y, z): two or more
struct ListExpr {
  std::vector<ExprPtr> elements;
};  // [a, b]
struct RecordField {
  Identifier name;
  ExprPtr value;
};
struct RecordExpr {
  std::vector<RecordField> fields;
};  // {a = 1, b = 2}, insertion order
struct UnaryExpr {
  UnaryOp op;
  ExprPtr operand;
};
struct BinaryExpr {
  BinaryOp op;
  ExprPtr left;
  ExprPtr right;
};
struct IfExpr {
  ExprPtr condition;
  ExprPtr then_branch;
  ExprPtr else_branch;
};

// An argument of a call: positional when `name` is empty, named (`count = 60`) otherwise.
struct Argument {
  std::optional<Identifier> name;
  ExprPtr value;
};
struct CallExpr {
  ExprPtr callee;
  std::vector<Argument> arguments;
};
struct IndexExpr {
  ExprPtr target;
  ExprPtr index;
};  // xs[i]
struct FieldExpr {
  ExprPtr target;
  Identifier field;
};  // r.field

// A parameter of a fn or lambda; `default_value` is null for a required parameter.
struct Parameter {
  Identifier name;
  ExprPtr default_value;
};
// `x => body`, `(a, b) => body`; also the function of a `fn` statement (with defaults).
struct LambdaExpr {
  std::vector<Parameter> parameters;
  ExprPtr body;
};

// `let a = 1, b = a + 1 in body`: local bindings, each seeing the ones before it.
struct LetBinding {
  Identifier name;
  ExprPtr value;
};
struct LetExpr {
  std::vector<LetBinding> bindings;
  ExprPtr body;
};

using ExprNode = std::variant<NumberLiteral, StringLiteral, BoolLiteral, NameRef, VectorExpr,
                              ListExpr, RecordExpr, UnaryExpr, BinaryExpr, IfExpr, CallExpr,
                              IndexExpr, FieldExpr, LambdaExpr, LetExpr>;

struct Expr {
  ExprNode node;
  SourceRange range;
};

ExprPtr make_expr(ExprNode node, SourceRange range);

// A fully parenthesised prefix form of the tree, for tests and debugging:
// `1 + 2 * x` -> "(+ 1 (* 2 x))", `f(a, n = 2)` -> "(call f a n=2)".
std::string dump(const Expr& expr);

// ---- Statements

struct UseStatement {
  std::string module;
  SourceRange module_range;
};  // use "profiles"
// `name = value`, or `param name = value` when `is_param`.
struct BindingStatement {
  Identifier name;
  ExprPtr value;
  bool is_param = false;
};
// fn name(a, b = 1) = body; `function` holds a LambdaExpr.
struct FnStatement {
  Identifier name;
  ExprPtr function;
};
struct SaveStatement {
  ExprPtr value;
  ExprPtr path;
};  // save VALUE to PATH
struct RenderStatement {
  ExprPtr value;
  ExprPtr path;
};  // render VALUE to PATH
struct ReportStatement {
  std::vector<ExprPtr> values;
};  // report A, B, ...

using StatementNode = std::variant<UseStatement, BindingStatement, FnStatement, SaveStatement,
                                   RenderStatement, ReportStatement>;

struct Statement {
  StatementNode node;
  SourceRange range;
};
using StatementPtr = std::shared_ptr<const Statement>;

// True for save, render and report.
bool is_effect(const Statement& statement);
// "save", "render", "report", "use", "fn", "param" or "binding".
const char* statement_keyword(const Statement& statement);

// A parsed script or module: its source and its statements in source order.
struct Script {
  SourceFilePtr file;
  std::vector<StatementPtr> statements;
};

}  // namespace fishbone::lang
