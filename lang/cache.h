#pragma once
// The evaluation cache and the evaluation records (what one evaluation did).

#include <chrono>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "lang/fingerprint.h"
#include "lang/value.h"

namespace fishbone::lang {

struct EvaluationRecord {
  enum class Outcome {
    computed,  // evaluated
    cached,    // taken from the cache
    failed,    // its evaluation raised an error (reported)
    skipped,   // something it needs failed
  };
  std::string name;  // the binding ("radius", "profiles:chamfer") or the effect's expression text
  Outcome outcome = Outcome::computed;
  std::chrono::nanoseconds duration{0};  // of this node alone (its inputs are records of their own)
};

// "computed", "cached", "failed" or "skipped".
const char* outcome_name(EvaluationRecord::Outcome outcome);

struct CacheEntry {
  Value value;
  Fingerprint fingerprint;      // what readers of the value key on (the key, for pure values)
  std::uint64_t last_used = 0;  // the evaluation generation that last used it
};

// Values by key: the fingerprint of an expression's structure and of everything it reads.
using EvaluationCache = std::unordered_map<Fingerprint, CacheEntry, FingerprintHash>;

}  // namespace fishbone::lang
