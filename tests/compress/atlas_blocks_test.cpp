// Compressed atlas pages: with block_align every tile (texture and gutter) sits on the 4x4 block
// grid of level 0, so the page's blocks over a tile are exactly the blocks of that tile composed
// alone (the same texture, gutter and edge rule on a page of its own) and compressed: no block
// mixes two textures. A gutter of 2 would put tiles on a 2-texel grid without it.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "atlas/page_composer.h"
#include "compress/image_codec.h"

namespace specula::compress {
namespace {

Rgba8Image page_image(const atlas::ComposedPage& page) {
  Rgba8Image image{int(page.side), int(page.side)};
  image.texels = page.levels[0];
  return image;
}

TEST(AtlasBlocks, EveryTileOfACompressedPageIsItsOwnTextureCompressedAlone) {
  std::mt19937 rng(44);
  const uint32_t sizes[][2] = {{13, 7}, {30, 21}, {5, 5}, {64, 3}, {17, 40}, {1, 1}, {9, 26}};
  std::vector<std::vector<uint8_t>> texels;
  std::vector<atlas::TileSource> tiles;
  for (const auto& s : sizes) {
    texels.emplace_back(size_t(s[0]) * s[1] * 4);
    for (uint8_t& t : texels.back()) t = uint8_t(rng());
  }
  for (size_t i = 0; i < texels.size(); ++i)
    tiles.push_back({.levels = {{sizes[i][0], sizes[i][1], texels[i]}},
                     .wrap_u = atlas::EdgeRule(i % 3), .wrap_v = atlas::EdgeRule((i + 1) % 3)});
  const atlas::ComposeOptions options{.gutter = 2, .clamp_lod = true, .max_side = 256, .block_align = true};
  const atlas::ComposedAtlas whole = atlas::compose_atlas(tiles, options);
  ASSERT_EQ(whole.pages.size(), 1u);
  const Rgba8Image page = page_image(whole.pages[0]);
  const std::vector<uint8_t> page_blocks = compress_image(page, Format::Bc1, {.quality = Quality::Fast, .threads = 1});
  const int page_blocks_along = blocks_along(page.width);
  for (size_t i = 0; i < tiles.size(); ++i) {
    SCOPED_TRACE("tile " + std::to_string(i));
    const atlas::ComposedAtlas alone = atlas::compose_atlas(std::span(&tiles[i], 1), options);
    const Rgba8Image own = page_image(alone.pages[0]);
    const std::vector<uint8_t> own_blocks = compress_image(own, Format::Bc1, {.quality = Quality::Fast, .threads = 1});
    // The tile's rectangle: its texture and gutter, from its placement less the gutter.
    const atlas::Placement& at = whole.placements[i];
    const atlas::Placement& own_at = alone.placements[0];
    const int x0 = int(at.x) - 2, y0 = int(at.y) - 2, ox0 = int(own_at.x) - 2, oy0 = int(own_at.y) - 2;
    ASSERT_EQ(x0 % 4, 0) << "the tile starts off the block grid";
    ASSERT_EQ(y0 % 4, 0) << "the tile starts off the block grid";
    const int bw = blocks_along(int(sizes[i][0]) + 4), bh = blocks_along(int(sizes[i][1]) + 4);
    for (int by = 0; by < bh; ++by)
      for (int bx = 0; bx < bw; ++bx) {
        const uint8_t* a = page_blocks.data() + 8 * (size_t(y0 / 4 + by) * size_t(page_blocks_along) + size_t(x0 / 4 + bx));
        const uint8_t* b = own_blocks.data() + 8 * (size_t(oy0 / 4 + by) * size_t(blocks_along(own.width)) + size_t(ox0 / 4 + bx));
        EXPECT_EQ(std::memcmp(a, b, 8), 0) << "block " << bx << "," << by << " of the tile";
      }
  }
}

}  // namespace
}  // namespace specula::compress
