// Traced probes on a scene whose objects move (names TracedProbes*): the tracer is refit in place,
// not rebuilt, and the map it bakes is the one a tracer built from scratch for that frame bakes.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

#include "profile/traced_probes.h"
#include "raytrace/test_scenes.h"

namespace specula::profile {
namespace {

using render::SceneUpdate;

// Frames of one scene share their imported assets (frame::AssetCache).
const std::shared_ptr<scene::ImportedScene>& floor_asset() {
  static const auto asset = raytrace::test::asset_from_mesh(raytrace::test::make_quad(4.0f));
  return asset;
}
const std::shared_ptr<scene::ImportedScene>& box_asset() {
  static const auto asset = raytrace::test::asset_from_mesh(frame::make_cube());
  return asset;
}

// A lit floor under a probe, and a glowing box beside the probe at x = box_x, stamped as moved at
// `tick`. The box floats clear of the floor, so no ray meets two instances at one distance.
frame::FrameData box_scene(float box_x, uint64_t tick, const glm::vec3& box_color = {0.8f, 0.2f, 0.1f}) {
  frame::FrameData frame;
  frame.draws.push_back(raytrace::test::draw_of(floor_asset(), glm::translate(glm::mat4(1.0f), {0, -1, 0}), {0.6f, 0.6f, 0.6f}));
  frame.draws.push_back(raytrace::test::draw_of(box_asset(), glm::translate(glm::mat4(1.0f), {box_x, 0.2f, 1.5f}),
                                                box_color, 0.5f * box_color));
  frame.draws[1].changed_tick = tick;
  frame.ambient = glm::vec3(0.2f);
  frame::LightData light;
  light.position = {0, 3, 0};
  light.light.color = {1, 1, 1};
  light.light.intensity = 20.0f;
  light.light.type = scene::LightType::Point;
  frame.lights.push_back(light);
  frame::ProbeData probe;
  probe.name = "centre";
  probe.probe.mapping = envmap::Mapping::Cube;
  probe.probe.size = 16;
  probe.probe.render = scene::ProbeRender::Traced;
  frame.probes.push_back(probe);
  return frame;
}

// What a tracer built from scratch for `frame` bakes for its probe 0, as TracedProbes asks.
envmap::EnvMap fresh_map(const frame::FrameData& frame) {
  const raytrace::FrameTracer tracer(frame);
  const frame::ProbeData& p = frame.probes[0];
  return raytrace::bake_probe(tracer.tracer(), raytrace::placement_of(frame, 0),
                              {.mapping = p.probe.mapping, .size = p.probe.size, .threads = 0,
                               .label = "probe '" + p.name + "'",
                               .world_from_map = raytrace::map_frame(frame, p.probe.mapping)});
}

// Texels (over every layer) where the two maps differ at all.
size_t differing_texels(const envmap::EnvMap& a, const envmap::EnvMap& b) {
  EXPECT_EQ(a.layers.size(), b.layers.size());
  size_t differing = 0;
  for (size_t l = 0; l < std::min(a.layers.size(), b.layers.size()); ++l) {
    const Image& x = a.layers[l];
    const Image& y = b.layers[l];
    EXPECT_EQ(x.width, y.width);
    EXPECT_EQ(x.height, y.height);
    for (int j = 0; j < std::min(x.height, y.height); ++j)
      for (int i = 0; i < std::min(x.width, y.width); ++i)
        differing += !std::equal(x.at(i, j), x.at(i, j) + x.channels, y.at(i, j));
  }
  return differing;
}

TEST(TracedProbes, AMovedBoxIsRefitAndBakesTheMapOfAFreshTracer) {
  TracedProbes traced;
  const frame::FrameData before = box_scene(-1.5f, 1);
  const envmap::EnvMap first = traced.probe_map(before, 0);
  EXPECT_EQ(traced.last_scene_update().kind, SceneUpdate::Kind::Built);
  EXPECT_EQ(differing_texels(first, fresh_map(before)), 0u);

  const frame::FrameData after = box_scene(1.5f, 2);
  const envmap::EnvMap& moved = traced.probe_map(after, 0);
  EXPECT_EQ(traced.last_scene_update().kind, SceneUpdate::Kind::Refit);
  EXPECT_GT(differing_texels(moved, first), 20u) << "the box's move must show in the map";
  EXPECT_EQ(differing_texels(moved, fresh_map(after)), 0u);

  traced.probe_map(after, 0);  // nothing changed: the tracer is kept as it is
  EXPECT_EQ(traced.last_scene_update().kind, SceneUpdate::Kind::Kept);
}

TEST(TracedProbes, ANewMaterialColourIsRefitAndANewPrimitiveRebuilds) {
  TracedProbes traced;
  traced.probe_map(box_scene(-1.5f, 1), 0);
  const frame::FrameData blue = box_scene(-1.5f, 1, {0.1f, 0.2f, 0.9f});
  const envmap::EnvMap& recoloured = traced.probe_map(blue, 0);
  EXPECT_EQ(traced.last_scene_update().kind, SceneUpdate::Kind::Refit);
  EXPECT_EQ(differing_texels(recoloured, fresh_map(blue)), 0u);

  frame::FrameData quad = box_scene(-1.5f, 3);  // the box's primitive replaced: a new bottom level
  quad.draws[1].asset = floor_asset();
  const envmap::EnvMap& rebuilt = traced.probe_map(quad, 0);
  EXPECT_EQ(traced.last_scene_update().kind, SceneUpdate::Kind::Rebuilt);
  EXPECT_EQ(differing_texels(rebuilt, fresh_map(quad)), 0u);
}

}  // namespace
}  // namespace specula::profile
