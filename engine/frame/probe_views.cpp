#include "frame/probe_views.h"

#include <cmath>

#include "envmap/map_directions.h"

namespace specula::frame {

glm::mat4 cube_face_view_projection(const glm::vec3& centre, uint32_t face, float near, float far) {
  // The face's axis c and the directions a, b along which s and t grow, taken from the mapping
  // itself so the renderer and every lookup agree by construction: d(s, t) ∝ c + sc a + tc b with
  // sc = 2s - 1, tc = 2t - 1, and clip x = sc, y = tc (rows go down in Vulkan, as t does).
  auto dir = [&](float s, float t) { return glm::vec3(envmap::inverse<float>(envmap::Mapping::Cube, int(face), glm::vec2(s, t))); };
  const glm::vec3 c = glm::round(dir(0.5f, 0.5f));
  const glm::vec3 a = glm::round(dir(1.0f, 0.5f) * std::sqrt(2.0f)) - c;
  const glm::vec3 b = glm::round(dir(0.5f, 1.0f) * std::sqrt(2.0f)) - c;
  // Rows of the matrix acting on p - centre: x = a.p, y = b.p, w = c.p, and Vulkan's 0..1 depth
  // z = far (w - near) / (far - near).
  const float za = far / (far - near), zb = -far * near / (far - near);
  glm::mat4 m(0.0f);
  for (int i = 0; i < 3; ++i) {
    m[i][0] = a[i];
    m[i][1] = b[i];
    m[i][2] = za * c[i];
    m[i][3] = c[i];
  }
  m[3] = glm::vec4(-glm::dot(a, centre), -glm::dot(b, centre), -za * glm::dot(c, centre) + zb, -glm::dot(c, centre));
  return m;
}

}  // namespace specula::frame
