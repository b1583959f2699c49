#include "profile/budget_choice.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace specula::profile {

BudgetChoice choose_for_budget(const std::vector<MethodResult>& results, double psnr_budget_db) {
  std::vector<size_t> meeting, usable;
  for (size_t i = 0; i < results.size(); ++i) {
    const MethodResult& r = results[i];
    if (!std::isfinite(r.update_ms) || std::isnan(r.psnr_db)) continue;
    usable.push_back(i);
    if (r.psnr_db >= psnr_budget_db) meeting.push_back(i);
  }
  const bool met = !meeting.empty();
  std::vector<size_t>& order = met ? meeting : usable;
  // Ties in time prefer accuracy, ties in accuracy prefer time; memory, then the input order,
  // make the choice deterministic.
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const MethodResult &x = results[a], &y = results[b];
    if (met) return std::tuple(x.update_ms, -x.psnr_db, x.memory_bytes, a) < std::tuple(y.update_ms, -y.psnr_db, y.memory_bytes, b);
    return std::tuple(-x.psnr_db, x.update_ms, x.memory_bytes, a) < std::tuple(-y.psnr_db, y.update_ms, y.memory_bytes, b);
  });
  BudgetChoice choice;
  choice.met = met;
  if (!order.empty()) choice.chosen = order[0];
  if (order.size() > 1) choice.runner_up = order[1];
  return choice;
}

}  // namespace specula::profile
