#pragma once
#include <vulkan/vulkan.h>

#include <memory>
#include <string>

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

  // Named presets (wgpu habit).
  static SamplerDescriptor linear_clamp(std::string label = "linear clamp");
  static SamplerDescriptor linear_repeat(std::string label = "linear repeat");
};

class Sampler {
 public:
  struct State {
    std::shared_ptr<detail::DeviceShared> device;
    SamplerDescriptor desc;
    VkSampler sampler = VK_NULL_HANDLE;
    ~State();
  };
  Sampler() = default;
  explicit Sampler(std::shared_ptr<State> state) : state_(std::move(state)) {}
  const std::string& label() const { return state_->desc.label; }
  explicit operator bool() const { return bool(state_); }
  const std::shared_ptr<State>& state() const { return state_; }
  bool operator==(const Sampler& o) const { return state_ == o.state_; }

 private:
  std::shared_ptr<State> state_;
};

}  // namespace specula::gpu
