#pragma once
// Probe textures back on the CPU, as engine/envmap maps: for comparison with bakes
// (raytrace/bake_probe.h) and with CPU resampling (envmap/resample.h).
#include <cstdint>

#include "envmap/env_map.h"
#include "envmap/mapping.h"
#include "gpu/queue.h"
#include "gpu/texture.h"

namespace specula::render {

// Level `level` of every layer of `texture` (a probe texture of `mapping` and `size`, see
// probe_conversion.h) as an EnvMap of linear RGB floats (alpha dropped), each layer the level's
// extent: envmap::layer_extent(mapping, size >> level) while size >> level >= 1. world_to_map is
// identity: the texture does not know its rotation (set it for hemispherical maps). Blocking (a
// submit and a wait). Throws gpu::Error naming the texture's label if it is not such a texture or
// has no such level.
envmap::EnvMap read_probe_map(gpu::Queue& queue, const gpu::Texture& texture, envmap::Mapping mapping, int size,
                              uint32_t level = 0);

}  // namespace specula::render
