// Equirectangular (lat-long): s = atan2(x, -z)/2π + ½ (centre column -z, seam at +z), t = θ/π with
// θ the angle from +y. θ is computed as atan2(sqrt(x²+z²), y), equal to acos(y) for unit vectors
// but accurate near the poles, where acos loses half the digits.
#include <cmath>

#include "envmap/mapping_formulas.h"

namespace specula::envmap::detail {

template <typename T>
MapCoordT<T> equirect_forward(const Vec3T<T>& d) {
  // atan2(0, 0) is undefined in GLSL: the poles get s = ½ explicitly on both sides.
  const bool pole = d.x == T(0) && d.z == T(0);
  const T s = pole ? T(0.5) : std::atan2(d.x, -d.z) / (T(2) * kPi<T>) + T(0.5);
  const T t = std::atan2(std::sqrt(d.x * d.x + d.z * d.z), d.y) / kPi<T>;
  return {0, clamp_uv(Vec2T<T>(s, t))};
}

template <typename T>
Vec3T<T> equirect_inverse(const Vec2T<T>& uv) {
  const T phi = (uv.x - T(0.5)) * (T(2) * kPi<T>);
  const T theta = glm::clamp(uv.y, T(0), T(1)) * kPi<T>;
  const T sin_theta = std::sin(theta);
  return {sin_theta * std::sin(phi), std::cos(theta), -sin_theta * std::cos(phi)};
}

template MapCoordT<float> equirect_forward(const Vec3T<float>&);
template MapCoordT<double> equirect_forward(const Vec3T<double>&);
template Vec3T<float> equirect_inverse(const Vec2T<float>&);
template Vec3T<double> equirect_inverse(const Vec2T<double>&);

}  // namespace specula::envmap::detail
