// Occupancy of our packers against stb_rect_pack (a packer we did not write) on the same input in
// one run: the smallest square page each fits a set on, texture texels over page texels.
#include <gtest/gtest.h>

#include "atlas/maxrects.h"
#include "atlas/occupancy_bench.h"
#include "atlas/seeded_sets.h"
#include "atlas/stb_rect_pack_peer.h"
#include "packing_checker.h"

namespace specula::atlas {
namespace {

SquareFit fit(const SinglePagePacker& packer, std::span<const Size> sizes, uint32_t gutter) {
  return smallest_square_fit(packer, sizes, {.max_side = 16384, .gutter = gutter});
}

TEST(PeerOccupancy, MaxRectsIsNeverBelowStbOnTheSeededSets) {
  for (const RectSet& set : seeded_sets())
    for (uint32_t gutter : {0u, 4u}) {
      const SquareFit ours = fit(pack_maxrects_on_page, set.sizes, gutter), stb = fit(pack_stb_on_page, set.sizes, gutter);
      SCOPED_TRACE(set.name + " gutter " + std::to_string(gutter));
      ASSERT_GT(stb.side, 0u);
      EXPECT_GE(ours.occupancy, stb.occupancy) << "maxrects " << ours.side << ", stb_rect_pack " << stb.side;
    }
}

// The goal of docs/atlas.md: at least 3 occupancy points above stb_rect_pack on the uniform
// 16..256 set and the set with aspect ratios up to 1:8, with and without a gutter.
TEST(PeerOccupancy, MaxRectsBeatsStbByThreePointsOnMixedSizes) {
  for (const RectSet& set : {uniform_squares_set(), aspect_set()})
    for (uint32_t gutter : {0u, 4u}) {
      const double points = 100 * (fit(pack_maxrects_on_page, set.sizes, gutter).occupancy -
                                   fit(pack_stb_on_page, set.sizes, gutter).occupancy);
      EXPECT_GE(points, 3.0) << set.name << " gutter " << gutter;
    }
}

// Random sets: MaxRects may lose to stb_rect_pack now and then (both are heuristics), but not
// often, and it wins on average.
TEST(PeerOccupancy, MaxRectsIsRarelyBelowStbOnRandomSets) {
  int below = 0, sets = 0;
  double points = 0;
  for (uint32_t seed = 100; seed < 115; ++seed)
    for (uint32_t gutter : {0u, 4u}) {
      const auto sizes = random_sizes(seed, 150, 8, 200);
      const double ours = fit(pack_maxrects_on_page, sizes, gutter).occupancy, stb = fit(pack_stb_on_page, sizes, gutter).occupancy;
      below += ours < stb;
      points += 100 * (ours - stb);
      ++sets;
    }
  EXPECT_LE(below, sets / 10) << below << " of " << sets << " sets below stb_rect_pack";
  EXPECT_GT(points / sets, 1.0) << "mean occupancy points above stb_rect_pack";
}

// The peer's packings pass the same checker, so the comparison is between valid packings of the
// same tiles (gutters and block cells included).
TEST(PeerOccupancy, StbPackingsOfTheSameTilesAreValid) {
  for (const RectSet& set : seeded_sets()) {
    const PackOptions options{.max_side = 16384, .gutter = 4, .block_align = true};
    const SquareFit f = smallest_square_fit(pack_stb_on_page, set.sizes, options);
    const auto packing = pack_stb_on_page(set.sizes, options, f.side);
    ASSERT_TRUE(packing.has_value()) << set.name;
    EXPECT_EQ(testing::check_packing(set.sizes, options, *packing), "") << set.name;
    const auto ours = pack_maxrects_on_page(set.sizes, options, smallest_square_fit(pack_maxrects_on_page, set.sizes, options).side);
    ASSERT_TRUE(ours.has_value()) << set.name;
    EXPECT_EQ(testing::check_packing(set.sizes, options, *ours), "") << set.name;
  }
}

}  // namespace
}  // namespace specula::atlas
