#include "frame/frustum.h"

#include <algorithm>
#include <limits>

namespace specula::frame {

Frustum frustum_from_view_projection(const glm::mat4& m) {
  // Rows of the matrix (glm is column-major: m[column][row]).
  auto row = [&](int r) { return glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
  const glm::vec4 x = row(0), y = row(1), z = row(2), w = row(3);
  return Frustum{{w + x, w - x, w + y, w - y, z, w - z}};
}

bool intersects(const Frustum& frustum, const Aabb& box) {
  for (const glm::vec4& p : frustum.planes) {
    // The corner farthest along the plane normal: if even it is outside, the whole box is.
    const glm::vec3 corner{p.x >= 0.0f ? box.max.x : box.min.x, p.y >= 0.0f ? box.max.y : box.min.y,
                           p.z >= 0.0f ? box.max.z : box.min.z};
    if (glm::dot(glm::vec3(p), corner) + p.w < 0.0f) return false;
  }
  return true;
}

Aabb transform_aabb(const glm::mat4& m, const Aabb& box) {
  Aabb out{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())};
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c{(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y, (i & 4) ? box.max.z : box.min.z};
    const glm::vec3 p = glm::vec3(m * glm::vec4(c, 1.0f));
    out.min = glm::min(out.min, p);
    out.max = glm::max(out.max, p);
  }
  return out;
}

Aabb bounds_of(std::span<const glm::vec3> points) {
  if (points.empty()) return {};
  Aabb out{points[0], points[0]};
  for (const glm::vec3& p : points) {
    out.min = glm::min(out.min, p);
    out.max = glm::max(out.max, p);
  }
  return out;
}

}  // namespace specula::frame
