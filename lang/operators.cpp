#include "lang/operators.h"

#include <cmath>

#include <fmt/format.h>

#include "lang/errors.h"

namespace fishbone::lang {
namespace {

[[noreturn]] void cannot(BinaryOp op, const Value& left, const Value& right) {
  throw ValueError(fmt::format("cannot apply '{}' to {} and {}", operator_text(op),
                               with_article(type_name(left)), with_article(type_name(right))));
}

double arithmetic(BinaryOp op, double a, double b) {
  switch (op) {
    case BinaryOp::add:
      return a + b;
    case BinaryOp::subtract:
      return a - b;
    case BinaryOp::multiply:
      return a * b;
    case BinaryOp::divide:
      if (b == 0) throw ValueError("division by zero");
      return a / b;
    case BinaryOp::remainder: {
      if (b == 0) throw ValueError("remainder of a division by zero");
      const double r = std::fmod(a, b);
      return (r != 0 && ((r < 0) != (b < 0))) ? r + b : r;
    }
    default:
      return 0;
  }
}

Value componentwise(BinaryOp op, const Vector& a, const Vector& b) {
  if (a.size() != b.size()) {
    throw ValueError(fmt::format("cannot apply '{}' to vectors of different sizes ({} and {})",
                                 operator_text(op), a.size(), b.size()));
  }
  Vector out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = arithmetic(op, a[i], b[i]);
  return Value::vector(std::move(out));
}

Value scaled(BinaryOp op, const Vector& v, double s) {
  Vector out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = arithmetic(op, v[i], s);
  return Value::vector(std::move(out));
}

Value arithmetic_values(BinaryOp op, const Value& left, const Value& right,
                        const ResourceLimits& limits) {
  if (left.is_number() && right.is_number())
    return arithmetic(op, left.as_number(), right.as_number());
  const bool additive = op == BinaryOp::add || op == BinaryOp::subtract;
  if (additive && left.is_vector() && right.is_vector()) {
    return componentwise(op, left.as_vector(), right.as_vector());
  }
  if ((op == BinaryOp::multiply || op == BinaryOp::divide) && left.is_vector() &&
      right.is_number()) {
    return scaled(op, left.as_vector(), right.as_number());
  }
  if (op == BinaryOp::multiply && left.is_number() && right.is_vector()) {
    return scaled(op, right.as_vector(), left.as_number());
  }
  if (op == BinaryOp::add && left.is_string() && right.is_string()) {
    const std::uint64_t bytes = left.as_string().size() + right.as_string().size();
    if (bytes > limits.string_bytes)
      throw ValueError(limit_message(fmt::format("the string would have {} bytes", bytes),
                                     "string_bytes", limits.string_bytes));
    return left.as_string() + right.as_string();
  }
  if (op == BinaryOp::add && left.is_list() && right.is_list()) {
    const std::uint64_t elements = left.as_list().size() + right.as_list().size();
    if (elements > limits.elements)
      throw ValueError(limit_message(fmt::format("the list would have {} elements", elements),
                                     "elements", limits.elements));
    List joined = left.as_list();
    joined.insert(joined.end(), right.as_list().begin(), right.as_list().end());
    return Value::list(std::move(joined));
  }
  cannot(op, left, right);
}

Value ordering(BinaryOp op, const Value& left, const Value& right) {
  int order = 0;
  if (left.is_number() && right.is_number()) {
    const double a = left.as_number();
    const double b = right.as_number();
    if (std::isnan(a) || std::isnan(b)) return false;
    order = a < b ? -1 : (a > b ? 1 : 0);
  } else if (left.is_string() && right.is_string()) {
    order = left.as_string().compare(right.as_string());
  } else {
    throw ValueError(fmt::format("cannot compare {} and {} with '{}'",
                                 with_article(type_name(left)), with_article(type_name(right)),
                                 operator_text(op)));
  }
  switch (op) {
    case BinaryOp::less:
      return order < 0;
    case BinaryOp::less_equal:
      return order <= 0;
    case BinaryOp::greater:
      return order > 0;
    default:
      return order >= 0;
  }
}

}  // namespace

Value apply_unary(UnaryOp op, const Value& operand) {
  if (op == UnaryOp::logical_not) {
    if (!operand.is_bool()) {
      throw ValueError(fmt::format("'not' needs a bool, not {}", with_article(type_name(operand))));
    }
    return !operand.as_bool();
  }
  if (operand.is_number()) return -operand.as_number();
  if (operand.is_vector()) return scaled(BinaryOp::multiply, operand.as_vector(), -1.0);
  throw ValueError(fmt::format("cannot apply '-' to {}", with_article(type_name(operand))));
}

Value apply_binary(BinaryOp op, const Value& left, const Value& right,
                   const ResourceLimits& limits) {
  switch (op) {
    case BinaryOp::equal:
      return left == right;
    case BinaryOp::not_equal:
      return !(left == right);
    case BinaryOp::less:
    case BinaryOp::less_equal:
    case BinaryOp::greater:
    case BinaryOp::greater_equal:
      return ordering(op, left, right);
    case BinaryOp::logical_and:
    case BinaryOp::logical_or:
      throw ValueError("internal error: 'and'/'or' are evaluated lazily");
    default:
      return arithmetic_values(op, left, right, limits);
  }
}

}  // namespace fishbone::lang
