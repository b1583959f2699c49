#pragma once
// Where a direction lands in an environment map: a layer (cube face in the order +x,-x,+y,-y,+z,-z;
// paraboloid half 0 = front z >= 0, 1 = back) and uv in [0,1]² (0,0 = top-left corner of the image).
// Templated on the scalar so that the statistics can run the very same formulas in double; the
// engine and the GLSL twin use float.
#include <glm/glm.hpp>

namespace specula::envmap {

template <typename T>
struct MapCoordT {
  int layer = 0;
  glm::vec<2, T> uv{T(0.5)};
};
using MapCoord = MapCoordT<float>;

template <typename T>
using Vec3T = glm::vec<3, T>;
template <typename T>
using Vec2T = glm::vec<2, T>;

}  // namespace specula::envmap
