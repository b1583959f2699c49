#include "raytrace/progress.h"

#include <cstdio>

namespace specula::raytrace {

namespace {
constexpr uint64_t kSteps = 10;  // a line per 10%: enough to see it move, few enough to read
}

Progress::Progress(std::string label, uint64_t total_units, bool enabled)
    : label_(std::move(label)), total_(total_units == 0 ? 1 : total_units), enabled_(enabled) {}

void Progress::advance(uint64_t units) {
  const uint64_t before = done_.fetch_add(units, std::memory_order_relaxed);
  if (!enabled_) return;
  const uint64_t step_before = before * kSteps / total_, step_after = (before + units) * kSteps / total_;
  if (step_after == step_before || step_after >= kSteps) return;
  const std::lock_guard lock(print_mutex_);
  if (step_after <= printed_step_) return;  // a later step was printed first
  printed_step_ = step_after;
  std::fprintf(stderr, "%s: %d%%\n", label_.c_str(), int(step_after * 100 / kSteps));
}

void Progress::finish() {
  if (enabled_) std::fprintf(stderr, "%s: 100%%\n", label_.c_str());
}

}  // namespace specula::raytrace
