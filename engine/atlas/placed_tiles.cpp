#include "atlas/placed_tiles.h"

#include <algorithm>

namespace specula::atlas {

namespace {

uint32_t ceil_power_of_two(uint32_t v) {
  uint32_t p = 1;
  while (p < v) p *= 2;
  return p;
}

Packing positions(const TileGrid& grid, std::span<const PlacedTile> tiles, uint32_t page_count) {
  Packing packing;
  packing.pages.resize(page_count);
  packing.placements.reserve(tiles.size());
  for (const PlacedTile& t : tiles) packing.placements.push_back(grid.texture_position(t.page, t.cells.x, t.cells.y));
  return packing;
}

}  // namespace

Packing make_packing(const TileGrid& grid, std::span<const PlacedTile> tiles, uint32_t page_count) {
  Packing packing = positions(grid, tiles, page_count);
  for (const PlacedTile& t : tiles) {
    Page& page = packing.pages[t.page];
    page.width = std::max(page.width, t.cells.right() * grid.cell());
    page.height = std::max(page.height, t.cells.bottom() * grid.cell());
  }
  if (grid.power_of_two())
    for (Page& page : packing.pages) page = {ceil_power_of_two(page.width), ceil_power_of_two(page.height)};
  return packing;
}

Packing make_square_packing(const TileGrid& grid, std::span<const PlacedTile> tiles, uint32_t side) {
  Packing packing = positions(grid, tiles, 1);
  packing.pages[0] = {side, side};
  return packing;
}

}  // namespace specula::atlas
