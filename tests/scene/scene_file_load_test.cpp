// Loading the full example scene: every component lands on the right entity with the values the
// file gives (tests/scene/data/scene_files/full.json).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/scene_file.h"

namespace specula::scene {
namespace {

const std::filesystem::path kDataDir = std::filesystem::path(SPECULA_SOURCE_DIR) / "tests/scene/data/scene_files";

class SceneFileLoad : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new LoadedScene(load_scene(kDataDir / "full.json")); }
  static void TearDownTestSuite() { delete scene_; }
  static ecs::Entity entity(std::string_view name) {
    const ecs::Entity e = find_entity(scene_->world, name);
    EXPECT_FALSE(e.is_null()) << name;
    return e;
  }
  static const ecs::World& world() { return scene_->world; }
  static LoadedScene* scene_;
};
LoadedScene* SceneFileLoad::scene_ = nullptr;

TEST_F(SceneFileLoad, SpawnsOneEntityPerFileEntryInFileOrder) {
  const auto entities = world().entities();
  ASSERT_EQ(entities.size(), 12u);
  EXPECT_EQ(world().get<Name>(entities.front()).value, "sky");
  EXPECT_EQ(world().get<Name>(entities.back()).value, "map_projector");
}

TEST_F(SceneFileLoad, AssetsResolveAgainstTheSceneFile) {
  const auto& assets = scene_->description.assets;
  ASSERT_EQ(assets.size(), 3u);
  const auto base = std::filesystem::absolute(kDataDir).lexically_normal();
  EXPECT_EQ(assets.at("triangle").kind, AssetKind::Gltf);
  EXPECT_EQ(assets.at("triangle").path, base / "models/triangle.gltf");
  EXPECT_EQ(assets.at("sky").kind, AssetKind::Image);
  EXPECT_EQ(world().get<MeshInstance>(entity("room")).asset_path, base / "models/triangle.gltf");
  EXPECT_EQ(world().get<Environment>(entity("sky")).image_path, base / "images/sky.png");
  EXPECT_EQ(world().get<Projector>(entity("slide_projector")).texture_path, base / "images/slide.png");
}

TEST_F(SceneFileLoad, SettingsAreInTheDescription) {
  EXPECT_EQ(scene_->description.settings.ambient, glm::vec3(0.03f, 0.03f, 0.04f));
  EXPECT_EQ(scene_->description.settings.camera, "main_camera");
  EXPECT_EQ(scene_->description.settings.textures,
            (TextureSettings{.compression = TextureCompression::Auto, .psnr_db = 38.0f, .quality = TextureQuality::Fast}));
}

TEST_F(SceneFileLoad, RenderCameraIsTheSettingsCameraElseTheFirst) {
  EXPECT_EQ(render_camera(*scene_), entity("main_camera"));
  LoadedScene without_setting = load_scene(kDataDir / "full.json");
  without_setting.description.settings.camera.clear();
  EXPECT_EQ(render_camera(without_setting), entity("main_camera"));  // the first one in the file
  without_setting.description.settings.camera = "side_camera";
  EXPECT_EQ(render_camera(without_setting), entity("side_camera"));
}

TEST_F(SceneFileLoad, TransformsResolveParentsAndUniformScale) {
  const auto& room = world().get<Transform>(entity("room"));
  EXPECT_EQ(room.scale, glm::vec3(2.0f));
  EXPECT_TRUE(room.parent.is_null());
  const auto& ball = world().get<Transform>(entity("mirror_ball"));
  EXPECT_EQ(ball.parent, entity("room"));
  EXPECT_EQ(ball.translation, glm::vec3(0, 1, 0));
  EXPECT_EQ(ball.rotation, glm::quat(1, 0, 0, 0));  // default: identity
  const auto& side = world().get<Transform>(entity("side_camera"));
  EXPECT_FLOAT_EQ(side.rotation.y, 0.7071068f);  // file order x, y, z, w
  EXPECT_FLOAT_EQ(side.rotation.w, 0.7071068f);
  EXPECT_FALSE(world().has<Transform>(entity("sky")));
}

TEST_F(SceneFileLoad, MeshInstanceNamesANodeOrTheWholeScene) {
  EXPECT_EQ(world().get<MeshInstance>(entity("mirror_ball")).node, "Triangle");
  EXPECT_EQ(world().get<MeshInstance>(entity("room")).node, "");
  EXPECT_FALSE(world().get<MeshInstance>(entity("mirror_ball")).lights);  // the file's KHR_lights_punctual lights off
  EXPECT_TRUE(world().get<MeshInstance>(entity("room")).lights);
}

TEST_F(SceneFileLoad, ReflectiveOverrideReadsItsProbe) {
  const auto& m = world().get<MaterialOverride>(entity("mirror_ball"));
  ASSERT_TRUE(m.reflective.has_value());
  EXPECT_FLOAT_EQ(m.reflective->reflectivity, 0.9f);
  EXPECT_EQ(m.reflective->probe, entity("room_probe"));
  EXPECT_TRUE(m.reflective->box_parallax);
  EXPECT_EQ(m.metallic, 1.0f);
  EXPECT_FALSE(m.emissive.has_value());
  EXPECT_FALSE(world().get<MaterialOverride>(entity("moving_box")).reflective.has_value());
}

TEST_F(SceneFileLoad, CamerasKeepAutoAspect) {
  const auto& main = world().get<PerspectiveCamera>(entity("main_camera"));
  EXPECT_EQ(main.fov_y_degrees, 50.0f);
  EXPECT_FALSE(main.aspect.has_value());
  EXPECT_EQ(main.far, 100.0f);
  const auto& side = world().get<PerspectiveCamera>(entity("side_camera"));
  EXPECT_FLOAT_EQ(*side.aspect, 1.7777778f);
  EXPECT_EQ(side.near, PerspectiveCamera{}.near);
}

TEST_F(SceneFileLoad, LightsOfEachType) {
  const auto& point = world().get<Light>(entity("ceiling_light"));
  EXPECT_EQ(point.type, LightType::Point);
  EXPECT_EQ(point.range, 10.0f);
  EXPECT_EQ(point.color, glm::vec3(1, 0.95f, 0.9f));
  const auto& sun = world().get<Light>(entity("sun"));
  EXPECT_EQ(sun.type, LightType::Directional);
  EXPECT_FALSE(sun.range.has_value());
  const auto& spot = world().get<Light>(entity("spot"));
  EXPECT_EQ(spot.type, LightType::Spot);
  EXPECT_EQ(spot.inner_cone_degrees, 15.0f);
  EXPECT_EQ(spot.outer_cone_degrees, 30.0f);
}

TEST_F(SceneFileLoad, EnvironmentAndProbe) {
  const auto& env = world().get<Environment>(entity("sky"));
  EXPECT_EQ(env.mapping, envmap::Mapping::Equirect);
  EXPECT_EQ(env.intensity, 1.5f);
  const auto& probe = world().get<EnvironmentProbe>(entity("room_probe"));
  EXPECT_EQ(probe.mapping, envmap::Mapping::Cube);
  EXPECT_EQ(probe.size, 128);
  EXPECT_EQ(probe.update.kind, ProbeUpdate::TimeSliced);
  EXPECT_EQ(probe.update.faces_per_frame, 2);
  ASSERT_TRUE(probe.parallax_box.has_value());
  EXPECT_EQ(probe.parallax_box->max, glm::vec3(2, 3, 2));
  ASSERT_TRUE(probe.influence_box.has_value());
  EXPECT_EQ(probe.influence_box->min, glm::vec3(-2.5f, -0.5f, -2.5f));
}

TEST_F(SceneFileLoad, PerspectiveAndOrthographicProjectors) {
  const auto& slide = world().get<Projector>(entity("slide_projector"));
  EXPECT_EQ(slide.projection, ProjectionKind::Perspective);
  EXPECT_EQ(slide.fov_y_degrees, 30.0f);
  EXPECT_EQ(slide.anti_projection, AntiProjection::Frustum);
  EXPECT_FLOAT_EQ(slide.soft_edge, 0.1f);
  const auto& map = world().get<Projector>(entity("map_projector"));
  EXPECT_EQ(map.projection, ProjectionKind::Orthographic);
  EXPECT_EQ(map.orthographic_size, 4.0f);
  EXPECT_EQ(map.anti_projection, AntiProjection::Reject);
  EXPECT_EQ(map.aspect, Projector{}.aspect);
}

TEST_F(SceneFileLoad, KeyframesDefaultToTheTransform) {
  const auto& a = world().get<Animation>(entity("moving_box"));
  EXPECT_TRUE(a.loop);
  ASSERT_EQ(a.keyframes.size(), 3u);
  EXPECT_EQ(a.keyframes[1].time_seconds, 2.0f);
  EXPECT_EQ(a.keyframes[1].translation, glm::vec3(-1, 0.5f, 0));
  EXPECT_EQ(a.keyframes[1].rotation, glm::quat(0, 0, 1, 0));  // glm order w, x, y, z
  // The last key gives neither, so it takes the entity's Transform.
  EXPECT_EQ(a.keyframes[2].translation, glm::vec3(1, 0.5f, 0));
  EXPECT_EQ(a.keyframes[2].rotation, glm::quat(1, 0, 0, 0));
}

TEST(SceneFileDocs, ExampleInTheFormatDocGivesTheSameWorldAsTheTestScene) {
  std::ifstream in(std::filesystem::path(SPECULA_SOURCE_DIR) / "docs/scene-format.md");
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const auto start = text.find("```json\n");
  ASSERT_NE(start, std::string::npos);
  const auto end = text.find("```", start + 8);
  ASSERT_NE(end, std::string::npos);
  // Resolved against the test data, where the example's assets are.
  const auto path = kDataDir / "full.json";
  const LoadedScene from_doc = load_scene_text(text.substr(start + 8, end - start - 8), path);
  const LoadedScene from_file = load_scene(path);
  // The saved text is deterministic and covers every component, so equal text means equal worlds.
  EXPECT_EQ(scene_to_json(from_doc.world, from_doc.description, path),
            scene_to_json(from_file.world, from_file.description, path));
}

}  // namespace
}  // namespace specula::scene
