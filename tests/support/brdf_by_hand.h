#pragma once
// The glTF 2.0 specification's appendix-B BRDF written out here, in double precision and in the
// angle form of its derivation (Walter et al. 2007), rather than taken from frame/shading_model.h
// (the half-vector form with the height-correlated visibility 0.5 / (...)): what the tests check
// against. Returns pi * f(l, v) * max(n.l, 0), the engine's light unit (a white matte surface under
// E = 1 shows radiance 1).
#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace specula::test_support {

struct HandSurface {
  std::array<double, 3> base{1.0, 1.0, 1.0};
  double metallic = 0.0, roughness = 1.0;
};

inline std::array<double, 3> brdf_by_hand(const HandSurface& s, glm::dvec3 n, glm::dvec3 v, glm::dvec3 l) {
  const double pi = 3.14159265358979323846;
  n = glm::normalize(n), v = glm::normalize(v), l = glm::normalize(l);
  const double cos_l = glm::dot(n, l), cos_v = glm::dot(n, v);
  if (cos_l <= 0.0) return {0.0, 0.0, 0.0};
  const glm::dvec3 h = glm::normalize(l + v);
  const double cos_h = glm::dot(n, h);
  const double alpha = s.roughness * s.roughness;
  // GGX normal distribution through the half vector's tangent.
  const double tan2_h = (1.0 - cos_h * cos_h) / (cos_h * cos_h);
  const double distribution = alpha * alpha / (pi * std::pow(cos_h, 4.0) * std::pow(alpha * alpha + tan2_h, 2.0));
  // Smith's height-correlated masking-shadowing G2 = 1 / (1 + Lambda(l) + Lambda(v)).
  const auto lambda = [&](double cosine) {
    const double tan2 = (1.0 - cosine * cosine) / (cosine * cosine);
    return (-1.0 + std::sqrt(1.0 + alpha * alpha * tan2)) / 2.0;
  };
  const double g2 = 1.0 / (1.0 + lambda(cos_l) + lambda(cos_v));
  std::array<double, 3> out;
  for (int c = 0; c < 3; ++c) {
    const double base = s.base[size_t(c)];
    const double f0 = 0.04 * (1.0 - s.metallic) + base * s.metallic;
    const double fresnel = f0 + (1.0 - f0) * std::pow(1.0 - glm::dot(v, h), 5.0);
    const double diffuse = (1.0 - fresnel) * base * (1.0 - s.metallic) / pi;
    const double specular = fresnel * distribution * g2 / (4.0 * cos_l * cos_v);
    out[size_t(c)] = pi * (diffuse + specular) * cos_l;
  }
  return out;
}

}  // namespace specula::test_support
