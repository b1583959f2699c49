// Frustum culling drops objects out of view, seen in the renderer's counter and in the GPU
// layer's draw count; the box test itself against planes of a known frustum.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "frame/frustum.h"
#include "gpu/gpu_test_fixture.h"
#include "render/forward_renderer.h"
#include "render_test_support.h"

namespace specula::render {
namespace {

TEST(RenderFrustum, BoxesInsideOutsideAndStraddling) {
  const frame::FrameData f = testing::frame_looking_at_origin(64, 64, 5.0f, 60.0f);
  const frame::Frustum frustum = frame::frustum_from_view_projection(f.camera.view_projection());
  EXPECT_TRUE(frame::intersects(frustum, {{-0.1f, -0.1f, -0.1f}, {0.1f, 0.1f, 0.1f}}));   // at the centre
  EXPECT_FALSE(frame::intersects(frustum, {{-0.1f, -0.1f, 6.0f}, {0.1f, 0.1f, 7.0f}}));    // behind the camera
  EXPECT_FALSE(frame::intersects(frustum, {{20.0f, -0.1f, -0.1f}, {21.0f, 0.1f, 0.1f}}));  // far right
  EXPECT_FALSE(frame::intersects(frustum, {{-0.1f, -0.1f, -200.0f}, {0.1f, 0.1f, -150.0f}}));  // beyond far
  EXPECT_TRUE(frame::intersects(frustum, {{2.5f, -0.1f, -0.1f}, {4.0f, 0.1f, 0.1f}}));     // straddles the right plane
}

class RenderCulling : public gpu::testing::GpuTest {};

TEST_F(RenderCulling, DropsObjectsOutOfViewByCounter) {
  frame::FrameData frame = testing::frame_looking_at_origin(32, 32, 3.0f, 60.0f);
  const auto quad = testing::quad_asset();
  frame.draws.push_back(testing::quad_item(quad, glm::mat4(1.0f), {1, 1, 1}));                                // visible
  frame.draws.push_back(testing::quad_item(quad, glm::translate(glm::mat4(1.0f), {0, 0, 10}), {1, 0, 0}));  // behind
  frame.draws.push_back(testing::quad_item(quad, glm::translate(glm::mat4(1.0f), {30, 0, 0}), {0, 1, 0}));  // right
  frame.draws.push_back(testing::quad_item(quad, glm::translate(glm::mat4(1.0f), {0, 1.5f, -1}), {0, 0, 1}));  // visible
  ForwardRenderer renderer(device, queue);
  const RenderedFrame culled = renderer.render(frame, {.read_back = false});
  EXPECT_EQ(culled.stats.draw_items, 4u);
  EXPECT_EQ(culled.stats.culled, 2u);
  EXPECT_EQ(culled.stats.drawn, 2u);
  ASSERT_EQ(culled.passes.size(), 1u);
  EXPECT_EQ(culled.passes[0].counters.draw_calls, 2u);
  EXPECT_EQ(culled.passes[0].counters.triangles, 4u);

  const RenderedFrame all = renderer.render(frame, {.frustum_culling = false, .read_back = false});
  EXPECT_EQ(all.stats.culled, 0u);
  EXPECT_EQ(all.passes[0].counters.draw_calls, 4u);
}

}  // namespace
}  // namespace specula::render
