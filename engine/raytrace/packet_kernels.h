#pragma once
// The packet kernels (the lights of shade_surface_packet, packet_shading.h; the resolve of
// resolve_triangle_lanes, triangle_lanes.h) as compiled for each instruction set: 16 lanes per
// instruction with AVX-512F, 8 with AVX2, else 4 (SSE2, which every x86-64 machine has;
// elsewhere the compiler's generic vectors). The widest the CPU runs is chosen once at run time,
// not by build flags, so that one binary runs on any x86-64 machine. One source per kernel
// (packet_shading_kernel.h, triangle_lanes_kernel.h) is compiled for each width by
// packet_kernels_*.cpp.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>

#include "raytrace/packet_shading.h"
#include "raytrace/triangle_lanes.h"

namespace specula::raytrace {

// The kernels of one instruction set `name` ("avx512f", "avx2", "sse2"; "generic" off x86),
// `width` lanes per instruction, each with the contract of the function it stands for.
struct PacketKernels {
  const char* name;
  size_t width;
  void (*shade)(const SurfacePacket& packet, std::span<const ShadingLight> lights, const glm::vec3& scene_ambient,
                std::span<glm::vec3> out);                                      // shade_surface_packet
  uint32_t (*resolve)(const TriangleLanes& lanes, SurfacePacket& packet);  // resolve_triangle_lanes
};

// The kernels this CPU can run, widest first (never empty: the baseline runs anywhere), so that
// tests can hold each of them to the scalar code, not only the ones the bake runs.
std::span<const PacketKernels> packet_kernels();

namespace packet_kernels_detail {
extern std::atomic<const PacketKernels*> active;  // the widest of packet_kernels() from start-up
}  // namespace packet_kernels_detail

// The kernels shade_surface_packet and resolve_triangle_lanes run: the widest, unless
// use_packet_kernels chose others. Inline, one load: it is called for every packet.
inline const PacketKernels& active_packet_kernels() {
  return *packet_kernels_detail::active.load(std::memory_order_relaxed);
}
// Makes `kernels` (one of packet_kernels()) the ones that run, and returns those it replaces: for
// tests that hold every kernel's bake to the ray-by-ray bake, not only the widest one's.
const PacketKernels& use_packet_kernels(const PacketKernels& kernels);

}  // namespace specula::raytrace
