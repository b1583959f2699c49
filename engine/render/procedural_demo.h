#pragma once
// The built-in demo scene, rendered until scene files drive the renderer: a lit, textured cube
// on a checker floor beside a mirror sphere. Each frame first renders the sphere's environment
// (sky, cube, floor) into a cube map from the sphere's centre with one multiview pass, then the
// camera view, where the sphere reflects r = v - 2 (n.v) n looked up in that cube map.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "gpu/device.h"
#include "gpu/pass_counters.h"
#include "gpu/queue.h"

namespace specula::render {

struct DemoOptions {
  uint32_t width = 960;
  uint32_t height = 540;
  uint32_t environment_size = 256;  // texels per cube face
  float time_seconds = 0.6f;        // the cube turns at 0.5 rad/s
  uint32_t sphere_rings = 48;       // tessellation of the mirror and sky spheres (2x segments);
                                    // benchmarks raise it to load the rasterizer
};

struct DemoFrame {
  uint32_t width = 0, height = 0;
  std::vector<std::byte> rgba;            // sRGB-encoded RGBA8, top row first
  std::vector<gpu::PassReport> passes;    // environment pass, then main pass
};

// Creates every GPU resource once; render() records, submits and reads back one frame, so a
// loop of render() calls measures steady-state frames (tools/specula/cmd_bench_malloc.cpp).
class ProceduralDemo {
 public:
  ProceduralDemo(const gpu::Device& device, gpu::Queue& queue, const DemoOptions& options);
  ~ProceduralDemo();
  ProceduralDemo(const ProceduralDemo&) = delete;
  ProceduralDemo& operator=(const ProceduralDemo&) = delete;

  DemoFrame render(float time_seconds);

 private:
  struct Resources;
  std::unique_ptr<Resources> r_;
};

// One frame at options.time_seconds.
DemoFrame render_procedural_demo(const gpu::Device& device, gpu::Queue& queue, const DemoOptions& options);

}  // namespace specula::render
