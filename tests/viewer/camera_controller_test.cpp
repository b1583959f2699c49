// The viewer's cameras against closed-form poses: reset recovers a lookAt camera's direction,
// orbit keeps its distance to the target, a full turn comes back, frame-to-fit puts a sphere
// around the bounds exactly inside the field of view.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "viewer/camera_controller.h"

namespace specula::viewer {
namespace {

frame::CameraData camera_at(glm::vec3 eye, glm::vec3 target) {
  frame::CameraData c;
  c.position = eye;
  c.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
  c.lens.fov_y_degrees = 50.0f;
  c.aspect = 16.0f / 9.0f;
  return c;
}

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-4f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(CameraController, ResetRecoversTheLookAtDirectionAndTarget) {
  const glm::vec3 eye(1, 2, 5), target(0, 0.5f, 0);
  CameraController c;
  c.reset(camera_at(eye, target), glm::length(target - eye));
  expect_near(c.forward(), glm::normalize(target - eye));
  expect_near(c.target(), target);
  c.set_mode(CameraMode::Orbit);
  frame::CameraData out = camera_at(eye, target);
  const glm::mat4 before = out.view;
  c.apply(out);
  for (int i = 0; i < 4; ++i) expect_near(glm::vec3(out.view[i]), glm::vec3(before[i]));
}

TEST(CameraController, OrbitKeepsTheDistanceAndAFullTurnComesBack) {
  CameraController c;
  c.reset(camera_at({0, 1, 4}, {0, 1, 0}), 4.0f);
  c.set_mode(CameraMode::Orbit);
  c.rotate(1.0f, 0.3f);
  EXPECT_NEAR(glm::length(c.position() - glm::vec3(0, 1, 0)), 4.0f, 1e-4f);
  // Yaw pi/2 from the eye on +z turns the view to -x, so the eye swings to +x: (4 sin yaw, 1, 4 cos yaw).
  CameraController q;
  q.reset(camera_at({0, 1, 4}, {0, 1, 0}), 4.0f);
  q.set_mode(CameraMode::Orbit);
  q.rotate(float(M_PI / 2), 0.0f);
  expect_near(q.position(), {4.0f * std::sin(float(M_PI / 2)), 1.0f, 4.0f * std::cos(float(M_PI / 2))}, 1e-3f);
  q.rotate(float(3 * M_PI / 2), 0.0f);
  expect_near(q.position(), {0, 1, 4}, 1e-3f);
}

TEST(CameraController, FlyMovesAlongTheViewDirection) {
  CameraController c;
  c.reset(camera_at({0, 0, 0}, {0, 0, -1}), 1.0f);
  c.set_mode(CameraMode::Fly);
  c.move({0.0f, 0.0f, 2.0f});
  expect_near(c.position(), {0, 0, -2});
  c.move({1.0f, 0.0f, 0.0f});  // right of -z is +x
  expect_near(c.position(), {1, 0, -2});
}

TEST(CameraController, FrameToFitPutsTheBoundingSphereInsideTheFieldOfView) {
  CameraController c;
  c.reset(camera_at({0, 0, 5}, {0, 0, 0}), 5.0f);
  const frame::Aabb box{{-1, -2, -3}, {3, 2, 1}};
  scene::PerspectiveCamera lens;
  lens.fov_y_degrees = 40.0f;
  c.frame_to_fit(box, lens, 2.0f);  // wide image: the vertical field of view is the narrower
  const float radius = 0.5f * glm::length(box.max - box.min);
  EXPECT_EQ(c.mode(), CameraMode::Orbit);
  expect_near(c.target(), {1, 0, -1});
  EXPECT_NEAR(c.distance(), radius / std::sin(glm::radians(20.0f)), 1e-4f);
  // Tall image: the horizontal half angle atan(tan(20 deg) * 0.5) is the narrower.
  c.frame_to_fit(box, lens, 0.5f);
  EXPECT_NEAR(c.distance(), radius / std::sin(std::atan(std::tan(glm::radians(20.0f)) * 0.5f)), 1e-4f);
}

}  // namespace
}  // namespace specula::viewer
