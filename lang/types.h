#pragma once
// Types in builtin signatures: which values a parameter accepts and what a builtin returns. The
// checker compares them with the types it can infer (literals, builtin results) and the evaluator
// checks every argument against them before a builtin runs.
//
// A Type is a union: `Type::number() | Type::function()` accepts either. Opaque types are named:
// `Type::object("mesh")`.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lang/value.h"

namespace fishbone::lang {

class Type {
 public:
  static Type any();
  static Type number();
  static Type string();
  static Type boolean();
  // A vector of `size` components (any size >= 2 when 0).
  static Type vector(std::size_t size = 0);
  static Type list();
  // A list whose every element has type `element`.
  static Type list_of(Type element);
  static Type record();
  static Type function();
  static Type object(std::string type_name);

  friend Type operator|(Type a, Type b);

  bool is_any() const { return any_; }
  // Whether `value` has this type.
  bool accepts(const Value& value) const;
  // Whether some value has both types (false means a value of `other` is always rejected).
  bool overlaps(const Type& other) const;
  // "a number", "a number or a function", "a vector (x, y, z)", "a list of vectors", "a mesh".
  std::string describe() const;

 private:
  Type() = default;
  static Type of_kind(ValueKind kind);
  bool has(ValueKind kind) const { return (kinds_ >> static_cast<unsigned>(kind)) & 1u; }
  std::string describe_plural() const;

  bool any_ = false;
  std::uint32_t kinds_ = 0;              // accepted data kinds (bit per ValueKind; objects below)
  std::vector<std::string> objects_;     // accepted object type names
  std::size_t vector_size_ = 0;          // 0: any size
  std::shared_ptr<const Type> element_;  // list element type, when constrained
};

// The type of a value, as precise as Type can say it.
Type type_of(const Value& value);

}  // namespace fishbone::lang
