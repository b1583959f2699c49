#include "atlas/tile_grid.h"

#include <string>

namespace specula::atlas {

namespace {

uint32_t floor_power_of_two(uint32_t v) {
  uint32_t p = 1;
  while (p <= v / 2) p *= 2;
  return v == 0 ? 0 : p;
}

}  // namespace

TileGrid::TileGrid(const PackOptions& options)
    : cell_(options.block_align ? 4 : 1), requested_max_side_(options.max_side), power_of_two_(options.power_of_two) {
  gutter_ = uint32_t((uint64_t(options.gutter) + cell_ - 1) / cell_ * cell_);
  max_page_side_ = options.max_side / cell_ * cell_;
  if (options.power_of_two) max_page_side_ = floor_power_of_two(max_page_side_);
  if (max_page_side_ < cell_) max_page_side_ = 0;
}

void TileGrid::check(std::span<const Size> sizes) const {
  if (max_page_side_ == 0) throw PackError("atlas: a max_side of " + std::to_string(requested_max_side_) + " leaves no page");
  for (size_t i = 0; i < sizes.size(); ++i) check(sizes[i], i);
}

void TileGrid::check(const Size& s, size_t index) const {
  const std::string name = "atlas: rectangle " + std::to_string(index) + " (" + std::to_string(s.width) + "x" +
                           std::to_string(s.height) + ")";
  if (s.width == 0 || s.height == 0) throw PackError(name + " has no texels");
  const uint64_t page_cells = cells_per_side(max_page_side_);
  if (max_page_side_ == 0 || tile_width(s) > page_cells || tile_height(s) > page_cells)
    throw PackError(name + " with a gutter of " + std::to_string(gutter_) + " does not fit a page of " +
                    std::to_string(max_page_side_) + " texels");
}

}  // namespace specula::atlas
