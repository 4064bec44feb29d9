// Tests of the own distributions on std::mt19937_64 (geom/mesh/random.h): pinned first values for
// seed 1 (the same on every machine), ranges, the rejection sampler, and rough uniformity.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "geom/mesh/random.h"

using namespace fishbone::geom;

namespace {

// Pearson's chi-square statistic of `counts` against equal expected counts.
double chi_square(const std::vector<long>& counts, long draws) {
  const double expected = static_cast<double>(draws) / static_cast<double>(counts.size());
  double sum = 0;
  for (long count : counts) {
    const double difference = static_cast<double>(count) - expected;
    sum += difference * difference / expected;
  }
  return sum;
}

}  // namespace

TEST_CASE("random: the engine is the standard mt19937_64") {
  // The C++ standard fixes the 10000th output of a default-constructed mt19937_64.
  RandomEngine engine;
  engine.discard(9999);
  CHECK(engine() == 9981545732273789042ULL);
  RandomEngine seeded(1);
  CHECK(seeded() == 2469588189546311528ULL);
  CHECK(seeded() == 2516265689700432462ULL);
  CHECK(seeded() == 8323445853463659930ULL);
}

TEST_CASE("random: first values for seed 1 are pinned") {
  RandomEngine a(1);
  CHECK(uniform01(a) == 0.13387664401253263);
  CHECK(uniform01(a) == 0.13640703636619722);
  CHECK(uniform01(a) == 0.45121490384453811);
  RandomEngine b(1);
  CHECK(uniform(b, -2, 3) == -1.330616779937337);
  CHECK(uniform(b, -2, 3) == -1.3179648181690138);
  CHECK(uniform(b, -2, 3) == 0.25607451922269053);
  RandomEngine c(1);
  const std::array<std::uint64_t, 5> indices{8, 2, 0, 6, 4};
  for (std::uint64_t expected : indices) CHECK(uniform_index(c, 10) == expected);
  RandomEngine d(1);
  const std::array<bool, 8> coins{false, false, false, false, false, true, false, false};
  for (bool expected : coins) CHECK(coin_flip(d) == expected);
}

TEST_CASE("random: uniform01 is the top 53 bits of one draw") {
  RandomEngine engine(77);
  RandomEngine copy(77);
  int mismatches = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t bits = copy() >> 11;
    mismatches += uniform01(engine) == std::ldexp(static_cast<double>(bits), -53) ? 0 : 1;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("random: values stay in their ranges") {
  RandomEngine engine(5);
  double smallest = 1;
  double largest = 0;
  bool jitter_in_range = true;
  bool index_in_range = true;
  for (int i = 0; i < 100000; ++i) {
    const double u = uniform01(engine);
    smallest = std::min(smallest, u);
    largest = std::max(largest, u);
    const double v = uniform(engine, -0.4, 0.4);
    jitter_in_range = jitter_in_range && v >= -0.4 && v < 0.4;
    index_in_range = index_in_range && uniform_index(engine, 7) < 7;
  }
  CHECK(smallest >= 0);
  CHECK(smallest < 1e-4);
  CHECK(largest < 1);
  CHECK(largest > 1 - 1e-4);
  CHECK(jitter_in_range);
  CHECK(index_in_range);
  // An interval one double wide: low + width * u rounds up to `high` for half the draws; the
  // result must still be below `high`.
  const double low = 1;
  const double high = std::nextafter(1.0, 2.0);
  bool below_high = true;
  for (int i = 0; i < 1000; ++i) below_high = below_high && uniform(engine, low, high) == low;
  CHECK(below_high);
  CHECK(uniform_index(engine, 1) == 0);
  CHECK_THROWS_AS(uniform_index(engine, 0), ArgumentError);
  CHECK_THROWS_AS(uniform(engine, 1, 1), ArgumentError);
  CHECK_THROWS_AS(uniform(engine, 2, 1), ArgumentError);
}

TEST_CASE("random: uniform_index rejects the biased tail") {
  // count = 2^63 + 1: 2^64 mod count = 2^63 - 1, so raw draws below 2^63 - 1 are rejected and
  // about two draws are used per value (a modulo sampler uses one and returns the values below
  // 2^63 - 1 twice as often as the others).
  const std::uint64_t count = (std::uint64_t{1} << 63) + 1;
  RandomEngine engine(11);
  long upper_half = 0;
  bool in_range = true;
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t value = uniform_index(engine, count);
    in_range = in_range && value < count;
    upper_half += value >= (count >> 1) ? 1 : 0;
  }
  // Replay the raw stream with the documented rule: accept a draw >= 2^63 - 1 == count - 2.
  RandomEngine raw(11);
  int draws_used = 0;
  for (int accepted = 0; accepted < 2000;) {
    ++draws_used;
    if (raw() >= count - 2) ++accepted;
  }
  CHECK(in_range);
  CHECK(engine() == raw());  // both streams are at the same position
  CHECK(draws_used > 3600);  // about 4000 expected
  CHECK(draws_used < 4400);
  CHECK(upper_half > 900);  // about half the values lie in the upper half of [0, count)
  CHECK(upper_half < 1100);
}

TEST_CASE("random: rough uniformity") {
  RandomEngine engine(2024);
  const long draws = 200000;
  std::vector<long> bins(20, 0);
  double mean = 0;
  for (long i = 0; i < draws; ++i) {
    const double u = uniform01(engine);
    mean += u;
    ++bins[static_cast<std::size_t>(u * 20)];
  }
  mean /= static_cast<double>(draws);
  CHECK(mean == Approx(0.5).margin(0.005));
  CHECK(chi_square(bins, draws) < 43.8);  // 19 degrees of freedom, p = 0.001

  std::vector<long> faces(6, 0);
  for (long i = 0; i < draws; ++i) ++faces[static_cast<std::size_t>(uniform_index(engine, 6))];
  CHECK(chi_square(faces, draws) < 20.5);  // 5 degrees of freedom, p = 0.001

  long heads = 0;
  for (long i = 0; i < draws; ++i) heads += coin_flip(engine) ? 1 : 0;
  CHECK(static_cast<double>(heads) / static_cast<double>(draws) == Approx(0.5).margin(0.005));
}

TEST_CASE("random: different seeds give different sequences") {
  RandomEngine a(1);
  RandomEngine b(2);
  int equal = 0;
  for (int i = 0; i < 100; ++i) equal += uniform01(a) == uniform01(b) ? 1 : 0;
  CHECK(equal == 0);
}
