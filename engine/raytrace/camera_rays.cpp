#include "raytrace/camera_rays.h"

namespace specula::raytrace {

CameraRays::CameraRays(const frame::CameraData& camera)
    : clip_to_world_(glm::inverse(glm::dmat4(camera.projection()) * glm::dmat4(camera.view))),
      width_(double(camera.width)),
      height_(double(camera.height)) {}

CameraRay CameraRays::through(double px, double py) const {
  const double x = 2.0 * px / width_ - 1.0, y = 2.0 * py / height_ - 1.0;
  const glm::dvec4 near_h = clip_to_world_ * glm::dvec4(x, y, 0.0, 1.0);
  const glm::dvec4 far_h = clip_to_world_ * glm::dvec4(x, y, 1.0, 1.0);
  const glm::dvec3 near_point = glm::dvec3(near_h) / near_h.w;
  const glm::dvec3 far_point = glm::dvec3(far_h) / far_h.w;
  const glm::dvec3 along = far_point - near_point;
  const double length = glm::length(along);
  return {.ray = {.origin = glm::vec3(near_point), .direction = glm::vec3(along / length)}, .t_far = float(length)};
}

RayFootprint CameraRays::quad_footprint(int x, int y) const {
  const double qx = double(x & ~1) + 0.5, qy = double(y & ~1) + 0.5;
  return {.base = through(qx, qy).ray, .dx = through(qx + 1.0, qy).ray, .dy = through(qx, qy + 1.0).ray, .valid = true};
}

}  // namespace specula::raytrace
