#pragma once
// The surfaces of a packet's lanes that hit one triangle of one instance, resolved together: what
// surface_geometry and sample_material compute for one ray, computed for as many lanes per
// instruction as the CPU has (packet_kernels.h: 16 with AVX-512F, one vector per packet field)
// from the packet's lanes (ray_lanes.h), and written straight into the SurfacePacket the lights
// are shaded from, each lane in its own place.
// A bake's tile mostly hits one triangle (a wall, a floor), so the triangle's setup, material and
// textures are looked up once, and each lane's chain of dependent operations (the interpolated
// normal's square root and division, the footprint's three plane intersections, each texture's uv
// and rho^2, its mip levels and bilinear coordinates) runs beside its neighbours' instead of after
// them. Only each lane's log2 and texture taps stay one lane at a time (texture_lanes_kernel.h).
//
// Every lane gets the bits surface_geometry and sample_material give its ray: the same operations
// in the same order (glm's dot sums x, y, then z; a vector over a scalar divides each component),
// which tests/raytrace/packet_bake_test.cpp holds against the ray-by-ray bake.
#include <cstddef>
#include <cstdint>

#include "raytrace/packet_shading.h"
#include "raytrace/ray_lanes.h"
#include "raytrace/surface_hit.h"

namespace specula::raytrace {

// The lanes of a packet that hit one triangle of one instance; the pointers stay valid for the call.
struct TriangleLanes {
  const TriangleSetup* triangle = nullptr;
  const scene::Material* material = nullptr;
  const InstanceTextures* textures = nullptr;
  const RayLanes* rays = nullptr;               // unit directions
  const FootprintLanes* footprints = nullptr;
  const HitLanes* hits = nullptr;
  uint32_t lanes = 0;       // bit i: lane i hit the triangle
  bool cull_back = false;   // the instance's faces are single-sided (TraceInstance::culling)
};

// Whether resolve_triangle_lanes computes what first_visible would for a hit on this instance:
// no alpha cut-out (which may pass the ray through) and no normal texture (its tangent frame is
// left to the one-ray path). The triangle must also have a plane (triangle_resolvable_in_lanes).
bool material_resolvable_in_lanes(const scene::Material& material, const InstanceTextures& textures);
bool triangle_resolvable_in_lanes(const TriangleSetup& triangle);

// Writes each lane i's shading inputs (surface_sample of its ray and surface) into packet lane i,
// and returns the lanes it wrote: every lane of lanes.lanes but those that see a culled back face,
// which the rasterizer does not draw (the caller passes them on, as first_visible does). Other
// lanes of the packet are left as they are.
uint32_t resolve_triangle_lanes(const TriangleLanes& lanes, SurfacePacket& packet);

}  // namespace specula::raytrace
