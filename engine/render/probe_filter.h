#pragma once
// GGX-prefiltered probe mips, rebuilt on the GPU after every probe update (docs/probes.md, "Glossy
// reflections"): level 0 of a probe map stays the unfiltered radiance (mirrors read it); level k
// holds the radiance prefiltered for roughness r_k = k / (levels - 1), by importance sampling the
// GGX lobe around each texel's direction with mip-filtered lookups into a box pyramid of level 0
// (shaders/probes/prefilter.comp). One shader serves every mapping through envmap.glsl's
// direction <-> texel functions. The pyramid is a texture of the map's shape that the caller
// keeps beside the map (ProbeResources), made by create_prefilter_pyramid: after `filter` it holds
// level 0 and its box mips, the chain a cube mirror's lookup minifies through (probe_lookup.glsl).

#include "envmap/mapping.h"
#include "gpu/bind_group.h"
#include "gpu/command_encoder.h"
#include "gpu/device.h"
#include "gpu/pipeline.h"
#include "gpu/sampler.h"
#include "gpu/texture.h"
#include "render/probe_mips.h"

namespace specula::render {

// Lobe samples per texel of level `level` of a `mapping` map of `levels` mip levels: more for
// rougher levels (docs/probes.md, "Glossy reflections": the rule, and the accuracy it was chosen from).
int prefilter_samples(uint32_t level, uint32_t levels, envmap::Mapping mapping);
// The accuracy prefilter_samples' counts were chosen for: each level's signal-to-error ratio
// against the same filter at 1,024 samples, on probes of real scenes
// (tests/render/prefilter_samples_test.cpp). 20 dB is what 64 samples leave on the middle levels
// (r 0.5-0.7); holding every level to it spends fewer samples on the smooth levels, which hold
// most of the texels (30 dB at 64 samples), and more on the roughest ones (15 dB at 64).
inline constexpr double kPrefilterAccuracyDb = 20.0;

// The roughness level k of a map with `levels` mip levels holds; the lookup's level for a
// roughness is its inverse, roughness * (levels - 1).
inline float prefilter_roughness(uint32_t level, uint32_t levels) {
  return levels > 1 ? float(level) / float(levels - 1) : 0.0f;
}

// The levels 1.. (bit k: level k) that a surface of `roughness` reads from a map of `levels` mip
// levels: probe_lookup.glsl reads level roughness * (levels - 1) linearly between its two
// neighbours, in the same float arithmetic; both are marked, since a weight of 0 still reads the
// upper one. 0 for roughness 0 (a mirror reads level 0 or the pyramid).
uint32_t prefilter_levels_read(float roughness, uint32_t levels);

// Every level from 1 to the highest one `mask` holds: what a surface reads whose roughness varies
// per pixel between 0 and the roughness that reads `mask`.
uint32_t levels_up_to(uint32_t mask);
inline constexpr uint32_t kAllPrefilterLevels = ~0u;

// The box pyramid `ProbeFilter::filter` needs for `map`: its size, layers, levels and format.
gpu::Texture create_prefilter_pyramid(const gpu::Device& device, const gpu::Texture& map);

class ProbeFilter {
 public:
  explicit ProbeFilter(const gpu::Device& device);

  // PyramidOnly: the pyramid alone (level 0 copied, its box mips), for a probe only mirrors read;
  // the map's levels 1.. keep what they held. FromPyramid: the masked levels filtered from the
  // pyramid as an earlier call left it, which must have been made since level 0 last changed (a
  // level a new reader needs, without copying level 0 again).
  enum class Levels { Prefiltered, PyramidOnly, FromPyramid };
  // Records the passes that rewrite levels 1.. of `map` (RGBA16Float, usage TextureBinding |
  // StorageBinding, `mapping`'s shape) from its level 0, through `pyramid` (create_prefilter_pyramid's);
  // level 0 is never written. `level_mask` (bit k: level k) limits the rewrite to those levels:
  // the others keep what they held. `samples` > 0 gives every level that many lobe samples instead
  // of prefilter_samples' (the accuracy measurement's references and candidates). The map needs
  // usage CopySrc too: level 0 is copied into the pyramid.
  void filter(gpu::CommandEncoder& encoder, const gpu::Texture& map, const gpu::Texture& pyramid, envmap::Mapping mapping,
              Levels levels = Levels::Prefiltered, uint32_t level_mask = kAllPrefilterLevels, int samples = 0);

 private:
  gpu::Device device_;
  ProbeMipBuilder mips_;
  gpu::BindGroupLayout layout_;
  gpu::ComputePipeline pipeline_;
  gpu::Sampler clamp_sampler_, wrap_sampler_;
  gpu::Texture empty_cube_, empty_layers_;
};

}  // namespace specula::render
