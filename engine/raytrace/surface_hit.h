#pragma once
// What a hit means for shading, computed as the rasterizer computes a fragment's inputs: position,
// normal and uvs interpolated with the hit's barycentrics (the perspective-correct barycentrics a
// rasterizer uses are exactly these), the normal transformed by the instance's normal matrix before
// interpolation and normalised after it, and the base colour texture sampled at the LOD of the
// ray's footprint (ray_footprint.h, texture_sampler.h).
#include <glm/glm.hpp>

#include <optional>

#include "raytrace/ray_footprint.h"
#include "raytrace/texture_cache.h"
#include "raytrace/trace_scene.h"

namespace specula::raytrace {

struct SurfaceHit {
  glm::vec3 position{0.0f};
  glm::vec3 geometric_normal{0.0f, 0.0f, 1.0f};  // unit, the front face's side
  glm::vec3 shading_normal{0.0f, 0.0f, 1.0f};    // unit, flipped to the viewer's side for back faces
  bool front_face = true;
  glm::vec4 base_color{1.0f};  // linear RGBA: factor * base-colour texture
  glm::vec3 emissive{0.0f};
  TrianglePlane plane;         // for carrying the footprint on through a mirror
};

SurfaceHit evaluate_surface(const TraceInstance& instance, const InstanceTextures& textures, const Hit& hit,
                            const Ray& ray, const RayFootprint& footprint);

// evaluate_surface in two steps, so that a hit the rasterizer would cull is known before the
// texture is sampled: the geometry (position, normals, plane, facing; base_color and emissive
// left at their defaults), then the material (base colour with its texture, emissive).
SurfaceHit surface_geometry(const TraceInstance& instance, const Hit& hit, const Ray& ray);
void sample_material(SurfaceHit& surface, const TraceInstance& instance, const InstanceTextures& textures,
                     const Hit& hit, const RayFootprint& footprint);

// The footprint of the mirror-reflected ray: each footprint ray reflected about the interpolated
// normal at its own point on the hit triangle's plane. Invalid in, or any ray parallel, gives invalid.
RayFootprint reflect_footprint(const TraceInstance& instance, const Hit& hit, const SurfaceHit& surface,
                               const RayFootprint& footprint);

}  // namespace specula::raytrace
