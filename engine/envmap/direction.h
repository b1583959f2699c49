#pragma once
// Turning whatever vector a caller passes into a unit direction, robustly.
//
// Any finite vector with at least one normal (>= FLT_MIN) component is scaled by its largest
// component first, so huge vectors do not overflow and tiny ones do not underflow, then normalised.
// Everything else is not a direction and gets the documented fallback +z (kFallbackDirection):
//   * the zero vector (±0.0 in any combination),
//   * vectors whose components are all subnormal: GPUs may flush subnormals to zero, and treating
//     them as zero here keeps the C++ and GLSL versions identical,
//   * vectors with a NaN or infinite component.
#include <cmath>
#include <limits>

#include "envmap/map_coord.h"

namespace specula::envmap {

template <typename T>
inline constexpr Vec3T<T> kFallbackDirection{T(0), T(0), T(1)};

// Whether `v` is a direction at all (see above); float limits for both scalars, as on the GPU.
template <typename T>
bool is_direction(const Vec3T<T>& v) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
  const T largest = std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
  return largest >= T(std::numeric_limits<float>::min());
}

// The angle in radians between two vectors of any nonzero length: atan2 of |a × b| and a · b,
// accurate near 0 and π where the arc cosine of the dot product is not.
inline double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

template <typename T>
Vec3T<T> sanitize_direction(const Vec3T<T>& v) {
  if (!is_direction(v)) return kFallbackDirection<T>;
  const T largest = std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
  const Vec3T<T> scaled = v / largest;  // largest component is now ±1: no overflow, no underflow
  return scaled / std::sqrt(glm::dot(scaled, scaled));
}

}  // namespace specula::envmap
