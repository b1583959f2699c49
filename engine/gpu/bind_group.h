#pragma once
// Bind group layouts, bind groups and pipeline layouts (WebGPU's binding model on descriptor sets).
#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/format.h"
#include "gpu/handle.h"
#include "gpu/sampler.h"
#include "gpu/texture.h"
#include "gpu/types.h"

namespace specula::gpu {

namespace detail { struct DeviceShared; }

enum class BufferBindingType { Uniform, Storage, ReadOnlyStorage };
enum class SamplerBindingType { Filtering, NonFiltering, Comparison };
enum class TextureSampleType { Float, UnfilterableFloat, Depth, Sint, Uint };
enum class StorageTextureAccess { WriteOnly, ReadOnly, ReadWrite };

struct BufferBindingLayout {
  BufferBindingType type = BufferBindingType::Uniform;
  bool has_dynamic_offset = false;
  uint64_t min_binding_size = 0;
  bool operator==(const BufferBindingLayout&) const = default;
};
struct SamplerBindingLayout {
  SamplerBindingType type = SamplerBindingType::Filtering;
  bool operator==(const SamplerBindingLayout&) const = default;
};
struct TextureBindingLayout {
  TextureSampleType sample_type = TextureSampleType::Float;
  TextureViewDimension view_dimension = TextureViewDimension::D2;
  bool multisampled = false;
  bool operator==(const TextureBindingLayout&) const = default;
};
struct StorageTextureBindingLayout {
  StorageTextureAccess access = StorageTextureAccess::WriteOnly;
  TextureFormat format = TextureFormat::RGBA8Unorm;
  TextureViewDimension view_dimension = TextureViewDimension::D2;
  bool operator==(const StorageTextureBindingLayout&) const = default;
};
using BindingType = std::variant<BufferBindingLayout, SamplerBindingLayout, TextureBindingLayout,
                                 StorageTextureBindingLayout>;

struct BindGroupLayoutEntry {
  uint32_t binding = 0;
  ShaderStage visibility = ShaderStage::None;
  BindingType type;
  bool operator==(const BindGroupLayoutEntry&) const = default;
};

struct BindGroupLayoutDescriptor {
  std::string label = "bind group layout";
  std::vector<BindGroupLayoutEntry> entries;
};

struct BindGroupLayoutState {
  std::shared_ptr<detail::DeviceShared> device;
  BindGroupLayoutDescriptor desc;
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  const BindGroupLayoutEntry* find(uint32_t binding) const;
  // Two layouts are compatible when their entries are equal (WebGPU compares by value).
  bool compatible_with(const BindGroupLayoutState& other) const { return desc.entries == other.desc.entries; }
  ~BindGroupLayoutState();
};

class BindGroupLayout : public Handle<BindGroupLayoutState> {
 public:
  using Handle::Handle;
  const std::string& label() const { return state_->desc.label; }
};

struct BufferBinding {
  Buffer buffer;
  uint64_t offset = 0;
  uint64_t size = 0;  // 0: the rest of the buffer
};
using BindingResource = std::variant<BufferBinding, Sampler, TextureView>;

struct BindGroupEntry {
  uint32_t binding = 0;
  BindingResource resource;
};

struct BindGroupDescriptor {
  std::string label = "bind group";
  BindGroupLayout layout;
  std::vector<BindGroupEntry> entries;
};

struct BindGroupState {
  std::shared_ptr<detail::DeviceShared> device;
  std::string label;
  std::shared_ptr<BindGroupLayout::State> layout;
  std::vector<BindGroupEntry> entries;  // keeps the resources alive
  // Views bound for sampling and for storage; render passes move them into the right layout.
  std::vector<std::shared_ptr<TextureView::State>> sampled_views, storage_views;
  uint32_t dynamic_offset_count = 0;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  ~BindGroupState();
};

class BindGroup : public Handle<BindGroupState> {
 public:
  using Handle::Handle;
  const std::string& label() const { return state_->label; }
};

struct PushConstantRange {
  ShaderStage stages = ShaderStage::None;
  uint32_t start = 0;  // bytes
  uint32_t end = 0;    // bytes, exclusive
};

struct PipelineLayoutDescriptor {
  std::string label = "pipeline layout";
  std::vector<BindGroupLayout> bind_group_layouts;
  std::vector<PushConstantRange> push_constant_ranges;
};

struct PipelineLayoutState {
  std::shared_ptr<detail::DeviceShared> device;
  PipelineLayoutDescriptor desc;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  ~PipelineLayoutState();
};

class PipelineLayout : public Handle<PipelineLayoutState> {
 public:
  using Handle::Handle;
  const std::string& label() const { return state_->desc.label; }
};

}  // namespace specula::gpu
