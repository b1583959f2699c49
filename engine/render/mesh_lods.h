#pragma once
// Coarser levels of detail of a primitive for probe passes, made once at asset upload by
// meshoptimizer's simplifier, and the rule that picks one per probe pass (docs/probes.md, "Levels
// of detail"): a level is drawn only when its geometric error, seen from the probe as an angle,
// is no larger than the angle of one texel of the map the pass renders: a 128² cube face cannot
// show the detail of a sphere of thousands of triangles metres away, and each triangle costs.
#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "frame/frame_data.h"
#include "render/mesh_clusters.h"
#include "scene/mesh.h"

namespace specula::render {

// One simplified level: its triangles (indices into the primitive's own vertices, which every
// level shares) and the simplifier's reported error, in object-space units (metres before the
// item's transform): how far the simplified surface may lie from the original.
struct SimplifiedLevel {
  std::vector<uint32_t> indices;
  float error = 0.0f;
};

// A level as uploaded: its triangles follow the primitive's own in the asset's index buffer.
struct MeshLod {
  uint32_t first_index = 0;  // relative to the primitive's first index, as MeshCluster::first_index
  uint32_t index_count = 0;
  float error = 0.0f;        // SimplifiedLevel::error
  std::vector<MeshCluster> clusters;  // first_index relative to the primitive's, as the level's own
};

// Each level aims at a quarter of the previous level's triangles; a level is kept only when it has
// at most half of them (the simplifier stops early where the shape or its borders allow no more),
// and none is made for primitives of fewer than kMinLodTriangles triangles.
inline constexpr uint32_t kMinLodTriangles = 64;
inline constexpr uint32_t kMaxLodLevels = 4;

// Coarser levels of `primitive`, finest first (errors ascending); empty when none pays. Each level
// is simplified from the full primitive, so its error is against the original, not the level above.
// UV and normal seams (split vertices) and open borders stay where they are.
std::vector<SimplifiedLevel> simplify_levels(const scene::Primitive& primitive);

// The angle (radians) of the smallest texel of a cube probe's faces of `size` texels: (2/N)·√2/3,
// at the face corners (derivation in docs/probes.md). Direct dual-paraboloid passes draw full
// detail: their warp moves only vertices, so their error is the mesh's tessellation, which any
// simplification makes coarser whatever its geometric error.
float probe_texel_angle(int size);

// The angle (radians) under which an error of `world_error` metres on an item with world bounds
// `bounds` can be seen from `eye`: asin(e / d), d the distance from eye to the nearest point of the
// box; pi/2 (never acceptable) when the eye is within e of the box.
float lod_error_angle(float world_error, const frame::Aabb& bounds, const glm::vec3& eye);

// The most `world` (object -> world) stretches any length: the spectral norm of its 3x3 part, so an
// object-space error becomes a world-space one under any scale, non-uniform or sheared.
float max_scale(const glm::mat4& world);

// The coarsest of `lods` (finest first, errors ascending) whose error, scaled by `scale` and seen
// from `eye` against `bounds`, is within `texel_angle`; -1: full detail.
int choose_lod(const std::vector<MeshLod>& lods, float scale, const frame::Aabb& bounds, const glm::vec3& eye,
               float texel_angle);

}  // namespace specula::render
