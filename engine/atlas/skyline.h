#pragma once
// The skyline packer for textures that arrive one at a time while streaming (skyline_bin.h): each
// add places one texture at once and never moves an earlier one. Pages are square, of a side
// fixed up front; a texture that fits on no page so far opens a new one.
//
//   SkylinePacker packer({.max_side = 4096, .gutter = 4});
//   Placement p = packer.add({256, 128});   // p.page, p.x, p.y
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "atlas/pack_types.h"
#include "atlas/skyline_bin.h"
#include "atlas/tile_grid.h"

namespace specula::atlas {

class SkylinePacker {
 public:
  // Pages of `page_side` texels (0: the largest the options allow), rounded down to the grid
  // cell (a power of two when asked). Throws PackError when that leaves no page.
  explicit SkylinePacker(const PackOptions& options, uint32_t page_side = 0);

  // Places one texture; throws PackError (naming it by the number of textures added before it)
  // when it has no texels or its tile is larger than a page.
  Placement add(const Size& size);

  uint32_t page_side() const { return page_side_; }
  std::vector<Page> pages() const;
  const std::vector<SkylineBin>& bins() const { return bins_; }
  // SkylineBin::check of every page: empty when the packer's state is consistent.
  std::string check() const;

 private:
  TileGrid grid_;  // the options' grid with this packer's page side as the largest
  uint32_t page_side_ = 0;
  uint32_t added_ = 0;
  std::vector<SkylineBin> bins_;
};

// Every size added in input order (the order textures arrive in), on as many pages as needed.
Packing pack_skyline(std::span<const Size> sizes, const PackOptions& options, uint32_t page_side = 0);

// Every size, in input order, on one square page of `side` texels, or nullopt when not all fit.
std::optional<Packing> pack_skyline_on_page(std::span<const Size> sizes, const PackOptions& options, uint32_t side);

}  // namespace specula::atlas
