#include "raytrace/lambert.h"

#include <cmath>

#include "render/shading_model.h"

namespace specula::raytrace {

glm::vec3 light_contribution(const render::LightData& data, const glm::vec3& position, const glm::vec3& normal) {
  const scene::Light& light = data.light;
  const glm::vec3 radiant = light.intensity * light.color;
  if (light.type == scene::LightType::Directional) return radiant * std::max(glm::dot(normal, -data.direction), 0.0f);
  const glm::vec3 to_light = data.position - position;
  const float distance = std::max(glm::length(to_light), kMinLightDistance);
  const glm::vec3 l = to_light / distance;
  const float n_dot_l = glm::dot(normal, l);
  if (!(n_dot_l > 0.0f)) return glm::vec3(0.0f);
  float falloff = render::range_window(distance, light.range.value_or(0.0f)) / (distance * distance);
  if (light.type == scene::LightType::Spot) {
    const float cos_outer = std::cos(glm::radians(light.outer_cone_degrees));
    const float cos_inner = std::cos(glm::radians(light.inner_cone_degrees));
    falloff *= render::spot_factor(glm::dot(-l, data.direction), cos_outer, cos_inner);
  }
  return radiant * (falloff * n_dot_l);
}

glm::vec3 shade_lambert(const SurfaceSample& surface, std::span<const render::LightData> lights,
                        const glm::vec3& scene_ambient) {
  glm::vec3 irradiance = glm::vec3(render::kAmbient) + scene_ambient;
  for (const render::LightData& light : lights) irradiance += light_contribution(light, surface.position, surface.normal);
  return surface.emissive + surface.base_color * irradiance;
}

}  // namespace specula::raytrace
