#include "raytrace/packet_shading.h"

#include "raytrace/packet_kernels.h"

namespace specula::raytrace {

void SurfacePacket::pad() {
  for (size_t lane = count; lane < kLanes; ++lane) set(lane, SurfaceSample{});
}

void shade_surface_packet(const SurfacePacket& p, std::span<const ShadingLight> lights, const glm::vec3& scene_ambient,
                          std::span<glm::vec3> out) {
  active_packet_kernels().shade(p, lights, scene_ambient, out);
}

}  // namespace specula::raytrace
