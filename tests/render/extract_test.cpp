// Extract of a small scene: draw counts per instanced node or whole scene, world transforms
// through a parent chain, material overrides, lights, camera, and animation written back first.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "core/error.h"
#include "frame/animation_system.h"
#include "frame/extract.h"
#include "render_test_support.h"
#include "scene/scene_file.h"

namespace specula::render {
namespace {

scene::LoadedScene small_scene() {
  const std::string assets = testing::source_path("scenes/assets").string();
  const std::string text = fmt::format(R"({{
  "assets": {{"gltf": {{"box": "{0}/box.gltf", "room": "{0}/room.gltf"}}}},
  "entities": [
    {{"name": "cam", "transform": {{"translation": [0, 1, 5]}}, "camera": {{"fov_y_degrees": 50}}}},
    {{"name": "a", "transform": {{"translation": [1, 0, 0]}}}},
    {{"name": "b", "transform": {{"translation": [0, 2, 0], "rotation": [0, 0.7071068, 0, 0.7071068], "parent": "a"}}}},
    {{"name": "c", "transform": {{"translation": [0, 0, 3], "parent": "b"}}, "mesh": {{"asset": "box"}},
     "material_override": {{"base_color": [0.1, 0.2, 0.3, 1], "reflective": {{"reflectivity": 0.5}}}}}},
    {{"name": "room", "mesh": {{"asset": "room"}}}},
    {{"name": "floor_only", "mesh": {{"asset": "room", "node": "floor"}}}},
    {{"name": "lamp", "transform": {{"translation": [0, 2.9, 0]}}, "light": {{"type": "point", "intensity": 10}}}},
    {{"name": "mover", "transform": {{"translation": [0, 0, 0]}},
     "animation": {{"keyframes": [{{"time": 0, "translation": [0, 0, 0]}}, {{"time": 2, "translation": [4, 0, 0]}}]}}}}
  ]
}})", assets);
  return scene::load_scene_text(text, testing::source_path("tests/render/small.json"));
}

TEST(RenderExtract, CountsDrawsPerNodeAndWholeScene) {
  scene::LoadedScene s = small_scene();
  frame::AssetCache assets;
  const frame::FrameData f = frame::extract_frame(s.world, s.description, assets, {.width = 200, .height = 100});
  // box: 1 primitive; room: 6 walls; the floor node alone: 1.
  ASSERT_EQ(f.draws.size(), 8u);
  EXPECT_EQ(assets.size(), 2u);  // room imported once for two entities
  EXPECT_EQ(f.draws[1].asset, f.draws[7].asset);
  EXPECT_EQ(f.lights.size(), 1u);
  EXPECT_FLOAT_EQ(f.camera.aspect, 2.0f);
  EXPECT_FLOAT_EQ(f.camera.position.z, 5.0f);
}

TEST(RenderExtract, WorldTransformsGoThroughTheParentChain) {
  scene::LoadedScene s = small_scene();
  frame::AssetCache assets;
  const frame::FrameData f = frame::extract_frame(s.world, s.description, assets, {});
  // a (1,0,0) * b (0,2,0) turned 90 degrees about +y * c (0,0,3): +z becomes +x, so (4, 2, 0).
  const glm::vec3 origin = glm::vec3(f.draws[0].world[3]);
  EXPECT_NEAR(origin.x, 4.0f, 1e-5f);
  EXPECT_NEAR(origin.y, 2.0f, 1e-5f);
  EXPECT_NEAR(origin.z, 0.0f, 1e-5f);
  // The unit box's world bounds are centred there (a 90 degree turn keeps it axis aligned).
  EXPECT_NEAR(f.draws[0].world_bounds.min.x, 3.5f, 1e-5f);
  EXPECT_NEAR(f.draws[0].world_bounds.max.y, 2.5f, 1e-5f);
  EXPECT_EQ(f.draws[0].material.base_color_factor, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
  ASSERT_TRUE(f.draws[0].reflective);
  EXPECT_FLOAT_EQ(f.draws[0].reflective->reflectivity, 0.5f);
  EXPECT_EQ(f.draws[0].probe, -1);
  // The room's red wall keeps its glTF material.
  EXPECT_EQ(f.draws[3].material.name, "red wall");
  EXPECT_FALSE(f.draws[3].reflective);
}

TEST(RenderExtract, AnimationIsAppliedBeforeExtract) {
  scene::LoadedScene s = small_scene();
  EXPECT_EQ(frame::apply_animation(s.world, 1.0f), 1u);
  const auto& t = s.world.get<scene::Transform>(scene::find_entity(s.world, "mover"));
  EXPECT_NEAR(t.translation.x, 2.0f, 1e-6f);
  frame::apply_animation(s.world, 10.0f);  // held at the last key (no loop)
  EXPECT_NEAR(s.world.get<scene::Transform>(scene::find_entity(s.world, "mover")).translation.x, 4.0f, 1e-6f);
}

TEST(RenderExtract, LoopingAnimationWraps) {
  scene::Animation a{.keyframes = {{0.0f, {0, 0, 0}}, {2.0f, {4, 0, 0}}}, .loop = true};
  EXPECT_NEAR(frame::sample_animation(a, 3.0f).translation.x, 2.0f, 1e-5f);
  EXPECT_NEAR(frame::sample_animation(a, 0.5f).translation.x, 1.0f, 1e-5f);
}

TEST(RenderExtract, UnknownCameraIsAnInputError) {
  scene::LoadedScene s = small_scene();
  frame::AssetCache assets;
  EXPECT_THROW(frame::extract_frame(s.world, s.description, assets, {.camera = "nope"}), InputError);
}

}  // namespace
}  // namespace specula::render
