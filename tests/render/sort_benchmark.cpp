// Benchmark (ctest -L benchmark): frames of scenes/gallery.json with --sort none and --sort state
// alternated in one process; prints the median CPU record and GPU pass times of each.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "gpu/gpu_test_fixture.h"
#include "render/scene_session.h"
#include "render_test_support.h"

namespace specula::render {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

class RenderSortBenchmark : public gpu::testing::GpuTest {};

TEST_F(RenderSortBenchmark, NoneAgainstState) {
  SceneSession session(device, queue, testing::source_path("scenes/gallery.json"), {.width = 320, .height = 180});
  std::vector<double> record[2], gpu_ms[2];
  uint32_t binds[2] = {0, 0};
  for (int i = 0; i < 2; ++i) session.render(0, {.read_back = false});  // warm up: uploads, pipelines
  for (int round = 0; round < 15; ++round)
    for (int mode = 0; mode < 2; ++mode) {
      const RenderedFrame f = session.render(0, {.sort = mode == 0 ? SortMode::None : SortMode::State, .read_back = false});
      record[mode].push_back(f.stats.cpu_record_ms);
      gpu_ms[mode].push_back(f.passes[0].gpu_time_ms);
      binds[mode] = f.passes[0].counters.bind_group_binds + f.passes[0].counters.pipeline_binds;
    }
  for (int mode = 0; mode < 2; ++mode)
    fmt::print("sort {:5}: binds {:4}, median cpu record {:.3f} ms, median gpu pass {:.3f} ms\n",
               mode == 0 ? "none" : "state", binds[mode], median(record[mode]), median(gpu_ms[mode]));
  EXPECT_LT(binds[1], binds[0]);
}

}  // namespace
}  // namespace specula::render
