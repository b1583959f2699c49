#pragma once
// Meshes made in code: a unit cube with per-face normals and uvs, and a UV sphere. Used by the
// built-in demo and by tests that need geometry without assets.
#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "scene/mesh.h"

namespace specula::frame {

struct MeshVertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
};

struct MeshData {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from outside
};

// Cube from -1 to 1 on each axis; each face has its own four vertices and uvs 0..1.
MeshData make_cube();
// Unit sphere with `rings` latitude bands and `segments` longitude segments (both >= 3).
MeshData make_uv_sphere(uint32_t rings, uint32_t segments);
// The mesh as an imported primitive (positions, normals, TEXCOORD_0, indices; no material).
scene::Primitive to_primitive(const MeshData& mesh);

}  // namespace specula::frame
