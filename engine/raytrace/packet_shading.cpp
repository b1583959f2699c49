#include "raytrace/packet_shading.h"

#include <vector>

namespace specula::raytrace {

// Each defined by its own translation unit's inclusion of packet_shading_kernel.h.
namespace packet_kernel {
namespace lanes4 {
void shade_packet(const SurfacePacket&, std::span<const ShadingLight>, const glm::vec3&, std::span<glm::vec3>);
}
#if defined(__x86_64__)
namespace avx2 {
void shade_packet(const SurfacePacket&, std::span<const ShadingLight>, const glm::vec3&, std::span<glm::vec3>);
}
namespace avx512 {
void shade_packet(const SurfacePacket&, std::span<const ShadingLight>, const glm::vec3&, std::span<glm::vec3>);
}
#endif
}  // namespace packet_kernel

namespace {

std::vector<PacketShadingKernel> supported_kernels() {
  std::vector<PacketShadingKernel> out;
#if defined(__x86_64__)
  // Also true only where the operating system saves the wider registers (libgcc reads XCR0).
  __builtin_cpu_init();
  // GCC's avx512f target implies AVX2 (and FMA, which -ffp-contract=off keeps unused): a virtual
  // machine could report AVX-512F with AVX2 masked, so both are required.
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx2"))
    out.push_back({"avx512f", 16, packet_kernel::avx512::shade_packet});
  if (__builtin_cpu_supports("avx2")) out.push_back({"avx2", 8, packet_kernel::avx2::shade_packet});
  out.push_back({"sse2", 4, packet_kernel::lanes4::shade_packet});
#else
  out.push_back({"generic", 4, packet_kernel::lanes4::shade_packet});
#endif
  return out;
}

}  // namespace

void SurfacePacket::pad() {
  for (size_t lane = count; lane < kLanes; ++lane) set(lane, SurfaceSample{});
}

std::span<const PacketShadingKernel> packet_shading_kernels() {
  static const std::vector<PacketShadingKernel> kernels = supported_kernels();
  return kernels;
}

void shade_surface_packet(const SurfacePacket& p, std::span<const ShadingLight> lights, const glm::vec3& scene_ambient,
                          std::span<glm::vec3> out) {
  static const auto shade = packet_shading_kernels().front().shade;
  shade(p, lights, scene_ambient, out);
}

}  // namespace specula::raytrace
