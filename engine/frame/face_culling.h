#pragma once
// Which side of a triangle is drawn: glTF 2.0's rule (material.doubleSided), the one rule the
// rasterizer (pipeline cull mode and front face) and the tracer (hits passed through) both follow.
// A single-sided material shows front faces only; a double-sided one shows both, its back faces
// lit with the normal reversed. Front faces wind counter-clockwise in the mesh's own space; a
// world matrix with a negative determinant mirrors the mesh, and then its clockwise triangles are
// the front faces.
#include <glm/glm.hpp>

#include <cstdint>

#include "frame/frame_data.h"

namespace specula::frame {

struct FaceCulling {
  bool cull_back = true;   // a single-sided material
  bool mirrored = false;   // det(world) < 0: the winding of front faces is reversed

  // 0..kFaceCullingVariants-1: the variant a rasterizer specializes its surface pipelines for.
  uint32_t index() const { return (cull_back ? 1u : 0u) | (mirrored ? 2u : 0u); }
  friend bool operator==(const FaceCulling&, const FaceCulling&) = default;
};
inline constexpr uint32_t kFaceCullingVariants = 4;

inline bool mirrors_winding(const glm::mat4& world) { return glm::determinant(glm::mat3(world)) < 0.0f; }

inline FaceCulling face_culling(const DrawItem& item) {
  return {.cull_back = !item.material.double_sided, .mirrored = mirrors_winding(item.world)};
}

}  // namespace specula::frame
