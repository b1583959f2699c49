// Device::create_render_pipeline and create_compute_pipeline (dynamic rendering, no VkRenderPass).
#include <fmt/format.h>

#include <set>

#include "gpu/device.h"
#include "gpu/error.h"
#include "gpu/multiview_emulation.h"
#include "gpu/vk_convert.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu {

RenderPipeline Device::create_render_pipeline(const RenderPipelineDescriptor& desc) const {
  const auto& d = owner_->shared;
  auto fail = [&](ErrorKind k, const std::string& rule) { throw Error(k, "RenderPipeline", desc.label, rule); };
  if (!desc.layout) fail(ErrorKind::InvalidDescriptor, "layout is not set");
  if (!desc.vertex.module || desc.vertex.module.stage() != ShaderStage::Vertex)
    fail(ErrorKind::InvalidDescriptor, "vertex.module must be a vertex shader");
  if (desc.fragment && (!desc.fragment->module || desc.fragment->module.stage() != ShaderStage::Fragment))
    fail(ErrorKind::InvalidDescriptor, "fragment.module must be a fragment shader");
  if (desc.vertex.buffers.size() > 8) fail(ErrorKind::InvalidDescriptor, "more than 8 vertex buffers");
  if (desc.multiview_mask && uint32_t(32 - __builtin_clz(desc.multiview_mask)) > limits_.max_multiview_view_count)
    fail(ErrorKind::InvalidDescriptor, "multiview_mask uses more views than the device supports");
  // A pipeline may draw into colour and depth at once: both must have the count.
  if (!detail::sample_count_in(
          d->properties.limits.framebufferColorSampleCounts & d->properties.limits.framebufferDepthSampleCounts,
          desc.sample_count))
    fail(ErrorKind::InvalidDescriptor, fmt::format("sample_count {} is not supported", desc.sample_count));

  auto check_constants = [&](const char* stage, const std::vector<SpecializationConstant>& constants) {
    std::set<uint32_t> ids;
    for (const SpecializationConstant& c : constants) {
      if (c.id == detail::kSpecMultiviewEmulated || c.id == detail::kSpecEmulatedViewIndex)
        fail(ErrorKind::InvalidDescriptor, fmt::format("{}.constants: id {} is the multiview emulation's", stage, c.id));
      if (!ids.insert(c.id).second) fail(ErrorKind::InvalidDescriptor, fmt::format("{}.constants: id {} is set twice", stage, c.id));
    }
  };
  check_constants("vertex", desc.vertex.constants);
  if (desc.fragment) check_constants("fragment", desc.fragment->constants);

  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  std::set<uint32_t> locations;
  for (uint32_t slot = 0; slot < desc.vertex.buffers.size(); ++slot) {
    const VertexBufferLayout& b = desc.vertex.buffers[slot];
    if (b.array_stride % 4) fail(ErrorKind::InvalidDescriptor, fmt::format("vertex buffer {}: array_stride must be a multiple of 4", slot));
    bindings.push_back({slot, uint32_t(b.array_stride),
                        b.step_mode == VertexStepMode::Instance ? VK_VERTEX_INPUT_RATE_INSTANCE : VK_VERTEX_INPUT_RATE_VERTEX});
    for (const VertexAttribute& a : b.attributes) {
      if (!locations.insert(a.shader_location).second)
        fail(ErrorKind::InvalidDescriptor, fmt::format("shader location {} is used twice", a.shader_location));
      if (b.array_stride && a.offset + vertex_format_size(a.format) > b.array_stride)
        fail(ErrorKind::InvalidDescriptor, fmt::format("attribute at location {} ends past array_stride", a.shader_location));
      attributes.push_back({a.shader_location, slot, detail::to_vk(a.format), uint32_t(a.offset)});
    }
  }

  std::vector<VkFormat> color_formats;
  std::vector<VkPipelineColorBlendAttachmentState> blends;
  if (desc.fragment) {
    for (size_t i = 0; i < desc.fragment->targets.size(); ++i) {
      const ColorTargetState& t = desc.fragment->targets[i];
      const FormatInfo& f = format_info(t.format);
      const FormatCapabilities caps = adapter_.format_capabilities(t.format);
      if (f.depth || !caps.attachment)
        fail(ErrorKind::UnsupportedFormat, fmt::format("target {}: format {} is not a colour attachment format", i, f.name));
      if (t.blend && !caps.blendable)
        fail(ErrorKind::UnsupportedFormat, fmt::format("target {}: format {} cannot blend", i, f.name));
      color_formats.push_back(f.vk);
      VkPipelineColorBlendAttachmentState bs{.colorWriteMask = VkColorComponentFlags(t.write_mask)};
      if (t.blend) {
        bs.blendEnable = VK_TRUE;
        bs.srcColorBlendFactor = detail::to_vk(t.blend->color.src_factor);
        bs.dstColorBlendFactor = detail::to_vk(t.blend->color.dst_factor);
        bs.colorBlendOp = detail::to_vk(t.blend->color.operation);
        bs.srcAlphaBlendFactor = detail::to_vk(t.blend->alpha.src_factor);
        bs.dstAlphaBlendFactor = detail::to_vk(t.blend->alpha.dst_factor);
        bs.alphaBlendOp = detail::to_vk(t.blend->alpha.operation);
      }
      blends.push_back(bs);
    }
  }
  VkFormat depth_format = VK_FORMAT_UNDEFINED, stencil_format = VK_FORMAT_UNDEFINED;
  if (desc.depth_stencil) {
    const FormatInfo& f = format_info(desc.depth_stencil->format);
    if (!f.depth || !adapter_.format_capabilities(desc.depth_stencil->format).attachment)
      fail(ErrorKind::UnsupportedFormat, fmt::format("depth_stencil.format {} is not a depth attachment format", f.name));
    depth_format = f.vk;
    if (f.stencil) stencil_format = f.vk;
  }

  VkPipelineShaderStageCreateInfo stages[2] = {
      {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_VERTEX_BIT,
       .module = desc.vertex.module.state()->module, .pName = "main"},
      {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
       .module = desc.fragment ? desc.fragment->module.state()->module : VK_NULL_HANDLE, .pName = "main"}};
  VkPipelineVertexInputStateCreateInfo vertex_input{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
      .vertexBindingDescriptionCount = uint32_t(bindings.size()), .pVertexBindingDescriptions = bindings.data(),
      .vertexAttributeDescriptionCount = uint32_t(attributes.size()), .pVertexAttributeDescriptions = attributes.data()};
  VkPipelineInputAssemblyStateCreateInfo assembly{.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
                                                  .topology = detail::to_vk(desc.primitive.topology)};
  VkPipelineViewportStateCreateInfo viewport{.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
                                             .viewportCount = 1, .scissorCount = 1};
  VkPipelineRasterizationStateCreateInfo raster{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
      .polygonMode = VK_POLYGON_MODE_FILL,
      .cullMode = detail::to_vk(desc.primitive.cull_mode),
      .frontFace = desc.primitive.front_face == FrontFace::Ccw ? VK_FRONT_FACE_COUNTER_CLOCKWISE : VK_FRONT_FACE_CLOCKWISE,
      .depthBiasEnable = desc.depth_stencil && (desc.depth_stencil->depth_bias_constant != 0 || desc.depth_stencil->depth_bias_slope_scale != 0),
      .depthBiasConstantFactor = desc.depth_stencil ? desc.depth_stencil->depth_bias_constant : 0.0f,
      .depthBiasSlopeFactor = desc.depth_stencil ? desc.depth_stencil->depth_bias_slope_scale : 0.0f,
      .lineWidth = 1.0f};
  VkPipelineMultisampleStateCreateInfo multisample{.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
                                                   .rasterizationSamples = VkSampleCountFlagBits(desc.sample_count)};
  VkPipelineDepthStencilStateCreateInfo depth{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
      .depthTestEnable = desc.depth_stencil.has_value(),
      .depthWriteEnable = desc.depth_stencil && desc.depth_stencil->depth_write_enabled,
      .depthCompareOp = desc.depth_stencil ? detail::to_vk(desc.depth_stencil->depth_compare) : VK_COMPARE_OP_ALWAYS};
  VkPipelineColorBlendStateCreateInfo blend{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                            .attachmentCount = uint32_t(blends.size()), .pAttachments = blends.data()};
  const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                           .dynamicStateCount = 2, .pDynamicStates = dynamic_states};
  VkPipelineRenderingCreateInfo rendering{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                          .viewMask = desc.multiview_mask,
                                          .colorAttachmentCount = uint32_t(color_formats.size()),
                                          .pColorAttachmentFormats = color_formats.data(),
                                          .depthAttachmentFormat = depth_format,
                                          .stencilAttachmentFormat = stencil_format};
  VkGraphicsPipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                    .pNext = &rendering,
                                    .stageCount = desc.fragment ? 2u : 1u,
                                    .pStages = stages,
                                    .pVertexInputState = &vertex_input,
                                    .pInputAssemblyState = &assembly,
                                    .pViewportState = &viewport,
                                    .pRasterizationState = &raster,
                                    .pMultisampleState = &multisample,
                                    .pDepthStencilState = &depth,
                                    .pColorBlendState = &blend,
                                    .pDynamicState = &dynamic,
                                    .layout = desc.layout.state()->layout};
  auto s = std::make_shared<RenderPipeline::State>();
  s->device = d;
  s->desc = desc;
  s->layout = desc.layout.state();
  auto create = [&](bool emulated, uint32_t view) {
    const detail::StageSpecialization vertex_spec(emulated, view, desc.vertex.constants);
    const detail::StageSpecialization fragment_spec(emulated, view, desc.fragment ? desc.fragment->constants
                                                                                  : std::vector<SpecializationConstant>{});
    stages[0].pSpecializationInfo = &vertex_spec.info;
    stages[1].pSpecializationInfo = &fragment_spec.info;
    VkPipeline pipeline = VK_NULL_HANDLE;
    detail::check(vkCreateGraphicsPipelines(d->device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
                  "vkCreateGraphicsPipelines", "RenderPipeline", desc.label);
    return pipeline;
  };
  if (desc.multiview_mask && !detail::multiview_is_native(*this)) {
    rendering.viewMask = 0;  // see multiview_emulation.h
    const uint32_t views = uint32_t(32 - __builtin_clz(desc.multiview_mask));
    s->view_pipelines.assign(views, VK_NULL_HANDLE);
    for (uint32_t v = 0; v < views; ++v)
      if (desc.multiview_mask & (1u << v)) s->view_pipelines[v] = create(true, v);
    s->pipeline = s->view_pipelines[__builtin_ctz(desc.multiview_mask)];
  } else {
    s->pipeline = create(false, 0);
  }
  return RenderPipeline(std::move(s));
}

ComputePipeline Device::create_compute_pipeline(const ComputePipelineDescriptor& desc) const {
  const auto& d = owner_->shared;
  if (!desc.layout) throw Error(ErrorKind::InvalidDescriptor, "ComputePipeline", desc.label, "layout is not set");
  if (!desc.module || desc.module.stage() != ShaderStage::Compute)
    throw Error(ErrorKind::InvalidDescriptor, "ComputePipeline", desc.label, "module must be a compute shader");
  VkComputePipelineCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
      .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                .module = desc.module.state()->module, .pName = "main"},
      .layout = desc.layout.state()->layout};
  auto s = std::make_shared<ComputePipeline::State>();
  s->device = d;
  s->desc = desc;
  s->layout = desc.layout.state();
  detail::check(vkCreateComputePipelines(d->device, VK_NULL_HANDLE, 1, &info, nullptr, &s->pipeline),
                "vkCreateComputePipelines", "ComputePipeline", desc.label);
  return ComputePipeline(std::move(s));
}

}  // namespace specula::gpu
