#pragma once
// The cheapest method that meets an accuracy budget (docs/probes.md, "Error budgets"): of the
// evaluated results, the one with the lowest update time whose frame PSNR against the ray-traced
// reference is at least the budget; when none meets it, the most accurate one, flagged as such.
#include <cstddef>
#include <optional>
#include <vector>

#include "profile/method_result.h"

namespace specula::profile {

struct BudgetChoice {
  std::optional<size_t> chosen;     // index into the results; empty only when none is usable
  std::optional<size_t> runner_up;  // the next in the same order (the next cheapest that meets
                                    // the budget, or the next most accurate when none does)
  bool met = false;                 // the chosen result's PSNR (against `reference`) >= the budget
};

// The PSNR is frame_psnr_db(result, reference). Usable results have a finite update_ms and a
// non-NaN PSNR (an exact frame's PSNR is +inf, which meets any budget). Met: order by update_ms,
// then higher PSNR, lower memory_bytes, index. Not met: order by higher PSNR, then lower
// update_ms, lower memory_bytes, index.
BudgetChoice choose_for_budget(const std::vector<MethodResult>& results, double psnr_budget_db,
                               FrameReference reference = FrameReference::CentreRay);

}  // namespace specula::profile
