#pragma once
// The grid the packers work on. Without block alignment a grid cell is one texel; with it, one
// 4x4 block, so that packing whole cells gives block-aligned positions and sizes for free. A
// texture's tile (texture plus gutter, rounded up to cells) is what a packer places.
#include <cstdint>
#include <span>

#include "atlas/pack_types.h"

namespace specula::atlas {

struct CellRect {
  uint32_t x = 0, y = 0, width = 0, height = 0;  // in cells
  uint32_t right() const { return x + width; }
  uint32_t bottom() const { return y + height; }
};

class TileGrid {
 public:
  explicit TileGrid(const PackOptions& options);

  uint32_t cell() const { return cell_; }      // texels per cell side: 1, or 4 with block alignment
  uint32_t gutter() const { return gutter_; }  // texels of gutter kept: the option rounded up to cells
  // The largest page side allowed, in texels: max_side rounded down to cells (and to a power of
  // two when asked). 0 when no page is possible.
  uint32_t max_page_side() const { return max_page_side_; }
  bool power_of_two() const { return power_of_two_; }

  // Tile size in cells; 64-bit so that huge input cannot wrap around.
  uint64_t tile_width(const Size& s) const { return cells(s.width) + 2 * uint64_t(gutter_ / cell_); }
  uint64_t tile_height(const Size& s) const { return cells(s.height) + 2 * uint64_t(gutter_ / cell_); }
  uint32_t cells_per_side(uint32_t side_texels) const { return side_texels / cell_; }

  // The texture's first texel for a tile placed at cell (cx, cy).
  Placement texture_position(uint32_t page, uint32_t cx, uint32_t cy) const {
    return {page, cx * cell_ + gutter_, cy * cell_ + gutter_};
  }

  // Throws PackError for any size no page of max_page_side() holds, or when no page is possible;
  // the message names the rectangle by its index (in `sizes`, or `index`).
  void check(std::span<const Size> sizes) const;
  void check(const Size& size, size_t index) const;

 private:
  uint64_t cells(uint32_t texels) const { return (uint64_t(texels) + cell_ - 1) / cell_; }

  uint32_t cell_ = 1;
  uint32_t gutter_ = 0;
  uint32_t max_page_side_ = 0;
  uint32_t requested_max_side_ = 0;
  bool power_of_two_ = false;
};

}  // namespace specula::atlas
