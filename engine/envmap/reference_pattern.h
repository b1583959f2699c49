#pragma once
// A built-in reference environment for error maps and tests: smooth, defined exactly in every
// direction and uniform over the sphere (no preferred pole or seam), with detail of a fixed angular
// wavelength so that resampling error shows where a mapping has too few texels.
#include <cmath>

#include <glm/glm.hpp>

namespace specula::envmap {

// Spatial frequency in radians⁻¹ of the pattern: wavelength 2π/k ≈ 0.31 rad (18°).
inline constexpr float kReferencePatternFrequency = 20.0f;

inline glm::vec4 reference_pattern(const glm::vec3& d) {
  const float k = kReferencePatternFrequency;
  const float a = std::sin(k * d.x) * std::sin(k * d.y) * std::sin(k * d.z);
  const float b = std::sin(0.5f * k * (d.x + d.y)) * std::cos(0.5f * k * d.z);
  return {0.6f + 0.4f * a, 0.6f + 0.4f * b, 0.6f + 0.2f * (a + b), 1.0f};
}

}  // namespace specula::envmap
