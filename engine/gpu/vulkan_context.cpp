#include "gpu/vulkan_context.h"

#include <fmt/format.h>

#include "gpu/error.h"
#include "gpu/pass_recording.h"

namespace specula::gpu::detail {
namespace {

// "VK_ERROR_DEVICE_LOST (the GPU device was lost)" and the like; null for results without a text.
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

}  // namespace

void check(VkResult result, std::string_view call, std::string_view object_type, std::string_view label) {
  if (result >= 0) return;
  const char* text = vk_result_text(result);
  throw Error(ErrorKind::Vulkan, object_type, label,
              text ? fmt::format("{} failed: {}", call, text) : fmt::format("{} failed with VkResult {}", call, int(result)));
}

InstanceShared::~InstanceShared() {
  if (messenger) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance, messenger, nullptr);
  }
  if (instance) vkDestroyInstance(instance, nullptr);
}

uint64_t DeviceShared::completed_value() const {
  uint64_t value = 0;
  vkGetSemaphoreCounterValue(device, timeline, &value);
  return value;
}

void DeviceShared::wait_for(uint64_t value) const {
  if (value == 0) return;
  VkSemaphoreWaitInfo info{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO, .semaphoreCount = 1,
                           .pSemaphores = &timeline, .pValues = &value};
  check(vkWaitSemaphores(device, &info, UINT64_MAX), "vkWaitSemaphores", "Device", label);
}

void DeviceShared::poll(bool wait) {
  std::vector<InFlight> done;
  {
    std::lock_guard lock(mutex);
    if (wait) wait_for(last_submitted);
    const uint64_t completed = completed_value();
    while (!in_flight.empty() && in_flight.front().value <= completed) {
      done.push_back(std::move(in_flight.front()));
      in_flight.pop_front();
    }
  }
  // Callbacks and releases run outside the lock: a callback may submit more work.
  for (auto& d : done)
    for (auto& cb : d.on_done) cb();
}

uint32_t DeviceShared::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                                        VkMemoryPropertyFlags preferred) const {
  for (int pass = 0; pass < 2; ++pass) {
    const VkMemoryPropertyFlags want = pass == 0 ? (required | preferred) : required;
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
      if ((type_bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & want) == want) return i;
  }
  throw Error(ErrorKind::Vulkan, "Device", label, "no memory type with the required properties");
}

DeviceShared::DeviceShared() = default;

DeviceShared::~DeviceShared() {
  if (!device) return;
  vkDeviceWaitIdle(device);
  in_flight.clear();
  if (timeline) vkDestroySemaphore(device, timeline, nullptr);
  vkDestroyDevice(device, nullptr);
}

DeviceOwner::~DeviceOwner() {
  // A lost device fails the wait; the error was (or will be) reported where it happened, and a
  // destructor must not throw.
  try {
    if (shared && shared->device) shared->poll(true);
  } catch (const std::exception&) {
  }
}

}  // namespace specula::gpu::detail
