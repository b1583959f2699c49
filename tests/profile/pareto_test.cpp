// The Pareto front against the definition checked pair by pair, on seeded random sets with many
// ties, and on small sets checked by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "profile/pareto.h"

namespace specula::profile {
namespace {

MethodResult at(double update_ms, double rmse) { return {.mapping = "cube", .rmse = rmse, .update_ms = update_ms}; }

// The definition, O(n^2): i is on the front when no j is at least as good on both and better
// on one; sorted by update_ms, then index.
std::vector<size_t> brute_force_front(const std::vector<MethodResult>& r) {
  std::vector<size_t> front;
  for (size_t i = 0; i < r.size(); ++i) {
    if (std::isnan(r[i].update_ms) || std::isnan(r[i].rmse)) continue;
    bool dominated = false;
    for (size_t j = 0; j < r.size() && !dominated; ++j)
      dominated = r[j].update_ms <= r[i].update_ms && r[j].rmse <= r[i].rmse &&
                  (r[j].update_ms < r[i].update_ms || r[j].rmse < r[i].rmse);
    if (!dominated) front.push_back(i);
  }
  std::stable_sort(front.begin(), front.end(), [&](size_t a, size_t b) { return r[a].update_ms < r[b].update_ms; });
  return front;
}

TEST(ProfilePareto, MatchesBruteForceOnRandomSets) {
  std::mt19937 rng(20261213);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = std::uniform_int_distribution<int>(0, 40)(rng);
    // Small integer grids force many equal times, equal errors and exact duplicates.
    const int grid = std::uniform_int_distribution<int>(2, 12)(rng);
    std::uniform_int_distribution<int> value(0, grid);
    std::uniform_real_distribution<double> real(0.0, 10.0);
    std::vector<MethodResult> r;
    for (int i = 0; i < n; ++i)
      r.push_back(trial % 2 ? at(value(rng), value(rng)) : at(real(rng), real(rng)));
    EXPECT_EQ(pareto_front(r), brute_force_front(r)) << "trial " << trial;
  }
}

TEST(ProfilePareto, HandCheckedTies) {
  // 0: (1, 5)  1: (1, 4) dominates 0 (same time, lower error)  2: (2, 4) dominated by 1 (same
  // error, slower)  3: (3, 1) on the front  4: (3, 1) its duplicate, also on the front
  // 5: (0.5, 9) fastest, on the front  6: (4, 1) dominated by 3 and 4.
  const std::vector<MethodResult> r = {at(1, 5), at(1, 4), at(2, 4), at(3, 1), at(3, 1), at(0.5, 9), at(4, 1)};
  EXPECT_EQ(pareto_front(r), (std::vector<size_t>{5, 1, 3, 4}));
  EXPECT_EQ(pareto_front({}), std::vector<size_t>{});
  EXPECT_EQ(pareto_front({at(2, 3)}), std::vector<size_t>{0});
}

TEST(ProfilePareto, NonFiniteValues) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  // The fastest with an infinite error is still not dominated; NaN is never on the front.
  const std::vector<MethodResult> r = {at(0, inf), at(1, 2), at(nan, 0), at(0.5, nan), at(inf, 0)};
  EXPECT_EQ(pareto_front(r), brute_force_front(r));
  EXPECT_EQ(pareto_front(r), (std::vector<size_t>{0, 1, 4}));
}

}  // namespace
}  // namespace specula::profile
