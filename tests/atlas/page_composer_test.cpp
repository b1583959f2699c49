// Atlas pages with per-tile mip chains and gutters (atlas/page_composer.h). The reference for
// what a gutter must hold is the Vulkan specification's texel addressing (its wrap formulas for
// repeat, mirrored repeat and clamp-to-edge, written here from the spec, not from the composer):
// at every kept level, the texels around a tile are what a sampler reading the texture alone
// would fetch there, and nothing in a tile's reach belongs to another tile.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <random>

#include "atlas/live_pages.h"
#include "atlas/page_composer.h"

namespace specula::atlas {
namespace {

// Vulkan 1.3, 16.9.3 "Wrapping Operation": texel index i of a level n texels wide.
int32_t vulkan_wrap(int32_t i, int32_t n, EdgeRule rule) {
  switch (rule) {
    case EdgeRule::Repeat: return ((i % n) + n) % n;  // i mod n
    case EdgeRule::Mirror: {                          // (n - 1) - mirror((i mod 2n) - n)
      const int32_t m = (((i % (2 * n)) + 2 * n) % (2 * n)) - n;
      const int32_t mirror = m >= 0 ? m : -(1 + m);
      return (n - 1) - mirror;
    }
    case EdgeRule::Clamp: return std::clamp(i, 0, n - 1);
  }
  return 0;
}

// A texture whose every texel of every level is distinct: (tile, level, x, y) encoded in RGBA.
struct TestTexture {
  std::vector<std::vector<uint8_t>> levels;
  TileSource source;
};

TestTexture make_texture(uint8_t id, uint32_t w, uint32_t h, EdgeRule u, EdgeRule v) {
  TestTexture t;
  for (uint32_t l = 0;; ++l) {
    const uint32_t lw = std::max(1u, w >> l), lh = std::max(1u, h >> l);
    std::vector<uint8_t> texels(size_t(lw) * lh * 4);
    for (uint32_t y = 0; y < lh; ++y)
      for (uint32_t x = 0; x < lw; ++x) {
        uint8_t* p = &texels[(size_t(y) * lw + x) * 4];
        p[0] = id, p[1] = uint8_t(l), p[2] = uint8_t(x), p[3] = uint8_t(y);
      }
    t.levels.push_back(std::move(texels));
    if (lw == 1 && lh == 1) break;
  }
  for (uint32_t l = 0; l < t.levels.size(); ++l)
    t.source.levels.push_back({std::max(1u, w >> l), std::max(1u, h >> l), t.levels[l]});
  t.source.wrap_u = u, t.source.wrap_v = v;
  return t;
}

const uint8_t* texel(const ComposedPage& page, uint32_t level, int64_t x, int64_t y) {
  const uint32_t side = std::max(1u, page.side >> level);
  return &page.levels[level][(size_t(y) * side + size_t(x)) * 4];
}

// Every tile of `textures` at `placements` on `pages` holds, with its gutter, what the sampler
// would fetch from that texture alone, at each of `level_count` levels.
void check_tiles(const std::vector<TestTexture>& textures, const std::vector<ComposedPage>& pages,
                 const std::vector<Placement>& placements, uint32_t level_count, const ComposeOptions& options) {
  ComposedAtlas atlas{pages, placements, level_count};
  for (size_t i = 0; i < textures.size(); ++i) {
    const Placement& at = atlas.placements[i];
    const ComposedPage& page = atlas.pages[at.page];
    for (uint32_t l = 0; l < atlas.level_count; ++l) {
      // The tile starts on a whole texel of every kept level.
      ASSERT_EQ(at.x % (1u << l), 0u);
      ASSERT_EQ(at.y % (1u << l), 0u);
      const Rgba8Level& level = textures[i].source.levels[std::min<size_t>(l, textures[i].source.levels.size() - 1)];
      const int64_t g = options.gutter >> l, x0 = at.x >> l, y0 = at.y >> l;
      for (int64_t dy = -g; dy < int64_t(level.height) + g; ++dy)
        for (int64_t dx = -g; dx < int64_t(level.width) + g; ++dx) {
          const uint8_t* p = texel(page, l, x0 + dx, y0 + dy);
          const int32_t ex = vulkan_wrap(int32_t(dx), int32_t(level.width), textures[i].source.wrap_u);
          const int32_t ey = vulkan_wrap(int32_t(dy), int32_t(level.height), textures[i].source.wrap_v);
          ASSERT_EQ(p[0], i) << "tile " << i << " level " << l << " at (" << dx << ", " << dy << ") holds tile " << int(p[0]);
          ASSERT_EQ(p[1], std::min<size_t>(l, textures[i].source.levels.size() - 1)) << "tile " << i << " level " << l;
          ASSERT_EQ(p[2], uint8_t(ex)) << "tile " << i << " level " << l << " dx " << dx;
          ASSERT_EQ(p[3], uint8_t(ey)) << "tile " << i << " level " << l << " dy " << dy;
        }
    }
  }
}

void check_atlas(const std::vector<TestTexture>& textures, const ComposeOptions& options) {
  std::vector<TileSource> sources;
  for (const TestTexture& t : textures) sources.push_back(t.source);
  const ComposedAtlas atlas = compose_atlas(sources, options);
  ASSERT_EQ(atlas.placements.size(), textures.size());
  const uint32_t kept = options.gutter == 0 ? 1 : uint32_t(std::bit_width(options.gutter));
  EXPECT_EQ(atlas.level_count, std::min(kept, atlas_level_count({.clamp_lod = false}, atlas.pages[0].side)));
  check_tiles(textures, atlas.pages, atlas.placements, atlas.level_count, options);
}

TEST(AtlasPageComposer, GuttersHoldWhatTheSamplerWouldFetchAtEveryKeptLevel) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<uint32_t> size(1, 90);
  const EdgeRule rules[] = {EdgeRule::Clamp, EdgeRule::Repeat, EdgeRule::Mirror};
  for (uint32_t gutter : {1u, 2u, 4u, 8u}) {
    std::vector<TestTexture> textures;
    for (uint8_t i = 0; i < 40; ++i) textures.push_back(make_texture(i, size(rng), size(rng), rules[i % 3], rules[(i / 3) % 3]));
    SCOPED_TRACE("gutter " + std::to_string(gutter));
    check_atlas(textures, {.gutter = gutter, .clamp_lod = true, .max_side = 512});
  }
}

TEST(AtlasPageComposer, PowerOfTwoTexturesKeepOneTexelOfGutterAtTheLastKeptLevel) {
  std::vector<TestTexture> textures;
  for (uint8_t i = 0; i < 12; ++i) textures.push_back(make_texture(i, 16u << (i % 4), 16u << ((i + 1) % 4), EdgeRule::Repeat, EdgeRule::Clamp));
  check_atlas(textures, {.gutter = 8, .clamp_lod = true, .max_side = 1024});
}

TEST(AtlasPageComposer, WithoutTheClampTheWholeChainIsKept) {
  std::vector<TileSource> sources;
  std::vector<TestTexture> textures;
  for (uint8_t i = 0; i < 4; ++i) textures.push_back(make_texture(i, 32, 32, EdgeRule::Clamp, EdgeRule::Clamp));
  for (const TestTexture& t : textures) sources.push_back(t.source);
  const ComposedAtlas atlas = compose_atlas(sources, {.gutter = 0, .clamp_lod = false, .max_side = 64});
  ASSERT_EQ(atlas.pages.size(), 1u);
  EXPECT_EQ(atlas.level_count, uint32_t(std::bit_width(atlas.pages[0].side)));
  EXPECT_EQ(atlas.pages[0].levels.back().size(), 4u);  // down to 1 x 1
}

// Textures added one at a time (atlas/live_pages.h): after each add every tile so far, the new one
// and the earlier ones, holds what the sampler would fetch; the add wrote its own region of each
// level and nothing else (every texel outside the regions so far is still 0); a texture no page
// has room for opens a page.
TEST(AtlasLivePages, EachAddWritesItsOwnTileOnlyAndEarlierTilesStay) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<uint32_t> size(1, 90);
  const EdgeRule rules[] = {EdgeRule::Clamp, EdgeRule::Repeat, EdgeRule::Mirror};
  for (uint32_t gutter : {1u, 4u, 16u}) {
    SCOPED_TRACE("gutter " + std::to_string(gutter));
    const ComposeOptions options{.gutter = gutter, .clamp_lod = true, .max_side = 4096};
    LivePages live(options, 256);
    std::vector<TestTexture> textures;
    std::vector<Placement> placements;
    std::vector<std::vector<std::vector<LevelRegion>>> regions;  // per page, per level: what adds wrote
    bool opened_more = false;
    for (uint8_t i = 0; i < 30; ++i) {
      textures.push_back(make_texture(i, size(rng), size(rng), rules[i % 3], rules[(i / 3) % 3]));
      const size_t pages_before = live.pages().size();
      const LiveTile t = live.add(textures.back().source);
      placements.push_back(t.placement);
      EXPECT_EQ(t.opened_page, live.pages().size() == pages_before + 1);
      opened_more = opened_more || (t.opened_page && i > 0);
      ASSERT_EQ(t.regions.size(), live.level_count());
      regions.resize(live.pages().size(), std::vector<std::vector<LevelRegion>>(live.level_count()));
      for (uint32_t l = 0; l < live.level_count(); ++l) {
        const LevelRegion& r = t.regions[l];
        const uint32_t g = gutter >> l;
        const Rgba8Level& level = textures.back().source.levels[std::min<size_t>(l, textures.back().source.levels.size() - 1)];
        EXPECT_EQ(r.x, (t.placement.x >> l) - g);  // a live tile lies wholly inside its page
        EXPECT_EQ(r.width, level.width + 2 * g);
        EXPECT_EQ(r.height, level.height + 2 * g);
        regions[t.placement.page][l].push_back(r);
      }
      check_tiles(textures, live.pages(), placements, live.level_count(), options);
      if (::testing::Test::HasFatalFailure()) return;
    }
    EXPECT_TRUE(opened_more) << "30 textures of up to 90 texels fill more than one 256-texel page";
    EXPECT_EQ(live.level_count(), uint32_t(std::bit_width(gutter)));
    for (size_t p = 0; p < live.pages().size(); ++p)
      for (uint32_t l = 0; l < live.level_count(); ++l) {
        const uint32_t side = std::max(1u, live.pages()[p].side >> l);
        for (uint32_t y = 0; y < side; ++y)
          for (uint32_t x = 0; x < side; ++x) {
            const bool written = std::any_of(regions[p][l].begin(), regions[p][l].end(), [&](const LevelRegion& r) {
              return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
            });
            if (written) continue;
            const uint8_t* t = texel(live.pages()[p], l, x, y);
            ASSERT_TRUE(t[0] == 0 && t[1] == 0 && t[2] == 0 && t[3] == 0) << "page " << p << " level " << l << " (" << x << ", " << y << ")";
          }
      }
  }
}

TEST(AtlasLivePages, TileLargerThanAPageIsRefusedAndChangesNothing) {
  LivePages live({.gutter = 4, .clamp_lod = true, .max_side = 4096}, 64);
  const TestTexture small = make_texture(1, 20, 20, EdgeRule::Clamp, EdgeRule::Clamp);
  const TestTexture large = make_texture(2, 60, 8, EdgeRule::Clamp, EdgeRule::Clamp);  // 60 + 2 x 4 > 64
  live.add(small.source);
  const std::vector<ComposedPage> before = live.pages();
  EXPECT_THROW(live.add(large.source), PackError);
  ASSERT_EQ(live.pages().size(), before.size());
  EXPECT_EQ(live.pages()[0].levels, before[0].levels);
}

TEST(AtlasPageComposer, GutterThatIsNotAPowerOfTwoIsRefused) {
  const std::vector<uint8_t> white(4 * 4 * 4, 255);
  const std::vector<TileSource> one{{.levels = {{4, 4, white}}}};
  EXPECT_THROW(compose_atlas(one, {.gutter = 3}), PackError);
  EXPECT_THROW(compose_atlas(std::vector<TileSource>{TileSource{}}, {.gutter = 4}), PackError);
}

}  // namespace
}  // namespace specula::atlas
