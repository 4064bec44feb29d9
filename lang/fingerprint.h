#pragma once
// Fingerprints for the evaluation cache: 128-bit hashes that are deterministic (no addresses,
// no iteration order of hash maps). A binding's cache key is the fingerprint of its expression's
// structure (positions and comments ignored, so reformatting keeps the cache) together with the
// fingerprints of everything it reads.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "lang/ast.h"

namespace fishbone::lang {

struct Fingerprint {
  std::uint64_t high = 0;
  std::uint64_t low = 0;

  friend bool operator==(const Fingerprint&, const Fingerprint&) = default;
  // 32 hex digits.
  std::string hex() const;
};

struct FingerprintHash {
  std::size_t operator()(const Fingerprint& fingerprint) const {
    return static_cast<std::size_t>(fingerprint.low);
  }
};

// Accumulates values into a fingerprint; the order of `add` calls matters.
class Hasher {
 public:
  Hasher& add(std::uint64_t value);
  Hasher& add(std::string_view text);
  Hasher& add_number(double value);
  Hasher& add(const Fingerprint& fingerprint);
  Fingerprint finish() const { return {high_, low_}; }

 private:
  std::uint64_t high_ = 0x6A09E667F3BCC908ull;
  std::uint64_t low_ = 0xBB67AE8584CAA73Bull;
};

// The structure of `expr`: equal for trees that differ only in positions.
Fingerprint structure_of(const Expr& expr);

}  // namespace fishbone::lang
