// The packet kernel behind shade_surface_packet, written once for any number of lanes and
// compiled once per instruction set: each of packet_shading_lanes4.cpp, packet_shading_avx2.cpp
// and packet_shading_avx512.cpp defines
//   SPECULA_PACKET_KERNEL_WIDTH      lanes per vector: 4, 8 or 16
//   SPECULA_PACKET_KERNEL_NAMESPACE  its own namespace under packet_kernel (avx2, ...)
//   SPECULA_PACKET_KERNEL_TARGET     optional: the instruction set, as __attribute__((target))
//                                    spells it ("avx2", "avx512f")
// and includes this file, which defines packet_kernel::NAMESPACE::shade_packet.
//
// The instruction set is given to the kernel's own functions only (a target pragma around them),
// never to the translation unit by compiler flags: the headers below are included before the
// pragma, so any inline function of theirs that a TU emits out of line keeps the baseline
// instruction set. Had a TU been built with -mavx512f, the linker could keep its copy of, say,
// a glm or std::span function for every caller, and the binary would stop on a CPU without
// AVX-512. Each kernel sits in its own namespace for the same reason: no symbol of one width is
// a symbol of another.
//
// Bits: every lane performs shade_surface's operations in its order (lambert.cpp,
// frame/shading_model.h), the scalar code's branches turned into selects. IEEE arithmetic and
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
#include <span>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include "frame/shading_model.h"
#include "raytrace/lambert.h"
#include "raytrace/packet_shading.h"

#if !defined(SPECULA_PACKET_KERNEL_WIDTH) || !defined(SPECULA_PACKET_KERNEL_NAMESPACE)
#error "define SPECULA_PACKET_KERNEL_WIDTH and SPECULA_PACKET_KERNEL_NAMESPACE before including packet_shading_kernel.h"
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

// The light-independent part of brdf_response for kWidth points.
struct BrdfLanes {
  V3 n, v;
  Lanes n_dot_v, alpha2, one_minus_alpha2, n_dot_v_term;  // n_dot_v_term: sqrt(n.v^2 (1 - alpha^2) + alpha^2)
  V3 c_diff, f0;
};

[[gnu::always_inline]] inline BrdfLanes brdf_lanes(const V3& n, const V3& v, const V3& base, Lanes metallic, Lanes roughness_in) {
  BrdfLanes b;
  b.n = n;
  b.v = v;
  b.n_dot_v = max_of(dot(n, v), splat(frame::kMinCosine));
  const Lanes roughness = max_of(roughness_in, splat(frame::kMinRoughness));
  const Lanes alpha = roughness * roughness;
  b.alpha2 = alpha * alpha;
  b.one_minus_alpha2 = splat(1.0f) - b.alpha2;
  b.n_dot_v_term = sqrt_lanes(b.n_dot_v * b.n_dot_v * b.one_minus_alpha2 + b.alpha2);
  b.c_diff = base * (splat(1.0f) - metallic);
  // glm::mix(x, y, a) = x * (1 - a) + y * a
  b.f0 = splat3(glm::vec3(frame::kDielectricF0)) * (splat(1.0f) - metallic) + base * metallic;
  return b;
}

// frame::brdf_response for unit l with n_dot_l = dot(n, l); lanes with n_dot_l <= 0 (or NaN) are
// the caller's to zero.
[[gnu::always_inline]] inline V3 brdf_response(const BrdfLanes& b, const V3& l, Lanes n_dot_l) {
  const V3 half = l + b.v;
  const V3 h = half * (splat(1.0f) / sqrt_lanes(dot(half, half)));  // glm::normalize: v * (1 / sqrt(v.v))
  const Lanes n_dot_h = max_of(dot(b.n, h), splat(0.0f));
  const Lanes v_dot_h = max_of(dot(b.v, h), splat(0.0f));
  const Lanes m = splat(1.0f) - v_dot_h;
  const Lanes m2 = m * m;
  const Lanes schlick = m2 * m2 * m;
  const V3 fresnel = b.f0 + (splat3(glm::vec3(1.0f)) - b.f0) * schlick;
  const Lanes d_term = n_dot_h * n_dot_h * (b.alpha2 - splat(1.0f)) + splat(1.0f);
  const Lanes distribution = b.alpha2 / (splat(frame::kPi) * d_term * d_term);
  const Lanes visibility =
      splat(0.5f) / (n_dot_l * b.n_dot_v_term + b.n_dot_v * sqrt_lanes(n_dot_l * n_dot_l * b.one_minus_alpha2 + b.alpha2));
  const V3 f = (splat3(glm::vec3(1.0f)) - fresnel) * b.c_diff * splat(1.0f / frame::kPi) + fresnel * (distribution * visibility);
  return f * (splat(frame::kPi) * n_dot_l);
}

// light_contribution (lambert.cpp) for kWidth points.
[[gnu::always_inline]] inline V3 light_lanes(const ShadingLight& light, const V3& position, const BrdfLanes& b) {
  const V3 zero = splat3(glm::vec3(0.0f));
  if (light.type == scene::LightType::Directional) {
    const V3 l = splat3(-light.direction);
    const Lanes n_dot_l = dot(b.n, l);
    return select3(n_dot_l > splat(0.0f), splat3(light.radiant) * brdf_response(b, l, n_dot_l), zero);
  }
  const V3 to_light = splat3(light.position) - position;
  const Lanes distance = max_of(sqrt_lanes(dot(to_light, to_light)), splat(kMinLightDistance));
  const Lanes inverse = splat(1.0f) / distance;
  const V3 l = to_light * inverse;
  const Lanes n_dot_l = dot(b.n, l);
  Lanes falloff = inverse * inverse;
  if (light.range > 0.0f) {
    // frame::range_window_ratio
    const Lanes r = distance * splat(light.inverse_range);
    const Lanes w = clamp_of(splat(1.0f) - r * r * r * r, splat(0.0f), splat(1.0f));
    falloff = (w * w) * falloff;
  }
  if (light.type == scene::LightType::Spot) {
    // frame::spot_factor of dot(-l, direction)
    const Lanes cos_angle = dot(V3{-l.x, -l.y, -l.z}, splat3(light.direction));
    Lanes spot;
    if (light.cos_inner <= light.cos_outer) {
      spot = select(cos_angle >= splat(light.cos_outer), splat(1.0f), splat(0.0f));
    } else {
      const Lanes t = clamp_of((cos_angle - splat(light.cos_outer)) / splat(light.cos_inner - light.cos_outer), splat(0.0f),
                               splat(1.0f));
      spot = t * t * (splat(3.0f) - splat(2.0f) * t);
    }
    falloff = falloff * spot;
  }
  return select3(n_dot_l > splat(0.0f), (splat3(light.radiant) * falloff) * brdf_response(b, l, n_dot_l), zero);
}

}  // namespace

void shade_packet(const SurfacePacket& p, std::span<const ShadingLight> lights, const glm::vec3& scene_ambient,
                  std::span<glm::vec3> out) {
  for (size_t first = 0; first < p.count; first += kWidth) {
    const V3 position{load(p.px + first), load(p.py + first), load(p.pz + first)};
    const V3 base{load(p.br + first), load(p.bg + first), load(p.bb + first)};
    const BrdfLanes b = brdf_lanes({load(p.nx + first), load(p.ny + first), load(p.nz + first)},
                                   {load(p.vx + first), load(p.vy + first), load(p.vz + first)}, base,
                                   load(p.metallic + first), load(p.roughness + first));
    V3 direct = splat3(glm::vec3(0.0f));
    for (const ShadingLight& light : lights) direct = direct + light_lanes(light, position, b);
    // emissive + base * (ambient * occlusion) + direct, shade_surface's order
    const V3 emissive{load(p.er + first), load(p.eg + first), load(p.eb + first)};
    const V3 radiance = emissive + base * (splat3(scene_ambient) * load(p.occlusion + first)) + direct;
    alignas(sizeof(Lanes)) float r[kWidth], g[kWidth], bl[kWidth];
    store(r, radiance.x);
    store(g, radiance.y);
    store(bl, radiance.z);
    for (size_t i = 0; i < kWidth && first + i < p.count; ++i) out[first + i] = glm::vec3(r[i], g[i], bl[i]);
  }
}

}  // namespace specula::raytrace::packet_kernel::SPECULA_PACKET_KERNEL_NAMESPACE

#if defined(SPECULA_PACKET_KERNEL_TARGET)
#if defined(__clang__)
SPECULA_PACKET_KERNEL_PRAGMA(clang attribute pop)
#else
SPECULA_PACKET_KERNEL_PRAGMA(GCC pop_options)
#endif
#endif
#undef SPECULA_PACKET_KERNEL_BEGIN
#undef SPECULA_PACKET_KERNEL_PRAGMA
