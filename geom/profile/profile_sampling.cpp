// Resampling solved profiles with alignment (DESIGN.md, "Construction notes: Fillet"): every
// element gets the same number of sample intervals on every rib, so element boundaries fall on
// the same grid column everywhere and become trajectories; within an element the samples are at
// equal arc length.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "geom/mesh/errors.h"
#include "geom/profile/profile_internal.h"

namespace fishbone::geom {

using namespace profile_detail;

namespace {

// An element counts as having length on a rib above this fraction of the rib's profile length
// (a zero-turn arc solved by Newton has length ~1e-17, not a real element).
constexpr double negligible_length = 1e-12;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void check_same_structure(std::span<const ProfileSolution> per_rib) {
  if (per_rib.empty()) {
    throw ArgumentError("per_rib", "sample allocation: no profile solutions (no ribs)");
  }
  std::size_t count = per_rib.front().elements.size();
  for (std::size_t rib = 0; rib < per_rib.size(); ++rib) {
    if (per_rib[rib].elements.size() != count) {
      throw ArgumentError("per_rib", fmt::format("sample allocation: rib {} has {} profile "
                                                 "elements, rib 0 has {}; every rib needs the "
                                                 "same profile structure",
                                                 rib, per_rib[rib].elements.size(), count));
    }
  }
}

// Picks the element to adjust: the largest key among the eligible, the lowest index on a tie.
template <class Eligible, class Key>
std::size_t best(std::size_t count, Eligible eligible, Key key) {
  std::size_t chosen = count;
  for (std::size_t i = 0; i < count; ++i) {
    if (eligible(i) && (chosen == count || key(i) > key(chosen))) chosen = i;
  }
  return chosen;
}

// Largest-remainder rounding of the quotas q_i = intervals * L_i / sum L, with at least one
// interval for every element that needs one and none for the others.
SampleAllocation allocate(const std::vector<double>& typical, const std::vector<bool>& needs,
                          int total_samples) {
  int needed = static_cast<int>(std::count(needs.begin(), needs.end(), true));
  if (total_samples < 2) {
    throw ArgumentError(
        "total_samples",
        fmt::format("sample allocation: a profile needs at least 2 samples (got {})",
                    total_samples));
  }
  int intervals = total_samples - 1;
  if (intervals < needed) {
    throw ArgumentError("total_samples",
                        fmt::format("sample allocation: {} samples are too few: {} profile "
                                    "elements have positive length and "
                                    "each needs at least one interval (use at least {} samples)",
                                    total_samples, needed, needed + 1));
  }
  double sum = 0;
  for (std::size_t i = 0; i < typical.size(); ++i) sum += needs[i] ? typical[i] : 0.0;
  std::size_t count = typical.size();
  std::vector<double> quota(count, 0.0);
  SampleAllocation allocation{std::vector<int>(count, 0)};
  std::vector<int>& n = allocation.intervals;
  for (std::size_t i = 0; i < count; ++i) {
    if (!needs[i]) continue;
    double share = sum > 0 ? typical[i] / sum : 1.0 / static_cast<double>(needed);
    quota[i] = static_cast<double>(intervals) * share;
    n[i] = std::max(1, static_cast<int>(std::floor(quota[i])));
  }
  auto total = [&] {
    int s = 0;
    for (int k : n) s += k;
    return s;
  };
  // The minimum of one interval can overshoot: take back from the most over-served.
  while (total() > intervals) {
    std::size_t i = best(
        count, [&](std::size_t j) { return n[j] > 1; },
        [&](std::size_t j) { return static_cast<double>(n[j]) - quota[j]; });
    --n[i];
  }
  while (total() < intervals) {
    std::size_t i = best(
        count, [&](std::size_t j) { return bool(needs[j]); },
        [&](std::size_t j) { return quota[j] - static_cast<double>(n[j]); });
    ++n[i];
  }
  return allocation;
}

}  // namespace

int SampleAllocation::total_samples() const {
  int sum = 1;
  for (int n : intervals) sum += n;
  return sum;
}

std::vector<double> typical_element_lengths(std::span<const ProfileSolution> per_rib) {
  check_same_structure(per_rib);
  std::size_t count = per_rib.front().elements.size();
  std::vector<double> typical(count, 0.0);
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<double> lengths;
    for (const ProfileSolution& rib : per_rib) lengths.push_back(rib.elements[i].length);
    typical[i] = median(std::move(lengths));
  }
  return typical;
}

SampleAllocation allocate_samples(std::span<const ProfileSolution> per_rib, int total_samples) {
  std::vector<double> typical = typical_element_lengths(per_rib);
  std::vector<bool> needs(typical.size(), false);
  for (const ProfileSolution& rib : per_rib) {
    double threshold = negligible_length * profile_length(rib);
    for (std::size_t i = 0; i < typical.size(); ++i) {
      if (rib.elements[i].length > threshold) needs[i] = true;
    }
  }
  return allocate(typical, needs, total_samples);
}

SampleAllocation allocate_samples_for_lengths(std::span<const double> typical_lengths,
                                              int total_samples) {
  std::vector<double> typical(typical_lengths.begin(), typical_lengths.end());
  std::vector<bool> needs(typical.size(), false);
  for (std::size_t i = 0; i < typical.size(); ++i) {
    if (!std::isfinite(typical[i]) || typical[i] < 0) {
      throw ArgumentError(
          "typical",
          fmt::format(
              "sample allocation: typical element length {} must be finite and >= 0 (got {})", i,
              number(typical[i])));
    }
    needs[i] = typical[i] > 0;
  }
  return allocate(typical, needs, total_samples);
}

std::vector<int> element_columns(const SampleAllocation& allocation) {
  std::vector<int> columns{0};
  for (int n : allocation.intervals) columns.push_back(columns.back() + n);
  return columns;
}

std::vector<Vec2> sample_profile(const ProfileSolution& solution,
                                 const SampleAllocation& allocation) {
  if (allocation.intervals.size() != solution.elements.size()) {
    throw ArgumentError(
        "allocation",
        fmt::format("sampling: the allocation has {} elements, the profile solution {}",
                    allocation.intervals.size(), solution.elements.size()));
  }
  std::vector<Vec2> samples;
  samples.reserve(static_cast<std::size_t>(allocation.total_samples()));
  for (std::size_t i = 0; i < solution.elements.size(); ++i) {
    int n = allocation.intervals[i];
    for (int k = 0; k < n; ++k) {
      double fraction = static_cast<double>(k) / static_cast<double>(n);
      samples.push_back(element_point(solution.elements[i], fraction));
    }
  }
  samples.push_back(solution.problem.end);
  return samples;
}

}  // namespace fishbone::geom
