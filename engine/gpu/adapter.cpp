#include "gpu/adapter.h"

#include <fmt/format.h>

#include "gpu/device.h"
#include "gpu/error.h"
#include "gpu/queue.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu {

Adapter::Adapter(std::shared_ptr<detail::InstanceShared> instance, VkPhysicalDevice physical)
    : instance_(std::move(instance)), physical_(physical) {
  VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &driver};
  vkGetPhysicalDeviceProperties2(physical_, &props);
  info_.name = props.properties.deviceName;
  info_.driver = fmt::format("{} {}", driver.driverName, driver.driverInfo);
  info_.device_type = props.properties.deviceType;
  info_.api_version = props.properties.apiVersion;
  info_.sub_texel_precision_bits = props.properties.limits.subTexelPrecisionBits;
  info_.mipmap_precision_bits = props.properties.limits.mipmapPrecisionBits;
  info_.timestamp_period_ns = props.properties.limits.timestampPeriod;
}

FormatCapabilities Adapter::format_capabilities(TextureFormat format) const {
  const FormatInfo& f = format_info(format);
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(physical_, f.vk, &props);
  const VkFormatFeatureFlags flags = props.optimalTilingFeatures;
  FormatCapabilities caps;
  caps.sampled = flags & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
  caps.filterable = flags & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  caps.attachment = flags & (f.depth ? VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT);
  caps.blendable = flags & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT;
  caps.storage = flags & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT;
  return caps;
}

std::pair<Device, Queue> Adapter::request_device(const DeviceDescriptor& desc) const {
  auto shared = std::make_shared<detail::DeviceShared>();
  shared->instance = instance_;
  shared->physical = physical_;
  shared->label = desc.label;
  vkGetPhysicalDeviceProperties(physical_, &shared->properties);
  vkGetPhysicalDeviceMemoryProperties(physical_, &shared->memory);

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &family_count, families.data());
  bool found = false;
  for (uint32_t i = 0; i < family_count; ++i) {
    if ((families[i].queueFlags & (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) ==
        (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) {
      shared->queue_family = i;
      shared->timestamps = families[i].timestampValidBits > 0;
      found = true;
      break;
    }
  }
  if (!found) throw Error(ErrorKind::InvalidDescriptor, "Device", desc.label, "no graphics+compute queue family");

  // What the layer needs (required) and what it uses when present (optional).
  VkPhysicalDeviceVulkan13Features have13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features have12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, .pNext = &have13};
  VkPhysicalDeviceVulkan11Features have11{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES, .pNext = &have12};
  VkPhysicalDeviceFeatures2 have{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &have11};
  vkGetPhysicalDeviceFeatures2(physical_, &have);
  auto require = [&](VkBool32 present, const char* name) {
    if (!present)
      throw Error(ErrorKind::InvalidDescriptor, "Device", desc.label,
                  fmt::format("adapter '{}' lacks the required feature {}", info_.name, name));
  };
  require(have11.multiview, "multiview");
  require(have12.timelineSemaphore, "timelineSemaphore");
  require(have12.hostQueryReset, "hostQueryReset");
  require(have13.dynamicRendering, "dynamicRendering");
  require(have13.synchronization2, "synchronization2");

  VkPhysicalDeviceVulkan13Features en13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
                                        .synchronization2 = VK_TRUE, .dynamicRendering = VK_TRUE};
  VkPhysicalDeviceVulkan12Features en12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, .pNext = &en13};
  en12.hostQueryReset = VK_TRUE;
  en12.shaderOutputLayer = have12.shaderOutputLayer;
  en12.shaderOutputViewportIndex = have12.shaderOutputViewportIndex;
  en12.timelineSemaphore = VK_TRUE;
  en12.scalarBlockLayout = have12.scalarBlockLayout;
  en12.descriptorIndexing = have12.descriptorIndexing;
  en12.runtimeDescriptorArray = have12.runtimeDescriptorArray;
  en12.shaderSampledImageArrayNonUniformIndexing = have12.shaderSampledImageArrayNonUniformIndexing;
  VkPhysicalDeviceVulkan11Features en11{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES, .pNext = &en12};
  en11.multiview = VK_TRUE;
  en11.shaderDrawParameters = have11.shaderDrawParameters;
  VkPhysicalDeviceFeatures2 enabled{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &en11};
  const VkPhysicalDeviceFeatures& h = have.features;
  VkPhysicalDeviceFeatures& e = enabled.features;
  e.textureCompressionBC = h.textureCompressionBC;
  e.textureCompressionETC2 = h.textureCompressionETC2;
  e.textureCompressionASTC_LDR = h.textureCompressionASTC_LDR;
  e.samplerAnisotropy = h.samplerAnisotropy;
  e.imageCubeArray = h.imageCubeArray;
  e.independentBlend = h.independentBlend;
  e.multiDrawIndirect = h.multiDrawIndirect;
  e.drawIndirectFirstInstance = h.drawIndirectFirstInstance;
  e.fragmentStoresAndAtomics = h.fragmentStoresAndAtomics;
  e.vertexPipelineStoresAndAtomics = h.vertexPipelineStoresAndAtomics;
  e.shaderStorageImageWriteWithoutFormat = h.shaderStorageImageWriteWithoutFormat;
  e.shaderStorageImageReadWithoutFormat = h.shaderStorageImageReadWithoutFormat;
  e.depthClamp = h.depthClamp;
  e.shaderClipDistance = h.shaderClipDistance;  // the dual-paraboloid probe pass clips at its hemisphere
  e.shaderFloat64 = h.shaderFloat64;
  e.shaderSampledImageArrayDynamicIndexing = h.shaderSampledImageArrayDynamicIndexing;
  shared->features = e;
  shared->features12 = en12;
  shared->features12.pNext = nullptr;
  shared->descriptor_indexing = have12.descriptorIndexing && have12.runtimeDescriptorArray &&
                                have12.shaderSampledImageArrayNonUniformIndexing;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                     .queueFamilyIndex = shared->queue_family, .queueCount = 1,
                                     .pQueuePriorities = &priority};
  const char* swapchain_extension = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  VkDeviceCreateInfo info{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, .pNext = &enabled,
                          .queueCreateInfoCount = 1, .pQueueCreateInfos = &queue_info,
                          .enabledExtensionCount = desc.swapchain ? 1u : 0u,
                          .ppEnabledExtensionNames = desc.swapchain ? &swapchain_extension : nullptr};
  detail::check(vkCreateDevice(physical_, &info, nullptr, &shared->device), "vkCreateDevice", "Device", desc.label);
  vkGetDeviceQueue(shared->device, shared->queue_family, 0, &shared->queue);

  VkSemaphoreTypeCreateInfo timeline_type{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO,
                                          .semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE, .initialValue = 0};
  VkSemaphoreCreateInfo sem_info{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO, .pNext = &timeline_type};
  detail::check(vkCreateSemaphore(shared->device, &sem_info, nullptr, &shared->timeline), "vkCreateSemaphore",
                "Device", desc.label);

  auto owner = std::make_shared<detail::DeviceOwner>();
  owner->shared = shared;
  Device device(owner, *this);
  return {device, Queue(device)};
}

}  // namespace specula::gpu
