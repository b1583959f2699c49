#include "render/draw_list.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace specula::render {

SortMode parse_sort_mode(std::string_view text) {
  if (text == "none") return SortMode::None;
  if (text == "state") return SortMode::State;
  throw std::invalid_argument("unknown sort mode '" + std::string(text) + "' (none, state)");
}

std::string_view to_string(SortMode mode) { return mode == SortMode::None ? "none" : "state"; }

void sort_draw_list(std::vector<DrawCommand>& commands, SortMode mode) {
  if (mode == SortMode::None) return;
  std::stable_sort(commands.begin(), commands.end(), [](const DrawCommand& a, const DrawCommand& b) { return a.key < b.key; });
}

}  // namespace specula::render
