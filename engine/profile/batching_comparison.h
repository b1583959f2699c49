#pragma once
// `specula profile --compare` (docs/atlases.md): every batching strategy (render/batching.h)
// renders the same frames of one scene, each with its own renderer, frames interleaved (frame f
// of every strategy before frame f + 1 of any) so that a shared machine's load falls on all of
// them alike. Per strategy, the median over the frames after the first of: draw calls, pipeline
// binds, bind-group binds and distinct textures bound, summed over every pass of a frame (probe
// passes too); CPU recording time (probes and record stages); GPU time; and the whole render()
// call. Frame 0 is left out: it uploads, compiles and builds the atlas.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gpu/device.h"
#include "gpu/queue.h"
#include "render/batching.h"
#include "render/forward_renderer.h"

namespace specula::profile {

struct StrategyResult {
  render::Batching batching = render::Batching::None;
  double draws = 0, pipelines = 0, bind_groups = 0, textures = 0;  // per frame, every pass
  double record_ms = 0, gpu_ms = 0, frame_ms = 0;                  // per frame, medians
  uint32_t atlas_pages = 0;
  uint64_t atlas_bytes = 0;
};

struct ComparisonOptions {
  uint64_t frames = 10;  // frame 0 and frames 1 .. frames - 1 measured (at least 2)
  uint32_t width = 960, height = 540;
  render::RenderOptions base;  // probe options; sort and material binding are set per strategy
  std::vector<render::Batching> strategies{render::Batching::None, render::Batching::Sorted, render::Batching::Atlas};
  std::function<void(const std::string&)> progress;  // one line per frame
};

std::vector<StrategyResult> compare_batching(const gpu::Device& device, gpu::Queue& queue,
                                             const std::filesystem::path& scene, const ComparisonOptions& options);

}  // namespace specula::profile
