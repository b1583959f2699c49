#pragma once
// Internal: failures a real driver gives rarely, made on demand so that tests can check how
// Specula reports them (one clear error line and a non-zero exit, never a crash or a hang).
//
//   SPECULA_GPU_FAULT=allocation:N    the Nth device-memory allocation fails with
//                                     VK_ERROR_OUT_OF_DEVICE_MEMORY
//   SPECULA_GPU_FAULT=device-lost:N   the Nth queue submission fails with VK_ERROR_DEVICE_LOST
//                                     (the work is not submitted)
//
// Unset (the normal case), both sites call the driver and nothing else happens.
#include <vulkan/vulkan.h>

namespace specula::gpu::detail {

enum class FaultSite { Allocation, Submission };

// VK_SUCCESS, or the error injected at this call of `site`.
VkResult injected_fault(FaultSite site);

}  // namespace specula::gpu::detail
