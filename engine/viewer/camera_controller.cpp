#include "viewer/camera_controller.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace specula::viewer {
namespace {

constexpr float kMaxPitch = 1.55f;  // just short of straight up or down, where lookAt degenerates

glm::vec3 direction(float yaw, float pitch) {
  return {-std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
}

}  // namespace

const char* camera_mode_name(CameraMode mode) {
  switch (mode) {
    case CameraMode::Scene: return "scene";
    case CameraMode::Orbit: return "orbit";
    case CameraMode::Fly: return "fly";
  }
  return "scene";
}

void CameraController::reset(const frame::CameraData& camera, float distance) {
  const glm::mat4 world = glm::inverse(camera.view);
  const glm::vec3 f = glm::normalize(-glm::vec3(world[2]));
  pitch_ = std::asin(std::clamp(f.y, -1.0f, 1.0f));
  yaw_ = std::atan2(-f.x, -f.z);
  eye_ = camera.position;
  distance_ = std::max(distance, 1e-3f);
  target_ = eye_ + f * distance_;
}

void CameraController::set_mode(CameraMode mode) {
  eye_ = position();
  target_ = eye_ + forward() * distance_;
  mode_ = mode;
}

glm::vec3 CameraController::forward() const { return direction(yaw_, pitch_); }

glm::vec3 CameraController::position() const {
  return mode_ == CameraMode::Orbit ? target_ - forward() * distance_ : eye_;
}

void CameraController::rotate(float yaw, float pitch) {
  const glm::vec3 eye = position();
  yaw_ += yaw;
  pitch_ = std::clamp(pitch_ + pitch, -kMaxPitch, kMaxPitch);
  if (mode_ == CameraMode::Fly) target_ = eye + forward() * distance_;
}

void CameraController::move(glm::vec3 delta) {
  const glm::vec3 f = forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, f);
  if (mode_ == CameraMode::Orbit) {
    target_ += (right * delta.x + up * delta.y + f * delta.z) * distance_;
  } else {
    eye_ += right * delta.x + up * delta.y + f * delta.z;
    target_ = eye_ + f * distance_;
  }
}

void CameraController::zoom(float factor) { distance_ = std::max(distance_ * factor, 1e-3f); }

void CameraController::frame_to_fit(const frame::Aabb& bounds, const scene::PerspectiveCamera& lens, float aspect) {
  target_ = 0.5f * (bounds.min + bounds.max);
  const float radius = std::max(0.5f * glm::length(bounds.max - bounds.min), 1e-3f);
  const float half_y = glm::radians(lens.fov_y_degrees) * 0.5f;
  const float half_x = std::atan(std::tan(half_y) * aspect);
  distance_ = radius / std::sin(std::min(half_y, half_x));
  mode_ = CameraMode::Orbit;
  eye_ = position();
}

void CameraController::apply(frame::CameraData& camera) const {
  if (mode_ == CameraMode::Scene) return;
  const glm::vec3 eye = position();
  camera.position = eye;
  camera.view = glm::lookAt(eye, eye + forward(), glm::vec3(0, 1, 0));
}

frame::Aabb scene_bounds(const frame::FrameData& frame) {
  if (frame.draws.empty()) return {};
  frame::Aabb b = frame.draws.front().world_bounds;
  for (const frame::DrawItem& d : frame.draws) {
    b.min = glm::min(b.min, d.world_bounds.min);
    b.max = glm::max(b.max, d.world_bounds.max);
  }
  return b;
}

}  // namespace specula::viewer
