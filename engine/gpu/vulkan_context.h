#pragma once
// Internal: the Vulkan objects shared by every handle of one instance or device, submission
// tracking (a timeline semaphore) and what keeps resources alive while the GPU uses them.
// Not part of the public API; the public types in the other headers wrap these.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "gpu/in_flight_queue.h"

namespace specula::gpu::detail {

// Whether `count` is a sample count Vulkan can express (a power of two up to 64) and `supported`
// (a VkSampleCountFlags limit, or several and-ed together) has it.
inline bool sample_count_in(VkSampleCountFlags supported, uint32_t count) {
  return count != 0 && (count & (count - 1)) == 0 && count <= 64 && (supported & count) != 0;
}

// Throws Error(Vulkan) naming the object when a Vulkan call fails.
void check(VkResult result, std::string_view call, std::string_view object_type, std::string_view label);

struct InstanceShared {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  std::mutex messages_mutex;
  std::vector<std::string> messages;  // validation warnings and errors, in order
  ~InstanceShared();
};

struct PassRecording;  // pass_recording.h

struct DeviceShared {
  std::shared_ptr<InstanceShared> instance;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  VkPhysicalDeviceFeatures features{};  // what was enabled
  bool descriptor_indexing = false;     // enabled: runtime arrays of sampled images, indexed non-uniformly
  VkPhysicalDeviceVulkan12Features features12{};  // what was enabled of these (pNext cleared)
  bool timestamps = false;              // the queue family has valid timestamp bits
  std::string label;
  // Whether view i of a multiview pass lands in layer i (probed on the first multiview
  // pipeline; see multiview_emulation.h). Guarded by multiview_probe_once.
  std::once_flag multiview_probe_once;
  bool multiview_native = true;
  bool probing_multiview = false;  // the probe itself must build a native multiview pipeline

  // Submission tracking: submission n signals `timeline` to n.
  VkSemaphore timeline = VK_NULL_HANDLE;
  std::mutex mutex;                              // guards the queue and the fields below
  uint64_t last_submitted = 0;
  struct InFlight {
    uint64_t value;
    std::vector<std::shared_ptr<const void>> retained;  // resources the submission uses
    std::vector<std::function<void()>> on_done;
  };
  InFlightQueue<InFlight> in_flight;

  // Finished passes' recordings, kept for their capacity (pass_recording.h).
  std::mutex recordings_mutex;
  std::vector<std::unique_ptr<PassRecording>> free_recordings;

  uint64_t completed_value() const;
  void wait_for(uint64_t value) const;
  // Releases what finished submissions retained and runs their callbacks; with wait, waits for all.
  void poll(bool wait);

  uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                            VkMemoryPropertyFlags preferred) const;
  DeviceShared();  // out of line, where PassRecording is complete
  ~DeviceShared();
};

// Keeps the device's in-flight list drained when the last public Device/Queue handle goes away;
// this breaks the cycle resource -> DeviceShared -> in-flight list -> resource.
struct DeviceOwner {
  std::shared_ptr<DeviceShared> shared;
  ~DeviceOwner();
};

}  // namespace specula::gpu::detail
