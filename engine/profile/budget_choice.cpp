#include "profile/budget_choice.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace specula::profile {

BudgetChoice choose_for_budget(const std::vector<MethodResult>& results, double psnr_budget_db, FrameReference reference) {
  std::vector<size_t> meeting, usable;
  std::vector<double> psnr(results.size());
  for (size_t i = 0; i < results.size(); ++i) {
    const MethodResult& r = results[i];
    psnr[i] = frame_psnr_db(r, reference);
    if (!std::isfinite(r.update_ms) || std::isnan(psnr[i])) continue;
    usable.push_back(i);
    if (psnr[i] >= psnr_budget_db) meeting.push_back(i);
  }
  const bool met = !meeting.empty();
  std::vector<size_t>& order = met ? meeting : usable;
  // Ties in time prefer accuracy, ties in accuracy prefer time; memory, then the input order,
  // make the choice deterministic.
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const MethodResult &x = results[a], &y = results[b];
    if (met) return std::tuple(x.update_ms, -psnr[a], x.memory_bytes, a) < std::tuple(y.update_ms, -psnr[b], y.memory_bytes, b);
    return std::tuple(-psnr[a], x.update_ms, x.memory_bytes, a) < std::tuple(-psnr[b], y.update_ms, y.memory_bytes, b);
  });
  BudgetChoice choice;
  choice.met = met;
  if (!order.empty()) choice.chosen = order[0];
  if (order.size() > 1) choice.runner_up = order[1];
  return choice;
}

}  // namespace specula::profile
