#include "render/environment_reflection.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <vector>

#include "envmap/envmap_io.h"
#include "envmap/resample.h"
#include "render/half_texels.h"
#include "render/probe_conversion.h"
#include "render/probe_lookup.h"

namespace specula::render {

using namespace specula::gpu;

bool has_rough_environment_reader(const frame::FrameData& frame) {
  return std::any_of(frame.draws.begin(), frame.draws.end(), [](const frame::DrawItem& d) {
    return d.is_mirror() && d.probe < 0 && d.material.roughness_factor > 0.0f;
  });
}

EnvironmentReflection::EnvironmentReflection(const Device& device, Queue& queue, BindGroupLayout layout,
                                             TextureView environment_brdf, TextureView empty_layers, Sampler sampler)
    : device_(device), queue_(queue), layout_(std::move(layout)), environment_brdf_(std::move(environment_brdf)),
      empty_layers_(std::move(empty_layers)), sampler_(std::move(sampler)) {}

const BindGroup* EnvironmentReflection::update(CommandEncoder& encoder, const frame::FrameData& frame,
                                               const std::function<ProbeFilter&()>& filter) {
  if (!frame.environment) return nullptr;
  const frame::EnvironmentData& env = *frame.environment;
  const std::pair<std::filesystem::path, envmap::Mapping> key{env.image_path, env.mapping};
  if (made_for_ != key) {
    if (!has_rough_environment_reader(frame)) return made_for_ ? &group_ : nullptr;  // nothing reads it yet
    const envmap::EnvMap source = envmap::load_envmap(env.image_path, env.mapping);
    const envmap::EnvMap cube = envmap::resample(source, envmap::Mapping::Cube, kEnvironmentReflectionSize);
    if (!cube_) {
      TextureDescriptor d = probe_texture_descriptor(envmap::Mapping::Cube, kEnvironmentReflectionSize, "environment reflection");
      d.usage = d.usage | TextureUsage::CopyDst;
      cube_ = device_.create_texture(d);
      pyramid_ = create_prefilter_pyramid(device_, cube_);
      uniforms_ = device_.create_buffer({.label = "environment reflection lookup", .size = sizeof(ProbeLookupUniforms),
                                         .usage = BufferUsage::Uniform | BufferUsage::CopyDst});
      const TextureView cube_view = cube_.create_view({.dimension = TextureViewDimension::Cube});
      group_ = device_.create_bind_group(
          {.label = "environment reflection lookup", .layout = layout_,
           .entries = {{0, BufferBinding{uniforms_}}, {1, cube_view}, {2, empty_layers_}, {3, sampler_}, {4, environment_brdf_},
                       {5, pyramid_.create_view({.dimension = TextureViewDimension::Cube})}}});
    }
    for (size_t face = 0; face < cube.layers.size(); ++face) {
      const Image& image = cube.layers[face];
      const std::vector<uint16_t> texels = rgba16f_texels(image);
      queue_.write_texture({.texture = cube_, .origin = {0, 0, uint32_t(face)}}, std::as_bytes(std::span(texels)), {},
                           {uint32_t(image.width), uint32_t(image.height), 1});
    }
    filter().filter(encoder, cube_, pyramid_, envmap::Mapping::Cube);
    made_for_ = key;
    written_rotation_.reset();
  }
  if (written_rotation_ == env.rotation) return &group_;
  written_rotation_ = env.rotation;
  // The cube is in the environment's own frame: the lookup turns world directions into it.
  ProbeLookupUniforms u;
  u.mode = {2, int(envmap::Mapping::Cube), 0, int(cube_.mip_level_count())};
  u.map_from_world = glm::mat4_cast(glm::conjugate(glm::normalize(env.rotation)));
  queue_.write_buffer(uniforms_, 0, std::as_bytes(std::span(&u, 1)));
  return &group_;
}

}  // namespace specula::render
