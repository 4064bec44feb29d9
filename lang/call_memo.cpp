#include "lang/call_memo.h"

#include <unordered_set>

#include <bit>

#include "lang/evaluator.h"

namespace fishbone::lang {

namespace {

// Tags keep values of different kinds apart (the number 1 is not the bool true).
enum : std::uint64_t {
  number_tag = 101,
  string_tag,
  bool_tag,
  vector_tag,
  list_tag,
  record_tag,
  builtin_tag,
  object_tag,
  element_tag,
};

bool holds_object(const Value& value) {
  switch (value.kind()) {
    case ValueKind::object:
      return true;
    case ValueKind::list:
      for (const Value& element : value.as_list())
        if (holds_object(element)) return true;
      return false;
    case ValueKind::record:
      for (const auto& field : value.as_record().fields())
        if (holds_object(field.second)) return true;
      return false;
    default:
      return false;
  }
}

}  // namespace

std::optional<Fingerprint> CallMemo::object_fingerprint(const ObjectPtr& object) const {
  const auto it = names_.find(object.get());
  if (it == names_.end() || it->second.object.lock() != object) return std::nullopt;
  return it->second.fingerprint;
}

std::optional<Fingerprint> CallMemo::fingerprint(const Value& value) const {
  std::unordered_map<const void*, std::optional<Fingerprint>> seen;
  return fingerprint(value, seen);
}

// Each shared list or record node is fingerprinted once (`seen`), so the walk is linear in the
// value's distinct nodes: fold(range(40), [], (a, i) => [a, a]) has 40 of them, not 2^40.
std::optional<Fingerprint> CallMemo::fingerprint(
    const Value& value, std::unordered_map<const void*, std::optional<Fingerprint>>& seen) const {
  if (value.is_list() || value.is_record()) {
    const void* node = value.node();
    if (const auto it = seen.find(node); it != seen.end()) return it->second;
    std::optional<Fingerprint> f = node_fingerprint(value, seen);
    seen.emplace(node, f);
    return f;
  }
  return node_fingerprint(value, seen);
}

std::optional<Fingerprint> CallMemo::node_fingerprint(
    const Value& value, std::unordered_map<const void*, std::optional<Fingerprint>>& seen) const {
  Hasher hasher;
  switch (value.kind()) {
    case ValueKind::number:
      // Bit for bit: -0 is not 0 to every builtin.
      return hasher.add(number_tag).add(std::bit_cast<std::uint64_t>(value.as_number())).finish();
    case ValueKind::string:
      return hasher.add(string_tag).add(value.as_string()).finish();
    case ValueKind::boolean:
      return hasher.add(bool_tag).add(value.as_bool() ? 1u : 2u).finish();
    case ValueKind::vector:
      hasher.add(vector_tag).add(value.as_vector().size());
      for (const double c : value.as_vector()) hasher.add(std::bit_cast<std::uint64_t>(c));
      return hasher.finish();
    case ValueKind::list:
      hasher.add(list_tag).add(value.as_list().size());
      for (const Value& element : value.as_list()) {
        const auto f = fingerprint(element, seen);
        if (!f) return std::nullopt;
        hasher.add(*f);
      }
      return hasher.finish();
    case ValueKind::record:
      hasher.add(record_tag).add(value.as_record().size());
      for (const auto& [name, field] : value.as_record().fields()) {
        const auto f = fingerprint(field, seen);
        if (!f) return std::nullopt;
        hasher.add(name).add(*f);
      }
      return hasher.finish();
    case ValueKind::function:
      if (const auto* builtin = dynamic_cast<const BuiltinCallable*>(value.as_function().get()))
        return hasher.add(builtin_tag).add(builtin->builtin().name).finish();
      return std::nullopt;  // a closure: what it captures is not fingerprinted
    case ValueKind::object: {
      const auto f = object_fingerprint(value.as_object());
      if (!f) return std::nullopt;
      return hasher.add(object_tag).add(*f).finish();
    }
  }
  return std::nullopt;
}

const Value* CallMemo::find(const Fingerprint& key) {
  const auto it = entries_.find(key);
  if (it == entries_.end()) return nullptr;
  it->second.last_used = generation_;
  ++hits_;
  return &it->second.value;
}

void CallMemo::remember(const Fingerprint& key, const Value& value) {
  if (!holds_object(value)) return;
  entries_[key] = Entry{value, generation_};
  std::unordered_set<const void*> visited;
  name_objects(value, key, 0, visited);
}

void CallMemo::name(const Value& value, const Fingerprint& fingerprint) {
  std::unordered_set<const void*> visited;
  name_objects(value, fingerprint, 0, visited);
}

// A list or record node shared by many parents is walked once (an object keeps its first name
// anyway), so naming is linear in the value's distinct nodes.
void CallMemo::name_objects(const Value& value, const Fingerprint& fingerprint, std::size_t depth,
                            std::unordered_set<const void*>& visited) {
  if (depth > max_value_depth) return;
  if ((value.is_list() || value.is_record()) && !visited.insert(value.node()).second) return;
  switch (value.kind()) {
    case ValueKind::object: {
      const ObjectPtr& object = value.as_object();
      // An object keeps the first name it was given (the call that made it).
      if (!object_fingerprint(object)) names_[object.get()] = Name{object, fingerprint};
      return;
    }
    case ValueKind::list: {
      const List& list = value.as_list();
      for (std::size_t i = 0; i < list.size(); ++i)
        name_objects(list[i], Hasher().add(element_tag).add(fingerprint).add(i).finish(), depth + 1,
                     visited);
      return;
    }
    case ValueKind::record:
      for (const auto& [field, element] : value.as_record().fields())
        name_objects(element, Hasher().add(element_tag).add(fingerprint).add(field).finish(),
                     depth + 1, visited);
      return;
    default:
      return;
  }
}

void CallMemo::touch(const Value& value) {
  touch_objects(value, 0);
}

void CallMemo::touch_objects(const Value& value, std::size_t depth) {
  if (depth > max_value_depth) return;
  switch (value.kind()) {
    case ValueKind::object:
      if (const auto f = object_fingerprint(value.as_object())) {
        const auto it = entries_.find(*f);
        if (it != entries_.end()) it->second.last_used = generation_;
      }
      return;
    case ValueKind::list:
      for (const Value& element : value.as_list()) touch_objects(element, depth + 1);
      return;
    case ValueKind::record:
      for (const auto& field : value.as_record().fields()) touch_objects(field.second, depth + 1);
      return;
    default:
      return;
  }
}

void CallMemo::evict_unused() {
  std::erase_if(entries_, [&](const auto& entry) { return entry.second.last_used != generation_; });
  std::erase_if(names_, [](const auto& name) { return name.second.object.expired(); });
}

}  // namespace fishbone::lang
