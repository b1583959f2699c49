// The disc shared by the hemispherical and spherical mappings: for unit r,
//   (s, t) = (x, y) / sqrt(2 (1 + z)),  s² + t² = (1 - z) / 2,
// the Lambert azimuthal equal-area projection scaled to the unit disc. The centre is +z, the rim is
// the single back direction -z. Image: u = ½ + ½ s, v = ½ - ½ t (top = +y).
#include <cmath>

#include "core/safe_math.h"
#include "envmap/mapping_formulas.h"

namespace specula::envmap::detail {

template <typename T>
MapCoordT<T> disc_forward(const Vec3T<T>& d) {
  const T q = d.x * d.x + d.y * d.y;
  Vec2T<T> st;
  if (d.z >= T(0)) {
    st = Vec2T<T>(d.x, d.y) / std::sqrt(T(2) * (T(1) + d.z));
  } else if (q > T(0)) {
    // Behind the viewer 1 + z cancels; for unit r it equals q / (1 - z), which does not.
    st = Vec2T<T>(d.x, d.y) * std::sqrt((T(1) - d.z) / (T(2) * q));
  } else {
    st = Vec2T<T>(T(1), T(0));  // exactly -z: the whole rim is this direction; pick its +s point
  }
  const T r2 = glm::dot(st, st);
  if (r2 > T(1)) st /= std::sqrt(r2);  // rounding only
  return {0, clamp_uv(Vec2T<T>(T(0.5) + T(0.5) * st.x, T(0.5) - T(0.5) * st.y))};
}

template <typename T>
Vec3T<T> disc_inverse(const Vec2T<T>& uv) {
  Vec2T<T> st(T(2) * uv.x - T(1), T(1) - T(2) * uv.y);
  T r2 = glm::dot(st, st);
  if (r2 > T(1)) {  // outside the disc (unused texels): the rim, i.e. -z
    st /= std::sqrt(r2);
    r2 = T(1);
  }
  const T f = T(2) * safe_sqrt(T(1) - r2);
  return {st.x * f, st.y * f, T(1) - T(2) * r2};
}

template MapCoordT<float> disc_forward(const Vec3T<float>&);
template MapCoordT<double> disc_forward(const Vec3T<double>&);
template Vec3T<float> disc_inverse(const Vec2T<float>&);
template Vec3T<double> disc_inverse(const Vec2T<double>&);

}  // namespace specula::envmap::detail
