#pragma once
// Atlas pages with mip chains that stay correct per tile (docs/atlases.md): every tile's level L
// is its own texture's level L, never a filtered mix of neighbours, and a gutter of g texels
// around it repeats the texture's edge as its sampler would (clamp-to-edge, repeat, mirrored
// repeat). With g a power of two, tiles are placed on a grid of g texels, so at every level
// L <= log2(g) a tile starts on a whole texel and keeps g / 2^L gutter texels: sampling a tile
// at those levels never reads another tile. Levels past log2(g) would, so a page built with
// `clamp_lod` stops there, and the shader samples up to that level only.
//
//   ComposedAtlas atlas = compose_atlas(tiles, {.gutter = 4, .clamp_lod = true});
//   atlas.pages[p].levels[L]   // RGBA8 texels of level L of page p, rows top first
#include <cstdint>
#include <span>
#include <vector>

#include "atlas/pack_types.h"

namespace specula::atlas {

// How a texture continues past its edge: what its gutter holds.
enum class EdgeRule { Clamp, Repeat, Mirror };

struct Rgba8Level {
  uint32_t width = 0, height = 0;
  std::span<const uint8_t> texels;  // width * height * 4
};

struct TileSource {
  std::vector<Rgba8Level> levels;  // the texture's own mip chain, level 0 first
  EdgeRule wrap_u = EdgeRule::Clamp, wrap_v = EdgeRule::Clamp;
};

struct ComposeOptions {
  uint32_t gutter = 4;         // 0 or a power of two
  bool clamp_lod = true;       // levels 0..log2(gutter) only; false: the whole chain (tiles bleed)
  uint32_t max_side = 4096;    // largest page side in texels
  // Tiles (texture and gutter) on the 4x4 block grid at level 0 whatever the gutter, for pages
  // that are block-compressed: no block then holds texels of two tiles.
  bool block_align = false;
};

struct ComposedPage {
  uint32_t side = 0;                        // level 0 is side x side
  std::vector<std::vector<uint8_t>> levels;  // RGBA8, level L is max(1, side >> L) square
};

struct ComposedAtlas {
  std::vector<ComposedPage> pages;
  std::vector<Placement> placements;  // per tile: its page and its level-0 texel position
  uint32_t level_count = 1;           // of every page
};

// The grid tiles sit on: the gutter's texels, at least 1. Throws PackError for a gutter that is
// not 0 or a power of two.
uint32_t atlas_grid_cell(const ComposeOptions& options);
// A tile (texture plus a gutter each side) in whole cells of that grid.
Size atlas_tile_cells(const Rgba8Level& level0, const ComposeOptions& options);
// A page of `side` texels with `level_count` levels, every texel 0.
ComposedPage blank_page(uint32_t side, uint32_t level_count);

// Texels [x, x + width) x [y, y + height) of one level of a page.
struct LevelRegion {
  uint32_t x = 0, y = 0, width = 0, height = 0;
};

// Writes `level` of `tile` with `gutter` texels on each side, its first texel at (x0, y0) of a
// level `side` texels square (RGBA8 `out`), clipped to that level; returns what it wrote.
LevelRegion write_tile_level(const TileSource& tile, const Rgba8Level& level, int64_t x0, int64_t y0, uint32_t gutter,
                             uint32_t side, std::vector<uint8_t>& out);

// Throws PackError for a gutter that is not 0 or a power of two, or a tile no page holds.
ComposedAtlas compose_atlas(std::span<const TileSource> tiles, const ComposeOptions& options);

// The level count compose_atlas gives pages of `side` texels.
uint32_t atlas_level_count(const ComposeOptions& options, uint32_t side);

}  // namespace specula::atlas
