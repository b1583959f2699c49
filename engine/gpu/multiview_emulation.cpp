#include "gpu/multiview_emulation.h"

#include <bit>
#include <type_traits>

#include "gpu/device.h"
#include "gpu/error.h"
#include "gpu/queue.h"
#include "gpu/render_pass.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu::detail {
namespace {

const char* kProbeVertex = R"(#version 460
void main() {
  vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
  gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
)";
const char* kProbeFragment = R"(#version 460
layout(location = 0) out vec4 color;
void main() { color = vec4(1.0); }
)";

bool probe(const Device& device) {
  auto& shared = *device.shared();
  shared.probing_multiview = true;
  Texture target = device.create_texture({.label = "multiview probe", .size = {1, 1, 2},
                                          .format = TextureFormat::RGBA8Unorm,
                                          .usage = TextureUsage::RenderAttachment | TextureUsage::CopySrc});
  auto module = [&](ShaderStage stage, const char* name, const char* code) {
    return device.create_shader_module({.source = {.stage = stage, .path = name, .code = code}});
  };
  RenderPipeline pipeline = device.create_render_pipeline({
      .label = "multiview probe",
      .layout = device.create_pipeline_layout({.label = "multiview probe"}),
      .vertex = {.module = module(ShaderStage::Vertex, "multiview_probe.vert", kProbeVertex)},
      .fragment = FragmentState{.module = module(ShaderStage::Fragment, "multiview_probe.frag", kProbeFragment),
                                .targets = {{.format = TextureFormat::RGBA8Unorm}}},
      .multiview_mask = 0b11});
  shared.probing_multiview = false;
  CommandEncoder enc = device.create_command_encoder({.label = "multiview probe"});
  {
    RenderPass pass = enc.begin_render_pass(
        {.label = "multiview probe",
         .color_attachments = {{.view = target.create_view({.dimension = TextureViewDimension::D2Array})}},
         .view_mask = 0b11});
    pass.set_pipeline(pipeline);
    pass.draw(3);
  }
  Queue queue(device);
  queue.submit(enc.finish());
  const std::vector<std::byte> texels = queue.read_texture(target, 0, 0, 2);
  return std::to_integer<int>(texels[4]) == 255;  // layer 1, red channel
}

}  // namespace

bool multiview_is_native(const Device& device) {
  auto& shared = *device.shared();
  if (shared.probing_multiview) return true;
  std::call_once(shared.multiview_probe_once, [&] { shared.multiview_native = probe(device); });
  return shared.multiview_native;
}

StageSpecialization::StageSpecialization(bool emulated, uint32_t view, const std::vector<SpecializationConstant>& constants) {
  values = {emulated ? 1u : 0u, view};
  entries = {VkSpecializationMapEntry{kSpecMultiviewEmulated, 0, 4}, VkSpecializationMapEntry{kSpecEmulatedViewIndex, 4, 4}};
  for (const SpecializationConstant& c : constants) {
    entries.push_back({c.id, uint32_t(values.size() * 4), 4});
    values.push_back(std::visit(
        [](auto v) -> uint32_t {
          if constexpr (std::is_same_v<decltype(v), bool>) return v ? 1u : 0u;
          else return std::bit_cast<uint32_t>(v);
        },
        c.value));
  }
  info = {uint32_t(entries.size()), entries.data(), values.size() * 4, values.data()};
}

std::vector<std::vector<VkImageView>> create_layer_views(EncoderState& encoder, const RenderPassDescriptor& desc,
                                                         uint32_t mask) {
  std::vector<const TextureView::State*> attachments;
  for (const auto& c : desc.color_attachments) attachments.push_back(c.view.state().get());
  if (desc.depth_stencil_attachment) attachments.push_back(desc.depth_stencil_attachment->view.state().get());
  std::vector<std::vector<VkImageView>> views(32 - __builtin_clz(mask));
  for (uint32_t view = 0; view < views.size(); ++view) {
    if (!(mask & (1u << view))) continue;
    for (const TextureView::State* a : attachments) {
      const FormatInfo& f = format_info(a->format);
      VkImageViewCreateInfo info{
          .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
          .image = a->texture->image,
          .viewType = VK_IMAGE_VIEW_TYPE_2D,
          .format = f.vk,
          .subresourceRange = {aspect_mask(a->format), a->base_mip, 1, a->base_layer + view, 1}};
      VkImageView v = VK_NULL_HANDLE;
      check(vkCreateImageView(encoder.device->device, &info, nullptr, &v), "vkCreateImageView", "RenderPass", desc.label);
      encoder.layer_views.push_back(v);
      views[view].push_back(v);
    }
  }
  return views;
}

}  // namespace specula::gpu::detail
