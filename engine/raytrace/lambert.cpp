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

glm::vec3 light_contribution(const ShadingLight& light, const glm::vec3& position, const glm::vec3& normal) {
  if (light.type == scene::LightType::Directional) return light.radiant * std::max(glm::dot(normal, -light.direction), 0.0f);
  const glm::vec3 to_light = light.position - position;
  const float distance = std::max(glm::length(to_light), kMinLightDistance);
  const float inverse = 1.0f / distance;  // one division for both n.l and the inverse square
  const float n_dot_l = glm::dot(normal, to_light) * inverse;
  if (!(n_dot_l > 0.0f)) return glm::vec3(0.0f);
  float falloff = (light.range > 0.0f ? frame::range_window_ratio(distance * light.inverse_range) : 1.0f) * (inverse * inverse);
  if (light.type == scene::LightType::Spot)
    falloff *= frame::spot_factor(glm::dot(-to_light * inverse, light.direction), light.cos_outer, light.cos_inner);
  return light.radiant * (falloff * n_dot_l);
}

glm::vec3 shade_lambert(const SurfaceSample& surface, std::span<const ShadingLight> lights, const glm::vec3& scene_ambient) {
  glm::vec3 irradiance = scene_ambient;
  for (const ShadingLight& light : lights) irradiance += light_contribution(light, surface.position, surface.normal);
  return surface.emissive + surface.base_color * irradiance;
}

}  // namespace specula::raytrace
