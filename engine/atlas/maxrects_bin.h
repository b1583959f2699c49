#pragma once
// One page of the MaxRects packer, in grid cells (tile_grid.h). The free space is kept as the list
// of maximal free rectangles (they overlap each other); a tile goes where it leaves the shortest
// leftover side (best short side fit), then every free rectangle it cuts is split into the up to
// four maximal rectangles around it, and free rectangles inside others are dropped.
#include <cstdint>
#include <optional>
#include <vector>

#include "atlas/tile_grid.h"

namespace specula::atlas {

struct MaxRectsFit {
  uint32_t x = 0, y = 0;
  uint32_t short_leftover = 0, long_leftover = 0;  // of the free rectangle it goes into
  // Better fits first: shortest leftover side, then longest, then top-most, then left-most.
  bool better_than(const MaxRectsFit& o) const;
};

// How best_fit ranks the free rectangles a tile fits in.
enum class FitRule {
  BestShortSide,  // the shortest leftover side (the default, MaxRects' BSSF)
  BottomLeft,     // the top-most position, then the left-most ("Tetris")
  BestArea,       // the smallest free rectangle, then the shortest leftover side
};

class MaxRectsBin {
 public:
  MaxRectsBin(uint32_t width, uint32_t height);

  // Where a width x height tile fits best, or nullopt when no free rectangle holds it.
  std::optional<MaxRectsFit> best_fit(uint32_t width, uint32_t height, FitRule rule = FitRule::BestShortSide) const;
  // Marks the rectangle used; it must lie in free space (a best_fit result).
  void place(const CellRect& rect);

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  const std::vector<CellRect>& free_rects() const { return free_; }

 private:
  uint32_t width_, height_;
  std::vector<CellRect> free_;
  std::vector<CellRect> fresh_;  // scratch: the pieces one place() cuts, kept to avoid allocations
};

}  // namespace specula::atlas
