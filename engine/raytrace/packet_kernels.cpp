#include "raytrace/packet_kernels.h"

#include <vector>

namespace specula::raytrace {

// Each defined by its own translation unit's inclusion of the kernels (packet_kernels_*.cpp).
namespace packet_kernel {
#define SPECULA_DECLARE_PACKET_KERNELS(ns)                                                                   \
  namespace ns {                                                                                             \
  void shade_packet(const SurfacePacket&, std::span<const ShadingLight>, const glm::vec3&, std::span<glm::vec3>); \
  uint32_t resolve_lanes(const TriangleLanes&, SurfacePacket&);                                              \
  }
SPECULA_DECLARE_PACKET_KERNELS(lanes4)
#if defined(__x86_64__)
SPECULA_DECLARE_PACKET_KERNELS(avx2)
SPECULA_DECLARE_PACKET_KERNELS(avx512)
#endif
#undef SPECULA_DECLARE_PACKET_KERNELS
}  // namespace packet_kernel

namespace {

std::vector<PacketKernels> supported_kernels() {
  using namespace packet_kernel;
  std::vector<PacketKernels> out;
#if defined(__x86_64__)
  // Also true only where the operating system saves the wider registers (libgcc reads XCR0).
  __builtin_cpu_init();
  // GCC's avx512f target implies AVX2 (and FMA, which -ffp-contract=off keeps unused): a virtual
  // machine could report AVX-512F with AVX2 masked, so both are required.
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx2"))
    out.push_back({"avx512f", 16, avx512::shade_packet, avx512::resolve_lanes});
  if (__builtin_cpu_supports("avx2")) out.push_back({"avx2", 8, avx2::shade_packet, avx2::resolve_lanes});
  out.push_back({"sse2", 4, lanes4::shade_packet, lanes4::resolve_lanes});
#else
  out.push_back({"generic", 4, lanes4::shade_packet, lanes4::resolve_lanes});
#endif
  return out;
}

}  // namespace

std::span<const PacketKernels> packet_kernels() {
  static const std::vector<PacketKernels> kernels = supported_kernels();
  return kernels;
}

namespace packet_kernels_detail {
std::atomic<const PacketKernels*> active{&packet_kernels().front()};
}  // namespace packet_kernels_detail

const PacketKernels& use_packet_kernels(const PacketKernels& kernels) {
  return *packet_kernels_detail::active.exchange(&kernels);
}

}  // namespace specula::raytrace
