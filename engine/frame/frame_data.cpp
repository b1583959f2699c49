#include "frame/frame_data.h"

#include <glm/gtc/matrix_transform.hpp>

namespace specula::frame {

glm::mat4 CameraData::projection() const {
  glm::mat4 p = glm::perspectiveRH_ZO(glm::radians(lens.fov_y_degrees), aspect, lens.near, lens.far);
  p[1][1] *= -1.0f;  // Vulkan's framebuffer y points down
  return p;
}

}  // namespace specula::frame
