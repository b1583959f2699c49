#pragma once
// Counts that mean exactly what the Khronos glTF-Validator's report `info` fields mean, so that
// `specula info --json` can be checked against the validator (tests/data/gltf-validator/).
// The validator counts the document, not what a renderer draws:
//  - drawCallCount: primitives over all meshes (every mode, draco-compressed ones too), not per
//    node instance;
//  - totalVertexCount: per primitive, the `count` of its attribute accessors;
//  - totalTriangleCount: per primitive, with n = index count (or vertex count when non-indexed):
//    TRIANGLES n/3 (rounded down), TRIANGLE_STRIP and TRIANGLE_FAN n-2 when n > 2, other modes 0;
//  - materialCount: entries of the materials array, used or not.
#include <cstdint>

namespace specula::scene {

struct GltfStats {
  std::int64_t draw_call_count = 0;
  std::int64_t total_vertex_count = 0;
  std::int64_t total_triangle_count = 0;
  std::int64_t material_count = 0;
  std::int64_t node_count = 0;
  std::int64_t mesh_count = 0;
  std::int64_t texture_count = 0;
};

}  // namespace specula::scene
