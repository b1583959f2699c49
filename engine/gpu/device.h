#pragma once
// The logical device: creates every GPU object. Each create_* validates its descriptor first
// (usage flags, format support, bind group against layout, ...) and throws gpu::Error naming the
// descriptor's label; only valid calls reach Vulkan.
#include <memory>

#include "gpu/adapter.h"
#include "gpu/bind_group.h"
#include "gpu/buffer.h"
#include "gpu/command_encoder.h"
#include "gpu/pipeline.h"
#include "gpu/query_set.h"
#include "gpu/sampler.h"
#include "gpu/shader_module.h"
#include "gpu/texture.h"

namespace specula::gpu {

namespace detail { struct DeviceShared; struct DeviceOwner; }

struct Limits {
  uint32_t max_texture_dimension_2d = 0;
  uint32_t max_texture_array_layers = 0;
  uint32_t max_bind_groups = 0;
  uint32_t max_push_constant_size = 0;
  uint64_t min_uniform_buffer_offset_alignment = 0;
  uint64_t min_storage_buffer_offset_alignment = 0;
  uint32_t max_multiview_view_count = 0;
  uint32_t max_per_stage_sampled_images = 0;  // maxPerStageDescriptorSampledImages
};

// Optional features, enabled wherever the adapter has them.
struct Features {
  bool multi_draw_indirect = false;           // draw_indexed_indirect with more than one draw
  bool draw_indirect_first_instance = false;  // indirect draws with a non-zero first instance
  bool descriptor_indexing = false;           // runtime arrays of sampled images, non-uniform indices
  // Each part of what one array of every texture indexed per draw needs (render/batching.h),
  // as the adapter has it; descriptor_indexing is the first three together.
  bool descriptor_indexing_core = false;                 // Vulkan 1.2 descriptorIndexing
  bool runtime_descriptor_array = false;                 // runtimeDescriptorArray
  bool sampled_image_array_non_uniform_indexing = false; // shaderSampledImageArrayNonUniformIndexing
  bool sampled_image_array_dynamic_indexing = false;     // shaderSampledImageArrayDynamicIndexing
};

class Device {
 public:
  Device(std::shared_ptr<detail::DeviceOwner> owner, Adapter adapter);

  Buffer create_buffer(const BufferDescriptor& desc) const;
  Texture create_texture(const TextureDescriptor& desc) const;
  Sampler create_sampler(const SamplerDescriptor& desc = {}) const;
  BindGroupLayout create_bind_group_layout(const BindGroupLayoutDescriptor& desc) const;
  BindGroup create_bind_group(const BindGroupDescriptor& desc) const;
  PipelineLayout create_pipeline_layout(const PipelineLayoutDescriptor& desc) const;
  ShaderModule create_shader_module(const ShaderModuleDescriptor& desc) const;
  RenderPipeline create_render_pipeline(const RenderPipelineDescriptor& desc) const;
  ComputePipeline create_compute_pipeline(const ComputePipelineDescriptor& desc) const;
  CommandEncoder create_command_encoder(const CommandEncoderDescriptor& desc = {}) const;
  QuerySet create_query_set(const QuerySetDescriptor& desc) const;

  // Releases resources whose GPU work is done and runs completion callbacks; wait blocks until
  // all submitted work is done.
  void poll(bool wait = false) const;

  const Adapter& adapter() const { return adapter_; }
  const Limits& limits() const { return limits_; }
  const Features& features() const { return features_; }
  const std::shared_ptr<detail::DeviceShared>& shared() const;

 private:
  std::shared_ptr<detail::DeviceOwner> owner_;
  Adapter adapter_;
  Limits limits_;
  Features features_;
};

}  // namespace specula::gpu
