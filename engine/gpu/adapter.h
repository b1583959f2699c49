#pragma once
// A physical device, what it supports, and the way to open a logical device on it.
#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <utility>

#include "gpu/format.h"

namespace specula::gpu {

namespace detail { struct InstanceShared; }
class Device;
class Queue;

struct FormatCapabilities {
  bool sampled = false;     // can be bound as a sampled texture
  bool filterable = false;  // linear filtering works
  bool attachment = false;  // colour or depth-stencil render attachment
  bool blendable = false;   // colour attachment with blending
  bool storage = false;     // storage texture
  bool any() const { return sampled || attachment || storage; }
};

struct AdapterInfo {
  std::string name;
  std::string driver;
  VkPhysicalDeviceType device_type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  uint32_t api_version = 0;
  uint32_t sub_texel_precision_bits = 0;  // bounds the filtering difference against a reference
  uint32_t mipmap_precision_bits = 0;
  float timestamp_period_ns = 1.0f;
};

struct DeviceDescriptor {
  std::string label = "device";
  // Enables VK_KHR_swapchain, for presenting to a window (gpu/swapchain.h).
  bool swapchain = false;
};

class Adapter {
 public:
  Adapter(std::shared_ptr<detail::InstanceShared> instance, VkPhysicalDevice physical);

  const AdapterInfo& info() const { return info_; }
  FormatCapabilities format_capabilities(TextureFormat format) const;
  // Opens the device with multiview, timeline semaphores, host query reset, dynamic rendering and
  // synchronization2 (all required), plus BC compression and anisotropy where available.
  std::pair<Device, Queue> request_device(const DeviceDescriptor& desc = {}) const;

 private:
  std::shared_ptr<detail::InstanceShared> instance_;
  VkPhysicalDevice physical_;
  AdapterInfo info_;
};

}  // namespace specula::gpu
