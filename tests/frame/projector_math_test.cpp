// The projector's texture matrix against hand-computed coordinates, and the anti-projection
// modes on points in front of, behind and on the plane of the projector (docs/projectors.md).
#include <gtest/gtest.h>

#include <cmath>

#include "frame/projector_math.h"

namespace specula::frame {
namespace {

// At the origin looking down -z, 90 degrees vertical, aspect 2, near 1, far 10.
scene::Projector perspective(scene::AntiProjection mode) {
  scene::Projector p;
  p.position = {0, 0, 0};
  p.direction = {0, 0, -1};
  p.fov_y_degrees = 90.0f;
  p.aspect = 2.0f;
  p.near = 1.0f;
  p.far = 10.0f;
  p.anti_projection = mode;
  return p;
}

TEST(ProjectorMath, PerspectiveUvOfKnownPoints) {
  const scene::Projector p = perspective(scene::AntiProjection::Frustum);
  // The axis goes to the centre; q is the distance along the axis.
  ProjectorSample c = evaluate_projector(p, {0, 0, -3});
  EXPECT_NEAR(c.uv.x, 0.5f, 1e-6f);
  EXPECT_NEAR(c.uv.y, 0.5f, 1e-6f);
  EXPECT_NEAR(c.h.w, 3.0f, 1e-5f);
  EXPECT_EQ(c.weight, 1.0f);
  // tan(45) = 1: at distance 4, y = +4 is the top edge (t = 0), x = +8 the right edge (s = 1).
  ProjectorSample tr = evaluate_projector(p, {8, 4, -4});
  EXPECT_NEAR(tr.uv.x, 1.0f, 1e-5f);
  EXPECT_NEAR(tr.uv.y, 0.0f, 1e-5f);
  // Half way to the left edge and half way down: (0.25, 0.75).
  ProjectorSample q = evaluate_projector(p, {-2, -1, -2});
  EXPECT_NEAR(q.uv.x, 0.25f, 1e-5f);
  EXPECT_NEAR(q.uv.y, 0.75f, 1e-5f);
}

TEST(ProjectorMath, OrthographicUvOfKnownPoints) {
  scene::Projector p = perspective(scene::AntiProjection::Frustum);
  p.projection = scene::ProjectionKind::Orthographic;
  p.orthographic_size = 2.0f;  // height 2, width 4
  p.position = {1, 0, 5};
  p.direction = {0, 0, -1};
  ProjectorSample s = evaluate_projector(p, {2, 0.5f, 0});
  EXPECT_NEAR(s.h.w, 1.0f, 1e-6f);
  EXPECT_NEAR(s.uv.x, 0.75f, 1e-5f);
  EXPECT_NEAR(s.uv.y, 0.25f, 1e-5f);
  EXPECT_NEAR(s.depth, 5.0f, 1e-5f);
  EXPECT_EQ(projector_light_direction(p, {2, 0.5f, 0}), glm::vec3(0, 0, 1));
}

TEST(ProjectorMath, PointBehindIsLitWithNoneOnlyAndMirrored) {
  // Behind the projector the divide by a negative q mirrors the image: the anti-projection.
  const glm::vec3 behind{2, 1, 2};
  ProjectorSample none = evaluate_projector(perspective(scene::AntiProjection::None), behind);
  EXPECT_LT(none.h.w, 0.0f);
  EXPECT_GT(none.weight, 0.0f);
  EXPECT_NEAR(none.uv.x, 0.25f, 1e-5f);  // (-2, -1, -2) mirrored through the centre of projection
  EXPECT_NEAR(none.uv.y, 0.75f, 1e-5f);
  EXPECT_EQ(evaluate_projector(perspective(scene::AntiProjection::Reject), behind).weight, 0.0f);
  EXPECT_EQ(evaluate_projector(perspective(scene::AntiProjection::Frustum), behind).weight, 0.0f);
  // Clamp: q becomes epsilon, the coordinates leave the texture (black border).
  ProjectorSample clamp = evaluate_projector(perspective(scene::AntiProjection::Clamp), behind);
  EXPECT_TRUE(clamp.uv.x < 0.0f || clamp.uv.x > 1.0f || clamp.uv.y < 0.0f || clamp.uv.y > 1.0f);
}

TEST(ProjectorMath, PlaneOfTheProjectorIsFinite) {
  for (auto mode : {scene::AntiProjection::None, scene::AntiProjection::Reject, scene::AntiProjection::Clamp,
                    scene::AntiProjection::Frustum})
    for (float z : {0.0f, 1e-9f, -1e-9f, 1e-5f, -1e-5f})
      for (glm::vec3 pt : {glm::vec3(0, 0, z), glm::vec3(3, -2, z), glm::vec3(1e4f, 1e4f, z)}) {
        ProjectorSample s = evaluate_projector(perspective(mode), pt);
        EXPECT_TRUE(std::isfinite(s.uv.x) && std::isfinite(s.uv.y) && std::isfinite(s.weight)) << pt.x << " " << z;
        EXPECT_GE(s.uv.x, -1.0f);
        EXPECT_LE(s.uv.x, 2.0f);
      }
}

TEST(ProjectorMath, FrustumSoftEdgeFades) {
  scene::Projector p = perspective(scene::AntiProjection::Frustum);
  p.soft_edge = 0.5f;
  EXPECT_EQ(evaluate_projector(p, {0, 0, -4}).weight, 1.0f);
  EXPECT_NEAR(evaluate_projector(p, {6, 0, -4}).weight, 0.5f, 1e-4f);  // 3/4 of the half extent
  EXPECT_EQ(evaluate_projector(p, {9, 0, -4}).weight, 0.0f);
  EXPECT_EQ(evaluate_projector(p, {0, 0, -0.5f}).weight, 0.0f);  // before near
  EXPECT_EQ(evaluate_projector(p, {0, 0, -11}).weight, 0.0f);    // beyond far
}

TEST(ProjectorMath, GrazingReceiverStretchesTheImage) {
  // On a receiver tilted by theta away from facing the projector, one texel covers 1/cos(theta)
  // times the length along the surface: du/da shrinks by cos(theta).
  const scene::Projector p = perspective(scene::AntiProjection::Frustum);
  auto du_da = [&](float theta) {
    const glm::vec3 c{0, 0, -4}, along{std::cos(theta), 0, std::sin(theta)};
    const float a = 0.01f;
    return (evaluate_projector(p, c + a * along).uv.x - evaluate_projector(p, c - a * along).uv.x) / (2 * a);
  };
  const float theta = glm::radians(75.0f);
  EXPECT_NEAR(du_da(0.0f) / du_da(theta), 1.0f / std::cos(theta), 0.01f / std::cos(theta));
}

}  // namespace
}  // namespace specula::frame
