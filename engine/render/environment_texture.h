#pragma once
// The distant environment on the GPU: the image of a single-layer mapping (equirect and the
// other one-image mappings of engine/envmap) as an RGBA16Float texture with one level.
#include <filesystem>

#include "envmap/mapping.h"
#include "gpu/device.h"
#include "gpu/queue.h"

namespace specula::render {

struct EnvironmentTexture {
  gpu::TextureView view;
  gpu::Sampler sampler;  // bilinear; repeats in s for the mappings whose s wraps around (lat-long)
};

// Throws InputError for an unreadable image or a multi-layer mapping (cube, dual paraboloid:
// they come with probes in a later issue).
EnvironmentTexture load_environment_texture(const gpu::Device& device, gpu::Queue& queue,
                                            const std::filesystem::path& path, envmap::Mapping mapping);
// A 1x1 black texture for scenes without an environment.
EnvironmentTexture black_environment(const gpu::Device& device, gpu::Queue& queue);

}  // namespace specula::render
