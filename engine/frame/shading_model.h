#pragma once
// The one shading model of Specula, written once here for the CPU (the ray tracer calls these)
// and once in shaders/forward/shading.glsl for the rasterizer; tests hold the two together.
//
//   radiance = emissive + base * (ambient + sum over lights of max(n.l, 0) * E_light)
//   directional: E = intensity (lux) * colour
//   point:       E = intensity (cd) * colour / d^2 * window(d)
//   spot:        point * smoothstep(cos(outer), cos(inner), cos(angle to axis))
//   window(d) = clamp(1 - (d / range)^4, 0, 1)^2 when a range is set, else 1 (glTF punctual lights)
//   ambient = the scene's settings.ambient (FrameData::ambient; default 0: no light the scene does not ask for)
// Display: exposure 1, Reinhard on luminance (c / (1 + L)), then the sRGB transfer curve.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace specula::frame {

// The window at r = distance / range.
inline float range_window_ratio(float r) {
  const float w = std::clamp(1.0f - r * r * r * r, 0.0f, 1.0f);
  return w * w;
}

inline float range_window(float distance, float range) {
  if (range <= 0.0f) return 1.0f;
  return range_window_ratio(distance / range);
}

inline float spot_factor(float cos_angle, float cos_outer, float cos_inner) {
  if (cos_inner <= cos_outer) return cos_angle >= cos_outer ? 1.0f : 0.0f;
  const float t = std::clamp((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

inline glm::vec3 tone_map(glm::vec3 c) {
  const float l = glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f));
  return c / (1.0f + l);
}

}  // namespace specula::frame
