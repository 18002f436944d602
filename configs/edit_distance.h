// Levenshtein distance, for "did you mean ...?" suggestions.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace floatsph {

std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, or "" when none is close enough to be a
// likely typo (distance above max(2, |word| / 2)).
std::string nearest_word(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace floatsph
