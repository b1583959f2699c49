#pragma once
// Frustum culling: six planes taken from a view-projection matrix (Vulkan clip space, depth 0..1)
// and a conservative test of world-space axis-aligned boxes against them.
#include <glm/glm.hpp>

#include <array>
#include <span>

#include "frame/frame_data.h"

namespace specula::frame {

struct Frustum {
  // Plane i keeps the points p with dot(planes[i].xyz, p) + planes[i].w >= 0: left, right,
  // bottom, top, near, far. Not normalised (only signs matter).
  std::array<glm::vec4, 6> planes;
};

// Gribb-Hartmann extraction for clip space x, y in [-w, w] and z in [0, w].
Frustum frustum_from_view_projection(const glm::mat4& view_projection);

// False only when the box lies entirely outside one plane (so some boxes outside the frustum near
// its corners are kept: the test never drops a visible box).
bool intersects(const Frustum& frustum, const Aabb& box);

// The box of the 8 transformed corners of `box`.
Aabb transform_aabb(const glm::mat4& m, const Aabb& box);
// The tight box of the points; an empty span gives a box at the origin.
Aabb bounds_of(std::span<const glm::vec3> points);

}  // namespace specula::frame
