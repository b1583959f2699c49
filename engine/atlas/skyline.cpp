#include "atlas/skyline.h"

#include <algorithm>

namespace specula::atlas {

namespace {

PackOptions with_page_side(PackOptions options, uint32_t page_side) {
  if (page_side != 0) options.max_side = std::min(page_side, options.max_side);
  return options;
}

}  // namespace

SkylinePacker::SkylinePacker(const PackOptions& options, uint32_t page_side)
    : grid_(with_page_side(options, page_side)), page_side_(grid_.max_page_side()) {
  grid_.check(std::span<const Size>{});
}

Placement SkylinePacker::add(const Size& size) {
  grid_.check(size, added_);
  const uint32_t w = uint32_t(grid_.tile_width(size)), h = uint32_t(grid_.tile_height(size));
  // The first page with room, so earlier pages fill up before later ones get used.
  std::optional<SkylineFit> fit;
  uint32_t page = 0;
  while (page < bins_.size() && !(fit = bins_[page].best_fit(w, h))) ++page;
  if (!fit) {  // grid_.check made sure a fresh page holds it
    const uint32_t cells = grid_.cells_per_side(page_side_);
    bins_.emplace_back(cells, cells);
    fit = bins_.back().best_fit(w, h);
  }
  bins_[page].place(*fit, w, h);
  ++added_;
  return grid_.texture_position(page, fit->x, fit->y);
}

std::vector<Page> SkylinePacker::pages() const { return std::vector<Page>(bins_.size(), Page{page_side_, page_side_}); }

std::string SkylinePacker::check() const {
  for (size_t p = 0; p < bins_.size(); ++p)
    if (std::string problem = bins_[p].check(); !problem.empty()) return "page " + std::to_string(p) + ": " + problem;
  return {};
}

Packing pack_skyline(std::span<const Size> sizes, const PackOptions& options, uint32_t page_side) {
  SkylinePacker packer(options, page_side);
  Packing packing;
  for (const Size& s : sizes) packing.placements.push_back(packer.add(s));
  packing.pages = packer.pages();
  return packing;
}

std::optional<Packing> pack_skyline_on_page(std::span<const Size> sizes, const PackOptions& options, uint32_t side) {
  const TileGrid grid(options);
  grid.check(sizes);
  SkylineBin bin(grid.cells_per_side(side), grid.cells_per_side(side));
  Packing packing;
  packing.pages = {Page{side, side}};
  for (const Size& s : sizes) {
    const uint32_t w = uint32_t(grid.tile_width(s)), h = uint32_t(grid.tile_height(s));
    const auto fit = bin.best_fit(w, h);
    if (!fit) return std::nullopt;
    bin.place(*fit, w, h);
    packing.placements.push_back(grid.texture_position(0, fit->x, fit->y));
  }
  return packing;
}

}  // namespace specula::atlas
