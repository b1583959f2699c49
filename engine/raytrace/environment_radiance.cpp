#include "raytrace/environment_radiance.h"

#include <glm/gtc/quaternion.hpp>

#include "envmap/envmap_io.h"

namespace specula::raytrace {

EnvironmentRadiance::EnvironmentRadiance(const std::optional<render::EnvironmentData>& environment) {
  if (!environment) return;
  envmap::EnvMap map = envmap::load_envmap(environment->image_path, environment->mapping);
  // The scene gives world-from-map; sampling needs map-from-world, its inverse (a rotation).
  map.world_to_map = glm::transpose(glm::mat3_cast(glm::normalize(environment->rotation)));
  map_ = std::move(map);
  intensity_ = environment->intensity;
}

EnvironmentRadiance::EnvironmentRadiance(envmap::EnvMap map, float intensity) : map_(std::move(map)), intensity_(intensity) {}

glm::vec3 EnvironmentRadiance::operator()(const glm::vec3& world_direction) const {
  if (!map_) return glm::vec3(0.0f);
  const glm::vec4 c = envmap::sample(*map_, world_direction);
  return intensity_ * (map_->channels() == 1 ? glm::vec3(c.r) : glm::vec3(c));
}

}  // namespace specula::raytrace
