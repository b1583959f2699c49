#pragma once
// shade_surface (lambert.h) for a whole packet of hits at once: the points in structure-of-arrays
// form, every light evaluated for as many lanes per instruction as the CPU has: 16 with AVX-512F,
// 8 with AVX2, else 4 (SSE2, which every x86-64 machine has; elsewhere the compiler's generic
// vectors), chosen once at run time, not by build flags, so that one binary runs on any x86-64
// machine. One kernel, packet_shading_kernel.h, is compiled for each (packet_kernels.h). Each
// lane's value is shade_surface's for that lane, to the bit: the same operations in the same order (IEEE
// arithmetic and square roots are exact per lane in every instruction set; the raytrace library
// is built with -ffp-contract=off so that neither side fuses a multiply-add the other does not),
// with the branches of the scalar code turned into selects. tests/raytrace/packet_bake_test.cpp
// holds every kernel the CPU can run to shade_surface.
#include <glm/glm.hpp>

#include <cstddef>
#include <span>

#include "raytrace/lambert.h"
#include "raytrace/trace_scene.h"

namespace specula::raytrace {

// Up to kCoherentRays surface points, one per lane. Every lane below `count` must be set (a lane
// whose value is not wanted may hold any sample); left uninitialised on construction, since
// zeroing all of it per packet cost more than filling it. Each array is one AVX-512 vector.
struct SurfacePacket {
  static constexpr size_t kLanes = kCoherentRays;
  alignas(64) float px[kLanes], py[kLanes], pz[kLanes];    // position
  alignas(64) float nx[kLanes], ny[kLanes], nz[kLanes];    // unit normal, on the viewer's side
  alignas(64) float vx[kLanes], vy[kLanes], vz[kLanes];    // unit, towards the viewer
  alignas(64) float br[kLanes], bg[kLanes], bb[kLanes];    // base colour, linear
  alignas(64) float er[kLanes], eg[kLanes], eb[kLanes];    // emissive radiance
  alignas(64) float metallic[kLanes], roughness[kLanes], occlusion[kLanes];
  size_t count = 0;

  // Writes lane `lane` (count is the caller's to set). Inline: the caller's sample is built in
  // registers and stored straight into the lanes, not written to the stack, read back and
  // scattered by a call per lane.
  void set(size_t lane, const SurfaceSample& s) {
    px[lane] = s.position.x, py[lane] = s.position.y, pz[lane] = s.position.z;
    nx[lane] = s.normal.x, ny[lane] = s.normal.y, nz[lane] = s.normal.z;
    vx[lane] = s.to_viewer.x, vy[lane] = s.to_viewer.y, vz[lane] = s.to_viewer.z;
    br[lane] = s.base_color.r, bg[lane] = s.base_color.g, bb[lane] = s.base_color.b;
    er[lane] = s.emissive.r, eg[lane] = s.emissive.g, eb[lane] = s.emissive.b;
    metallic[lane] = s.metallic, roughness[lane] = s.roughness, occlusion[lane] = s.occlusion;
  }
  // Fills the lanes from `count` to kLanes with a default sample, so that a kernel of any width
  // reads defined values in its last vector.
  void pad();
};

// out[i] = shade_surface(lane i, lights, scene_ambient) for i < packet.count, by the widest of
// packet_kernels() (packet_kernels.h). The packet must be padded (SurfacePacket::pad).
void shade_surface_packet(const SurfacePacket& packet, std::span<const ShadingLight> lights, const glm::vec3& scene_ambient,
                          std::span<glm::vec3> out);

}  // namespace specula::raytrace
