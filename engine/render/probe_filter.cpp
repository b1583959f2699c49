#include "render/probe_filter.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include "gpu/error.h"
#include "gpu/render_pass.h"
#include "render/probe_conversion.h"

namespace specula::render {
namespace {

constexpr uint32_t kGroupSide = 8;  // local_size_x/y of prefilter.comp

struct PrefilterPush {
  int32_t mapping;
  int32_t samples;
  float roughness;
};
static_assert(sizeof(PrefilterPush) == 12);

gpu::Texture empty_texture(const gpu::Device& device, const char* label, uint32_t layers) {
  return device.create_texture({.label = label, .size = {1, 1, layers}, .format = kProbeFormat,
                                .usage = gpu::TextureUsage::TextureBinding | gpu::TextureUsage::CopyDst});
}

}  // namespace

ProbeFilter::ProbeFilter(const gpu::Device& device)
    : device_(device),
      mips_(device),
      clamp_sampler_(device.create_sampler({.label = "probe prefilter", .mag_filter = gpu::FilterMode::Linear,
                                            .min_filter = gpu::FilterMode::Linear, .mipmap_filter = gpu::FilterMode::Linear})),
      wrap_sampler_(device.create_sampler({.label = "probe prefilter (wraps in s)", .address_mode_u = gpu::AddressMode::Repeat,
                                           .mag_filter = gpu::FilterMode::Linear, .min_filter = gpu::FilterMode::Linear,
                                           .mipmap_filter = gpu::FilterMode::Linear})),
      empty_cube_(empty_texture(device, "prefilter: no cube", 6)),
      empty_layers_(empty_texture(device, "prefilter: no layers", 1)) {
  layout_ = device.create_bind_group_layout(
      {.label = "probe prefilter",
       .entries = {{0, gpu::ShaderStage::Compute, gpu::TextureBindingLayout{.view_dimension = gpu::TextureViewDimension::Cube}},
                   {1, gpu::ShaderStage::Compute, gpu::TextureBindingLayout{.view_dimension = gpu::TextureViewDimension::D2Array}},
                   {2, gpu::ShaderStage::Compute, gpu::SamplerBindingLayout{}},
                   {3, gpu::ShaderStage::Compute,
                    gpu::StorageTextureBindingLayout{.access = gpu::StorageTextureAccess::WriteOnly, .format = kProbeFormat,
                                                     .view_dimension = gpu::TextureViewDimension::D2Array}}}});
  pipeline_ = device.create_compute_pipeline(
      {.label = "probe prefilter",
       .layout = device.create_pipeline_layout({.label = "probe prefilter", .bind_group_layouts = {layout_},
                                                .push_constant_ranges = {{gpu::ShaderStage::Compute, 0, sizeof(PrefilterPush)}}}),
       .module = device.create_shader_module({.source = {.stage = gpu::ShaderStage::Compute, .path = "probes/prefilter.comp"}})});
}

uint32_t prefilter_levels_read(float roughness, uint32_t levels) {
  if (!(roughness > 0.0f) || levels < 2) return 0;
  const float level = roughness * float(levels - 1);  // as probe_lookup.glsl
  const uint32_t below = uint32_t(std::clamp(std::floor(level), 0.0f, float(levels - 1)));
  uint32_t mask = 0;
  for (uint32_t k = std::max(below, 1u); k <= std::min(below + 1, levels - 1); ++k) mask |= 1u << k;
  return mask;
}

int prefilter_samples(uint32_t level, uint32_t levels, envmap::Mapping mapping) {
  // The error a level's count leaves grows with its roughness, not with the map's size: the
  // mip-filtered lookups read the pyramid's level of the sample's solid angle, so a rough level's
  // few samples read coarse box mips, whose blur is the error. These thresholds are where each
  // count, measured on probes of three real scenes, stops holding kPrefilterAccuracyDb
  // (docs/probes.md, "Glossy reflections"). The smoothest levels are the largest: most of the
  // filter's cost is in the counts below 0.25.
  // The sphere maps' rim spreads the back pole over the whole circle, so a lobe there covers far
  // more texels than its solid angle says: twice the samples keep their rim texels within the
  // analytic bound of tests/render/probe_filter_test.cpp.
  const int rim = mapping == envmap::Mapping::Hemispherical || mapping == envmap::Mapping::Spherical ? 2 : 1;
  const float roughness = prefilter_roughness(level, levels);
  // A level exactly at a threshold (a 256 map's r 0.25 and 0.75) takes the higher count: the
  // measured ratios fall to about the bound there.
  if (roughness < 0.125f) return 16 * rim;
  if (roughness < 0.25f) return 32 * rim;
  if (roughness < 0.75f) return 64 * rim;
  if (roughness < 0.9f) return 128 * rim;
  return 256 * rim;
}

uint32_t levels_up_to(uint32_t mask) {
  return mask == 0 ? 0 : ((std::bit_floor(mask) << 1) - 1) & ~1u;
}

gpu::Texture create_prefilter_pyramid(const gpu::Device& device, const gpu::Texture& map) {
  gpu::TextureDescriptor d = map.descriptor();
  d.label = map.label() + " prefilter pyramid";
  d.usage = gpu::TextureUsage::TextureBinding | gpu::TextureUsage::StorageBinding | gpu::TextureUsage::CopyDst;
  return device.create_texture(d);
}

void ProbeFilter::filter(gpu::CommandEncoder& encoder, const gpu::Texture& map, const gpu::Texture& pyramid,
                         envmap::Mapping mapping, Levels which, uint32_t level_mask, int samples) {
  auto fail = [&](const std::string& rule) {
    throw gpu::Error(gpu::ErrorKind::InvalidDescriptor, "Texture", map.label(), rule);
  };
  require_probe_compute_texture(map, "probe prefiltering");
  if (pyramid.width() != map.width() || pyramid.height() != map.height() || pyramid.layer_count() != map.layer_count() ||
      pyramid.mip_level_count() != map.mip_level_count())
    fail("the prefilter pyramid must have the map's size, layers and levels (create_prefilter_pyramid)");
  if (!gpu::has(map.descriptor().usage, gpu::TextureUsage::CopySrc)) fail("probe prefiltering needs usage CopySrc (level 0 is copied)");
  const uint32_t levels = map.mip_level_count();
  const bool cube = mapping == envmap::Mapping::Cube;
  const gpu::TextureView none_cube = empty_cube_.create_view({.dimension = gpu::TextureViewDimension::Cube});
  const gpu::TextureView none_layers = empty_layers_.create_view({.dimension = gpu::TextureViewDimension::D2Array});
  const gpu::Sampler& sampler = envmap::is_panorama(mapping) ? wrap_sampler_ : clamp_sampler_;
  auto dispatch = [&](const std::string& label, const gpu::BindGroup& group, const PrefilterPush& push, uint32_t level) {
    const uint32_t w = std::max(1u, map.width() >> level), h = std::max(1u, map.height() >> level);
    gpu::ComputePass pass = encoder.begin_compute_pass({.label = label});
    pass.set_pipeline(pipeline_);
    pass.set_bind_group(0, group);
    pass.set_push_constants(0, push);
    pass.dispatch((w + kGroupSide - 1) / kGroupSide, (h + kGroupSide - 1) / kGroupSide, map.layer_count());
  };
  if (which != Levels::FromPyramid) {
    // Level 0 into the pyramid, then its box mips: the radiance every level is filtered from.
    encoder.copy_texture_to_texture({.texture = map}, {.texture = pyramid}, {map.width(), map.height(), map.layer_count()});
    mips_.build(encoder, pyramid);
  }
  if (which == Levels::PyramidOnly || levels < 2) return;
  const gpu::TextureView source = pyramid.create_view(
      {.dimension = cube ? gpu::TextureViewDimension::Cube : gpu::TextureViewDimension::D2Array});
  for (uint32_t level = 1; level < levels; ++level) {
    if (!(level_mask & (1u << level))) continue;
    const gpu::BindGroup group = device_.create_bind_group(
        {.label = fmt::format("prefilter {} level {}", map.label(), level),
         .layout = layout_,
         .entries = {{0, cube ? source : none_cube},
                     {1, cube ? none_layers : source},
                     {2, sampler},
                     {3, map.create_view({.dimension = gpu::TextureViewDimension::D2Array, .base_mip_level = level,
                                          .mip_level_count = 1})}}});
    dispatch(fmt::format("prefilter {} level {}", map.label(), level), group,
             {.mapping = int32_t(mapping), .samples = samples > 0 ? samples : prefilter_samples(level, levels, mapping),
              .roughness = prefilter_roughness(level, levels)},
             level);
  }
}

}  // namespace specula::render
