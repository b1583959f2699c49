#pragma once
#include <vulkan/vulkan.h>

#include <memory>
#include <string>

#include "gpu/handle.h"
#include "gpu/shader_compiler.h"

namespace specula::gpu {

namespace detail { struct DeviceShared; }

struct ShaderModuleDescriptor {
  std::string label;  // empty: the source path
  ShaderSource source;
};

struct ShaderModuleState {
  std::shared_ptr<detail::DeviceShared> device;
  std::string label;
  ShaderStage stage = ShaderStage::None;
  VkShaderModule module = VK_NULL_HANDLE;
  ~ShaderModuleState();
};

class ShaderModule : public Handle<ShaderModuleState> {
 public:
  using Handle::Handle;
  const std::string& label() const { return state_->label; }
  ShaderStage stage() const { return state_->stage; }
};

}  // namespace specula::gpu
