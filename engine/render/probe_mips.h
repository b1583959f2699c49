#pragma once
// Mip chains of probe textures, rebuilt on the GPU after every probe update (render or conversion).
// Each level is the 2x2 box average of the level above, per layer, in linear radiance
// (shaders/probes/downsample.comp). For odd sizes the last row or column of the level above is
// dropped (texel (x, y) averages (2x..2x+1, 2y..2y+1), clamped to the level); power-of-two
// probes, the usual case, are exact box pyramids.
#include "gpu/bind_group.h"
#include "gpu/command_encoder.h"
#include "gpu/device.h"
#include "gpu/pipeline.h"
#include "gpu/texture.h"

namespace specula::render {

class ProbeMipBuilder {
 public:
  explicit ProbeMipBuilder(const gpu::Device& device);

  // Records one compute pass per level writing levels 1.. of every layer of `texture` (RGBA16Float,
  // usage TextureBinding | StorageBinding) from level 0. Throws gpu::Error naming the texture's
  // label otherwise. A texture with one level records nothing.
  void build(gpu::CommandEncoder& encoder, const gpu::Texture& texture);

 private:
  gpu::Device device_;
  gpu::BindGroupLayout layout_;
  gpu::ComputePipeline pipeline_;
};

}  // namespace specula::render
