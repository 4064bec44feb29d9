#pragma once
// The memo of pure builtin calls: identical pure calls with identical arguments give the same
// value, the same object, wherever they are evaluated (two `cut(...)` of one mesh and backbone in
// a fn are one set of ribs; a design variant that re-evaluates a binding reuses every call in it
// whose arguments did not change). Builtins reuse parts of their own work the same way
// (CallContext::memoized: the stitch's cut of an unchanged boundary).
//
// A call's key is the builtin's name and the fingerprints of its bound arguments (defaults
// included), each with whether it was written (a builtin can ask: Arguments::given); the order
// and the names they were written with do not matter. A value's fingerprint is its content for
// numbers (bit for bit), strings, bools, vectors, lists and records and builtins (by name); an
// object's is the key of the call that made it (for a Purity::reads_inputs builtin, that key with
// the input stamps it recorded). A closure, or an object no call here made, has none: a call with
// one is evaluated as usual, never memoized. Only results that hold an object are kept (numbers and
// lists are values: equal is as good as the same), and not a call that warned, read inputs or
// failed.
//
// The interpreter owns one memo for its life, next to its evaluation cache, and drops what the
// latest evaluation did not use (evict_unused). It is used by one thread.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "lang/fingerprint.h"
#include "lang/value.h"

namespace fishbone::lang {

class CallMemo {
 public:
  // The fingerprint of `value`, if it has one (see above).
  std::optional<Fingerprint> fingerprint(const Value& value) const;

  // The value remembered under `key` (marked used by the current evaluation), or null.
  const Value* find(const Fingerprint& key);
  // Remembers `value` under `key` when it holds an object, and names the objects it holds
  // (the value itself by `key`, an element or field by `key` and its position).
  void remember(const Fingerprint& key, const Value& value);
  // Names the objects `value` holds, without remembering it (a reads_inputs result).
  void name(const Value& value, const Fingerprint& fingerprint);
  // Marks the entries that made the objects of `value` used (a binding taken from the
  // evaluation cache still holds them).
  void touch(const Value& value);

  // The evaluation now running (entries it uses are kept by evict_unused).
  void begin(std::uint64_t generation) { generation_ = generation; }
  // Drops the entries the current evaluation did not use, and the names of objects gone.
  void evict_unused();

  std::size_t size() const { return entries_.size(); }
  std::size_t hits() const { return hits_; }

 private:
  struct Entry {
    Value value;
    std::uint64_t last_used = 0;
  };
  struct Name {
    std::weak_ptr<const Object> object;  // an address is only the same object while it lives
    Fingerprint fingerprint;
  };
  std::optional<Fingerprint> object_fingerprint(const ObjectPtr& object) const;
  std::optional<Fingerprint> fingerprint(
      const Value& value, std::unordered_map<const void*, std::optional<Fingerprint>>& seen) const;
  std::optional<Fingerprint> node_fingerprint(
      const Value& value, std::unordered_map<const void*, std::optional<Fingerprint>>& seen) const;
  void name_objects(const Value& value, const Fingerprint& fingerprint, std::size_t depth,
                    std::unordered_set<const void*>& visited);
  void touch_objects(const Value& value, std::size_t depth);

  std::unordered_map<Fingerprint, Entry, FingerprintHash> entries_;
  std::unordered_map<const Object*, Name> names_;  // lookup only
  std::uint64_t generation_ = 0;
  std::size_t hits_ = 0;
};

}  // namespace fishbone::lang
