#pragma once
// What a hit means for shading, computed as the rasterizer computes a fragment's inputs: position,
// normal, uvs and COLOR_0 interpolated with the hit's barycentrics (the perspective-correct
// barycentrics a rasterizer uses are exactly these), the normal transformed by the instance's normal
// matrix before interpolation and normalised after it, and the base colour and emissive textures
// metallic-roughness, occlusion and normal textures sampled at the LOD of the ray's footprint (ray_footprint.h, texture_sampler.h).
//
// The work is split in two: what every hit on one triangle of one instance shares (its world
// corners, plane and normals: TriangleSetup) and what each hit adds. Neighbouring rays (a bake's
// texel tile, a camera row) mostly hit the triangle the previous one hit, so TriangleCache keeps
// the last few setups and a hit on one of them costs only its own interpolation.
#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <limits>

#include "raytrace/ray_footprint.h"
#include "raytrace/texture_cache.h"
#include "raytrace/trace_scene.h"

namespace specula::raytrace {

// One triangle of one instance in world space.
struct TriangleSetup {
  static constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  uint32_t instance = kNone, triangle = kNone;
  TrianglePlane plane;                    // of the world corners, with the dual basis
  glm::vec3 front_normal{0.0f};           // unit, the front face's side; zero for a zero-area triangle
  std::array<glm::vec3, 3> normals{};     // corner normals through the normal matrix, not normalised
  bool has_normals = false;               // false: the primitive has none (flat: front_normal)
  std::array<glm::vec2, 3> base_color_uv{};  // the base colour texture's corner uvs, transform applied
  bool has_base_color_uv = false;            // false: no uv set (the texture reads uv 0)
  std::array<glm::vec2, 3> emissive_uv{};    // the emissive texture's, likewise
  bool has_emissive_uv = false;
  std::array<glm::vec2, 3> metallic_roughness_uv{};  // the metallic-roughness texture's, likewise
  bool has_metallic_roughness_uv = false;
  std::array<glm::vec2, 3> occlusion_uv{};  // the occlusion texture's, likewise
  bool has_occlusion_uv = false;
  std::array<glm::vec2, 3> normal_uv{};     // the normal texture's, likewise
  bool has_normal_uv = false;
  // Corner tangents through the world matrix's upper 3x3, w times -1 for a mirroring matrix (the
  // bitangent cross(n, t) turns with it); only with a normal texture and the primitive's tangents.
  std::array<glm::vec4, 3> tangents{};
  bool has_tangents = false;
  std::array<glm::vec4, 3> colors{};         // COLOR_0 at the corners
  bool has_colors = false;                   // false: none (white)
};

TriangleSetup triangle_setup(const TraceInstance& instance, uint32_t instance_index, uint32_t triangle);

// The last few TriangleSetups, direct-mapped on a hash of (instance, triangle). One per thread (not
// shared): a bake keeps one per task. Valid for one TraceScene while its instances do not move.
class TriangleCache {
 public:
  const TriangleSetup& get(const TraceScene& scene, uint32_t instance, uint32_t triangle);

 private:
  static constexpr int kEntryBits = 3;
  static constexpr size_t kEntries = size_t(1) << kEntryBits;
  std::array<TriangleSetup, kEntries> entries_{};
};

struct SurfaceHit {
  glm::vec3 position{0.0f};
  glm::vec3 geometric_normal{0.0f, 0.0f, 1.0f};  // unit, the front face's side
  glm::vec3 shading_normal{0.0f, 0.0f, 1.0f};    // unit, flipped to the viewer's side for back faces
  bool front_face = true;
  glm::vec4 base_color{1.0f};  // linear RGBA: factor * base-colour texture * COLOR_0
  glm::vec3 emissive{0.0f};    // linear: factor (with emissive strength) * emissive texture
  float metallic = 1.0f;       // factor * the metallic-roughness texture's B (glTF defaults: 1, 1)
  float roughness = 1.0f;      // factor * its G
  float occlusion = 1.0f;      // 1 + strength * (occlusion texture's R - 1); 1 without one
};

// The geometry of a hit on `triangle` (position, normals, facing) written into `out`, whose
// material fields are left as they are (sample_material sets every one of them), so that a hit the
// rasterizer would cull is known before the texture is sampled. Written in place: a SurfaceHit
// returned and copied reloaded, as vectors, the fields just stored one by one (a store-forwarding
// stall that cost the bake about 5%).
void surface_geometry(const TriangleSetup& triangle, const Hit& hit, const Ray& ray, SurfaceHit& out);
// Then the material: base colour, emission, metallic, roughness and occlusion with their textures at the footprint's LOD,
// and the shading normal through the normal texture (frame::normal_mapped, on the front face's frame).
void sample_material(SurfaceHit& surface, const TriangleSetup& triangle, const scene::Material& material,
                     const InstanceTextures& textures, const Hit& hit, const RayFootprint& footprint);

// The footprint of the mirror-reflected ray: each footprint ray reflected about the interpolated
// normal at its own point on the hit triangle's plane. Invalid in, or any ray parallel, gives invalid.
RayFootprint reflect_footprint(const TriangleSetup& triangle, const SurfaceHit& surface, const RayFootprint& footprint);

}  // namespace specula::raytrace
