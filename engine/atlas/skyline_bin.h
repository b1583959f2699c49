#pragma once
// One page of the skyline packer, in grid cells (tile_grid.h). The page is filled from the top
// down; the skyline is the lowest used row across each run of columns, as segments left to right.
// A tile goes at the start of the segment where its bottom edge ends highest (nearest the top),
// ties broken by the fewest cells it leaves unusable beneath it; it then raises the skyline under
// it. Space below the skyline is never used again, which is what makes adding one tile cheap
// enough to do while streaming.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "atlas/tile_grid.h"

namespace specula::atlas {

struct SkylineSegment {
  uint32_t x = 0;      // first column
  uint32_t width = 0;  // columns
  uint32_t y = 0;      // first free row below the used space
};

struct SkylineFit {
  uint32_t x = 0, y = 0;
  uint64_t waste = 0;  // cells left enclosed under the tile
  bool better_than(const SkylineFit& o) const;
};

class SkylineBin {
 public:
  SkylineBin(uint32_t width, uint32_t height);

  std::optional<SkylineFit> best_fit(uint32_t width, uint32_t height) const;
  // Places a width x height tile at a best_fit result and raises the skyline.
  void place(const SkylineFit& fit, uint32_t width, uint32_t height);

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  const std::vector<SkylineSegment>& skyline() const { return skyline_; }
  const std::vector<CellRect>& placed() const { return placed_; }

  // The packer's own checks of its state: the skyline covers every column once, left to right,
  // with neighbours at different heights; no tile leaves the page, reaches below the skyline or
  // overlaps another. An empty string when all hold, else what is wrong.
  std::string check() const;

 private:
  uint32_t width_, height_;
  std::vector<SkylineSegment> skyline_;
  std::vector<CellRect> placed_;
};

}  // namespace specula::atlas
