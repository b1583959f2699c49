#include "render/probe_lookup.h"

#include <algorithm>

namespace specula::render {

ProbeLookupUniforms pack_probe_lookup(const ProbeData& probe, const glm::mat3& map_from_world) {
  ProbeLookupUniforms u;
  u.centre = glm::vec4(probe.position, 1.0f);
  if (probe.probe.parallax_box) {
    u.box_min = glm::vec4(probe.probe.parallax_box->min, 0.0f);
    u.box_max = glm::vec4(probe.probe.parallax_box->max, 0.0f);
  }
  u.mode = {1, int(probe.probe.mapping), probe.probe.parallax_box ? 1 : 0, 0};
  u.map_from_world = glm::mat4(map_from_world);
  return u;
}

glm::vec3 box_exit_point(const glm::vec3& p, const glm::vec3& d, const scene::Box& box) {
  const glm::vec3 inv = 1.0f / d;
  const glm::vec3 t_far = glm::max((box.min - p) * inv, (box.max - p) * inv);
  const float t = std::min({t_far.x, t_far.y, t_far.z});
  return p + std::max(t, 0.0f) * d;
}

}  // namespace specula::render
