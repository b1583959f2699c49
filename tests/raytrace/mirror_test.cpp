// Mirrors against the environment they reflect, and the recursion limit against a geometric series.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "raytrace/frame_tracer.h"
#include "test_scenes.h"

namespace specula::raytrace {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(RaytraceMirror, PlaneMirrorShowsTheEnvironmentInTheReflectedDirection) {
  frame::FrameData frame;
  frame.draws.push_back(test::draw_of(test::asset_from_mesh(test::make_quad(50.0f)), glm::mat4(1.0f), {0.3f, 0.3f, 0.3f}));
  frame.draws[0].reflective = scene::Reflective{.reflectivity = 1.0f};
  frame.draws[0].material.roughness_factor = 0.0f;  // a perfect mirror (glossy_test.cpp has the rough ones)
  const envmap::EnvMap sky = test::gradient_envmap(64);
  const FrameTracer tracer(frame, EnvironmentRadiance(sky, 2.0f));
  for (const glm::vec3 target : {glm::vec3(0.3f, 0, -0.2f), glm::vec3(-2, 0, 1), glm::vec3(0, 0, 0)}) {
    const glm::vec3 eye(0.1f, 2, 2);
    const glm::vec3 d = glm::normalize(target - eye);
    const glm::vec3 mirrored(d.x, -d.y, d.z);
    const glm::vec3 expected = 2.0f * glm::vec3(envmap::sample(sky, mirrored));
    const glm::vec3 got = tracer.tracer().radiance({eye, d}, 0.0f, kInf, {});
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-5f);
    // Not the direct view: the test can tell a mirror from a window.
    EXPECT_GT(glm::length(expected - 2.0f * glm::vec3(envmap::sample(sky, d))), 0.05f);
  }
}

TEST(RaytraceMirror, RecursionLimitCutsTheSeriesBetweenTwoHalfMirrors) {
  // Two facing half mirrors (reflectivity 0.5, black base, emissive e) and a ray bouncing along
  // their common normal: L = 0.5 e + 0.5 L' per bounce and the black sky after the last one, so
  // L = e (1 - 0.5^(D+1)) with D mirror bounces traced.
  frame::FrameData frame;
  auto quad = test::asset_from_mesh(test::make_quad(10.0f));
  const glm::vec3 e(0.8f, 0.4f, 0.2f);
  frame.draws.push_back(test::draw_of(quad, glm::mat4(1.0f), glm::vec3(0.0f), e));
  frame.draws.push_back(test::draw_of(quad, glm::translate(glm::mat4(1.0f), {0, 2, 0}) *
                                                glm::rotate(glm::mat4(1.0f), glm::pi<float>(), {1, 0, 0}),
                                      glm::vec3(0.0f), e));
  for (auto& d : frame.draws) {
    d.reflective = scene::Reflective{.reflectivity = 0.5f};
    d.material.roughness_factor = 0.0f;
  }
  for (int depth : {0, 1, 3, 6}) {
    const FrameTracer tracer(frame, TraceSettings{.max_depth = depth});
    const glm::vec3 got = tracer.tracer().radiance({{0.2f, 1, 0.1f}, {0, -1, 0}}, 0.0f, kInf, {});
    const float factor = 1.0f - std::pow(0.5f, float(depth + 1));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], e[c] * factor, 1e-5f) << "depth " << depth;
  }
}

}  // namespace
}  // namespace specula::raytrace
