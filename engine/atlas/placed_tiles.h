#pragma once
// What a packer produces before it is a Packing: each tile's page and cells. make_packing turns
// them into texture positions in texels and trims each page to the extent its tiles use.
#include <cstdint>
#include <span>

#include "atlas/tile_grid.h"

namespace specula::atlas {

struct PlacedTile {
  uint32_t page = 0;
  CellRect cells;
};

// `tiles[i]` is input i's tile; pages hold at least one tile each. A page is as wide and high as
// its tiles reach, rounded up to a power of two when the options ask for one.
Packing make_packing(const TileGrid& grid, std::span<const PlacedTile> tiles, uint32_t page_count);

// A single square page of `side` texels holding every tile.
Packing make_square_packing(const TileGrid& grid, std::span<const PlacedTile> tiles, uint32_t side);

}  // namespace specula::atlas
