#pragma once
// Deterministic per-sample random numbers: every pixel/texel and sample index hashes to its own
// numbers, so results do not depend on which thread computed what, or in which order. No state is
// shared between samples (a shared RNG would make the bytes depend on scheduling).
#include <cstdint>

namespace specula::raytrace {

// PCG's output permutation on a 32-bit state (Jarzynski and Olano, "Hash Functions for GPU
// Rendering", 2020): a good hash at a few instructions.
inline uint32_t pcg_hash(uint32_t v) {
  const uint32_t state = v * 747796405u + 2891336453u;
  const uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// Two uniform numbers in [0, 1) for sample `sample` of item `item` (pixel or texel index) of
// stream `stream` (layer, or anything else that tells otherwise equal items apart).
struct Uniform2 {
  float x = 0.5f, y = 0.5f;
};
inline Uniform2 sample_uniform2(uint32_t stream, uint64_t item, uint32_t sample) {
  const uint32_t h = pcg_hash(stream ^ pcg_hash(uint32_t(item) ^ pcg_hash(uint32_t(item >> 32) ^ pcg_hash(sample))));
  const uint32_t h2 = pcg_hash(h);
  constexpr float kToUnit = 1.0f / 16777216.0f;  // 24 bits: exactly representable, < 1
  return {float(h >> 8) * kToUnit, float(h2 >> 8) * kToUnit};
}

}  // namespace specula::raytrace
