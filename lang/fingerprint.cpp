#include "lang/fingerprint.h"

#include <bit>
#include <cmath>

#include <fmt/format.h>

namespace fishbone::lang {
namespace {

std::uint64_t mix(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class StructureHasher {
 public:
  void hash(const Expr& expr) {
    hasher_.add(static_cast<std::uint64_t>(expr.node.index()));
    std::visit([&](const auto& node) { visit(node); }, expr.node);
  }
  Fingerprint finish() const { return hasher_.finish(); }

 private:
  void hash_all(const std::vector<ExprPtr>& exprs) {
    hasher_.add(exprs.size());
    for (const auto& expr : exprs) hash(*expr);
  }
  void visit(const NumberLiteral& n) { hasher_.add_number(n.value); }
  void visit(const StringLiteral& s) { hasher_.add(s.value); }
  void visit(const BoolLiteral& b) { hasher_.add(b.value ? 1u : 2u); }
  void visit(const NameRef& n) { hasher_.add(n.name); }
  void visit(const VectorExpr& v) { hash_all(v.components); }
  void visit(const ListExpr& l) { hash_all(l.elements); }
  void visit(const RecordExpr& r) {
    hasher_.add(r.fields.size());
    for (const auto& field : r.fields) {
      hasher_.add(field.name.name);
      hash(*field.value);
    }
  }
  void visit(const UnaryExpr& u) {
    hasher_.add(static_cast<std::uint64_t>(u.op));
    hash(*u.operand);
  }
  void visit(const BinaryExpr& b) {
    hasher_.add(static_cast<std::uint64_t>(b.op));
    hash(*b.left);
    hash(*b.right);
  }
  void visit(const IfExpr& i) {
    hash(*i.condition);
    hash(*i.then_branch);
    hash(*i.else_branch);
  }
  void visit(const CallExpr& c) {
    hash(*c.callee);
    hasher_.add(c.arguments.size());
    for (const auto& argument : c.arguments) {
      hasher_.add(argument.name ? argument.name->name : std::string_view("\x01positional"));
      hash(*argument.value);
    }
  }
  void visit(const IndexExpr& i) {
    hash(*i.target);
    hash(*i.index);
  }
  void visit(const FieldExpr& f) {
    hash(*f.target);
    hasher_.add(f.field.name);
  }
  void visit(const LambdaExpr& l) {
    hasher_.add(l.parameters.size());
    for (const auto& parameter : l.parameters) {
      hasher_.add(parameter.name.name);
      hasher_.add(parameter.default_value ? 1u : 0u);
      if (parameter.default_value) hash(*parameter.default_value);
    }
    hash(*l.body);
  }
  void visit(const LetExpr& l) {
    hasher_.add(std::string_view("\x01let"));
    hasher_.add(l.bindings.size());
    for (const auto& binding : l.bindings) {
      hasher_.add(binding.name.name);
      hash(*binding.value);
    }
    hash(*l.body);
  }

  Hasher hasher_;
};

}  // namespace

std::string Fingerprint::hex() const {
  return fmt::format("{:016x}{:016x}", high, low);
}

Hasher& Hasher::add(std::uint64_t value) {
  high_ = mix(high_ ^ (value + 0x9E3779B97F4A7C15ull));
  low_ = mix(low_ + (value ^ 0xC2B2AE3D27D4EB4Full) * 0x165667B19E3779F9ull);
  return *this;
}

Hasher& Hasher::add(std::string_view text) {
  add(text.size());
  std::uint64_t word = 0;
  std::size_t filled = 0;
  for (const char c : text) {
    word = (word << 8) | static_cast<unsigned char>(c);
    if (++filled == 8) {
      add(word);
      word = 0;
      filled = 0;
    }
  }
  if (filled > 0) add(word);
  return *this;
}

Hasher& Hasher::add_number(double value) {
  if (value == 0) value = 0;  // -0 and 0 are the same literal
  return add(std::bit_cast<std::uint64_t>(value));
}

Hasher& Hasher::add(const Fingerprint& fingerprint) {
  add(fingerprint.high);
  return add(fingerprint.low);
}

Fingerprint structure_of(const Expr& expr) {
  StructureHasher hasher;
  hasher.hash(expr);
  return hasher.finish();
}

}  // namespace fishbone::lang
