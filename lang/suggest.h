#pragma once
// "Did you mean": the closest candidate by edit distance (insertions, deletions, substitutions
// and transpositions of neighbours each count 1).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fishbone::lang {

std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `wanted` when it is close enough: at most a third of the longer name's
// length (at least 1), and fewer edits than `wanted` has characters (so 'y' never suggests 'a').
// Ties go to the alphabetically first.
std::optional<std::string> closest_name(std::string_view wanted,
                                        const std::vector<std::string>& candidates);

// "; did you mean 'radius'?" or "".
std::string did_you_mean(std::string_view wanted, const std::vector<std::string>& candidates);

}  // namespace fishbone::lang
