#include "atlas/page_composer.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>

#include "atlas/maxrects.h"

namespace specula::atlas {
namespace {

// Index of texel `i` of a texture `n` texels wide as seen past its edge by `rule`.
uint32_t edge_texel(int64_t i, uint32_t n, EdgeRule rule) {
  const int64_t size = n;
  switch (rule) {
    case EdgeRule::Clamp: return uint32_t(std::clamp<int64_t>(i, 0, size - 1));
    case EdgeRule::Repeat: return uint32_t(((i % size) + size) % size);
    case EdgeRule::Mirror: {
      const int64_t period = 2 * size;
      const int64_t m = ((i % period) + period) % period;
      return uint32_t(m < size ? m : period - 1 - m);
    }
  }
  return 0;
}

}  // namespace

LevelRegion write_tile_level(const TileSource& tile, const Rgba8Level& level, int64_t x0, int64_t y0, uint32_t gutter,
                             uint32_t side, std::vector<uint8_t>& out) {
  const int64_t g = gutter;
  for (int64_t dy = -g; dy < int64_t(level.height) + g; ++dy) {
    const int64_t y = y0 + dy;
    if (y < 0 || y >= side) continue;
    const uint32_t sy = edge_texel(dy, level.height, tile.wrap_v);
    for (int64_t dx = -g; dx < int64_t(level.width) + g; ++dx) {
      const int64_t x = x0 + dx;
      if (x < 0 || x >= side) continue;
      const uint32_t sx = edge_texel(dx, level.width, tile.wrap_u);
      std::memcpy(&out[(size_t(y) * side + size_t(x)) * 4], &level.texels[(size_t(sy) * level.width + sx) * 4], 4);
    }
  }
  const int64_t left = std::max<int64_t>(x0 - g, 0), top = std::max<int64_t>(y0 - g, 0);
  const int64_t right = std::min<int64_t>(x0 + int64_t(level.width) + g, side);
  const int64_t bottom = std::min<int64_t>(y0 + int64_t(level.height) + g, side);
  if (right <= left || bottom <= top) return {};
  return {uint32_t(left), uint32_t(top), uint32_t(right - left), uint32_t(bottom - top)};
}

uint32_t atlas_level_count(const ComposeOptions& options, uint32_t side) {
  const uint32_t full = uint32_t(std::bit_width(std::max(side, 1u)));
  if (!options.clamp_lod) return full;
  const uint32_t clamped = options.gutter == 0 ? 1u : uint32_t(std::bit_width(options.gutter));
  return std::min(clamped, full);
}

uint32_t atlas_grid_cell(const ComposeOptions& options) {
  if (options.gutter != 0 && !std::has_single_bit(options.gutter))
    throw PackError("atlas gutter " + std::to_string(options.gutter) + " is not 0 or a power of two");
  // A power of two: the gutter's, or a 4x4 block's when blocks need it and the gutter is smaller.
  return std::max(options.gutter, options.block_align ? 4u : 1u);
}

Size atlas_tile_cells(const Rgba8Level& l0, const ComposeOptions& options) {
  const uint32_t cell = atlas_grid_cell(options);
  return {(l0.width + 2 * options.gutter + cell - 1) / cell, (l0.height + 2 * options.gutter + cell - 1) / cell};
}

ComposedPage blank_page(uint32_t side, uint32_t level_count) {
  ComposedPage p;
  p.side = side;
  for (uint32_t l = 0; l < level_count; ++l) {
    const size_t s = std::max(1u, side >> l);
    p.levels.emplace_back(s * s * 4, uint8_t(0));
  }
  return p;
}

ComposedAtlas compose_atlas(std::span<const TileSource> tiles, const ComposeOptions& options) {
  // Pack on a grid of `cell` texels: tile = texture + 2 gutters, rounded up to whole cells.
  const uint32_t cell = atlas_grid_cell(options);
  std::vector<Size> cells(tiles.size());
  for (size_t i = 0; i < tiles.size(); ++i) {
    if (tiles[i].levels.empty()) throw PackError("atlas tile " + std::to_string(i) + " has no texels");
    cells[i] = atlas_tile_cells(tiles[i].levels[0], options);
  }
  const Packing packing = pack_maxrects(cells, {.max_side = options.max_side / cell});

  ComposedAtlas atlas;
  // One level count for every page, so that every tile's shader clamp is the same.
  std::vector<uint32_t> sides;
  for (const Page& page : packing.pages) sides.push_back(std::max(page.width, page.height) * cell);
  atlas.level_count = sides.empty() ? 1 : atlas_level_count(options, sides[0]);
  for (uint32_t side : sides) atlas.level_count = std::min(atlas.level_count, atlas_level_count(options, side));
  for (uint32_t side : sides) atlas.pages.push_back(blank_page(side, atlas.level_count));
  atlas.placements.resize(tiles.size());
  for (size_t i = 0; i < tiles.size(); ++i) {
    const Placement& at = packing.placements[i];
    const Placement texture{at.page, at.x * cell + options.gutter, at.y * cell + options.gutter};
    atlas.placements[i] = texture;
    ComposedPage& page = atlas.pages[at.page];
    for (uint32_t l = 0; l < atlas.level_count; ++l) {
      const Rgba8Level& level = tiles[i].levels[std::min<size_t>(l, tiles[i].levels.size() - 1)];
      write_tile_level(tiles[i], level, int64_t(texture.x >> l), int64_t(texture.y >> l), options.gutter >> l,
                       std::max(1u, page.side >> l), page.levels[l]);
    }
  }
  return atlas;
}

}  // namespace specula::atlas
