#include "gpu/fault_injection.h"

#include <atomic>
#include <cstdlib>
#include <string_view>

namespace specula::gpu::detail {
namespace {

struct Plan {
  FaultSite site = FaultSite::Allocation;
  long call = 0;  // 1-based; 0: no fault
};

Plan plan_from_environment() {
  const char* text = std::getenv("SPECULA_GPU_FAULT");
  if (!text) return {};
  const std::string_view spec(text);
  for (const auto& [prefix, site] : {std::pair{std::string_view("allocation:"), FaultSite::Allocation},
                                     std::pair{std::string_view("device-lost:"), FaultSite::Submission}})
    if (spec.substr(0, prefix.size()) == prefix) return {site, std::strtol(text + prefix.size(), nullptr, 10)};
  return {};
}

}  // namespace

VkResult injected_fault(FaultSite site) {
  static const Plan plan = plan_from_environment();
  static std::atomic<long> calls[2];
  if (plan.call <= 0 || plan.site != site) return VK_SUCCESS;
  if (calls[int(site)].fetch_add(1) + 1 != plan.call) return VK_SUCCESS;
  return site == FaultSite::Allocation ? VK_ERROR_OUT_OF_DEVICE_MEMORY : VK_ERROR_DEVICE_LOST;
}

}  // namespace specula::gpu::detail
