#pragma once
// What the operators do to values. Numbers: + - * / % (the remainder has the sign of the
// divisor, like Python's; dividing by zero is an error). Vectors: + and - componentwise between
// vectors of one size, * and / by a number, unary -. Strings and lists: + concatenates.
// == and != compare any two values (deep for data, identity for functions and objects);
// < <= > >= compare two numbers or two strings. `and`, `or`, `not` take bools (the evaluator
// short-circuits `and`/`or`).
//
// Errors throw ValueError with the message; the evaluator places it at the expression.

#include "lang/ast.h"
#include "lang/limits.h"
#include "lang/value.h"

namespace fishbone::lang {

Value apply_unary(UnaryOp op, const Value& operand);
// Every binary operator but `and` and `or`. A concatenation longer than `limits` allows
// (elements, string_bytes) is a ValueError naming the limit.
Value apply_binary(BinaryOp op, const Value& left, const Value& right,
                   const ResourceLimits& limits = default_limits());

}  // namespace fishbone::lang
