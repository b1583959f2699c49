#pragma once
// Render and compute pipelines. Viewport and scissor are always dynamic state.
#include <vulkan/vulkan.h>

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "gpu/bind_group.h"
#include "gpu/format.h"
#include "gpu/handle.h"
#include "gpu/shader_module.h"
#include "gpu/types.h"

namespace specula::gpu {

struct VertexAttribute {
  VertexFormat format = VertexFormat::Float32x3;
  uint64_t offset = 0;
  uint32_t shader_location = 0;
};
struct VertexBufferLayout {
  uint64_t array_stride = 0;
  VertexStepMode step_mode = VertexStepMode::Vertex;
  std::vector<VertexAttribute> attributes;
};
// The value one pipeline gives a shader's `layout(constant_id = id) const` (a specialization
// constant; WebGPU's pipeline-overridable constant): the driver compiles the stage with it folded
// in, so branches and loop bounds it decides cost nothing. Its type must be the declaration's
// (bool, int, uint, float). Ids 200 and 201 belong to the multiview emulation (multiview_emulation.h).
struct SpecializationConstant {
  uint32_t id = 0;
  std::variant<bool, int32_t, uint32_t, float> value = false;
};

struct VertexState {
  ShaderModule module;
  std::vector<VertexBufferLayout> buffers;
  std::vector<SpecializationConstant> constants;
};

struct BlendComponent {
  BlendOperation operation = BlendOperation::Add;
  BlendFactor src_factor = BlendFactor::One;
  BlendFactor dst_factor = BlendFactor::Zero;
};
struct BlendState {
  BlendComponent color;
  BlendComponent alpha;
  static const BlendState REPLACE;
  static const BlendState ALPHA_BLENDING;
  static const BlendState ADDITIVE;
};
struct ColorTargetState {
  TextureFormat format = TextureFormat::RGBA8Unorm;
  std::optional<BlendState> blend;
  ColorWrites write_mask = ColorWrites::All;
};
struct FragmentState {
  ShaderModule module;
  std::vector<ColorTargetState> targets;
  std::vector<SpecializationConstant> constants;
};
struct PrimitiveState {
  PrimitiveTopology topology = PrimitiveTopology::TriangleList;
  FrontFace front_face = FrontFace::Ccw;
  CullMode cull_mode = CullMode::None;
};
struct DepthStencilState {
  TextureFormat format = TextureFormat::Depth32Float;
  bool depth_write_enabled = true;
  CompareFunction depth_compare = CompareFunction::Less;
  float depth_bias_constant = 0.0f;
  float depth_bias_slope_scale = 0.0f;
};

struct RenderPipelineDescriptor {
  std::string label = "render pipeline";
  PipelineLayout layout;
  VertexState vertex;
  std::optional<FragmentState> fragment;
  PrimitiveState primitive;
  std::optional<DepthStencilState> depth_stencil;
  uint32_t multiview_mask = 0;  // bit i renders view i (gl_ViewIndex); must equal the pass's view mask
  uint32_t sample_count = 1;    // must equal the pass's attachments' (multisampling: 4)
};

struct RenderPipelineState {
  std::shared_ptr<detail::DeviceShared> device;
  RenderPipelineDescriptor desc;
  std::shared_ptr<PipelineLayout::State> layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  // Emulated multiview (multiview_emulation.h): one pipeline per view, indexed by view.
  std::vector<VkPipeline> view_pipelines;
  ~RenderPipelineState();
};

class RenderPipeline : public Handle<RenderPipelineState> {
 public:
  using Handle::Handle;
  const std::string& label() const { return state_->desc.label; }
};

struct ComputePipelineDescriptor {
  std::string label = "compute pipeline";
  PipelineLayout layout;
  ShaderModule module;
};

struct ComputePipelineState {
  std::shared_ptr<detail::DeviceShared> device;
  ComputePipelineDescriptor desc;
  std::shared_ptr<PipelineLayout::State> layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  ~ComputePipelineState();
};

class ComputePipeline : public Handle<ComputePipelineState> {
 public:
  using Handle::Handle;
  const std::string& label() const { return state_->desc.label; }
};

}  // namespace specula::gpu
