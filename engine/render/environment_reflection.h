#pragma once
// Rough reflective surfaces without a probe read the distant environment prefiltered as probes are
// (docs/probes.md, "The reflection term"): the environment image resampled on the CPU into a cube
// (area-correct, envmap/resample.h) in the environment's own frame, uploaded as level 0, and its
// levels 1.. GGX-prefiltered by the probes' ProbeFilter (shaders/probes/prefilter.comp). Made the
// first time a frame has such a surface, and again only when the environment's image or mapping
// changes; its rotation and intensity are read at lookup time. Mirrors (roughness 0) keep reading
// the full-resolution environment image.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "frame/frame_data.h"
#include "gpu/bind_group.h"
#include "gpu/command_encoder.h"
#include "gpu/device.h"
#include "gpu/queue.h"
#include "gpu/texture.h"
#include "render/probe_filter.h"

namespace specula::render {

// The prefiltered cube's face size: texels of 0.7 degrees at level 0, 8 levels (roughness steps of 1/7).
inline constexpr int kEnvironmentReflectionSize = 128;

// Whether a visible-or-not rough reflective draw of `frame` reads the distant environment (no probe).
bool has_rough_environment_reader(const frame::FrameData& frame);

class EnvironmentReflection {
 public:
  // `layout`: the probe lookup group's (forward_layouts.h); `environment_brdf` its binding 4; the
  // empty textures fill the bindings a cube lookup leaves unused.
  EnvironmentReflection(const gpu::Device& device, gpu::Queue& queue, gpu::BindGroupLayout layout, gpu::TextureView environment_brdf,
                        gpu::TextureView empty_layers, gpu::Sampler sampler);

  // Brings the prefiltered environment up to date for `frame` (recording its filter passes into
  // `encoder`, through `filter`: the probes' ProbeFilter, asked for only when there is something
  // to filter, so that a frame without probes or rough readers makes none) when a rough surface reads it; the lookup group then has mode.x 2
  // (probe_lookup.glsl). Null while there is nothing to read: no environment, or no such surface
  // yet. InputError (naming the file) for an unreadable image.
  const gpu::BindGroup* update(gpu::CommandEncoder& encoder, const frame::FrameData& frame,
                               const std::function<ProbeFilter&()>& filter);

 private:
  const gpu::Device& device_;
  gpu::Queue& queue_;
  gpu::BindGroupLayout layout_;
  gpu::TextureView environment_brdf_, empty_layers_;
  gpu::Sampler sampler_;
  std::optional<std::pair<std::filesystem::path, envmap::Mapping>> made_for_;
  std::optional<glm::quat> written_rotation_;  // the environment rotation the lookup uniforms hold
  gpu::Texture cube_, pyramid_;
  gpu::Buffer uniforms_;
  gpu::BindGroup group_;
};

}  // namespace specula::render
