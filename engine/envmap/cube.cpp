// Cube map with the Vulkan/OpenGL face selection (Vulkan spec, "Cube Map Face Selection"):
//   face  major  sc   tc
//   +x    x      -z   -y
//   -x    x      +z   -y
//   +y    y      +x   +z
//   -y    y      +x   -z
//   +z    z      +x   -y
//   -z    z      -x   -y
// u = ½ (sc/|ma| + 1), v = ½ (tc/|ma| + 1). Ties (edges, corners) go to x before y before z; the
// two candidate faces give the same direction there, so the tie rule never costs accuracy.
#include <cmath>

#include "envmap/mapping_formulas.h"

namespace specula::envmap::detail {

template <typename T>
MapCoordT<T> cube_forward(const Vec3T<T>& d) {
  const Vec3T<T> a = glm::abs(d);
  int face;
  T ma, sc, tc;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x >= T(0) ? 0 : 1;
    ma = a.x;
    sc = d.x >= T(0) ? -d.z : d.z;
    tc = -d.y;
  } else if (a.y >= a.z) {
    face = d.y >= T(0) ? 2 : 3;
    ma = a.y;
    sc = d.x;
    tc = d.y >= T(0) ? d.z : -d.z;
  } else {
    face = d.z >= T(0) ? 4 : 5;
    ma = a.z;
    sc = d.z >= T(0) ? d.x : -d.x;
    tc = -d.y;
  }
  return {face, clamp_uv(Vec2T<T>(T(0.5) * (sc / ma + T(1)), T(0.5) * (tc / ma + T(1))))};
}

template <typename T>
Vec3T<T> cube_inverse(int face, const Vec2T<T>& uv) {
  const T sc = T(2) * uv.x - T(1);
  const T tc = T(2) * uv.y - T(1);
  Vec3T<T> d;
  switch (face) {
    case 0: d = {T(1), -tc, -sc}; break;
    case 1: d = {T(-1), -tc, sc}; break;
    case 2: d = {sc, T(1), tc}; break;
    case 3: d = {sc, T(-1), -tc}; break;
    case 4: d = {sc, -tc, T(1)}; break;
    default: d = {-sc, -tc, T(-1)}; break;
  }
  return glm::normalize(d);
}

template MapCoordT<float> cube_forward(const Vec3T<float>&);
template MapCoordT<double> cube_forward(const Vec3T<double>&);
template Vec3T<float> cube_inverse(int, const Vec2T<float>&);
template Vec3T<double> cube_inverse(int, const Vec2T<double>&);

}  // namespace specula::envmap::detail
