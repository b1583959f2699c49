#pragma once
// The per-mapping formulas (one .cpp per mapping). Each forward takes a UNIT direction in the map
// frame and returns uv clamped to [0,1]; each inverse takes any uv (texel centres outside the used
// region included) and returns a unit direction. Callers normally use forward()/inverse() in
// map_directions.h, which sanitise the input and dispatch on the mapping. shaders/envmap.glsl
// holds the same formulas, line for line.
#include "envmap/map_coord.h"

namespace specula::envmap::detail {

template <typename T> MapCoordT<T> cylindrical_forward(const Vec3T<T>& d);
template <typename T> MapCoordT<T> cylindrical_atan_forward(const Vec3T<T>& d);
template <typename T> Vec3T<T> cylindrical_inverse(const Vec2T<T>& uv);

// Hemispherical and spherical share this disc (docs/mappings.md: one function for unit r).
template <typename T> MapCoordT<T> disc_forward(const Vec3T<T>& d);
template <typename T> Vec3T<T> disc_inverse(const Vec2T<T>& uv);

template <typename T> MapCoordT<T> cube_forward(const Vec3T<T>& d);
// Accepts uv outside [0,1]: the direction through the extended face plane (seamless filtering).
template <typename T> Vec3T<T> cube_inverse(int face, const Vec2T<T>& uv);

template <typename T> MapCoordT<T> dual_paraboloid_forward(const Vec3T<T>& d);
// Outside the disc the formula continues into the other hemisphere, which is what filtering wants.
template <typename T> Vec3T<T> dual_paraboloid_inverse(int layer, const Vec2T<T>& uv);

template <typename T> MapCoordT<T> equirect_forward(const Vec3T<T>& d);
template <typename T> Vec3T<T> equirect_inverse(const Vec2T<T>& uv);

template <typename T> MapCoordT<T> octahedral_forward(const Vec3T<T>& d);
template <typename T> Vec3T<T> octahedral_inverse(const Vec2T<T>& uv);

// uv in [0,1]: every forward ends with this, so rounding never leaves the texture.
template <typename T>
Vec2T<T> clamp_uv(const Vec2T<T>& uv) {
  return glm::clamp(uv, Vec2T<T>(T(0)), Vec2T<T>(T(1)));
}

template <typename T>
inline constexpr T kPi = T(3.14159265358979323846);

}  // namespace specula::envmap::detail
