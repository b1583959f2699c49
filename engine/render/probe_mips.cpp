#include "render/probe_mips.h"

#include <fmt/format.h>

#include <algorithm>

#include "gpu/error.h"
#include "gpu/render_pass.h"
#include "render/probe_conversion.h"

namespace specula::render {
namespace {

constexpr uint32_t kGroupSide = 8;  // local_size_x/y of downsample.comp

}  // namespace

ProbeMipBuilder::ProbeMipBuilder(const gpu::Device& device) : device_(device) {
  layout_ = device.create_bind_group_layout(
      {.label = "probe mips",
       .entries = {{0, gpu::ShaderStage::Compute, gpu::TextureBindingLayout{.view_dimension = gpu::TextureViewDimension::D2Array}},
                   {1, gpu::ShaderStage::Compute,
                    gpu::StorageTextureBindingLayout{.access = gpu::StorageTextureAccess::WriteOnly, .format = kProbeFormat,
                                                     .view_dimension = gpu::TextureViewDimension::D2Array}}}});
  pipeline_ = device.create_compute_pipeline(
      {.label = "probe mips",
       .layout = device.create_pipeline_layout({.label = "probe mips", .bind_group_layouts = {layout_}}),
       .module = device.create_shader_module({.source = {.stage = gpu::ShaderStage::Compute, .path = "probes/downsample.comp"}})});
}

void ProbeMipBuilder::build(gpu::CommandEncoder& encoder, const gpu::Texture& texture) {
  require_probe_compute_texture(texture, "probe mips");

  for (uint32_t level = 1; level < texture.mip_level_count(); ++level) {
    // Level L-1 is sampled, level L written: two views of one mip each, so one pass holds them in
    // different layouts (the GPU layer's barriers order the passes).
    const gpu::BindGroup group = device_.create_bind_group(
        {.label = fmt::format("probe mips {} level {}", texture.label(), level),
         .layout = layout_,
         .entries = {{0, texture.create_view({.dimension = gpu::TextureViewDimension::D2Array, .base_mip_level = level - 1,
                                              .mip_level_count = 1})},
                     {1, texture.create_view({.dimension = gpu::TextureViewDimension::D2Array, .base_mip_level = level,
                                              .mip_level_count = 1})}}});
    const uint32_t w = std::max(1u, texture.width() >> level), h = std::max(1u, texture.height() >> level);
    gpu::ComputePass pass = encoder.begin_compute_pass({.label = fmt::format("downsample {} to level {}", texture.label(), level)});
    pass.set_pipeline(pipeline_);
    pass.set_bind_group(0, group);
    pass.dispatch((w + kGroupSide - 1) / kGroupSide, (h + kGroupSide - 1) / kGroupSide, texture.layer_count());
  }
}

}  // namespace specula::render
