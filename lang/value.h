#pragma once
// The values of .fish: number (double), string, bool, vector (two or more numbers: `(x, y, z)`),
// list, record (named fields in insertion order), function (a fish closure or a builtin), and
// opaque objects that the language knows only by a type name (mesh, backbone, ribs, trajectory,
// grid, profile, metrics, ...), supplied by builtins.
//
// Values are immutable and cheap to copy (lists, records, functions and objects are shared).
// Equality is deep for data (records: the same fields with equal values, in any order; numbers
// as IEEE doubles, so NaN equals nothing) and identity for functions and objects; hash_value
// agrees with it.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace fishbone::lang {

class Value;
class Record;
using Vector = std::vector<double>;
using List = std::vector<Value>;

// Lists, records and closures nest at most this deep (a deeper one is a ValueError), so that
// copying, comparing, printing and destroying a value never recurses without bound.
inline constexpr std::size_t max_value_depth = 1000;

// A geometric (or other host) value. Builtins derive from it; the language only names its type
// and describes it.
class Object {
 public:
  virtual ~Object() = default;
  // The type name used in signatures and messages: "mesh", "backbone", "ribs", ...
  virtual std::string_view type_name() const = 0;
  // A one-line description for the REPL and `report`; default "<mesh>".
  virtual std::string describe() const;
  // Named fields, for `value.field`, JSON and the report table (e.g. metrics); default none.
  virtual std::optional<Record> to_record() const;
};
using ObjectPtr = std::shared_ptr<const Object>;

// A function value. The evaluator defines the kinds (closures, builtins); builtins receive them as
// Values and call them back through CallContext::call (builtins.h).
class Callable {
 public:
  virtual ~Callable() = default;
  // "fn 'chamfer'", "a lambda", "builtin 'sqrt'".
  virtual std::string describe() const = 0;
  // How deeply the values it holds nest (see max_value_depth).
  virtual std::size_t depth() const { return 0; }
};
using CallablePtr = std::shared_ptr<const Callable>;

enum class ValueKind { number, string, boolean, vector, list, record, function, object };

class Value {
 public:
  Value() : data_(0.0) {}
  Value(double number) : data_(number) {}
  template <std::integral T>
  requires(!std::same_as<T, bool>) Value(T number) : data_(static_cast<double>(number)) {}
  Value(bool boolean) : data_(boolean) {}
  Value(const char* string) : data_(std::string(string)) {}
  Value(std::string_view string) : data_(std::string(string)) {}
  Value(std::string string) : data_(std::move(string)) {}

  static Value vector(Vector components);  // two or more components
  // Throw ValueError when the result would nest deeper than max_value_depth.
  static Value list(List elements);
  static Value record(Record record);
  static Value function(CallablePtr function);
  static Value object(ObjectPtr object);

  ValueKind kind() const;
  bool is_number() const { return kind() == ValueKind::number; }
  bool is_string() const { return kind() == ValueKind::string; }
  bool is_bool() const { return kind() == ValueKind::boolean; }
  bool is_vector() const { return kind() == ValueKind::vector; }
  bool is_list() const { return kind() == ValueKind::list; }
  bool is_record() const { return kind() == ValueKind::record; }
  bool is_function() const { return kind() == ValueKind::function; }
  bool is_object() const { return kind() == ValueKind::object; }

  // Accessors throw ValueError ("expected a number, not a string") on another kind.
  double as_number() const;
  const std::string& as_string() const;
  bool as_bool() const;
  const Vector& as_vector() const;
  const List& as_list() const;
  const Record& as_record() const;
  const CallablePtr& as_function() const;
  const ObjectPtr& as_object() const;
  // 0 for numbers, strings, bools, vectors and objects; 1 + the deepest element for lists and
  // records; what a function's closure holds.
  std::size_t depth() const;
  // The shared node of a list or record (null for other kinds): walks over values use it to
  // visit a node shared by many parents once. An address: never part of an output.
  const void* node() const;
  // Whether a NaN is anywhere inside (a value holding one is not equal to itself).
  bool holds_nan() const;
  // The object as T, or null when it is not an object of type T.
  template <typename T>
  std::shared_ptr<const T> as() const {
    if (!is_object()) return nullptr;
    return std::dynamic_pointer_cast<const T>(as_object());
  }

 private:
  struct ListBox;
  struct RecordBox;
  using Data = std::variant<double, std::string, bool, Vector, std::shared_ptr<const ListBox>,
                            std::shared_ptr<const RecordBox>, CallablePtr, ObjectPtr>;
  explicit Value(Data data) : data_(std::move(data)) {}
  Data data_;
};

// Named fields in insertion order (the order they are written, kept in JSON and tables).
class Record {
 public:
  using Field = std::pair<std::string, Value>;

  Record() = default;
  Record(std::initializer_list<Field> fields);

  // Sets `name` (replacing its value in place, or appending it). Returns *this for chaining.
  Record& set(std::string name, Value value);
  const Value* find(std::string_view name) const;
  // Throws ValueError when there is no field `name`.
  const Value& at(std::string_view name) const;
  bool contains(std::string_view name) const { return find(name) != nullptr; }
  const std::vector<Field>& fields() const { return fields_; }
  std::size_t size() const { return fields_.size(); }

 private:
  std::vector<Field> fields_;
};

bool operator==(const Value& a, const Value& b);
bool operator==(const Record& a, const Record& b);

// A deterministic hash (no addresses, no iteration order): equal values hash equal.
// Equality and hashing visit a node shared by several parents once, so they take time linear in
// the distinct nodes (`fold(range(40), [], (a, i) => [a, a])` has 41), not in the tree's size.
std::uint64_t hash_value(const Value& value);

// "number", "string", "bool", "vector", "list", "record", "function" or "object".
const char* kind_name(ValueKind kind);

// kind_name of the value's kind, or the object's type name.
std::string type_name(const Value& value);
// "a number", "an object": the name with its article, for messages.
std::string with_article(std::string_view name);

// The number as the shortest text that reads back to the same double ("0.25", "17", "1e+20").
std::string format_number(double number);

// One line: 0.25, "text", true, (1, 2, 3), [1, 2], {a = 1, b = "x"}, <fn 'f'>, <mesh ...>.
// A text longer than `max_bytes` (a value sharing its nodes can print as exponentially much) is
// a ValueError naming the string_bytes limit, raised as soon as the text passes it.
std::string to_display(const Value& value, std::uint64_t max_bytes);
std::string to_display(const Value& value);  // with the default string_bytes limit

}  // namespace fishbone::lang
