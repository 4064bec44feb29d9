#include "lang/types.h"

#include <algorithm>

#include <fmt/format.h>

namespace fishbone::lang {
namespace {

std::string join_alternatives(const std::vector<std::string>& parts) {
  std::string text;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) text += i + 1 == parts.size() ? " or " : ", ";
    text += parts[i];
  }
  return text;
}

std::string plural(std::string_view noun) {
  const bool sibilant =
      noun.ends_with("s") || noun.ends_with("sh") || noun.ends_with("ch") || noun.ends_with("x");
  return fmt::format("{}{}", noun, sibilant ? "es" : "s");
}

std::string vector_components(std::size_t size) {
  if (size == 2) return " (x, y)";
  if (size == 3) return " (x, y, z)";
  if (size > 3) return fmt::format(" of {} components", size);
  return "";
}

constexpr ValueKind data_kinds[] = {ValueKind::number,  ValueKind::string, ValueKind::boolean,
                                    ValueKind::vector,  ValueKind::list,   ValueKind::record,
                                    ValueKind::function};

}  // namespace

Type Type::any() {
  Type type;
  type.any_ = true;
  return type;
}

Type Type::of_kind(ValueKind kind) {
  Type type;
  type.kinds_ = 1u << static_cast<unsigned>(kind);
  return type;
}

Type Type::number() {
  return of_kind(ValueKind::number);
}
Type Type::string() {
  return of_kind(ValueKind::string);
}
Type Type::boolean() {
  return of_kind(ValueKind::boolean);
}
Type Type::list() {
  return of_kind(ValueKind::list);
}
Type Type::record() {
  return of_kind(ValueKind::record);
}
Type Type::function() {
  return of_kind(ValueKind::function);
}

Type Type::vector(std::size_t size) {
  Type type = of_kind(ValueKind::vector);
  type.vector_size_ = size;
  return type;
}

Type Type::list_of(Type element) {
  Type type = of_kind(ValueKind::list);
  if (!element.any_) type.element_ = std::make_shared<const Type>(std::move(element));
  return type;
}

Type Type::object(std::string type_name) {
  Type type;
  type.objects_.push_back(std::move(type_name));
  return type;
}

Type operator|(Type a, Type b) {
  if (a.any_ || b.any_) return Type::any();
  Type type = a;
  type.kinds_ |= b.kinds_;
  for (auto& name : b.objects_) {
    if (std::find(type.objects_.begin(), type.objects_.end(), name) == type.objects_.end()) {
      type.objects_.push_back(name);
    }
  }
  if (a.has(ValueKind::vector) && b.has(ValueKind::vector) && a.vector_size_ != b.vector_size_) {
    type.vector_size_ = 0;
  } else if (!a.has(ValueKind::vector)) {
    type.vector_size_ = b.vector_size_;
  }
  const bool both_lists = a.has(ValueKind::list) && b.has(ValueKind::list);
  if (!a.has(ValueKind::list)) type.element_ = b.element_;
  if (both_lists &&
      (!a.element_ || !b.element_ || a.element_->describe() != b.element_->describe())) {
    type.element_ = nullptr;
  }
  return type;
}

bool Type::accepts(const Value& value) const {
  if (any_) return true;
  switch (value.kind()) {
    case ValueKind::vector:
      return has(ValueKind::vector) &&
             (vector_size_ == 0 || vector_size_ == value.as_vector().size());
    case ValueKind::list:
      return has(ValueKind::list) &&
             (!element_ || std::all_of(value.as_list().begin(), value.as_list().end(),
                                       [&](const Value& v) { return element_->accepts(v); }));
    case ValueKind::object:
      return std::find(objects_.begin(), objects_.end(), value.as_object()->type_name()) !=
             objects_.end();
    default:
      return has(value.kind());
  }
}

bool Type::overlaps(const Type& other) const {
  if (any_ || other.any_) return true;
  for (const ValueKind kind : data_kinds) {
    if (!has(kind) || !other.has(kind)) continue;
    if (kind == ValueKind::vector && vector_size_ != 0 && other.vector_size_ != 0 &&
        vector_size_ != other.vector_size_) {
      continue;
    }
    if (kind == ValueKind::list && element_ && other.element_ &&
        !element_->overlaps(*other.element_)) {
      continue;
    }
    return true;
  }
  return std::any_of(objects_.begin(), objects_.end(), [&](const std::string& name) {
    return std::find(other.objects_.begin(), other.objects_.end(), name) != other.objects_.end();
  });
}

std::string Type::describe() const {
  if (any_) return "any value";
  std::vector<std::string> parts;
  for (const ValueKind kind : data_kinds) {
    if (!has(kind)) continue;
    std::string part = with_article(kind_name(kind));
    if (kind == ValueKind::vector) part += vector_components(vector_size_);
    if (kind == ValueKind::list && element_)
      part += fmt::format(" of {}", element_->describe_plural());
    parts.push_back(std::move(part));
  }
  for (const auto& name : objects_) parts.push_back(with_article(name));
  return join_alternatives(parts);
}

std::string Type::describe_plural() const {
  if (any_) return "values";
  std::vector<std::string> parts;
  for (const ValueKind kind : data_kinds) {
    if (!has(kind)) continue;
    std::string part = plural(kind_name(kind));
    if (kind == ValueKind::vector) part += vector_components(vector_size_);
    if (kind == ValueKind::list && element_)
      part += fmt::format(" of {}", element_->describe_plural());
    parts.push_back(std::move(part));
  }
  for (const auto& name : objects_) parts.push_back(plural(name));
  return join_alternatives(parts);
}

Type type_of(const Value& value) {
  switch (value.kind()) {
    case ValueKind::number:
      return Type::number();
    case ValueKind::string:
      return Type::string();
    case ValueKind::boolean:
      return Type::boolean();
    case ValueKind::vector:
      return Type::vector(value.as_vector().size());
    case ValueKind::list:
      return Type::list();
    case ValueKind::record:
      return Type::record();
    case ValueKind::function:
      return Type::function();
    case ValueKind::object:
      return Type::object(std::string(value.as_object()->type_name()));
  }
  return Type::any();
}

}  // namespace fishbone::lang
