#pragma once
// The reflection term of reflective materials, written once for both renderers (docs/probes.md,
// "Glossy reflections"): the GGX specular integral with F = 1,
//   R(v) = integral over l of L(l) D(h) G(l, v) / (4 n.l n.v) (n.l) dl,   alpha = roughness^2,
// mixed into the shaded colour by the material's reflectivity. D is GGX (Trowbridge-Reitz), G the
// height-correlated Smith term of glTF's appendix B. Roughness 0 is the perfect mirror: L(reflect(-v, n)).
//
// The tracer estimates R by importance sampling h from D(h) (n.h): l = reflect(-v, h) then carries
// the weight G (v.h) / (n.h n.v). The rasterizer splits the sum (Karis 2013): the probe's radiance
// prefiltered around r (render/probe_filter.h) times directional_albedo(n.v, roughness) below, the
// same integral over a uniform white environment, from a table made at start-up
// (render/environment_brdf.h).
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace specula::frame {

inline float ggx_alpha(float roughness) { return roughness * roughness; }

// Smith's height-correlated masking-shadowing G(l, v) over 2 n.l n.v (glTF's V_GGX times 2), so
// that the sample weight below stays finite at grazing n.v. Cosines clamped to >= 0.
inline float smith_g_over_2_nl_nv(float n_l, float n_v, float alpha) {
  const float a2 = alpha * alpha;
  n_l = std::max(n_l, 0.0f);
  n_v = std::max(n_v, 0.0f);
  const float lambda_v = n_l * std::sqrt(n_v * n_v * (1.0f - a2) + a2);
  const float lambda_l = n_v * std::sqrt(n_l * n_l * (1.0f - a2) + a2);
  const float denominator = lambda_v + lambda_l;
  return denominator > 0.0f ? 1.0f / denominator : 0.0f;
}

// A half vector drawn with density D(h) (n.h) in the frame whose z is n, from two uniform numbers
// in [0, 1): cos^2(theta_h) = (1 - u1) / (1 + (alpha^2 - 1) u1), phi = 2 pi u2.
inline glm::vec3 sample_ggx_half_vector_local(float u1, float u2, float alpha) {
  const float a2 = alpha * alpha;
  const float cos2 = (1.0f - u1) / (1.0f + (a2 - 1.0f) * u1);
  const float cos_theta = std::sqrt(std::clamp(cos2, 0.0f, 1.0f));
  const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
  const float phi = 2.0f * 3.14159265358979f * u2;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

// A tangent frame around unit n (Duff et al. 2017, "Building an orthonormal basis, revisited").
inline glm::mat3 frame_around(const glm::vec3& n) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float b = n.x * n.y * a;
  return {glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x), glm::vec3(b, sign + n.y * n.y * a, -n.y), n};
}

struct GlossySample {
  glm::vec3 direction{0.0f};  // l, unit
  float weight = 0.0f;        // G (v.h) / (n.h n.v); 0 where l lies below the surface
};

// One sample of R(v)'s estimator: L(l) * weight averages to R(v). v: unit, towards the viewer.
inline GlossySample sample_glossy_reflection(const glm::vec3& n, const glm::vec3& v, float roughness, float u1, float u2) {
  const float alpha = ggx_alpha(roughness);
  const glm::vec3 h = frame_around(n) * sample_ggx_half_vector_local(u1, u2, alpha);
  const float v_h = glm::dot(v, h);
  GlossySample out;
  out.direction = glm::normalize(2.0f * v_h * h - v);
  const float n_l = glm::dot(n, out.direction), n_v = glm::dot(n, v), n_h = glm::dot(n, h);
  if (n_l <= 0.0f || v_h <= 0.0f || n_h <= 0.0f) return out;
  // G (v.h) / (n.h n.v) = 2 n.l (G / (2 n.l n.v)) (v.h) / n.h
  out.weight = 2.0f * n_l * smith_g_over_2_nl_nv(n_l, n_v, alpha) * v_h / n_h;
  return out;
}

// E(n.v, roughness): R(v) over a uniform environment of radiance 1 (the split sum's A + B with
// F = 1), estimated from `samples` stratified lobe samples (a Hammersley set: deterministic).
// Exactly 1 at roughness 0.
inline float directional_albedo(float n_v, float roughness, int samples) {
  if (roughness <= 0.0f) return 1.0f;
  const glm::vec3 n(0.0f, 0.0f, 1.0f);
  const float c = std::clamp(n_v, 1e-4f, 1.0f);
  const glm::vec3 v(std::sqrt(1.0f - c * c), 0.0f, c);
  double sum = 0.0;
  for (int i = 0; i < samples; ++i) {
    uint32_t bits = uint32_t(i);  // radical inverse in base 2
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    sum += sample_glossy_reflection(n, v, roughness, (float(i) + 0.5f) / float(samples), float(bits) * 2.3283064365386963e-10f)
               .weight;
  }
  return float(sum / samples);
}

}  // namespace specula::frame
