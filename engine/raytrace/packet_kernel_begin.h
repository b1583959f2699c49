// The start of the packet kernels (packet_shading_kernel.h: the lights; triangle_lanes_kernel.h:
// the resolve of lanes on one triangle), written once for any number of lanes and compiled once
// per instruction set: each of packet_kernels_lanes4.cpp, packet_kernels_avx2.cpp and
// packet_kernels_avx512.cpp defines
//   SPECULA_PACKET_KERNEL_WIDTH      lanes per vector: 4, 8 or 16
//   SPECULA_PACKET_KERNEL_NAMESPACE  its own namespace under packet_kernel (avx2, ...)
//   SPECULA_PACKET_KERNEL_TARGET     optional: the instruction set, as __attribute__((target))
//                                    spells it ("avx2", "avx512f")
// and includes this file, the kernels, then packet_kernel_end.h. This file includes every header
// the kernels use, then begins the instruction set and defines the lane helpers in
// packet_kernel::NAMESPACE.
//
// The instruction set is given to the kernel's own functions only (a target pragma around them),
// never to the translation unit by compiler flags: the headers below are included before the
// pragma, so any inline function of theirs that a TU emits out of line keeps the baseline
// instruction set. Had a TU been built with -mavx512f, the linker could keep its copy of, say,
// a glm or std::span function for every caller, and the binary would stop on a CPU without
// AVX-512. Each kernel sits in its own namespace for the same reason: no symbol of one width is
// a symbol of another.
//
// Bits: every lane performs the scalar code's operations in its order, its branches turned into
// selects. IEEE arithmetic and
// square roots round the same in SSE, AVX and AVX-512 registers; a target with FMA does not fuse
// anything because the raytrace library is built with -ffp-contract=off (CMakeLists.txt).
// tests/raytrace/check_packet_kernel_code.cmake checks the built library for fused multiply-adds,
// and for AVX code outside these kernels.
//
// No include guard: one inclusion per translation unit, by the three files above.
#include <glm/glm.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include "frame/shading_model.h"
#include "raytrace/lambert.h"
#include "raytrace/packet_shading.h"
#include "raytrace/ray_lanes.h"
#include "raytrace/texture_sampler.h"
#include "raytrace/triangle_lanes.h"

#if !defined(SPECULA_PACKET_KERNEL_WIDTH) || !defined(SPECULA_PACKET_KERNEL_NAMESPACE)
#error "define SPECULA_PACKET_KERNEL_WIDTH and SPECULA_PACKET_KERNEL_NAMESPACE before including packet_kernel_begin.h"
#endif

// The target's name is expanded as the argument of SPECULA_PACKET_KERNEL_BEGIN (# alone would
// quote the macro's name).
#define SPECULA_PACKET_KERNEL_PRAGMA(x) _Pragma(#x)
#if defined(__clang__)
#define SPECULA_PACKET_KERNEL_BEGIN(isa) \
  SPECULA_PACKET_KERNEL_PRAGMA(clang attribute push(__attribute__((target(isa))), apply_to = function))
#else
#define SPECULA_PACKET_KERNEL_BEGIN(isa) \
  SPECULA_PACKET_KERNEL_PRAGMA(GCC push_options) SPECULA_PACKET_KERNEL_PRAGMA(GCC target(isa))
#endif
#if defined(SPECULA_PACKET_KERNEL_TARGET)
SPECULA_PACKET_KERNEL_BEGIN(SPECULA_PACKET_KERNEL_TARGET)
#endif

namespace specula::raytrace::packet_kernel::SPECULA_PACKET_KERNEL_NAMESPACE {
namespace {

inline constexpr size_t kWidth = SPECULA_PACKET_KERNEL_WIDTH;
static_assert(kWidth == 4 || kWidth == 8 || kWidth == 16);
static_assert(SurfacePacket::kLanes % kWidth == 0);

using Lanes = float __attribute__((vector_size(kWidth * sizeof(float))));
using LaneMask = int32_t __attribute__((vector_size(kWidth * sizeof(int32_t))));  // a comparison: all ones where true

// One broadcast (a lane-by-lane loop became up to 16 masked broadcasts per splat).
[[gnu::always_inline]] inline Lanes splat(float x) {
#if SPECULA_PACKET_KERNEL_WIDTH == 16 && defined(__x86_64__)
  return Lanes(_mm512_set1_ps(x));
#elif SPECULA_PACKET_KERNEL_WIDTH == 8 && defined(__x86_64__)
  return Lanes(_mm256_set1_ps(x));
#elif SPECULA_PACKET_KERNEL_WIDTH == 4 && defined(__SSE2__)
  return Lanes(_mm_set1_ps(x));
#else
  Lanes out;
  for (size_t i = 0; i < kWidth; ++i) out[i] = x;
  return out;
#endif
}

[[gnu::always_inline]] inline Lanes load(const float* p) {
  Lanes out;
  std::memcpy(&out, p, sizeof(out));
  return out;
}

[[gnu::always_inline]] inline void store(float* p, Lanes x) { std::memcpy(p, &x, sizeof(x)); }

// The correctly rounded square root per lane, as std::sqrt gives it.
[[gnu::always_inline]] inline Lanes sqrt_lanes(Lanes x) {
#if SPECULA_PACKET_KERNEL_WIDTH == 16 && defined(__x86_64__)
  // The masked form with every lane selected: GCC 12's _mm512_sqrt_ps starts from an
  // "undefined" vector that -Wuninitialized reports.
  return Lanes(_mm512_mask_sqrt_ps(__m512(x), __mmask16(0xffff), __m512(x)));
#elif SPECULA_PACKET_KERNEL_WIDTH == 8 && defined(__x86_64__)
  return Lanes(_mm256_sqrt_ps(__m256(x)));
#elif SPECULA_PACKET_KERNEL_WIDTH == 4 && defined(__SSE2__)
  return Lanes(_mm_sqrt_ps(__m128(x)));
#else
  Lanes out;
  for (size_t i = 0; i < kWidth; ++i) out[i] = std::sqrt(x[i]);
  return out;
#endif
}

[[gnu::always_inline]] inline Lanes select(LaneMask m, Lanes a, Lanes b) { return m ? a : b; }
// std::floor per lane, to its bits (signed zeros and values past 2^23 included).
[[gnu::always_inline]] inline Lanes floor_lanes(Lanes x) {
#if SPECULA_PACKET_KERNEL_WIDTH == 16 && defined(__x86_64__)
  // The masked form for the reason sqrt_lanes gives.
  return Lanes(_mm512_mask_roundscale_ps(__m512(x), __mmask16(0xffff), __m512(x), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
#elif SPECULA_PACKET_KERNEL_WIDTH == 8 && defined(__x86_64__)
  return Lanes(_mm256_floor_ps(__m256(x)));
#else
  Lanes out;
  for (size_t i = 0; i < kWidth; ++i) out[i] = std::floor(x[i]);
  return out;
#endif
}

// std::abs: the sign bit cleared.
[[gnu::always_inline]] inline Lanes abs_of(Lanes x) { return Lanes(LaneMask(x) & ~LaneMask(splat(-0.0f))); }
// std::isfinite per lane (NaN compares false).
[[gnu::always_inline]] inline LaneMask finite(Lanes x) { return abs_of(x) <= splat(std::numeric_limits<float>::max()); }

// Bits first..first + kWidth - 1 of a packet's lane mask (ray_lanes.h) as a comparison's result.
[[gnu::always_inline]] inline LaneMask lanes_of(uint32_t mask, size_t first) {
  LaneMask bit;
  for (size_t i = 0; i < kWidth; ++i) bit[i] = int32_t(1u << i);
  const uint32_t m = mask >> first;
  LaneMask all;
  for (size_t i = 0; i < kWidth; ++i) all[i] = int32_t(m);
  return (all & bit) != 0;
}

// A comparison's result as bits first..first + kWidth - 1 of a packet's lane mask.
[[gnu::always_inline]] inline uint32_t mask_of(LaneMask m, size_t first) {
#if SPECULA_PACKET_KERNEL_WIDTH == 16 && defined(__x86_64__)
  const uint32_t bits = _mm512_cmpneq_epi32_mask(__m512i(m), _mm512_setzero_si512());
#elif SPECULA_PACKET_KERNEL_WIDTH == 8 && defined(__x86_64__)
  const uint32_t bits = uint32_t(_mm256_movemask_ps(__m256(m)));
#elif SPECULA_PACKET_KERNEL_WIDTH == 4 && defined(__SSE2__)
  const uint32_t bits = uint32_t(_mm_movemask_ps(__m128(m)));
#else
  uint32_t bits = 0;
  for (size_t i = 0; i < kWidth; ++i) bits |= uint32_t(m[i] != 0) << i;
#endif
  return bits << first;
}
// std::max(a, b) and std::clamp(v, lo, hi) exactly, NaN included: (a < b) ? b : a.
[[gnu::always_inline]] inline Lanes max_of(Lanes a, Lanes b) { return select(a < b, b, a); }
[[gnu::always_inline]] inline Lanes clamp_of(Lanes v, Lanes lo, Lanes hi) { return select(v < lo, lo, select(hi < v, hi, v)); }

struct V3 {
  Lanes x, y, z;
};
[[gnu::always_inline]] inline V3 splat3(const glm::vec3& v) { return {splat(v.x), splat(v.y), splat(v.z)}; }
[[gnu::always_inline]] inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
[[gnu::always_inline]] inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
[[gnu::always_inline]] inline V3 operator*(const V3& a, const V3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
[[gnu::always_inline]] inline V3 operator*(const V3& a, Lanes s) { return {a.x * s, a.y * s, a.z * s}; }
[[gnu::always_inline]] inline V3 select3(LaneMask m, const V3& a, const V3& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
// glm::dot's order: (x + y) + z.
[[gnu::always_inline]] inline Lanes dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace
}  // namespace specula::raytrace::packet_kernel::SPECULA_PACKET_KERNEL_NAMESPACE
