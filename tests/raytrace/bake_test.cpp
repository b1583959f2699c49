// Probe bakes against analytic radiance: a uniform environment, and a closed emissive sphere.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "envmap/mapping.h"
#include "raytrace/bake_probe.h"
#include "raytrace/frame_tracer.h"
#include "test_scenes.h"

namespace specula::raytrace {
namespace {

void expect_every_texel(const envmap::EnvMap& map, const glm::vec3& expected, float tolerance, const std::string& what) {
  for (const Image& layer : map.layers)
    for (size_t i = 0; i < layer.pixels.size(); ++i)
      ASSERT_NEAR(layer.pixels[i], expected[int(i % 3)], tolerance) << what << " value " << i;
}

TEST(RaytraceBake, UniformEnvironmentBakesToItsRadianceInEveryMapping) {
  const glm::vec3 sky(0.7f, 1.5f, 3.0f);
  const FrameTracer tracer(frame::FrameData{}, EnvironmentRadiance(test::uniform_envmap(envmap::Mapping::Equirect, 8, sky), 1.0f));
  for (envmap::Mapping m : envmap::kRobustMappings)
    for (uint32_t spp : {1u, 2u}) {
      const envmap::EnvMap map = bake_probe(tracer.tracer(), {}, {.mapping = m, .size = 8, .spp = spp});
      ASSERT_EQ(int(map.layers.size()), envmap::layer_count(m));
      EXPECT_EQ(map.width(), envmap::layer_extent(m, 8).width);
      expect_every_texel(map, sky, 1e-6f, std::string(envmap::mapping_name(m)));
    }
}

frame::FrameData sphere_room(bool double_sided) {
  frame::FrameData frame;
  const glm::vec3 glow(0.2f, 0.6f, 1.1f);
  frame.draws.push_back(test::draw_of(test::asset_from_mesh(frame::make_uv_sphere(12, 24)),
                                      glm::scale(glm::mat4(1.0f), glm::vec3(5.0f)), glm::vec3(0.0f), glow));
  frame.draws[0].material.double_sided = double_sided;
  return frame;
}

TEST(RaytraceBake, ProbeInsideAClosedEmissiveSphereSeesOnlyItsEmission) {
  const glm::vec3 sky(9.0f, 9.0f, 9.0f);
  const FrameTracer tracer(sphere_room(true), EnvironmentRadiance(test::uniform_envmap(envmap::Mapping::Equirect, 8, sky), 1.0f));
  for (envmap::Mapping m : {envmap::Mapping::Cube, envmap::Mapping::Octahedral, envmap::Mapping::Equirect})
    expect_every_texel(bake_probe(tracer.tracer(), {.centre = {0.3f, -0.2f, 0.1f}}, {.mapping = m, .size = 8, .spp = 2}),
                       {0.2f, 0.6f, 1.1f}, 1e-6f, std::string(envmap::mapping_name(m)));
}

TEST(RaytraceBake, SingleSidedSphereSeenFromInsideIsCulledLikeTheRasterizerCullsIt) {
  const glm::vec3 sky(9.0f, 8.0f, 7.0f);
  const FrameTracer tracer(sphere_room(false), EnvironmentRadiance(test::uniform_envmap(envmap::Mapping::Equirect, 8, sky), 1.0f));
  expect_every_texel(bake_probe(tracer.tracer(), {}, {.mapping = envmap::Mapping::Cube, .size = 6}), sky, 1e-6f, "cube");
}

TEST(RaytraceBake, FarPlaneLetsTheEnvironmentShowThroughLikeAClippedRaster) {
  const glm::vec3 sky(0.5f, 0.5f, 0.5f);
  const FrameTracer tracer(sphere_room(true), EnvironmentRadiance(test::uniform_envmap(envmap::Mapping::Equirect, 8, sky), 1.0f));
  // The sphere is ~5 m away: a 4 m far plane clips it.
  expect_every_texel(bake_probe(tracer.tracer(), {.far = 4.0f}, {.mapping = envmap::Mapping::Octahedral, .size = 6}), sky,
                     1e-6f, "octahedral");
}

}  // namespace
}  // namespace specula::raytrace
