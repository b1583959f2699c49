// The streaming skyline packer: after every add its own checker (SkylinePacker::check) and the
// independent one (packing_checker.h) must both find the packing so far valid.
#include <gtest/gtest.h>

#include "atlas/seeded_sets.h"
#include "atlas/skyline.h"
#include "packing_checker.h"

namespace specula::atlas {
namespace {

using testing::check_packing;

// Adds `sizes` one by one on pages of `page_side`, checking after each add.
void add_and_check_each(std::span<const Size> sizes, const PackOptions& options, uint32_t page_side) {
  SkylinePacker packer(options, page_side);
  Packing so_far;
  for (size_t i = 0; i < sizes.size(); ++i) {
    so_far.placements.push_back(packer.add(sizes[i]));
    so_far.pages = packer.pages();
    const std::string own = packer.check(), independent = check_packing(sizes.first(i + 1), options, so_far);
    ASSERT_EQ(own, "") << "after add " << i;
    ASSERT_EQ(independent, "") << "after add " << i;
  }
}

TEST(Skyline, IncrementalAddsOfSeededSetsStayValid) {
  for (const RectSet& set : seeded_sets()) {
    SCOPED_TRACE(set.name);
    add_and_check_each(set.sizes, {.max_side = 16384}, 1024);  // several pages
    add_and_check_each(set.sizes, {.max_side = 16384, .gutter = 4, .block_align = true}, 2048);
    add_and_check_each(set.sizes, {.max_side = 16384, .gutter = 3, .power_of_two = true}, 1500);  // pages of 1024
  }
}

TEST(Skyline, IncrementalAddsOfRandomSetsStayValid) {
  for (uint32_t seed = 0; seed < 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto sizes = random_sizes(seed, 150, 1, 200 + seed * 10);
    add_and_check_each(sizes, {.max_side = 4096, .gutter = seed % 5, .block_align = seed % 2 == 1}, 512 + seed * 16);
  }
}

TEST(Skyline, OfflinePackingIsValid) {
  for (const RectSet& set : seeded_sets()) {
    const PackOptions options{.max_side = 2048, .gutter = 2};
    EXPECT_EQ(check_packing(set.sizes, options, pack_skyline(set.sizes, options)), "") << set.name;
  }
}

TEST(Skyline, PagesFollowTheOptions) {
  EXPECT_EQ(SkylinePacker({.max_side = 1000, .power_of_two = true}).page_side(), 512u);
  EXPECT_EQ(SkylinePacker({.max_side = 1003, .block_align = true}).page_side(), 1000u);
  EXPECT_EQ(SkylinePacker({.max_side = 4096}, 300).page_side(), 300u);
  EXPECT_THROW(SkylinePacker({.max_side = 2, .block_align = true}), PackError);
}

TEST(Skyline, BadAddsAreClearErrorsAndLeaveThePackerUsable) {
  SkylinePacker packer({.max_side = 4096, .gutter = 2}, 256);
  packer.add({100, 100});
  try {
    packer.add({300, 10});
    FAIL() << "no error for a tile wider than the page";
  } catch (const PackError& e) {
    EXPECT_STREQ(e.what(), "atlas: rectangle 1 (300x10) with a gutter of 2 does not fit a page of 256 texels");
  }
  EXPECT_THROW(packer.add({10, 0}), PackError);
  const Placement p = packer.add({252, 252});  // exactly a page with its gutter: a second page
  EXPECT_EQ(p, (Placement{1, 2, 2}));
  EXPECT_EQ(packer.check(), "");
  EXPECT_EQ(packer.pages().size(), 2u);
}

}  // namespace
}  // namespace specula::atlas
