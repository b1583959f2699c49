// The budget choice against its definition checked result by result: no usable result meeting
// the budget is cheaper than the chosen one, and with no result meeting it, none is more accurate.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "profile/budget_choice.h"

namespace specula::profile {
namespace {

MethodResult at(double update_ms, double psnr_db) { return {.mapping = "cube", .psnr_db = psnr_db, .update_ms = update_ms}; }

TEST(ProfileBudgetChoice, NoCheaperResultMeetsTheBudget) {
  std::mt19937 rng(20261220);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int trial = 0; trial < 500; ++trial) {
    const int n = std::uniform_int_distribution<int>(0, 30)(rng);
    std::uniform_int_distribution<int> grid(0, 8);  // many ties in time and in PSNR
    std::vector<MethodResult> r;
    for (int i = 0; i < n; ++i) {
      const int kind = grid(rng);
      r.push_back(at(kind == 0 ? nan : grid(rng), kind == 1 ? nan : kind == 2 ? INFINITY : 20 + 2 * grid(rng)));
    }
    const double budget = 20 + 2 * grid(rng) + (trial % 3 == 0 ? 1.0 : 0.0);
    const BudgetChoice c = choose_for_budget(r, budget);
    int usable = 0, meeting = 0;
    for (const MethodResult& x : r) {
      const bool ok = std::isfinite(x.update_ms) && !std::isnan(x.psnr_db);
      usable += ok;
      meeting += ok && x.psnr_db >= budget;
    }
    ASSERT_EQ(c.chosen.has_value(), usable > 0) << "trial " << trial;
    ASSERT_EQ(c.runner_up.has_value(), (meeting > 0 ? meeting : usable) > 1) << "trial " << trial;
    EXPECT_EQ(c.met, meeting > 0) << "trial " << trial;
    if (!c.chosen) continue;
    const MethodResult& chosen = r[*c.chosen];
    for (const MethodResult& x : r) {
      if (!std::isfinite(x.update_ms) || std::isnan(x.psnr_db)) continue;
      if (c.met) {
        EXPECT_GE(chosen.psnr_db, budget);
        if (x.psnr_db >= budget) {
          EXPECT_LE(chosen.update_ms, x.update_ms) << "trial " << trial;
        }
      } else {
        EXPECT_GE(chosen.psnr_db, x.psnr_db) << "trial " << trial;
      }
    }
  }
}

TEST(ProfileBudgetChoice, TiesAndUnreachableBudgets) {
  // 0 (2 ms, 30 dB), 1 (1 ms, 28 dB), 2 (1 ms, 33 dB), 3 (5 ms, 40 dB)
  const std::vector<MethodResult> r = {at(2, 30), at(1, 28), at(1, 33), at(5, 40)};
  BudgetChoice c = choose_for_budget(r, 30);
  EXPECT_TRUE(c.met);
  EXPECT_EQ(c.chosen, 2u);  // the 1 ms tie goes to the more accurate one
  EXPECT_EQ(c.runner_up, 0u);
  c = choose_for_budget(r, 35);
  EXPECT_EQ(c.chosen, 3u);
  EXPECT_FALSE(c.runner_up.has_value());
  c = choose_for_budget(r, 45);
  EXPECT_FALSE(c.met);
  EXPECT_EQ(c.chosen, 3u);  // the most accurate
  EXPECT_EQ(c.runner_up, 2u);
}

TEST(ProfileBudgetChoice, MeetsTheBudgetAgainstTheReferenceAsked) {
  // 0: 1 ms, 28 dB against the centre ray and 32 dB antialiased; 1: 3 ms, 31 and 33 dB.
  std::vector<MethodResult> r = {at(1, 28), at(3, 31)};
  r[0].psnr_aa_db = 32, r[1].psnr_aa_db = 33;
  EXPECT_EQ(choose_for_budget(r, 30).chosen, 1u);
  EXPECT_EQ(choose_for_budget(r, 30, FrameReference::CentreRay).chosen, 1u);
  const BudgetChoice aa = choose_for_budget(r, 30, FrameReference::Antialiased);
  EXPECT_TRUE(aa.met);
  EXPECT_EQ(aa.chosen, 0u);
  EXPECT_EQ(aa.runner_up, 1u);
  // Unreachable either way: the most accurate by the reference asked.
  r[0].psnr_aa_db = 34;
  EXPECT_EQ(choose_for_budget(r, 40, FrameReference::Antialiased).chosen, 0u);
  EXPECT_EQ(choose_for_budget(r, 40, FrameReference::CentreRay).chosen, 1u);
}

}  // namespace
}  // namespace specula::profile
