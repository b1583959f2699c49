// Lifetime and small methods of the resource handles. A State is destroyed when its last handle
// and the last in-flight submission that uses it are gone (the queue retains used States).
#include <fmt/format.h>

#include "gpu/bind_group.h"
#include "gpu/buffer.h"
#include "gpu/error.h"
#include "gpu/pass_counters.h"
#include "gpu/pipeline.h"
#include "gpu/query_set.h"
#include "gpu/sampler.h"
#include "gpu/shader_module.h"
#include "gpu/texture.h"
#include "gpu/vk_convert.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu {

BufferState::~BufferState() {
  if (buffer) vkDestroyBuffer(device->device, buffer, nullptr);
  if (memory) vkFreeMemory(device->device, memory, nullptr);
}

std::span<const std::byte> Buffer::map_read() {
  if (!has(state_->desc.usage, BufferUsage::MapRead))
    throw Error(ErrorKind::MissingUsage, "Buffer", label(), "map_read needs BufferUsage::MapRead");
  state_->device->wait_for(state_->last_use);
  return {state_->mapped, size_t(state_->desc.size)};
}

std::span<std::byte> Buffer::map_write() {
  if (!has(state_->desc.usage, BufferUsage::MapWrite))
    throw Error(ErrorKind::MissingUsage, "Buffer", label(), "map_write needs BufferUsage::MapWrite");
  state_->device->wait_for(state_->last_use);  // the GPU may still read the old contents
  return {state_->mapped, size_t(state_->desc.size)};
}

TextureState::~TextureState() {
  if (image && owns_image) vkDestroyImage(device->device, image, nullptr);
  if (memory) vkFreeMemory(device->device, memory, nullptr);
}

TextureViewState::~TextureViewState() {
  if (view) vkDestroyImageView(texture->device->device, view, nullptr);
}

TextureView Texture::create_view(const TextureViewDescriptor& d) const {
  const TextureDescriptor& t = state_->desc;
  auto v = std::make_shared<TextureView::State>();
  v->texture = state_;
  v->label = d.label.empty() ? t.label + " view" : d.label;
  v->format = d.format == TextureFormat::Undefined ? t.format : d.format;
  v->aspect = d.aspect;
  const uint32_t layers = state_->layer_count();
  auto fail = [&](const std::string& rule) { throw Error(ErrorKind::InvalidDescriptor, "TextureView", v->label, rule); };
  if (d.base_mip_level >= t.mip_level_count)
    fail(fmt::format("base_mip_level {} >= mip_level_count {} of texture '{}'", d.base_mip_level, t.mip_level_count, t.label));
  if (d.base_array_layer >= layers)
    fail(fmt::format("base_array_layer {} >= layer count {} of texture '{}'", d.base_array_layer, layers, t.label));
  v->base_mip = d.base_mip_level;
  v->mip_count = d.mip_level_count ? d.mip_level_count : t.mip_level_count - d.base_mip_level;
  v->base_layer = d.base_array_layer;
  v->layer_count = d.array_layer_count ? d.array_layer_count : layers - d.base_array_layer;
  if (v->base_mip + v->mip_count > t.mip_level_count) fail("mip range exceeds the texture's mip levels");
  if (v->base_layer + v->layer_count > layers) fail("layer range exceeds the texture's layers");
  if (v->format != t.format) fail("views must use the texture's format (no view_formats support)");
  TextureViewDimension dim = d.dimension;
  if (dim == TextureViewDimension::Undefined) {
    if (t.dimension == TextureDimension::D3) dim = TextureViewDimension::D3;
    else if (t.dimension == TextureDimension::D1) dim = TextureViewDimension::D1;
    else dim = v->layer_count == 1 ? TextureViewDimension::D2 : TextureViewDimension::D2Array;
  }
  if (dim == TextureViewDimension::D2 && v->layer_count != 1) fail("a 2D view must have exactly one layer");
  if (dim == TextureViewDimension::Cube || dim == TextureViewDimension::CubeArray) {
    if (t.size.width != t.size.height) fail("cube views need a square texture");
    if (dim == TextureViewDimension::Cube && v->layer_count != 6) fail("a cube view must have 6 layers");
    if (dim == TextureViewDimension::CubeArray && (v->layer_count % 6 != 0))
      fail("a cube array view needs a multiple of 6 layers");
  }
  v->dimension = dim;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  const FormatInfo& f = format_info(t.format);
  if (f.depth) {
    aspect = d.aspect == TextureAspect::StencilOnly ? VK_IMAGE_ASPECT_STENCIL_BIT : VK_IMAGE_ASPECT_DEPTH_BIT;
    if (d.aspect == TextureAspect::All && f.stencil) aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
  }
  VkImageViewCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                             .image = state_->image,
                             .viewType = detail::to_vk(dim),
                             .format = f.vk,
                             .subresourceRange = {aspect, v->base_mip, v->mip_count, v->base_layer, v->layer_count}};
  detail::check(vkCreateImageView(state_->device->device, &info, nullptr, &v->view), "vkCreateImageView",
                "TextureView", v->label);
  return TextureView(std::move(v));
}

SamplerState::~SamplerState() {
  if (sampler) vkDestroySampler(device->device, sampler, nullptr);
}

SamplerDescriptor SamplerDescriptor::linear_clamp(std::string label) {
  return {.label = std::move(label), .mag_filter = FilterMode::Linear, .min_filter = FilterMode::Linear,
          .mipmap_filter = FilterMode::Linear};
}

BindGroupLayoutState::~BindGroupLayoutState() {
  if (layout) vkDestroyDescriptorSetLayout(device->device, layout, nullptr);
}
const BindGroupLayoutEntry* BindGroupLayout::State::find(uint32_t binding) const {
  for (const auto& e : desc.entries)
    if (e.binding == binding) return &e;
  return nullptr;
}
BindGroupState::~BindGroupState() {
  if (pool) vkDestroyDescriptorPool(device->device, pool, nullptr);
}
PipelineLayoutState::~PipelineLayoutState() {
  if (layout) vkDestroyPipelineLayout(device->device, layout, nullptr);
}
ShaderModuleState::~ShaderModuleState() {
  if (module) vkDestroyShaderModule(device->device, module, nullptr);
}
RenderPipelineState::~RenderPipelineState() {
  for (VkPipeline v : view_pipelines)
    if (v != pipeline) vkDestroyPipeline(device->device, v, nullptr);
  if (pipeline) vkDestroyPipeline(device->device, pipeline, nullptr);
}
ComputePipelineState::~ComputePipelineState() {
  if (pipeline) vkDestroyPipeline(device->device, pipeline, nullptr);
}

const BlendState BlendState::REPLACE{};
const BlendState BlendState::ALPHA_BLENDING{
    {BlendOperation::Add, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha},
    {BlendOperation::Add, BlendFactor::One, BlendFactor::OneMinusSrcAlpha}};
const BlendState BlendState::ADDITIVE{{BlendOperation::Add, BlendFactor::One, BlendFactor::One},
                                      {BlendOperation::Add, BlendFactor::One, BlendFactor::One}};

QuerySetState::~QuerySetState() {
  if (pool) vkDestroyQueryPool(device->device, pool, nullptr);
}

std::vector<uint64_t> QuerySet::read_timestamps_ns() const {
  state_->device->wait_for(state_->last_use);
  std::vector<uint64_t> values(state_->desc.count * 2, 0);  // value + availability per query
  vkGetQueryPoolResults(state_->device->device, state_->pool, 0, state_->desc.count, values.size() * 8,
                        values.data(), 16, VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
  const double period = state_->device->properties.limits.timestampPeriod;
  std::vector<uint64_t> ns(state_->desc.count);
  for (uint32_t i = 0; i < state_->desc.count; ++i)
    ns[i] = values[2 * i + 1] ? uint64_t(double(values[2 * i]) * period) : 0;
  return ns;
}

PassCounters& PassCounters::operator+=(const PassCounters& o) {
  pipeline_binds += o.pipeline_binds;
  bind_group_binds += o.bind_group_binds;
  textures_bound += o.textures_bound;
  vertex_buffer_binds += o.vertex_buffer_binds;
  index_buffer_binds += o.index_buffer_binds;
  push_constant_updates += o.push_constant_updates;
  draw_calls += o.draw_calls;
  triangles += o.triangles;
  redundant_pipeline_binds += o.redundant_pipeline_binds;
  redundant_bind_group_binds += o.redundant_bind_group_binds;
  redundant_vertex_buffer_binds += o.redundant_vertex_buffer_binds;
  redundant_index_buffer_binds += o.redundant_index_buffer_binds;
  return *this;
}

}  // namespace specula::gpu
