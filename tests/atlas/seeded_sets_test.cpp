// The seeded sets are the same everywhere: std::mt19937's output is fixed by the standard (its
// 10000th value from the default seed is 4123659995, [rand.predef]), and uniform_int is plain
// integer arithmetic on it.
#include <gtest/gtest.h>

#include <algorithm>

#include "atlas/seeded_sets.h"

namespace specula::atlas {
namespace {

TEST(SeededSets, TheGeneratorIsTheStandardOne) {
  std::mt19937 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 4123659995u);
}

// Multiply-shift maps the 32-bit draw d to lo + floor(d * n / 2^32): the extremes of d give the
// ends of the range.
TEST(SeededSets, UniformIntCoversItsRangeAndNoMore) {
  std::mt19937 rng(1);
  uint32_t lo = 1000, hi = 0;
  std::vector<int> seen(5, 0);
  for (int i = 0; i < 100000; ++i) {
    const uint32_t v = uniform_int(rng, 5, 9);
    lo = std::min(lo, v), hi = std::max(hi, v);
    ++seen[v - 5];
  }
  EXPECT_EQ(lo, 5u);
  EXPECT_EQ(hi, 9u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(seen[k], 20000, 600);  // 4.5 sigma of a binomial(1e5, 0.2)
}

TEST(SeededSets, SizesAreWhatTheNamesSay) {
  const auto sets = seeded_sets();
  ASSERT_EQ(sets.size(), 4u);
  auto within = [](const RectSet& s, uint32_t lo, uint32_t hi) {
    return std::all_of(s.sizes.begin(), s.sizes.end(),
                       [&](const Size& z) { return z.width >= lo && z.width <= hi && z.height >= lo && z.height <= hi; });
  };
  EXPECT_EQ(sets[0].sizes.size(), 200u);
  EXPECT_TRUE(within(sets[0], 16, 256));
  EXPECT_EQ(sets[1].sizes.size(), 1000u);
  EXPECT_TRUE(within(sets[1], 8, 128));
  EXPECT_EQ(sets[2].sizes.size(), 100u);
  for (const Size& s : sets[2].sizes) EXPECT_TRUE(s.width == s.height && s.width >= 32 && s.width <= 512 && (s.width & (s.width - 1)) == 0);
  EXPECT_EQ(sets[3].sizes.size(), 500u);
  for (const Size& s : sets[3].sizes) {
    const uint32_t l = std::max(s.width, s.height), m = std::min(s.width, s.height);
    EXPECT_TRUE(l >= 16 && l <= 256 && m * 8 >= l) << s.width << "x" << s.height;
  }
  EXPECT_EQ(seeded_sets()[3].sizes, sets[3].sizes);  // the same on every call
}

}  // namespace
}  // namespace specula::atlas
