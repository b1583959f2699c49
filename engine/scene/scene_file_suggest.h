#pragma once
// "Did you mean" suggestions for misspelt keys and names in scene files.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace specula::scene {

// Levenshtein distance: insertions, deletions and substitutions of single bytes.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word` if it is close enough to be a likely typo, else empty.
std::string_view closest_match(std::string_view word, std::span<const std::string_view> candidates);

// "; did you mean \"x\"?" for the closest match, or "" when nothing is close.
std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace specula::scene
