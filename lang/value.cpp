#include "lang/value.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "lang/errors.h"
#include "lang/limits.h"

namespace fishbone::lang {
namespace {

// splitmix64's finaliser: a strong, portable 64-bit mix.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint64_t combine(std::uint64_t seed, std::uint64_t value) {
  return mix(seed ^ mix(value));
}

std::uint64_t hash_text(std::string_view text) {
  std::uint64_t h = 0xCBF29CE484222325ull;  // FNV-1a, then mixed
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001B3ull;
  return mix(h);
}

std::uint64_t hash_number(double number) {
  if (number == 0) number = 0;            // -0 == 0
  if (std::isnan(number)) return 0x7FF8;  // every NaN alike
  return mix(std::bit_cast<std::uint64_t>(number));
}

[[noreturn]] void wrong_kind(const char* expected, const Value& value) {
  throw ValueError(
      fmt::format("expected {}, not {}", with_article(expected), with_article(type_name(value))));
}

// The string as a .fish literal: quotes, and escapes for what would break the line.
std::string quote(std::string_view text) {
  std::string quoted = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        quoted += "\\\"";
        break;
      case '\\':
        quoted += "\\\\";
        break;
      case '\n':
        quoted += "\\n";
        break;
      case '\t':
        quoted += "\\t";
        break;
      case '\r':
        quoted += "\\r";
        break;
      case '\0':
        quoted += "\\0";
        break;
      default:
        quoted += c;
    }
  }
  return quoted + '"';
}

}  // namespace

struct Value::ListBox {
  List elements;
  std::size_t depth = 1;
  bool holds_nan = false;
};

struct Value::RecordBox {
  Record record;
  std::size_t depth = 1;
  bool holds_nan = false;
};

namespace {

std::size_t nested_depth(std::size_t deepest_element) {
  const std::size_t depth = deepest_element + 1;
  if (depth > max_value_depth) {
    throw ValueError(
        fmt::format("value nested too deeply (the limit is {} levels)", max_value_depth));
  }
  return depth;
}

}  // namespace

std::string Object::describe() const {
  return fmt::format("<{}>", type_name());
}

std::optional<Record> Object::to_record() const {
  return std::nullopt;
}

Value Value::vector(Vector components) {
  return Value(Data(std::move(components)));
}

Value Value::list(List elements) {
  std::size_t deepest = 0;
  bool nan = false;
  for (const Value& element : elements) {
    deepest = std::max(deepest, element.depth());
    nan = nan || element.holds_nan();
  }
  const std::size_t depth = nested_depth(deepest);
  return Value(Data(std::make_shared<const ListBox>(ListBox{std::move(elements), depth, nan})));
}

Value Value::record(Record record) {
  std::size_t deepest = 0;
  bool nan = false;
  for (const auto& field : record.fields()) {
    deepest = std::max(deepest, field.second.depth());
    nan = nan || field.second.holds_nan();
  }
  const std::size_t depth = nested_depth(deepest);
  return Value(Data(std::make_shared<const RecordBox>(RecordBox{std::move(record), depth, nan})));
}

const void* Value::node() const {
  switch (kind()) {
    case ValueKind::list:
      return std::get<std::shared_ptr<const ListBox>>(data_).get();
    case ValueKind::record:
      return std::get<std::shared_ptr<const RecordBox>>(data_).get();
    default:
      return nullptr;
  }
}

bool Value::holds_nan() const {
  switch (kind()) {
    case ValueKind::number:
      return std::isnan(std::get<double>(data_));
    case ValueKind::vector: {
      const Vector& components = std::get<Vector>(data_);
      return std::any_of(components.begin(), components.end(),
                         [](double c) { return std::isnan(c); });
    }
    case ValueKind::list:
      return std::get<std::shared_ptr<const ListBox>>(data_)->holds_nan;
    case ValueKind::record:
      return std::get<std::shared_ptr<const RecordBox>>(data_)->holds_nan;
    default:
      return false;
  }
}

std::size_t Value::depth() const {
  switch (kind()) {
    case ValueKind::list:
      return std::get<std::shared_ptr<const ListBox>>(data_)->depth;
    case ValueKind::record:
      return std::get<std::shared_ptr<const RecordBox>>(data_)->depth;
    case ValueKind::function:
      return std::get<CallablePtr>(data_)->depth();
    default:
      return 0;
  }
}

Value Value::function(CallablePtr function) {
  return Value(Data(std::move(function)));
}

Value Value::object(ObjectPtr object) {
  return Value(Data(std::move(object)));
}

ValueKind Value::kind() const {
  return static_cast<ValueKind>(data_.index());
}

double Value::as_number() const {
  if (!is_number()) wrong_kind("number", *this);
  return std::get<double>(data_);
}

const std::string& Value::as_string() const {
  if (!is_string()) wrong_kind("string", *this);
  return std::get<std::string>(data_);
}

bool Value::as_bool() const {
  if (!is_bool()) wrong_kind("bool", *this);
  return std::get<bool>(data_);
}

const Vector& Value::as_vector() const {
  if (!is_vector()) wrong_kind("vector", *this);
  return std::get<Vector>(data_);
}

const List& Value::as_list() const {
  if (!is_list()) wrong_kind("list", *this);
  return std::get<std::shared_ptr<const ListBox>>(data_)->elements;
}

const Record& Value::as_record() const {
  if (!is_record()) wrong_kind("record", *this);
  return std::get<std::shared_ptr<const RecordBox>>(data_)->record;
}

const CallablePtr& Value::as_function() const {
  if (!is_function()) wrong_kind("function", *this);
  return std::get<CallablePtr>(data_);
}

const ObjectPtr& Value::as_object() const {
  if (!is_object()) wrong_kind("object", *this);
  return std::get<ObjectPtr>(data_);
}

Record::Record(std::initializer_list<Field> fields) {
  for (const auto& [name, value] : fields) set(name, value);
}

Record& Record::set(std::string name, Value value) {
  for (auto& field : fields_) {
    if (field.first == name) {
      field.second = std::move(value);
      return *this;
    }
  }
  fields_.emplace_back(std::move(name), std::move(value));
  return *this;
}

const Value* Record::find(std::string_view name) const {
  for (const auto& field : fields_) {
    if (field.first == name) return &field.second;
  }
  return nullptr;
}

const Value& Record::at(std::string_view name) const {
  if (const Value* value = find(name)) return *value;
  throw ValueError(fmt::format("the record has no field '{}'", name));
}

namespace {

struct NodePairHash {
  std::size_t operator()(const std::pair<const void*, const void*>& pair) const {
    return std::hash<const void*>()(pair.first) * 31 + std::hash<const void*>()(pair.second);
  }
};

// Deep equality that remembers the pairs of shared nodes it has proven equal, so a node shared
// by many parents is compared once: linear in the distinct nodes.
class EqualityWalk {
 public:
  bool equal(const Value& a, const Value& b) {
    if (a.kind() != b.kind()) return false;
    switch (a.kind()) {
      case ValueKind::number:
        return a.as_number() == b.as_number();
      case ValueKind::string:
        return a.as_string() == b.as_string();
      case ValueKind::boolean:
        return a.as_bool() == b.as_bool();
      case ValueKind::vector:
        return a.as_vector() == b.as_vector();
      case ValueKind::list:
      case ValueKind::record:
        return nodes_equal(a, b);
      case ValueKind::function:
        return a.as_function() == b.as_function();
      case ValueKind::object:
        return a.as_object() == b.as_object();
    }
    return false;
  }

  // Records are equal when they have the same fields with equal values, in any order.
  bool equal(const Record& a, const Record& b) {
    if (a.size() != b.size()) return false;
    return std::all_of(a.fields().begin(), a.fields().end(), [&](const Record::Field& field) {
      const Value* other = b.find(field.first);
      return other && equal(*other, field.second);
    });
  }

 private:
  bool nodes_equal(const Value& a, const Value& b) {
    if (a.node() == b.node() && !a.holds_nan()) return true;  // NaN is not equal to itself
    const std::pair key{a.node(), b.node()};
    if (proven_.contains(key)) return true;
    bool same = false;
    if (a.is_list()) {
      const List& x = a.as_list();
      const List& y = b.as_list();
      same = x.size() == y.size();
      for (std::size_t i = 0; same && i < x.size(); ++i) same = equal(x[i], y[i]);
    } else {
      same = equal(a.as_record(), b.as_record());
    }
    if (same && a.depth() > 1) proven_.insert(key);
    return same;
  }

  std::unordered_set<std::pair<const void*, const void*>, NodePairHash> proven_;
};

// hash_value, remembering the hash of each shared node it has seen.
class HashWalk {
 public:
  std::uint64_t hash(const Value& value) {
    std::uint64_t h = mix(static_cast<std::uint64_t>(value.kind()) + 1);
    switch (value.kind()) {
      case ValueKind::number:
        return combine(h, hash_number(value.as_number()));
      case ValueKind::string:
        return combine(h, hash_text(value.as_string()));
      case ValueKind::boolean:
        return combine(h, value.as_bool() ? 1 : 2);
      case ValueKind::vector:
        for (const double c : value.as_vector()) h = combine(h, hash_number(c));
        return h;
      case ValueKind::list:
      case ValueKind::record: {
        if (const auto known = seen_.find(value.node()); known != seen_.end()) return known->second;
        const std::uint64_t result = node_hash(value, h);
        if (value.depth() > 1) seen_.emplace(value.node(), result);
        return result;
      }
      case ValueKind::function:
        return combine(h, hash_text(value.as_function()->describe()));
      case ValueKind::object:
        return combine(h, hash_text(value.as_object()->type_name()));
    }
    return h;
  }

 private:
  std::uint64_t node_hash(const Value& value, std::uint64_t h) {
    if (value.is_list()) {
      for (const Value& element : value.as_list()) h = combine(h, hash(element));
      return h;
    }
    std::uint64_t fields = 0;  // a sum: the same for every field order, as equality is
    for (const auto& [name, field] : value.as_record().fields())
      fields += combine(hash_text(name), hash(field));
    return combine(h, fields);
  }

  std::unordered_map<const void*, std::uint64_t> seen_;
};

}  // namespace

bool operator==(const Record& a, const Record& b) {
  return EqualityWalk().equal(a, b);
}

bool operator==(const Value& a, const Value& b) {
  return EqualityWalk().equal(a, b);
}

std::uint64_t hash_value(const Value& value) {
  return HashWalk().hash(value);
}

const char* kind_name(ValueKind kind) {
  switch (kind) {
    case ValueKind::number:
      return "number";
    case ValueKind::string:
      return "string";
    case ValueKind::boolean:
      return "bool";
    case ValueKind::vector:
      return "vector";
    case ValueKind::list:
      return "list";
    case ValueKind::record:
      return "record";
    case ValueKind::function:
      return "function";
    case ValueKind::object:
      return "object";
  }
  return "value";
}

std::string type_name(const Value& value) {
  if (value.is_object()) return std::string(value.as_object()->type_name());
  return kind_name(value.kind());
}

std::string with_article(std::string_view name) {
  const bool vowel =
      !name.empty() && std::string_view("aeiou").find(name.front()) != std::string_view::npos;
  return fmt::format("{} {}", vowel ? "an" : "a", name);
}

std::string format_number(double number) {
  // -0 prints as 0: a coordinate of an edited point that came out as -0 is the same point.
  return fmt::format("{}", number == 0 ? 0.0 : number);
}

namespace {

// Appends the display text of values to one string, refusing to pass `max_bytes`.
class DisplayWriter {
 public:
  explicit DisplayWriter(std::uint64_t max_bytes) : max_bytes_(max_bytes) {}

  void write(const Value& value) {
    switch (value.kind()) {
      case ValueKind::number:
        append(format_number(value.as_number()));
        return;
      case ValueKind::string:
        append(quote(value.as_string()));
        return;
      case ValueKind::boolean:
        append(value.as_bool() ? "true" : "false");
        return;
      case ValueKind::vector: {
        bool first = true;
        for (const double c : value.as_vector()) {
          append(first ? "(" : ", ");
          append(format_number(c));
          first = false;
        }
        append(")");
        return;
      }
      case ValueKind::list: {
        append("[");
        bool first = true;
        for (const Value& element : value.as_list()) {
          if (!first) append(", ");
          write(element);
          first = false;
        }
        append("]");
        return;
      }
      case ValueKind::record: {
        append("{");
        bool first = true;
        for (const auto& [name, field] : value.as_record().fields()) {
          if (!first) append(", ");
          append(name);
          append(" = ");
          write(field);
          first = false;
        }
        append("}");
        return;
      }
      case ValueKind::function:
        append(fmt::format("<{}>", value.as_function()->describe()));
        return;
      case ValueKind::object:
        append(value.as_object()->describe());
        return;
    }
  }
  std::string take() { return std::move(text_); }

 private:
  void append(std::string_view piece) {
    if (text_.size() + piece.size() > max_bytes_)
      throw ValueError(limit_message("the value's text is too long", "string_bytes", max_bytes_));
    text_ += piece;
  }

  std::uint64_t max_bytes_;
  std::string text_;
};

}  // namespace

std::string to_display(const Value& value, std::uint64_t max_bytes) {
  DisplayWriter writer(max_bytes);
  writer.write(value);
  return writer.take();
}

std::string to_display(const Value& value) {
  return to_display(value, default_limits().string_bytes);
}

}  // namespace fishbone::lang
