#include "viewer/present_pass.h"

#include "gpu/format.h"
#include "gpu/render_pass.h"

namespace specula::viewer {

using namespace specula::gpu;

PresentPass::PresentPass(const Device& device, TextureFormat target) : device_(device) {
  layout_ = device.create_bind_group_layout(
      {.label = "present", .entries = {{0, ShaderStage::Fragment, TextureBindingLayout{.sample_type = TextureSampleType::UnfilterableFloat}}}});
  std::vector<std::pair<std::string, std::string>> defines;
  if (!format_info(target).srgb) defines.push_back({"ENCODE_SRGB", "1"});
  pipeline_ = device.create_render_pipeline(
      {.label = "present", .layout = device.create_pipeline_layout({.label = "present", .bind_group_layouts = {layout_}}),
       .vertex = {.module = device.create_shader_module({.source = {.stage = ShaderStage::Vertex, .path = "common/fullscreen.vert"}})},
       .fragment = FragmentState{.module = device.create_shader_module(
                                     {.source = {.stage = ShaderStage::Fragment, .path = "viewer/present.frag", .defines = defines}}),
                                 .targets = {{.format = target}}}});
}

void PresentPass::draw(CommandEncoder& encoder, const Texture& color, const TextureView& target) {
  const BindGroup group = device_.create_bind_group({.label = "present", .layout = layout_, .entries = {{0, color.create_view()}}});
  RenderPass pass = encoder.begin_render_pass({.label = "present", .color_attachments = {{.view = target, .load_op = LoadOp::Clear}}});
  pass.set_pipeline(pipeline_);
  pass.set_bind_group(0, group);
  pass.draw(3);
}

}  // namespace specula::viewer
