#pragma once
// The views a probe is rendered with: one perspective view per cube face, 90° wide, oriented so
// that texel (s, t) of face f shows the direction envmap::inverse(Cube, f, (s, t)) — the cube of
// engine/envmap and shaders/envmap.glsl, which is the Vulkan face table. Clip space is Vulkan's
// (depth 0..1 from near to far, NDC y down the rows).
#include <glm/glm.hpp>

#include "frame/frame_data.h"

namespace specula::frame {

// World -> clip for cube face `face` (0..5: +x, -x, +y, -y, +z, -z) of a probe at `centre`.
glm::mat4 cube_face_view_projection(const glm::vec3& centre, uint32_t face, float near, float far);

}  // namespace specula::frame
