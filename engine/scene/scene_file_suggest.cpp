#include "scene/scene_file_suggest.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace specula::scene {

namespace {

// Typos are one or two edits away; a longer word may be a third off and still be recognisable.
// Beyond that a suggestion is more often misleading than helpful.
constexpr std::size_t kMinSuggestionDistance = 2;
constexpr std::size_t kSuggestionLengthDivisor = 3;

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string_view closest_match(std::string_view word, std::span<const std::string_view> candidates) {
  const std::size_t limit = std::max(kMinSuggestionDistance, word.size() / kSuggestionLengthDivisor);
  std::string_view best;
  std::size_t best_distance = limit + 1;
  for (const std::string_view candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates) {
  const std::string_view match = closest_match(word, candidates);
  return match.empty() ? std::string() : fmt::format("; did you mean \"{}\"?", match);
}

}  // namespace specula::scene
