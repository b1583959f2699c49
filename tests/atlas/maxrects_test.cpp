// MaxRects packings checked by the independent checker (packing_checker.h), and its limits.
#include <gtest/gtest.h>

#include <random>

#include "atlas/maxrects.h"
#include "atlas/seeded_sets.h"
#include "packing_checker.h"

namespace specula::atlas {
namespace {

using testing::check_packing;

struct Variant {
  uint32_t gutter;
  bool block_align, power_of_two;
};
const Variant kVariants[] = {{0, false, false}, {4, false, false}, {1, true, false}, {3, false, true}, {4, true, true}};

TEST(MaxRects, EverySeededSetIsValidOnOnePage) {
  for (const RectSet& set : seeded_sets())
    for (const Variant& v : kVariants) {
      const PackOptions options{.max_side = 16384, .gutter = v.gutter, .block_align = v.block_align, .power_of_two = v.power_of_two};
      const Packing packing = pack_maxrects(set.sizes, options);
      SCOPED_TRACE(set.name + " gutter " + std::to_string(v.gutter) + (v.block_align ? " aligned" : "") + (v.power_of_two ? " pow2" : ""));
      EXPECT_EQ(check_packing(set.sizes, options, packing), "");
      EXPECT_EQ(packing.pages.size(), 1u);
    }
}

TEST(MaxRects, RandomSetsAndOptionsAreValidOnSeveralPages) {
  std::mt19937 rng(7);
  for (uint32_t trial = 0; trial < 40; ++trial) {
    const PackOptions options{.max_side = 256 + uniform_int(rng, 0, 1792), .gutter = uniform_int(rng, 0, 6),
                              .block_align = (rng() & 1) != 0, .power_of_two = (rng() & 2) != 0};
    const auto sizes = random_sizes(trial, uniform_int(rng, 1, 400), 1, uniform_int(rng, 2, 240));
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Packing packing = pack_maxrects(sizes, options);
    EXPECT_EQ(check_packing(sizes, options, packing), "");
  }
}

// 200x200 textures on 512 pages: at most two side by side and two above each other (three need
// 600 texels), so four per page. 101 of them need 26 pages, the last holding one texture on a page
// shrunk to it.
TEST(MaxRects, MoreThanFitsGoesOnExtraPages) {
  const std::vector<Size> sizes(101, Size{200, 200});
  const PackOptions options{.max_side = 512};
  const Packing packing = pack_maxrects(sizes, options);
  EXPECT_EQ(check_packing(sizes, options, packing), "");
  ASSERT_EQ(packing.pages.size(), 26u);
  EXPECT_EQ(packing.pages.back().width, 200u);
  EXPECT_EQ(packing.pages.back().height, 200u);
}

// Sixteen 64x64 squares tile a 256 square exactly: the smallest page, fully occupied.
TEST(MaxRects, PerfectTilingFillsTheSmallestPage) {
  const std::vector<Size> sizes(16, Size{64, 64});
  const Packing packing = pack_maxrects(sizes, {.max_side = 4096});
  ASSERT_EQ(packing.pages.size(), 1u);
  EXPECT_EQ(packing.pages[0].width, 256u);
  EXPECT_EQ(packing.pages[0].height, 256u);
  EXPECT_DOUBLE_EQ(testing::page_occupancy(sizes, packing), 1.0);
}

TEST(MaxRects, DegenerateInputIsAClearError) {
  EXPECT_TRUE(pack_maxrects({}, {}).pages.empty());
  const std::vector<Size> zero = {{16, 16}, {0, 8}};
  try {
    pack_maxrects(zero, {});
    FAIL() << "no error for a 0x8 rectangle";
  } catch (const PackError& e) {
    EXPECT_STREQ(e.what(), "atlas: rectangle 1 (0x8) has no texels");
  }
  const std::vector<Size> huge = {{5000, 10}};
  EXPECT_THROW(pack_maxrects(huge, {.max_side = 4096}), PackError);
  const std::vector<Size> gutter_too_wide = {{4090, 10}};  // 4090 + 2 x 4 > 4096
  EXPECT_THROW(pack_maxrects(gutter_too_wide, {.max_side = 4096, .gutter = 4}), PackError);
  EXPECT_NO_THROW(pack_maxrects(gutter_too_wide, {.max_side = 4096, .gutter = 3}));
  const std::vector<Size> enormous = {{0xFFFFFFFFu, 0xFFFFFFFFu}};  // no wrap-around to a small tile
  EXPECT_THROW(pack_maxrects(enormous, {.max_side = 4096, .gutter = 8}), PackError);
  EXPECT_THROW(pack_maxrects(zero, {.max_side = 3, .block_align = true}), PackError);  // no 4x4 page at all
}

}  // namespace
}  // namespace specula::atlas
