// The same bytes whatever the thread count, and shards that together equal the unsharded bake.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

#include "raytrace/bake_all.h"
#include "raytrace/frame_tracer.h"
#include "raytrace/trace_image.h"
#include "support/files.h"
#include "test_scenes.h"

namespace specula::raytrace {
namespace {

frame::FrameData busy_frame() {
  frame::FrameData frame;
  frame.draws.push_back(test::draw_of(test::asset_from_mesh(test::make_quad(4.0f)), glm::mat4(1.0f), {0.7f, 0.6f, 0.5f}));
  frame.draws.push_back(test::draw_of(test::asset_from_mesh(frame::make_uv_sphere(16, 32)),
                                      glm::translate(glm::mat4(1.0f), {0, 1, 0}), {0.2f, 0.2f, 0.2f}));
  frame.draws[1].reflective = scene::Reflective{.reflectivity = 0.8f};
  frame::LightData sun;
  sun.light.type = scene::LightType::Directional;
  sun.direction = glm::normalize(glm::vec3(0.3f, -1, 0.2f));
  frame.lights.push_back(sun);
  frame.camera = test::look_at_camera({0, 2, 4}, {0, 1, 0}, 40, 30);
  for (const char* name : {"d", "a", "c", "b"}) {
    frame::ProbeData probe;
    probe.name = name;
    probe.position = {float(name[0] - 'a') - 1.5f, 0.5f, 1.0f};
    probe.probe.mapping = name[0] == 'b' ? envmap::Mapping::Octahedral : envmap::Mapping::Cube;
    probe.probe.size = 8;
    frame.probes.push_back(probe);
  }
  return frame;
}

bool same_pixels(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}


TEST(RaytraceDeterminism, TraceGivesTheSameBytesOnOneAndTwoThreads) {
  const FrameTracer tracer(busy_frame(), EnvironmentRadiance(test::gradient_envmap(32), 1.0f));
  const Image one = trace_image(tracer, {.spp = 3, .threads = 1});
  const Image two = trace_image(tracer, {.spp = 3, .threads = 2});
  EXPECT_TRUE(same_pixels(one, two));
  EXPECT_FALSE(same_pixels(one, trace_image(tracer, {.spp = 1, .threads = 2})));  // the jitter does something
}

TEST(RaytraceDeterminism, BakeGivesTheSameBytesOnOneAndTwoThreads) {
  const FrameTracer tracer(busy_frame(), EnvironmentRadiance(test::gradient_envmap(32), 1.0f));
  const ProbePlacement at{.centre = {0.5f, 0.5f, 1.5f}};
  // spp 1 traces 4 x 4 tiles as packets (14 leaves partial tiles), spp 2 one ray at a time.
  for (uint32_t spp : {1u, 2u}) {
    const envmap::EnvMap one = bake_probe(tracer.tracer(), at, {.mapping = envmap::Mapping::Cube, .size = 14, .spp = spp, .threads = 1});
    const envmap::EnvMap two = bake_probe(tracer.tracer(), at, {.mapping = envmap::Mapping::Cube, .size = 14, .spp = spp, .threads = 2});
    for (size_t l = 0; l < one.layers.size(); ++l) EXPECT_TRUE(same_pixels(one.layers[l], two.layers[l])) << "spp " << spp << " layer " << l;
  }
}

TEST(RaytraceDeterminism, EveryProbeIsInExactlyOneShard) {
  const auto probes = busy_frame().probes;
  std::vector<int> seen(probes.size(), 0);
  for (int i = 0; i < 3; ++i)
    for (size_t p : probes_of_shard(probes, {i, 3})) ++seen[p];
  for (int s : seen) EXPECT_EQ(s, 1);
  EXPECT_EQ(probes_of_shard(probes, {0, 1}).front(), 1u);  // name order: "a" first
  EXPECT_THROW(parse_shard("3/3"), std::invalid_argument);
  EXPECT_THROW(parse_shard("1"), std::invalid_argument);
  EXPECT_THROW(parse_shard("0/0"), std::invalid_argument);
  EXPECT_EQ(parse_shard("2/5").index, 2);
}

TEST(RaytraceDeterminism, ThreeShardsWriteTheSameFilesAsOneUnshardedBake) {
  const FrameTracer tracer(busy_frame(), EnvironmentRadiance(test::gradient_envmap(32), 1.0f));
  const auto root = std::filesystem::temp_directory_path() / ("raytrace_shards_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  for (uint32_t spp : {1u, 2u}) {  // packets and one ray at a time
    const auto dir = root / ("spp" + std::to_string(spp));
    const BakeAllOptions options{.spp = spp, .threads = 2};
    std::vector<std::filesystem::path> sharded;
    for (int i = 0; i < 3; ++i)
      for (const auto& f : bake_all(tracer, dir / "sharded", {i, 3}, options)) sharded.push_back(f);
    const auto whole = bake_all(tracer, dir / "whole", {0, 1}, {.spp = spp, .threads = 1});
    ASSERT_EQ(sharded.size(), 4u);
    ASSERT_EQ(whole.size(), 4u);
    for (const auto& f : whole) {
      const std::string a = test_support::read_text(f), b = test_support::read_text(dir / "sharded" / f.filename());
      EXPECT_FALSE(a.empty());
      EXPECT_EQ(a, b) << "spp " << spp << " " << f.filename();
    }
  }
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace specula::raytrace
