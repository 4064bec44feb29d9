#pragma once
// Distributions on std::mt19937_64 written out here, so that a seed gives the same sequence on
// every machine and standard library (DESIGN.md, "Numerics and reproducibility": the standard
// distributions such as std::uniform_real_distribution are implementation-defined).
//
// std::mt19937_64 itself is fully specified by the C++ standard; every function below uses a
// fixed number of engine draws (or a rejection loop whose draws depend only on the engine's
// output), so the values are identical wherever the engine is.

#include <cmath>
#include <cstdint>
#include <random>
#include "geom/mesh/errors.h"

namespace fishbone::geom {

using RandomEngine = std::mt19937_64;

// Uniform double in [0, 1): the top 53 bits of one 64-bit draw, times 2^-53. Every value
// k * 2^-53 (k = 0 .. 2^53 - 1) is equally likely. One engine draw.
inline double uniform01(RandomEngine& engine) {
  const std::uint64_t bits = engine() >> 11;  // 64 - 53 = 11
  return static_cast<double>(bits) * 0x1.0p-53;
}

// Uniform double in [low, high) (low < high, both finite): low + (high - low) * uniform01,
// with a result that rounds up to `high` replaced by the largest double below it. One draw.
// Throws ArgumentError unless low < high.
inline double uniform(RandomEngine& engine, double low, double high) {
  if (!(low < high)) throw ArgumentError("high", "uniform: needs low < high");
  const double value = low + (high - low) * uniform01(engine);
  return value < high ? value : std::nextafter(high, low);
}

// Uniform integer in [0, count) without modulo bias: draws are rejected below
// 2^64 mod count, so the accepted range is a whole multiple of count. Expected draws < 2.
// Throws ArgumentError for count == 0.
inline std::uint64_t uniform_index(RandomEngine& engine, std::uint64_t count) {
  if (count == 0) throw ArgumentError("count", "uniform_index: needs count > 0");
  const std::uint64_t threshold = (0 - count) % count;  // == 2^64 mod count
  for (;;) {
    const std::uint64_t bits = engine();
    if (bits >= threshold) return bits % count;
  }
}

// A fair coin: the top bit of one draw.
inline bool coin_flip(RandomEngine& engine) {
  return (engine() >> 63) != 0;
}

}  // namespace fishbone::geom
