#pragma once
// Probes whose texels the ray tracer bakes on the frame's scene ("render": "traced",
// docs/probes.md, "Traced probes"): the render::ProbeTexelSource that `specula render`,
// `specula profile` and `specula evaluate` hand the renderer. A traced probe is exact up to the
// texel's one ray, and on lavapipe a small cube is traced in less time than it is rasterized.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "raytrace/bake_probe.h"
#include "raytrace/frame_tracer.h"
#include "render/probe_texel_source.h"

namespace specula::profile {

class TracedProbes final : public render::ProbeTexelSource {
 public:
  explicit TracedProbes(int threads = 0) : threads_(threads) {}

  // The tracer changes only when what it copies from the frame changed since the last call: a
  // transform (a draw's changed_tick), the number of draws, lights, projectors, the ambient term,
  // the environment, material factors. Then it is refit in place when the frame draws the same
  // primitives with the same textures under the same environment (FrameTracer::refit: the
  // top-level BVH recommitted, the rest kept), and built anew otherwise. A static scene builds its
  // BVH and loads its environment once. The rays of each probe's mapping and size are kept between
  // calls, and so is its map's memory.
  const envmap::EnvMap& probe_map(const frame::FrameData& frame, size_t probe) override;
  render::SceneUpdate last_scene_update() const override { return last_update_; }

 private:
  struct Baked {
    std::unique_ptr<raytrace::BakeRays> rays;
    envmap::EnvMap map;
  };
  int threads_ = 0;
  std::unique_ptr<raytrace::FrameTracer> tracer_;
  uint64_t scene_key_ = 0;
  render::SceneUpdate last_update_;
  std::map<std::string, Baked> probes_;
};

}  // namespace specula::profile
