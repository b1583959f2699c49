#pragma once
// Four lanes of floats for the one-ray footprint (ray_footprint.cpp: its three rays in three
// lanes; GCC/Clang vector extensions, SSE2 registers on x86-64), with the few operations it needs
// written so that each lane rounds as the scalar code it stands for: IEEE arithmetic is exact per
// lane. Exact only where neither side fuses a multiply-add: the raytrace library is built with
// -ffp-contract=off (CMakeLists.txt). The packet kernels have their own lanes of any width
// (packet_kernel_begin.h).
#include <glm/glm.hpp>

#include <cstddef>
#include <limits>

namespace specula::raytrace::lanes {

using Lanes = float __attribute__((vector_size(16)));
using LaneMask = int __attribute__((vector_size(16)));  // a comparison's result: all ones where true
inline constexpr size_t kWidth = 4;

inline Lanes splat(float x) { return Lanes{x, x, x, x}; }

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
inline V3 operator*(const V3& a, Lanes s) { return {a.x * s, a.y * s, a.z * s}; }
// glm::dot's order: (x + y) + z.
inline Lanes dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace specula::raytrace::lanes
