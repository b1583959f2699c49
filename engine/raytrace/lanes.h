#pragma once
// Four lanes of floats for the packet code (GCC/Clang vector extensions: SSE2 registers on x86-64,
// which every x86-64 machine has, the generic equivalent elsewhere), with the few operations it
// needs written so that each lane rounds as the scalar code it stands for: IEEE arithmetic and
// square roots are exact per lane, and std::max/std::clamp keep their NaN behaviour as selects.
// Exact only where neither side fuses a multiply-add: the raytrace library is built with
// -ffp-contract=off (CMakeLists.txt).
#include <glm/glm.hpp>

#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#else
#include <cmath>
#endif

namespace specula::raytrace::lanes {

using Lanes = float __attribute__((vector_size(16)));
using LaneMask = int __attribute__((vector_size(16)));  // a comparison's result: all ones where true
inline constexpr size_t kWidth = 4;

inline Lanes splat(float x) { return Lanes{x, x, x, x}; }

inline Lanes load(const float* p) {
  Lanes out;
  std::memcpy(&out, p, sizeof(out));
  return out;
}

inline void store(float* p, Lanes x) { std::memcpy(p, &x, sizeof(x)); }

// The correctly rounded square root per lane, as std::sqrt gives it.
inline Lanes sqrt_lanes(Lanes x) {
#if defined(__SSE2__)
  return Lanes(_mm_sqrt_ps(__m128(x)));
#else
  return Lanes{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}

inline Lanes select(LaneMask m, Lanes a, Lanes b) { return m ? a : b; }
// std::max(a, b) and std::clamp(v, lo, hi) exactly, NaN included: (a < b) ? b : a.
inline Lanes max_of(Lanes a, Lanes b) { return select(a < b, b, a); }
inline Lanes clamp_of(Lanes v, Lanes lo, Lanes hi) { return select(v < lo, lo, select(hi < v, hi, v)); }
// std::abs: the sign bit cleared.
inline Lanes abs_of(Lanes x) { return Lanes(LaneMask(x) & LaneMask{0x7fffffff, 0x7fffffff, 0x7fffffff, 0x7fffffff}); }
// std::isfinite per lane (NaN compares false).
inline LaneMask finite(Lanes x) { return abs_of(x) <= splat(std::numeric_limits<float>::max()); }

struct V3 {
  Lanes x, y, z;
};
inline V3 splat3(const glm::vec3& v) { return {splat(v.x), splat(v.y), splat(v.z)}; }
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(const V3& a, const V3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline V3 operator*(const V3& a, Lanes s) { return {a.x * s, a.y * s, a.z * s}; }
inline V3 select3(LaneMask m, const V3& a, const V3& b) { return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)}; }
// glm::dot's order: (x + y) + z.
inline Lanes dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace specula::raytrace::lanes
