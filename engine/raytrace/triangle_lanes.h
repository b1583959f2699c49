#pragma once
// The surfaces of a packet's lanes that hit one triangle of one instance, resolved together: what
// surface_geometry and sample_material compute for one ray, computed for four lanes per
// instruction (lanes.h) and written straight into the SurfacePacket the lights are shaded from.
// A bake's tile mostly hits one triangle (a wall, a floor), so the triangle's setup, material and
// textures are looked up once, and each lane's chain of dependent operations (the interpolated
// normal's square root and division, the footprint's three plane intersections, each texture's uv
// and rho^2) runs beside its neighbours' instead of after them. Only each lane's log2 and texture
// taps stay one lane at a time (sample_texture).
//
// Every lane gets the bits surface_geometry and sample_material give its ray: the same operations
// in the same order (glm's dot sums x, y, then z; a vector over a scalar divides each component),
// which tests/raytrace/packet_bake_test.cpp holds against the ray-by-ray bake.
#include <cstddef>

#include "raytrace/packet_shading.h"
#include "raytrace/surface_hit.h"

namespace specula::raytrace {

// Lanes on one triangle, at most kCoherentRays; each lane's pointers stay valid for the call.
struct TriangleLanes {
  const TriangleSetup* triangle = nullptr;
  const scene::Material* material = nullptr;
  const InstanceTextures* textures = nullptr;
  size_t count = 0;
  const Hit* hits[kCoherentRays];
  const Ray* rays[kCoherentRays];                 // unit directions
  const RayFootprint* footprints[kCoherentRays];
  bool front_face[kCoherentRays];                 // surface_geometry's test, made by the caller to cull
};

// Whether resolve_triangle_lanes computes what first_visible would for a hit on this instance:
// no alpha cut-out (which may pass the ray through) and no normal texture (its tangent frame is
// left to the one-ray path). The triangle must also have a plane (triangle_resolvable_in_lanes).
bool material_resolvable_in_lanes(const scene::Material& material, const InstanceTextures& textures);
bool triangle_resolvable_in_lanes(const TriangleSetup& triangle);

// Writes lane i's shading inputs (surface_sample of its ray and surface) into packet lane
// first + i, for i < lanes.count. Lanes the rasterizer would cull must not be passed.
void resolve_triangle_lanes(const TriangleLanes& lanes, SurfacePacket& packet, size_t first);

}  // namespace specula::raytrace
