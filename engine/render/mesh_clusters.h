#pragma once
// Clusters of consecutive triangles of a primitive, each with its object-space bounds, so a pass
// can cull parts of a large mesh (a probe face sees a quarter of a room's walls, not the whole
// room). Index order is kept: the triangles of a cluster are a contiguous index range, and runs of
// visible clusters merge into one draw.
#include <cstdint>
#include <vector>

#include "render/frame_data.h"
#include "scene/mesh.h"

namespace specula::render {

// 64 triangles: small enough that a cluster rarely straddles many cube faces, large enough that
// culling a cluster costs far less than rasterizing it (~140 ns per triangle per face here).
inline constexpr uint32_t kTrianglesPerCluster = 64;

struct MeshCluster {
  uint32_t first_index = 0;  // relative to the primitive's first index
  uint32_t index_count = 0;  // 3 per triangle
  Aabb bounds;               // object space
};

// Consecutive runs of `triangles_per_cluster` triangles (the last run may be shorter).
std::vector<MeshCluster> build_clusters(const scene::Primitive& primitive,
                                        uint32_t triangles_per_cluster = kTrianglesPerCluster);

}  // namespace specula::render
