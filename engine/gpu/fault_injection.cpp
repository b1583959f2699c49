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

const char* vk_result_text(VkResult result) {
  switch (result) {
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY (out of host memory)";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY (out of GPU memory)";
    case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST (the GPU device was lost)";
    case VK_ERROR_MEMORY_MAP_FAILED: return "VK_ERROR_MEMORY_MAP_FAILED";
    case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
    case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case VK_ERROR_TOO_MANY_OBJECTS: return "VK_ERROR_TOO_MANY_OBJECTS";
    case VK_ERROR_FORMAT_NOT_SUPPORTED: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    case VK_ERROR_OUT_OF_POOL_MEMORY: return "VK_ERROR_OUT_OF_POOL_MEMORY";
    default: return nullptr;
  }
}

}  // namespace specula::gpu::detail
