#pragma once
// Reading and writing the first three channels of an Image pixel as a glm::vec3.
#include <glm/vec3.hpp>

namespace specula::raytrace {

inline void store_rgb(float* pixel, const glm::vec3& c) {
  pixel[0] = c.r;
  pixel[1] = c.g;
  pixel[2] = c.b;
}

inline glm::vec3 load_rgb(const float* pixel) { return {pixel[0], pixel[1], pixel[2]}; }

}  // namespace specula::raytrace
