#include "atlas/maxrects.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "atlas/maxrects_bin.h"
#include "atlas/page_search.h"
#include "atlas/placed_tiles.h"

namespace specula::atlas {

namespace {

// Longest side first, then the other side: the large, awkward tiles go in while the page is
// still open, the small ones fill what is left between them.
std::vector<uint32_t> longest_side_first(const TileGrid& grid, std::span<const Size> sizes) {
  std::vector<uint32_t> order(sizes.size());
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](uint32_t i) {
    const uint64_t w = grid.tile_width(sizes[i]), h = grid.tile_height(sizes[i]);
    return std::pair{std::max(w, h), std::min(w, h)};
  };
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) > key(b); });
  return order;
}

// Further orders tried when one page must hold every tile (with each fit rule in turn): a set
// that the longest-side order does not fit on a page often fits by area, or by one side, first.
std::vector<std::vector<uint32_t>> candidate_orders(const TileGrid& grid, std::span<const Size> sizes) {
  std::vector<std::vector<uint32_t>> orders{longest_side_first(grid, sizes)};
  auto by = [&](auto key) {
    std::vector<uint32_t> order = orders[0];
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) > key(b); });
    orders.push_back(std::move(order));
  };
  by([&](uint32_t i) { return grid.tile_width(sizes[i]) * grid.tile_height(sizes[i]); });
  by([&](uint32_t i) { return grid.tile_height(sizes[i]); });
  by([&](uint32_t i) { return grid.tile_width(sizes[i]); });
  by([&](uint32_t i) { return grid.tile_width(sizes[i]) + grid.tile_height(sizes[i]); });
  return orders;
}

CellRect tile_at(const TileGrid& grid, const Size& s, const MaxRectsFit& fit) {
  return {fit.x, fit.y, uint32_t(grid.tile_width(s)), uint32_t(grid.tile_height(s))};
}

// The tiles of `order` on one square page of `side_cells`, into tiles[i] (page `page`); false as
// soon as one does not fit.
bool fill_one_page(const TileGrid& grid, std::span<const Size> sizes, std::span<const uint32_t> order,
                   uint32_t side_cells, uint32_t page, std::vector<PlacedTile>& tiles, FitRule rule = FitRule::BestShortSide) {
  MaxRectsBin bin(side_cells, side_cells);
  for (uint32_t i : order) {
    const auto fit = bin.best_fit(uint32_t(grid.tile_width(sizes[i])), uint32_t(grid.tile_height(sizes[i])), rule);
    if (!fit) return false;
    tiles[i] = {page, tile_at(grid, sizes[i], *fit)};
    bin.place(tiles[i].cells);
  }
  return true;
}

}  // namespace

std::optional<Packing> pack_maxrects_on_page(std::span<const Size> sizes, const PackOptions& options, uint32_t side) {
  const TileGrid grid(options);
  grid.check(sizes);
  std::vector<PlacedTile> tiles(sizes.size());
  for (FitRule rule : {FitRule::BestShortSide, FitRule::BottomLeft, FitRule::BestArea})
    for (const std::vector<uint32_t>& order : candidate_orders(grid, sizes))
      if (fill_one_page(grid, sizes, order, grid.cells_per_side(side), 0, tiles, rule))
        return make_square_packing(grid, tiles, side);
  return std::nullopt;
}

Packing pack_maxrects(std::span<const Size> sizes, const PackOptions& options) {
  const TileGrid grid(options);
  grid.check(sizes);
  if (sizes.empty()) return {};
  const std::vector<uint32_t> order = longest_side_first(grid, sizes);
  const uint32_t full = grid.cells_per_side(grid.max_page_side());
  std::vector<MaxRectsBin> bins;
  std::vector<PlacedTile> tiles(sizes.size());
  for (uint32_t i : order) {
    const uint32_t w = uint32_t(grid.tile_width(sizes[i])), h = uint32_t(grid.tile_height(sizes[i]));
    std::optional<MaxRectsFit> best;
    uint32_t best_page = 0;
    for (uint32_t p = 0; p < bins.size(); ++p)
      if (auto fit = bins[p].best_fit(w, h); fit && (!best || fit->better_than(*best))) best = fit, best_page = p;
    if (!best) {  // TileGrid::check made sure a fresh page holds it
      bins.emplace_back(full, full);
      best_page = uint32_t(bins.size() - 1);
      best = bins.back().best_fit(w, h);
    }
    tiles[i] = {best_page, tile_at(grid, sizes[i], *best)};
    bins[best_page].place(tiles[i].cells);
  }

  // Shrink the last page: its textures again, on the smallest square that holds them.
  const uint32_t last = uint32_t(bins.size() - 1);
  std::vector<uint32_t> on_last;
  std::vector<Size> last_sizes;
  for (uint32_t i : order)
    if (tiles[i].page == last) on_last.push_back(i), last_sizes.push_back(sizes[i]);
  std::vector<PlacedTile> trial(sizes.size());
  const uint32_t side = smallest_square_side(grid, square_side_lower_bound(grid, last_sizes), [&](uint32_t s) {
    return fill_one_page(grid, sizes, on_last, grid.cells_per_side(s), last, trial);
  });
  fill_one_page(grid, sizes, on_last, grid.cells_per_side(side), last, tiles);  // the full page fits them, so side > 0
  return make_packing(grid, tiles, uint32_t(bins.size()));
}

}  // namespace specula::atlas
