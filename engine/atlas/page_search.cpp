#include "atlas/page_search.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace specula::atlas {

uint64_t square_side_lower_bound(const TileGrid& grid, std::span<const Size> sizes) {
  uint64_t area = 0, longest = 0;
  for (const Size& s : sizes) {
    area += grid.tile_width(s) * grid.tile_height(s);
    longest = std::max({longest, grid.tile_width(s), grid.tile_height(s)});
  }
  uint64_t side = uint64_t(std::sqrt(double(area)));
  while (side * side < area) ++side;  // exact ceiling whatever sqrt rounded to
  return std::max(side, longest) * grid.cell();
}

uint32_t smallest_square_side(const TileGrid& grid, uint64_t lower_bound, const std::function<bool(uint32_t)>& fits) {
  const uint32_t largest = grid.max_page_side();
  if (largest == 0 || lower_bound > largest) return 0;
  std::vector<uint32_t> sides;  // the allowed sides from lower_bound up, ascending
  if (grid.power_of_two()) {
    for (uint64_t s = grid.cell(); s <= largest; s *= 2)
      if (s >= lower_bound) sides.push_back(uint32_t(s));
  } else {
    const uint64_t cell = grid.cell();
    for (uint64_t s = std::max<uint64_t>((lower_bound + cell - 1) / cell, 1) * cell; s <= largest; s += cell)
      sides.push_back(uint32_t(s));
  }
  if (sides.empty() || !fits(sides.back())) return 0;
  size_t lo = 0, hi = sides.size() - 1;  // invariant: sides[hi] fits
  while (lo < hi) {
    const size_t mid = lo + (hi - lo) / 2;
    if (fits(sides[mid])) hi = mid;
    else lo = mid + 1;
  }
  return sides[hi];
}

}  // namespace specula::atlas
