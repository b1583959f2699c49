#include "raytrace/triangle_lanes.h"

#include "raytrace/packet_kernels.h"

namespace specula::raytrace {

bool material_resolvable_in_lanes(const scene::Material& material, const InstanceTextures& textures) {
  return material.alpha_mode != scene::AlphaMode::Mask && textures.normal == nullptr;
}

bool triangle_resolvable_in_lanes(const TriangleSetup& triangle) {
  return !triangle.plane.degenerate && triangle.front_normal != glm::vec3(0.0f);
}

uint32_t resolve_triangle_lanes(const TriangleLanes& lanes, SurfacePacket& packet) {
  return active_packet_kernels().resolve(lanes, packet);
}

}  // namespace specula::raytrace
