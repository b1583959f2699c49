// On scenes/gallery.json (many materials in interleaved scene order), --sort state binds fewer
// bind groups and pipelines than --sort none in the same run, for the same draws. Times are
// measured by render_benchmark (label benchmark), not asserted here.
#include <gtest/gtest.h>

#include "gpu/gpu_test_fixture.h"
#include "render/scene_session.h"
#include "render_test_support.h"

namespace specula::render {
namespace {

class RenderSortState : public gpu::testing::GpuTest {};

TEST_F(RenderSortState, StateSortBindsLessThanSceneOrder) {
  SceneSession session(device, queue, testing::source_path("scenes/gallery.json"), {.width = 96, .height = 54});
  const RenderedFrame none = session.render(0, {.sort = SortMode::None, .read_back = false});
  const RenderedFrame state = session.render(0, {.sort = SortMode::State, .read_back = false});
  ASSERT_EQ(none.passes.size(), 1u);
  ASSERT_EQ(state.passes.size(), 1u);
  const gpu::PassCounters& n = none.passes[0].counters;
  const gpu::PassCounters& s = state.passes[0].counters;
  EXPECT_EQ(n.draw_calls, s.draw_calls);
  EXPECT_EQ(n.triangles, s.triangles);
  EXPECT_GT(state.stats.materials, 10u) << "gallery should have many materials";
  // Sorted: one bind per distinct material, plus the frame group, plus (gallery has mirrors that
  // read the distant environment) the one lookup group of bind group 2 and the one of bind group 3
  // (no second probe to blend in); and one per pipeline.
  EXPECT_EQ(s.bind_group_binds, state.stats.materials + 3);
  EXPECT_LT(s.bind_group_binds * 2, n.bind_group_binds);
  // One pipeline bind per pipeline at most: the camera's surface pipelines (face-culling and shader
  // variants, render/surface_pipelines.h) and the sky, so draws sharing a pipeline sort together.
  size_t camera_pipelines = 0;
  for (const SurfaceVariant& v : session.renderer().surface_variants()) camera_pipelines += v.pipelines.starts_with("camera");
  EXPECT_GT(camera_pipelines, 1u);
  EXPECT_LE(s.pipeline_binds, camera_pipelines + 1);
  EXPECT_LT(s.pipeline_binds, n.pipeline_binds);
  // The submit loop itself skips unchanged state, so the layer sees nothing redundant.
  EXPECT_EQ(s.redundant_bind_group_binds + s.redundant_pipeline_binds, 0u);
  EXPECT_EQ(n.redundant_bind_group_binds + n.redundant_pipeline_binds, 0u);
}

}  // namespace
}  // namespace specula::render
