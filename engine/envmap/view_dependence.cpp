#include "envmap/view_dependence.h"

#include <cmath>

#include "envmap/map_directions.h"
#include "envmap/sweep.h"

namespace specula::envmap {

glm::mat3 turned_view(float degrees) {
  const float a = glm::radians(degrees);
  // Camera rotated by a about +y; world-to-eye is the inverse (transpose) rotation.
  const glm::mat3 camera_to_world(glm::vec3(std::cos(a), 0, -std::sin(a)), glm::vec3(0, 1, 0),
                                  glm::vec3(std::sin(a), 0, std::cos(a)));
  return glm::transpose(camera_to_world);
}

ViewTurnError view_turn_error(Mapping mapping, const Radiance& environment, int size, float turn_degrees,
                              size_t directions) {
  const glm::mat3 before = turned_view(0.0f), after = turned_view(turn_degrees);
  const bool eye_space = mapping == Mapping::Hemispherical;
  ResampleOptions built;
  built.world_to_map = eye_space ? before : mapping == Mapping::Spherical ? frame_from_axis(glm::vec3(0, 0, 1))
                                                                          : glm::mat3(1.0f);
  const EnvMap stale = resample(environment, 4, mapping, size, built);
  ResampleOptions rebuilt = built;
  rebuilt.world_to_map = after;
  const EnvMap fresh = eye_space ? resample(environment, 4, mapping, size, rebuilt) : stale;

  // The renderer's lookup for world reflection vector r: an eye-space map is read with r in the
  // eye space of the current view, whatever view it was built for; the others with r itself.
  const auto lookup = [&](const EnvMap& map, const glm::vec3& r) {
    return eye_space ? sample(map, glm::transpose(map.world_to_map) * eye_direction(after, r)) : sample(map, r);
  };
  double stale_difference = 0, fresh_difference = 0, energy = 0;
  for (const glm::vec3& r : random_directions(directions, 17)) {
    const glm::vec3 truth(environment(r));
    const glm::vec3 d_stale = glm::vec3(lookup(stale, r)) - truth, d_fresh = glm::vec3(lookup(fresh, r)) - truth;
    stale_difference += glm::dot(d_stale, d_stale);
    fresh_difference += glm::dot(d_fresh, d_fresh);
    energy += glm::dot(truth, truth);
  }
  return {std::sqrt(stale_difference / energy), std::sqrt(fresh_difference / energy)};
}

}  // namespace specula::envmap
