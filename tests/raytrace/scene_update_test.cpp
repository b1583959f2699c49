// Moving instances updates the top-level BVH in place; changing what is drawn rebuilds.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "raytrace/trace_scene.h"
#include "test_scenes.h"

namespace specula::raytrace {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// One asset for every frame: frames of one scene share their imported assets (frame::AssetCache).
const std::shared_ptr<scene::ImportedScene>& quad_asset() {
  static const auto asset = test::asset_from_mesh(test::make_quad(1.0f));
  return asset;
}

frame::FrameData two_quads(float offset) {
  frame::FrameData frame;
  const auto& quad = quad_asset();
  frame.draws.push_back(test::draw_of(quad, glm::translate(glm::mat4(1.0f), {offset, 0, 0}), {1, 1, 1}));
  frame.draws.push_back(test::draw_of(quad, glm::translate(glm::mat4(1.0f), {0, 0, 10}), {1, 1, 1}));
  return frame;
}

TEST(RaytraceSceneUpdate, InstancesShareOneBvhPerPrimitiveAndHitsNameTheirDrawItem) {
  const TraceScene scene(two_quads(0.0f));
  EXPECT_EQ(scene.distinct_primitive_count(), 1u);
  EXPECT_EQ(scene.triangle_count(), 4u);
  const auto a = scene.intersect({0.5f, 3, 0.5f}, {0, -1, 0}, 0, kInf);
  const auto b = scene.intersect({0.5f, 3, 10.5f}, {0, -1, 0}, 0, kInf);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->instance, 0u);
  EXPECT_EQ(b->instance, 1u);
  EXPECT_NEAR(a->t, 3.0f, 1e-6f);
}

TEST(RaytraceSceneUpdate, MovingAnInstanceUpdatesInPlaceAndRaysSeeTheNewPosition) {
  TraceScene scene(two_quads(0.0f));
  EXPECT_FALSE(scene.intersect({5.5f, 3, 0}, {0, -1, 0}, 0, kInf));
  const UpdateCost cost = scene.update(two_quads(5.0f));
  EXPECT_FALSE(cost.rebuilt);
  EXPECT_EQ(cost.moved_instances, 1u);
  const auto hit = scene.intersect({5.5f, 3, 0}, {0, -1, 0}, 0, kInf);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->instance, 0u);
  EXPECT_FALSE(scene.intersect({0.5f, 3, 0}, {0, -1, 0}, 0, kInf));
  EXPECT_EQ(scene.update(two_quads(5.0f)).moved_instances, 0u);
}

TEST(RaytraceSceneUpdate, DrawingSomethingElseRebuilds) {
  TraceScene scene(two_quads(0.0f));
  frame::FrameData more = two_quads(0.0f);
  more.draws.push_back(test::draw_of(test::asset_from_mesh(frame::make_cube()), glm::mat4(1.0f), {1, 1, 1}));
  const UpdateCost cost = scene.update(more);
  EXPECT_TRUE(cost.rebuilt);
  EXPECT_EQ(scene.distinct_primitive_count(), 2u);
  EXPECT_EQ(scene.instance_count(), 3u);
}

}  // namespace
}  // namespace specula::raytrace
