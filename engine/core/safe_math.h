#pragma once
// Clamped versions of sqrt/acos/asin for geometry near singularities (pbrt-v4 habit): the result is
// always finite, and debug builds check that the input was only a rounding error outside the domain.
#include <algorithm>
#include <cassert>
#include <cmath>

namespace specula {

// How far outside the domain an argument may be and still count as a rounding error.
inline constexpr float kSafeMathTolerance = 1e-3f;

inline float safe_sqrt(float x) {
  assert(x >= -kSafeMathTolerance);
  return std::sqrt(std::max(0.0f, x));
}
inline double safe_sqrt(double x) {
  assert(x >= -1e-9);
  return std::sqrt(std::max(0.0, x));
}
inline float safe_acos(float x) {
  assert(x >= -1.0f - kSafeMathTolerance && x <= 1.0f + kSafeMathTolerance);
  return std::acos(std::clamp(x, -1.0f, 1.0f));
}
inline double safe_acos(double x) {
  assert(x >= -1.0 - 1e-9 && x <= 1.0 + 1e-9);
  return std::acos(std::clamp(x, -1.0, 1.0));
}
inline float safe_asin(float x) {
  assert(x >= -1.0f - kSafeMathTolerance && x <= 1.0f + kSafeMathTolerance);
  return std::asin(std::clamp(x, -1.0f, 1.0f));
}
inline double safe_asin(double x) {
  assert(x >= -1.0 - 1e-9 && x <= 1.0 + 1e-9);
  return std::asin(std::clamp(x, -1.0, 1.0));
}

}  // namespace specula
