#include "envmap/map_directions.h"

#include "envmap/mapping_formulas.h"

namespace specula::envmap {

template <typename T>
MapCoordT<T> forward(Mapping mapping, const Vec3T<T>& direction) {
  const Vec3T<T> d = sanitize_direction(direction);
  switch (mapping) {
    case Mapping::Cylindrical: return detail::cylindrical_forward(d);
    case Mapping::CylindricalAtan: return detail::cylindrical_atan_forward(d);
    case Mapping::Hemispherical:
    case Mapping::Spherical: return detail::disc_forward(d);
    case Mapping::Cube: return detail::cube_forward(d);
    case Mapping::DualParaboloid: return detail::dual_paraboloid_forward(d);
    case Mapping::Equirect: return detail::equirect_forward(d);
    case Mapping::Octahedral: return detail::octahedral_forward(d);
  }
  return {};
}

template <typename T>
Vec3T<T> inverse(Mapping mapping, int layer, const Vec2T<T>& uv) {
  switch (mapping) {
    case Mapping::Cylindrical:
    case Mapping::CylindricalAtan: return detail::cylindrical_inverse(uv);
    case Mapping::Hemispherical:
    case Mapping::Spherical: return detail::disc_inverse(uv);
    case Mapping::Cube: return detail::cube_inverse(layer, uv);
    case Mapping::DualParaboloid: return detail::dual_paraboloid_inverse(layer, uv);
    case Mapping::Equirect: return detail::equirect_inverse(uv);
    case Mapping::Octahedral: return detail::octahedral_inverse(uv);
  }
  return kFallbackDirection<T>;
}

template MapCoordT<float> forward(Mapping, const Vec3T<float>&);
template MapCoordT<double> forward(Mapping, const Vec3T<double>&);
template Vec3T<float> inverse(Mapping, int, const Vec2T<float>&);
template Vec3T<double> inverse(Mapping, int, const Vec2T<double>&);

MapCoord hemispherical_forward(const glm::vec3& direction_eye) {
  return forward(Mapping::Hemispherical, direction_eye);
}

glm::vec3 eye_direction(const glm::mat3& view, const glm::vec3& direction_world) {
  return view * sanitize_direction(direction_world);
}

glm::mat3 frame_from_axis(const glm::vec3& axis, const glm::vec3& up) {
  const glm::vec3 z = sanitize_direction(axis);
  glm::vec3 y = up - glm::dot(up, z) * z;
  if (glm::dot(y, y) < 1e-12f) y = glm::vec3(1, 0, 0) - z.x * z;
  y = glm::normalize(y);
  const glm::vec3 x = glm::cross(y, z);
  // Rows are the map axes: map = M * world.
  return glm::transpose(glm::mat3(x, y, z));
}

MapCoord spherical_forward(const glm::vec3& direction_world, const glm::vec3& map_axis) {
  // Sanitise before rotating so that huge vectors cannot overflow in the rotation.
  return forward(Mapping::Spherical, frame_from_axis(map_axis) * sanitize_direction(direction_world));
}

}  // namespace specula::envmap
