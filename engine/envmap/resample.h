#pragma once
// Resampling an environment into any mapping, area-correct: each output texel is the solid-angle
// weighted mean of S×S jittered samples, one per stratum of the texel (weights: the stratum's solid
// angle, |∂d/∂u × ∂d/∂v| at its centre, in double). Jitter comes from a hash of (seed, layer, texel),
// so the result does not depend on thread count or scheduling. Texels outside the disc of a disc
// map are filled too (the inverse map continues or clamps there), so filtering at the rim reads
// sensible values.
#include <cstdint>
#include <functional>

#include <glm/glm.hpp>

#include "envmap/env_map.h"

namespace specula::envmap {

// Radiance in a WORLD direction (unit vector), up to 4 channels.
using Radiance = std::function<glm::vec4(const glm::vec3& world_direction)>;

struct ResampleOptions {
  int samples = 4;                 // S: S×S samples per output texel
  uint64_t seed = 1;
  glm::mat3 world_to_map{1.0f};    // orientation of the output (hemispherical view, spherical axis)
  std::function<void(double fraction_done)> progress;  // optional; called from worker threads, serialised
};

EnvMap resample(const Radiance& radiance, int channels, Mapping target, int size, const ResampleOptions& options = {});
EnvMap resample(const EnvMap& source, Mapping target, int size, const ResampleOptions& options = {});

// Solid-angle weighted relative RMS difference of two lat-long (equirect) images of equal size:
// sqrt(Σ w |a-b|²) / sqrt(Σ w |a|²) over all pixels and channels, w = sin θ of the row.
double equirect_relative_rms(const Image& reference, const Image& test);

}  // namespace specula::envmap
