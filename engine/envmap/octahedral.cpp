// Octahedral: p = r / (|x|+|y|+|z|); the upper half z >= 0 fills the diamond |s|+|t| <= 1 with
// (s,t) = (p.x, p.y); the lower half is folded onto the four corners,
// (s,t) = ((1-|p.y|) sgn p.x, (1-|p.x|) sgn p.y), with sgn(±0) = +1 so the fold never collapses.
// Image: u = ½ + ½ s, v = ½ + ½ t (the common convention of Cigolle et al. 2014; no flip).
// Filtering across the square's border needs the mirrored-border rule in env_map.cpp.
#include <cmath>

#include "envmap/mapping_formulas.h"

namespace specula::envmap::detail {

namespace {
template <typename T>
T sign_not_zero(T v) {
  return v >= T(0) ? T(1) : T(-1);
}
}  // namespace

template <typename T>
MapCoordT<T> octahedral_forward(const Vec3T<T>& d) {
  const Vec3T<T> p = d / (std::abs(d.x) + std::abs(d.y) + std::abs(d.z));
  Vec2T<T> st(p.x, p.y);
  if (p.z < T(0))
    st = Vec2T<T>((T(1) - std::abs(p.y)) * sign_not_zero(p.x), (T(1) - std::abs(p.x)) * sign_not_zero(p.y));
  return {0, clamp_uv(Vec2T<T>(T(0.5) + T(0.5) * st.x, T(0.5) + T(0.5) * st.y))};
}

template <typename T>
Vec3T<T> octahedral_inverse(const Vec2T<T>& uv) {
  const Vec2T<T> st(T(2) * uv.x - T(1), T(2) * uv.y - T(1));
  const T z = T(1) - std::abs(st.x) - std::abs(st.y);
  Vec2T<T> xy = st;
  if (z < T(0))
    xy = Vec2T<T>((T(1) - std::abs(st.y)) * sign_not_zero(st.x), (T(1) - std::abs(st.x)) * sign_not_zero(st.y));
  return glm::normalize(Vec3T<T>(xy.x, xy.y, z));
}

template MapCoordT<float> octahedral_forward(const Vec3T<float>&);
template MapCoordT<double> octahedral_forward(const Vec3T<double>&);
template Vec3T<float> octahedral_inverse(const Vec2T<float>&);
template Vec3T<double> octahedral_inverse(const Vec2T<double>&);

}  // namespace specula::envmap::detail
