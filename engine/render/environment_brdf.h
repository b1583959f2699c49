#pragma once
// The split sum's environment BRDF table (frame/glossy_reflection.h, docs/probes.md "Glossy
// reflections"): E(n.v, roughness), the reflection term over a uniform white environment, made
// once per process on the CPU (the first renderer's start-up) and read by the reflective lookup (probe_lookup.glsl, binding 4).
// Texel (i, j) holds E at n.v = i / (side - 1), roughness = j / (side - 1), in red, so a linear
// lookup at (x (side - 1) + 0.5) / side interpolates between exact samples; row 0 is exactly 1.
#include <vector>

#include "gpu/device.h"
#include "gpu/queue.h"
#include "gpu/texture.h"

namespace specula::render {

inline constexpr int kEnvironmentBrdfSide = 32;
inline constexpr int kEnvironmentBrdfSamples = 1024;

// side x side values, row-major by roughness.
std::vector<float> environment_brdf_values(int side = kEnvironmentBrdfSide, int samples = kEnvironmentBrdfSamples);

// The table as an RGBA16Float texture (E in red), uploaded through `queue`.
gpu::Texture create_environment_brdf_table(const gpu::Device& device, gpu::Queue& queue);

}  // namespace specula::render
