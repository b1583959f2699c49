// A lit quad's pixels equal the shading model within 1/255. The expected colour is computed here
// from first principles (light, normal, base colour, the appendix-B BRDF of support/brdf_by_hand.h,
// Reinhard on luminance, the sRGB curve), not with shading_model.h, so a wrong formula on either
// side fails.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

#include "gpu/gpu_test_fixture.h"
#include "render/forward_renderer.h"
#include "render_test_support.h"
#include "support/brdf_by_hand.h"

namespace specula::render {
namespace {

constexpr uint32_t kSize = 48;
constexpr float kDistance = 3.0f, kFov = 60.0f;
const glm::vec3 kBase{0.6f, 0.4f, 0.2f};
constexpr float kRoughness = 0.5f;  // a dielectric (metallic 0)

frame::DrawItem lit_quad() {
  frame::DrawItem quad = testing::quad_item(testing::quad_asset(), glm::mat4(1.0f), kBase);
  quad.material.metallic_factor = 0.0f;
  quad.material.roughness_factor = kRoughness;
  return quad;
}

// pi f(l, v) max(n.l, 0) of the quad (normal +z) at p, seen from the camera at (0, 0, kDistance).
glm::dvec3 response(const glm::dvec3& p, const glm::dvec3& to_light) {
  const auto r = test_support::brdf_by_hand({.base = {kBase.r, kBase.g, kBase.b}, .metallic = 0.0, .roughness = kRoughness},
                                            {0, 0, 1}, glm::dvec3(0, 0, kDistance) - p, to_light);
  return {r[0], r[1], r[2]};
}

double srgb_encode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

glm::dvec3 display(glm::dvec3 radiance) {
  const double luminance = 0.2126 * radiance.r + 0.7152 * radiance.g + 0.0722 * radiance.b;
  const glm::dvec3 mapped = radiance / (1.0 + luminance);
  return {srgb_encode(mapped.r), srgb_encode(mapped.g), srgb_encode(mapped.b)};
}

// Where pixel (i, j)'s centre sees the z = 0 plane, for the camera of frame_looking_at_origin.
glm::dvec3 pixel_on_plane(uint32_t i, uint32_t j) {
  const double t = std::tan(kFov * 0.5 * 3.14159265358979323846 / 180.0) * kDistance;
  const double ndc_x = 2.0 * (i + 0.5) / kSize - 1.0, ndc_y = 2.0 * (j + 0.5) / kSize - 1.0;
  return {ndc_x * t, -ndc_y * t, 0.0};  // row 0 at the top
}

class RenderLambert : public gpu::testing::GpuTest {
 protected:
  void expect_pixels(const frame::FrameData& frame, const std::function<glm::dvec3(glm::dvec3)>& expected_radiance) {
    ForwardRenderer renderer(device, queue);
    const RenderedFrame image = renderer.render(frame);
    ASSERT_EQ(image.rgba.size(), size_t(kSize) * kSize * 4);
    int checked = 0;
    for (uint32_t j = 4; j < kSize - 4; j += 3)
      for (uint32_t i = 4; i < kSize - 4; i += 3) {
        const glm::dvec3 p = pixel_on_plane(i, j);
        if (std::abs(p.x) > 0.95 || std::abs(p.y) > 0.95) continue;  // off the quad or on its edge
        const glm::dvec3 want = display(expected_radiance(p));
        const std::byte* got = &image.rgba[(size_t(j) * kSize + i) * 4];
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(double(std::to_integer<int>(got[c])) / 255.0, want[c], 1.0 / 255.0)
              << "pixel " << i << "," << j << " channel " << c;
        ++checked;
      }
    EXPECT_GT(checked, 50);
  }
};

TEST_F(RenderLambert, DirectionalLightMatchesFormula) {
  frame::FrameData frame = testing::frame_looking_at_origin(kSize, kSize, kDistance, kFov);
  frame.draws.push_back(lit_quad());
  const glm::vec3 travel = glm::normalize(glm::vec3(0.3f, -0.4f, -1.0f));
  frame::LightData sun;
  sun.light = {.type = scene::LightType::Directional, .color = {1.0f, 0.9f, 0.8f}, .intensity = 2.0f};
  sun.direction = travel;
  frame.lights.push_back(sun);
  frame.ambient = {0.02f, 0.03f, 0.04f};
  expect_pixels(frame, [&](glm::dvec3 p) {
    const glm::dvec3 e = 2.0 * glm::dvec3(1.0, 0.9, 0.8);
    return glm::dvec3(kBase) * glm::dvec3(0.02, 0.03, 0.04) + e * response(p, -glm::dvec3(travel));
  });
}

TEST_F(RenderLambert, PointAndSpotLightsMatchFormula) {
  frame::FrameData frame = testing::frame_looking_at_origin(kSize, kSize, kDistance, kFov);
  frame.draws.push_back(lit_quad());
  const glm::dvec3 point_at{0.5, 0.3, 1.0}, spot_at{-0.6, 0.2, 1.5};
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, -0.1, -1.0));
  frame::LightData point;
  point.light = {.type = scene::LightType::Point, .color = {1.0f, 1.0f, 0.9f}, .intensity = 3.0f, .range = 2.5f};
  point.position = point_at;
  frame::LightData spot;
  spot.light = {.type = scene::LightType::Spot, .color = {0.7f, 0.8f, 1.0f}, .intensity = 4.0f,
                .inner_cone_degrees = 10.0f, .outer_cone_degrees = 35.0f};
  spot.position = spot_at;
  spot.direction = glm::vec3(axis);
  frame.lights = {point, spot};
  expect_pixels(frame, [&](glm::dvec3 p) {
    // Point: I / d^2, glTF range window (1 - (d/r)^4)^2 clamped.
    const glm::dvec3 to_point = point_at - p;
    const double d = glm::length(to_point);
    const double w = std::pow(std::clamp(1.0 - std::pow(d / 2.5, 4.0), 0.0, 1.0), 2.0);
    const glm::dvec3 e_point = 3.0 * glm::dvec3(1.0, 1.0, 0.9) / (d * d) * w * response(p, to_point);
    // Spot: smoothstep between the cone cosines on the angle to the axis, no range.
    const glm::dvec3 to_spot = spot_at - p;
    const double ds = glm::length(to_spot);
    const double cos_angle = glm::dot(-to_spot / ds, axis);
    const double co = std::cos(glm::radians(35.0)), ci = std::cos(glm::radians(10.0));
    const double t = std::clamp((cos_angle - co) / (ci - co), 0.0, 1.0);
    const glm::dvec3 e_spot = 4.0 * glm::dvec3(0.7, 0.8, 1.0) / (ds * ds) * (t * t * (3.0 - 2.0 * t)) * response(p, to_spot);
    return e_point + e_spot;
  });
}

}  // namespace
}  // namespace specula::render
