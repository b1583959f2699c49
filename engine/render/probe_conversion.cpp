#include "render/probe_conversion.h"

#include <fmt/format.h>

#include <algorithm>

#include "gpu/bind_group.h"
#include "gpu/error.h"
#include "gpu/render_pass.h"

namespace specula::render {
namespace {

using gpu::Error;
using gpu::ErrorKind;

// Workgroup of shaders/probes/convert_cube.comp (local_size_x/y).
constexpr uint32_t kGroupSide = 8;

// Push constants of convert_cube.comp: world_from_map as three std430 columns (a mat3 would be
// padded the same way, this makes the padding explicit), then the mapping.
struct ConvertPush {
  glm::vec4 world_from_map[3];
  int32_t mapping;
  int32_t pad[3];
};
static_assert(sizeof(ConvertPush) == 64);

void require(bool ok, const char* what, const std::string& label, const std::string& rule) {
  if (!ok) throw Error(ErrorKind::InvalidDescriptor, what, label, rule);
}

// `texture` must be a probe texture of `mapping` (any size): what convert and read-back rely on.
int probe_size_of(const gpu::Texture& texture, envmap::Mapping mapping, const char* role) {
  const std::string name = fmt::format("{} of a {} probe", role, envmap::mapping_name(mapping));
  require(texture.format() == kProbeFormat, "Texture", texture.label(),
          fmt::format("{} must be RGBA16Float, is {}", name, gpu::format_info(texture.format()).name));
  require(int(texture.layer_count()) == envmap::layer_count(mapping), "Texture", texture.label(),
          fmt::format("{} needs {} layers, has {}", name, envmap::layer_count(mapping), texture.layer_count()));
  const int size = int(texture.height());
  const envmap::LayerExtent e = envmap::layer_extent(mapping, size);
  require(int(texture.width()) == e.width, "Texture", texture.label(),
          fmt::format("{} of height {} must be {} wide, is {}", name, size, e.width, texture.width()));
  return size;
}

}  // namespace

void require_probe_compute_texture(const gpu::Texture& texture, std::string_view work) {
  require(texture.format() == kProbeFormat, "Texture", texture.label(),
          fmt::format("{} need RGBA16Float, the texture is {}", work, gpu::format_info(texture.format()).name));
  const gpu::TextureUsage needed = gpu::TextureUsage::TextureBinding | gpu::TextureUsage::StorageBinding;
  require((texture.descriptor().usage & needed) == needed, "Texture", texture.label(),
          fmt::format("{} need usage TextureBinding | StorageBinding", work));
}

uint32_t full_mip_count(uint32_t width, uint32_t height) {
  uint32_t levels = 1;
  for (uint32_t side = std::max(width, height); side > 1; side >>= 1) ++levels;
  return levels;
}

gpu::TextureDescriptor probe_texture_descriptor(envmap::Mapping mapping, int size, const std::string& label) {
  require(size >= 1, "Texture", label, fmt::format("a probe size must be at least 1, got {}", size));
  const envmap::LayerExtent e = envmap::layer_extent(mapping, size);
  return {.label = label,
          .size = {uint32_t(e.width), uint32_t(e.height), uint32_t(envmap::layer_count(mapping))},
          .mip_level_count = full_mip_count(uint32_t(e.width), uint32_t(e.height)),
          .format = kProbeFormat,
          .usage = gpu::TextureUsage::TextureBinding | gpu::TextureUsage::RenderAttachment |
                   gpu::TextureUsage::StorageBinding | gpu::TextureUsage::CopySrc};
}

gpu::Texture create_probe_texture(const gpu::Device& device, envmap::Mapping mapping, int size, const std::string& label) {
  return device.create_texture(probe_texture_descriptor(mapping, size, label));
}

uint64_t probe_texture_bytes(envmap::Mapping mapping, int size) {
  const gpu::TextureDescriptor d = probe_texture_descriptor(mapping, size, "probe_texture_bytes");
  const uint64_t texel_bytes = gpu::format_info(d.format).block_bytes;
  uint64_t bytes = 0;
  for (uint32_t level = 0; level < d.mip_level_count; ++level)
    bytes += uint64_t(std::max(1u, d.size.width >> level)) * std::max(1u, d.size.height >> level) * texel_bytes;
  return bytes * d.size.depth_or_array_layers;
}

ProbeConverter::ProbeConverter(const gpu::Device& device) : device_(device) {
  layout_ = device.create_bind_group_layout(
      {.label = "probe conversion",
       .entries = {{0, gpu::ShaderStage::Compute, gpu::TextureBindingLayout{.view_dimension = gpu::TextureViewDimension::Cube}},
                   {1, gpu::ShaderStage::Compute, gpu::SamplerBindingLayout{}},
                   {2, gpu::ShaderStage::Compute,
                    gpu::StorageTextureBindingLayout{.access = gpu::StorageTextureAccess::WriteOnly, .format = kProbeFormat,
                                                     .view_dimension = gpu::TextureViewDimension::D2Array}}}});
  gpu::PipelineLayout pipeline_layout = device.create_pipeline_layout(
      {.label = "probe conversion", .bind_group_layouts = {layout_},
       .push_constant_ranges = {{gpu::ShaderStage::Compute, 0, sizeof(ConvertPush)}}});
  pipeline_ = device.create_compute_pipeline(
      {.label = "probe conversion", .layout = pipeline_layout,
       .module = device.create_shader_module({.source = {.stage = gpu::ShaderStage::Compute, .path = "probes/convert_cube.comp"}})});
  sampler_ = device.create_sampler(gpu::SamplerDescriptor::linear_clamp("probe conversion trilinear"));
}

void ProbeConverter::convert(gpu::CommandEncoder& encoder, const gpu::Texture& cube, const gpu::Texture& target,
                             envmap::Mapping mapping, const glm::mat3& world_from_map) {
  probe_size_of(cube, envmap::Mapping::Cube, "the source");
  probe_size_of(target, mapping, "the target");
  require(has(cube.descriptor().usage, gpu::TextureUsage::TextureBinding), "Texture", cube.label(),
          "the source cube needs usage TextureBinding");
  require(has(target.descriptor().usage, gpu::TextureUsage::StorageBinding), "Texture", target.label(),
          "a conversion target needs usage StorageBinding");
  require(cube.state() != target.state(), "Texture", target.label(), "a cube cannot be converted into itself");

  const gpu::BindGroup group = device_.create_bind_group(
      {.label = "probe conversion " + target.label(),
       .layout = layout_,
       .entries = {{0, cube.create_view({.dimension = gpu::TextureViewDimension::Cube})},
                   {1, sampler_},
                   {2, target.create_view({.dimension = gpu::TextureViewDimension::D2Array, .mip_level_count = 1})}}});
  ConvertPush push{};
  for (int c = 0; c < 3; ++c) push.world_from_map[c] = glm::vec4(world_from_map[c], 0.0f);
  push.mapping = int32_t(mapping);  // ENVMAP_* in envmap.glsl follow enum class Mapping's order

  gpu::ComputePass pass = encoder.begin_compute_pass({.label = "convert cube to " + target.label()});
  pass.set_pipeline(pipeline_);
  pass.set_bind_group(0, group);
  pass.set_push_constants(0, push);
  pass.dispatch((target.width() + kGroupSide - 1) / kGroupSide, (target.height() + kGroupSide - 1) / kGroupSide,
                target.layer_count());
}

}  // namespace specula::render
