// Dual paraboloid: front (layer 0, z >= 0, -0.0 included) (s,t) = (x,y)/(1+z); back (layer 1)
// (s,t) = (x,y)/(1-z). The denominators are >= 1, so there is no singular direction; the rim
// z = 0 is where the halves meet and where filtering needs texels outside the disc, which the
// inverse fills by continuing the formula into the other hemisphere. Paraboloid maps are
// stereographic projections, hence conformal (anisotropy 1) with density ratio 4 (centre/rim).
// Image: u = ½ + ½ s, v = ½ - ½ t.
#include <cmath>

#include "envmap/mapping_formulas.h"

namespace specula::envmap::detail {

template <typename T>
MapCoordT<T> dual_paraboloid_forward(const Vec3T<T>& d) {
  const bool front = d.z >= T(0);
  Vec2T<T> st = Vec2T<T>(d.x, d.y) / (T(1) + std::abs(d.z));
  const T r2 = glm::dot(st, st);
  if (r2 > T(1)) st /= std::sqrt(r2);  // rounding only
  return {front ? 0 : 1, clamp_uv(Vec2T<T>(T(0.5) + T(0.5) * st.x, T(0.5) - T(0.5) * st.y))};
}

template <typename T>
Vec3T<T> dual_paraboloid_inverse(int layer, const Vec2T<T>& uv) {
  const Vec2T<T> st(T(2) * uv.x - T(1), T(1) - T(2) * uv.y);
  const T r2 = glm::dot(st, st);
  const T z = (T(1) - r2) / (T(1) + r2);
  const Vec3T<T> d(T(2) * st.x / (T(1) + r2), T(2) * st.y / (T(1) + r2), layer == 0 ? z : -z);
  return glm::normalize(d);
}

template MapCoordT<float> dual_paraboloid_forward(const Vec3T<float>&);
template MapCoordT<double> dual_paraboloid_forward(const Vec3T<double>&);
template Vec3T<float> dual_paraboloid_inverse(int, const Vec2T<float>&);
template Vec3T<double> dual_paraboloid_inverse(int, const Vec2T<double>&);

}  // namespace specula::envmap::detail
