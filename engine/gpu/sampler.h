#pragma once
#include <vulkan/vulkan.h>

#include <memory>
#include <string>

#include "gpu/handle.h"
#include "gpu/types.h"

namespace specula::gpu {

namespace detail { struct DeviceShared; }

struct SamplerDescriptor {
  std::string label = "sampler";
  AddressMode address_mode_u = AddressMode::ClampToEdge;
  AddressMode address_mode_v = AddressMode::ClampToEdge;
  AddressMode address_mode_w = AddressMode::ClampToEdge;
  FilterMode mag_filter = FilterMode::Nearest;
  FilterMode min_filter = FilterMode::Nearest;
  FilterMode mipmap_filter = FilterMode::Nearest;
  float lod_min_clamp = 0.0f;
  float lod_max_clamp = 32.0f;
  CompareFunction compare = CompareFunction::Undefined;  // Undefined: not a comparison sampler
  uint16_t anisotropy_clamp = 1;
  BorderColor border_color = BorderColor::TransparentBlack;  // used by AddressMode::ClampToBorder

  // Named preset (wgpu habit).
  static SamplerDescriptor linear_clamp(std::string label = "linear clamp");
};

struct SamplerState {
  std::shared_ptr<detail::DeviceShared> device;
  SamplerDescriptor desc;
  VkSampler sampler = VK_NULL_HANDLE;
  ~SamplerState();
};

class Sampler : public Handle<SamplerState> {
 public:
  using Handle::Handle;
  const std::string& label() const { return state_->desc.label; }
};

}  // namespace specula::gpu
