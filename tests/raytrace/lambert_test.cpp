// The shading model on a plane, against its formula evaluated by hand (frame/shading_model.h; the
// BRDF from brdf_by_hand.h).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

#include "support/brdf_by_hand.h"
#include "raytrace/frame_tracer.h"
#include "test_scenes.h"

namespace specula::raytrace {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// The scene's settings.ambient on every test plane: the only fill light there is.
constexpr float kFill = 0.08f;

// A dielectric of roughness 0.6 unless a test says otherwise (glTF's default material is a metal).
constexpr float kRoughness = 0.6f;

frame::FrameData plane_frame(const glm::vec3& base) {
  frame::FrameData frame;
  frame.draws.push_back(test::draw_of(test::asset_from_mesh(test::make_quad(50.0f)), glm::mat4(1.0f), base));
  frame.draws.back().material.metallic_factor = 0.0f;
  frame.draws.back().material.roughness_factor = kRoughness;
  frame.camera = test::look_at_camera({0, 3, 3}, {0, 0, 0}, 32, 24);
  frame.ambient = glm::vec3(kFill);
  return frame;
}

// The point light's range window and the spot's cone, written out here from the model's formulas
// (the header of frame/shading_model.h) rather than taken from that file: they are what this checks.
float window_by_hand(float d, float range) {
  const float w = std::clamp(1.0f - std::pow(d / range, 4.0f), 0.0f, 1.0f);
  return w * w;
}
float cone_by_hand(float cos_angle, float cos_outer, float cos_inner) {
  const float t = std::clamp((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);  // smoothstep
}

glm::vec3 radiance_from(const FrameTracer& t, const glm::vec3& eye, const glm::vec3& point) {
  const Ray ray{.origin = eye, .direction = glm::normalize(point - eye)};
  return t.tracer().radiance(ray, 0.0f, kInf, {});
}

glm::vec3 radiance_down_at(const FrameTracer& t, const glm::vec3& point) { return radiance_from(t, point + glm::vec3(0, 5, 0), point); }

// The plane's BRDF response (white, roughness kRoughness) seen from `eye`, lit from `to_light`.
double response(const glm::vec3& point, const glm::vec3& eye, const glm::vec3& to_light, double base = 1.0) {
  return test_support::brdf_by_hand({.base = {base, base, base}, .metallic = 0.0, .roughness = kRoughness}, {0, 1, 0},
                            glm::dvec3(eye - point), glm::dvec3(to_light))[0];
}

TEST(RaytraceLambert, DirectionalLightOnPlaneIsBaseTimesAmbientPlusTheBrdf) {
  const glm::vec3 base(0.8f, 0.5f, 0.2f);
  frame::FrameData frame = plane_frame(base);
  frame::LightData sun;
  sun.light.type = scene::LightType::Directional;
  sun.light.intensity = 3.0f;
  sun.light.color = {1.0f, 0.9f, 0.8f};
  sun.direction = glm::normalize(glm::vec3(-1, -2, 0));
  frame.lights.push_back(sun);
  const FrameTracer tracer(frame);
  const glm::vec3 eye(0, 3, 3);
  for (const glm::vec3 point : {glm::vec3(0, 0, 0), glm::vec3(2, 0, -1), glm::vec3(-4, 0, 1), glm::vec3(1, 0, 2.5f)}) {
    const glm::vec3 got = radiance_from(tracer, eye, point);
    const auto brdf = test_support::brdf_by_hand({.base = {base.r, base.g, base.b}, .roughness = kRoughness}, {0, 1, 0},
                                         glm::dvec3(eye - point), glm::dvec3(-sun.direction));
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(got[c], base[c] * kFill + 3.0 * sun.light.color[c] * brdf[size_t(c)], 1e-5) << point.x << "," << point.z;
  }
}

TEST(RaytraceLambert, PointLightFallsOffWithInverseSquareAndCosine) {
  frame::FrameData frame = plane_frame({1, 1, 1});
  frame::LightData bulb;
  bulb.light.type = scene::LightType::Point;
  bulb.light.intensity = 10.0f;
  bulb.position = {0, 2, 0};
  frame.lights.push_back(bulb);
  const FrameTracer tracer(frame);
  for (const glm::vec3 point : {glm::vec3(0, 0, 0), glm::vec3(0.5f, 0, 0.3f), glm::vec3(-3, 0, 1)}) {
    const glm::vec3 to_light = bulb.position - point;
    const float d2 = glm::dot(to_light, to_light);
    EXPECT_NEAR(radiance_down_at(tracer, point).g, kFill + 10.0f / d2 * response(point, point + glm::vec3(0, 5, 0), to_light), 1e-5f);
  }
}

TEST(RaytraceLambert, SpotConeAndRangeWindowFollowTheShadingModel) {
  frame::FrameData frame = plane_frame({1, 1, 1});
  frame::LightData spot;
  spot.light.type = scene::LightType::Spot;
  spot.light.intensity = 8.0f;
  spot.light.inner_cone_degrees = 10.0f;
  spot.light.outer_cone_degrees = 30.0f;
  spot.light.range = 5.0f;
  spot.position = {0, 2, 0};
  spot.direction = {0, -1, 0};
  frame.lights.push_back(spot);
  const FrameTracer tracer(frame);
  // Directly below: inside the inner cone, d = 2.
  const glm::vec3 above(0, 5, 0);
  EXPECT_NEAR(radiance_down_at(tracer, {0, 0, 0}).r,
              kFill + 8.0f / 4.0f * window_by_hand(2.0f, 5.0f) * response({0, 0, 0}, above, {0, 1, 0}), 1e-5f);
  // 20 degrees off axis: halfway between the cone cosines' smoothstep.
  const float x = 2.0f * std::tan(glm::radians(20.0f));
  const float d = std::sqrt(4.0f + x * x);
  const glm::vec3 point(x, 0, 0);
  const double expected = kFill + 8.0f / (d * d) * response(point, point + above, spot.position - point) * window_by_hand(d, 5.0f) *
                                      cone_by_hand(2.0f / d, std::cos(glm::radians(30.0f)), std::cos(glm::radians(10.0f)));
  EXPECT_NEAR(radiance_down_at(tracer, point).r, expected, 1e-5f);
  // Outside the outer cone: ambient only.
  EXPECT_NEAR(radiance_down_at(tracer, {2, 0, 0}).r, kFill, 1e-6f);
}

TEST(RaytraceLambert, EmissiveAddsAndBackFacesOfSingleSidedMaterialsAreCulled) {
  frame::FrameData frame = plane_frame({0.5f, 0.5f, 0.5f});
  frame.draws[0].material.emissive_factor = {0.25f, 0.0f, 0.0f};
  const Ray from_below{.origin = {0, -5, 0}, .direction = {0, 1, 0}};
  {
    const FrameTracer tracer(frame);
    EXPECT_NEAR(radiance_down_at(tracer, {1, 0, 1}).r, 0.25f + 0.5f * kFill, 1e-6f);
    EXPECT_EQ(tracer.tracer().radiance(from_below, 0.0f, kInf, {}), glm::vec3(0.0f));  // culled: the black sky
  }
  frame.draws[0].material.double_sided = true;
  const FrameTracer tracer(frame);
  EXPECT_NEAR(tracer.tracer().radiance(from_below, 0.0f, kInf, {}).g, 0.5f * kFill, 1e-6f);
}

// No hidden light: without settings.ambient and lights, only emission is seen.
TEST(RaytraceLambert, WithoutAmbientOrLightsOnlyEmissionIsSeen) {
  frame::FrameData frame = plane_frame({0.5f, 0.5f, 0.5f});
  frame.ambient = glm::vec3(0.0f);
  EXPECT_EQ(radiance_down_at(FrameTracer(frame), {1, 0, 1}), glm::vec3(0.0f));
  frame.draws[0].material.emissive_factor = {0.0f, 0.3f, 0.0f};
  EXPECT_EQ(radiance_down_at(FrameTracer(frame), {1, 0, 1}), glm::vec3(0.0f, 0.3f, 0.0f));
}

}  // namespace
}  // namespace specula::raytrace
