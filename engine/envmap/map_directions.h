#pragma once
// Directions <-> map coordinates: the forward and inverse maps of every mapping (formulas in the
// per-mapping .cpp files, twin in shaders/envmap.glsl: envmap_forward / envmap_inverse).
//
//   forward(m, d):          any vector d in the map frame → layer and uv in [0,1]². d need not be
//                           unit length; zero, subnormal-only, NaN or infinite vectors map as +z
//                           (see direction.h). Never returns NaN.
//   inverse(m, layer, uv):  uv (usually a texel centre) → unit direction in the map frame.
//
// Frames: hemispherical takes an EYE-space direction (the map is built for one view, viewer at
// infinity); spherical takes a WORLD-space direction and a map axis (the direction at the centre of
// the disc). The helpers below do those changes of frame; EnvMap (env_map.h) keeps the rotation.
#include <glm/glm.hpp>

#include "envmap/direction.h"
#include "envmap/map_coord.h"
#include "envmap/mapping.h"

namespace specula::envmap {

template <typename T>
MapCoordT<T> forward(Mapping mapping, const Vec3T<T>& direction);
template <typename T>
Vec3T<T> inverse(Mapping mapping, int layer, const Vec2T<T>& uv);

// Hemispherical map of one view: `view` rotates world directions into eye space (camera looks down
// -z, so the map centre +z is the direction back towards the viewer).
MapCoord hemispherical_forward(const glm::vec3& direction_eye);
glm::vec3 eye_direction(const glm::mat3& view, const glm::vec3& direction_world);

// A world-to-map rotation whose +z is `axis` and whose +y is as close to `up` as possible
// (falls back to +x when up is parallel to the axis).
glm::mat3 frame_from_axis(const glm::vec3& axis, const glm::vec3& up = {0, 1, 0});
MapCoord spherical_forward(const glm::vec3& direction_world, const glm::vec3& map_axis);

}  // namespace specula::envmap
