#include "raytrace/lambert.h"

#include <cmath>

#include "frame/shading_model.h"

namespace specula::raytrace {

ShadingLight shading_light(const frame::LightData& data) {
  const scene::Light& light = data.light;
  return {.type = light.type,
          .radiant = light.intensity * light.color,
          .position = data.position,
          .direction = data.direction,
          .range = light.range.value_or(0.0f),
          .inverse_range = light.range.value_or(0.0f) > 0.0f ? 1.0f / *light.range : 0.0f,
          .cos_outer = std::cos(glm::radians(light.outer_cone_degrees)),
          .cos_inner = std::cos(glm::radians(light.inner_cone_degrees))};
}

std::vector<ShadingLight> shading_lights(std::span<const frame::LightData> lights) {
  std::vector<ShadingLight> out;
  out.reserve(lights.size());
  for (const frame::LightData& light : lights) out.push_back(shading_light(light));
  return out;
}

glm::vec3 light_contribution(const ShadingLight& light, const SurfaceSample& s) {
  const frame::BrdfSurface brdf{.base = s.base_color, .metallic = s.metallic, .roughness = s.roughness};
  if (light.type == scene::LightType::Directional) return light.radiant * frame::brdf_response(brdf, s.normal, s.to_viewer, -light.direction);
  const glm::vec3 to_light = light.position - s.position;
  const float distance = std::max(glm::length(to_light), kMinLightDistance);
  const float inverse = 1.0f / distance;  // one division for both l and the inverse square
  const glm::vec3 l = to_light * inverse;
  if (!(glm::dot(s.normal, l) > 0.0f)) return glm::vec3(0.0f);  // unlit side: no falloff to work out
  float falloff = (light.range > 0.0f ? frame::range_window_ratio(distance * light.inverse_range) : 1.0f) * (inverse * inverse);
  if (light.type == scene::LightType::Spot) falloff *= frame::spot_factor(glm::dot(-l, light.direction), light.cos_outer, light.cos_inner);
  return (light.radiant * falloff) * frame::brdf_response(brdf, s.normal, s.to_viewer, l);
}

glm::vec3 shade_surface(const SurfaceSample& surface, std::span<const ShadingLight> lights, const glm::vec3& scene_ambient) {
  glm::vec3 direct(0.0f);
  for (const ShadingLight& light : lights) direct += light_contribution(light, surface);
  return surface.emissive + surface.base_color * (scene_ambient * surface.occlusion) + direct;
}

}  // namespace specula::raytrace
