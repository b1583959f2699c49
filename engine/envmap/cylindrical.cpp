// Cylindrical mapping: s = atan2(x, z)/2π + ½ (seam at -z), t = y (equal-area: Archimedes' hat-box
// theorem), image top = +y. The textbook variant uses atan(x / z) and folds the back half-space
// z < 0 (and z = -0.0) onto the front one; it is kept to show that failure.
#include <cmath>

#include "core/safe_math.h"
#include "envmap/mapping_formulas.h"

namespace specula::envmap::detail {

template <typename T>
MapCoordT<T> cylindrical_forward(const Vec3T<T>& d) {
  // atan2(0, 0) is undefined in GLSL: the poles get s = ½ explicitly on both sides.
  const bool pole = d.x == T(0) && d.z == T(0);
  const T s = pole ? T(0.5) : std::atan2(d.x, d.z) / (T(2) * kPi<T>) + T(0.5);
  const T t = T(0.5) - T(0.5) * d.y;
  return {0, clamp_uv(Vec2T<T>(s, t))};
}

template <typename T>
MapCoordT<T> cylindrical_atan_forward(const Vec3T<T>& d) {
  // Literal textbook form. x/z is ±inf for z = ±0 (atan gives ±π/2, the sign from the zero's sign);
  // only the poles (x = z = 0) give 0/0 = NaN, which is caught so that no NaN leaves the mapping.
  T s = std::atan(d.x / d.z) / (T(2) * kPi<T>) + T(0.5);
  if (std::isnan(s)) s = T(0.5);
  const T t = T(0.5) - T(0.5) * d.y;
  return {0, clamp_uv(Vec2T<T>(s, t))};
}

template <typename T>
Vec3T<T> cylindrical_inverse(const Vec2T<T>& uv) {
  const T phi = (uv.x - T(0.5)) * (T(2) * kPi<T>);
  const T y = glm::clamp(T(1) - T(2) * uv.y, T(-1), T(1));
  const T rho = safe_sqrt((T(1) - y) * (T(1) + y));  // (1-y)(1+y) keeps precision near the poles
  return {rho * std::sin(phi), y, rho * std::cos(phi)};
}

template MapCoordT<float> cylindrical_forward(const Vec3T<float>&);
template MapCoordT<double> cylindrical_forward(const Vec3T<double>&);
template MapCoordT<float> cylindrical_atan_forward(const Vec3T<float>&);
template MapCoordT<double> cylindrical_atan_forward(const Vec3T<double>&);
template Vec3T<float> cylindrical_inverse(const Vec2T<float>&);
template Vec3T<double> cylindrical_inverse(const Vec2T<double>&);

}  // namespace specula::envmap::detail
