#include "profile/batching_comparison.h"

#include <algorithm>
#include <chrono>
#include <memory>

#include "core/measurement.h"
#include "render/scene_session.h"

namespace specula::profile {
namespace {

struct Samples {
  std::vector<double> draws, pipelines, bind_groups, textures, record_ms, gpu_ms, frame_ms;
};

}  // namespace

std::vector<StrategyResult> compare_batching(const gpu::Device& device, gpu::Queue& queue, const std::filesystem::path& scene,
                                             const ComparisonOptions& options) {
  const size_t n = options.strategies.size();
  std::vector<std::unique_ptr<render::SceneSession>> sessions;
  for (size_t s = 0; s < n; ++s)
    sessions.push_back(std::make_unique<render::SceneSession>(device, queue, scene,
                                                              render::SceneSessionOptions{options.width, options.height}));
  std::vector<Samples> samples(n);
  std::vector<StrategyResult> results(n);
  const uint64_t frames = std::max<uint64_t>(options.frames, 2);
  for (uint64_t f = 0; f < frames; ++f) {
    for (size_t s = 0; s < n; ++s) {
      render::RenderOptions o = options.base;
      o.read_back = false;
      render::apply_batching(options.strategies[s], o);
      const auto start = std::chrono::steady_clock::now();
      const render::RenderedFrame frame = sessions[s]->render(f, o);
      // render() returns after submitting; wait, so the frame's time includes the GPU's work.
      device.poll(true);
      const double frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      results[s].batching = options.strategies[s];
      results[s].atlas_pages = frame.stats.atlas_pages;
      results[s].atlas_bytes = frame.stats.atlas_bytes;
      if (f == 0) continue;
      double draws = 0, pipelines = 0, groups = 0, textures = 0, gpu = 0;
      for (const gpu::PassReport& p : frame.passes) {
        draws += p.counters.draw_calls;
        pipelines += p.counters.pipeline_binds;
        groups += p.counters.bind_group_binds;
        textures += p.counters.textures_bound;
        gpu += std::max(0.0, p.gpu_time_ms);
      }
      Samples& m = samples[s];
      m.draws.push_back(draws);
      m.pipelines.push_back(pipelines);
      m.bind_groups.push_back(groups);
      m.textures.push_back(textures);
      m.record_ms.push_back(frame.stats.cpu_probes_ms + frame.stats.cpu_record_ms);
      m.gpu_ms.push_back(gpu);
      m.frame_ms.push_back(frame_ms);
    }
    if (options.progress) options.progress("frame " + std::to_string(f + 1) + " of " + std::to_string(frames));
  }
  for (size_t s = 0; s < n; ++s) {
    const Samples& m = samples[s];
    StrategyResult& r = results[s];
    r.draws = median(m.draws);
    r.pipelines = median(m.pipelines);
    r.bind_groups = median(m.bind_groups);
    r.textures = median(m.textures);
    r.record_ms = median(m.record_ms);
    r.gpu_ms = median(m.gpu_ms);
    r.frame_ms = median(m.frame_ms);
  }
  return results;
}

}  // namespace specula::profile
