#pragma once
#include <vulkan/vulkan.h>

#include <memory>
#include <string>

#include "gpu/shader_compiler.h"

namespace specula::gpu {

namespace detail { struct DeviceShared; }

struct ShaderModuleDescriptor {
  std::string label;  // empty: the source path
  ShaderSource source;
};

class ShaderModule {
 public:
  struct State {
    std::shared_ptr<detail::DeviceShared> device;
    std::string label;
    ShaderStage stage = ShaderStage::None;
    VkShaderModule module = VK_NULL_HANDLE;
    ~State();
  };
  ShaderModule() = default;
  explicit ShaderModule(std::shared_ptr<State> state) : state_(std::move(state)) {}
  const std::string& label() const { return state_->label; }
  ShaderStage stage() const { return state_->stage; }
  explicit operator bool() const { return bool(state_); }
  const std::shared_ptr<State>& state() const { return state_; }

 private:
  std::shared_ptr<State> state_;
};

}  // namespace specula::gpu
