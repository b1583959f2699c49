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

double view_turn_error(Mapping mapping, const Radiance& environment, int size, float turn_degrees, size_t directions) {
  const glm::mat3 before = turned_view(0.0f), after = turned_view(turn_degrees);
  const bool eye_space = mapping == Mapping::Hemispherical;
  ResampleOptions built;
  built.world_to_map = eye_space ? before : frame_from_axis(glm::vec3(0, 0, 1));
  ResampleOptions rebuilt = built;
  if (eye_space) rebuilt.world_to_map = after;
  const EnvMap stale = resample(environment, 4, mapping, size, built);
  const EnvMap fresh = resample(environment, 4, mapping, size, rebuilt);

  double difference = 0, energy = 0;
  for (const glm::vec3& r : random_directions(directions, 17)) {
    glm::vec4 old_value, new_value;
    if (eye_space) {
      // The renderer looks up the eye-space vector of the NEW view; the stale map reads it as if it
      // were eye space of the old view.
      const glm::vec3 r_eye = eye_direction(after, r);
      old_value = sample(stale, glm::transpose(before) * r_eye);
      new_value = sample(fresh, glm::transpose(after) * r_eye);
    } else {
      old_value = sample(stale, r);  // world-space lookup: the view does not enter
      new_value = sample(fresh, r);
    }
    const glm::vec3 delta(old_value - new_value);
    difference += glm::dot(delta, delta);
    energy += glm::dot(glm::vec3(new_value), glm::vec3(new_value));
  }
  return std::sqrt(difference / energy);
}

}  // namespace specula::envmap
