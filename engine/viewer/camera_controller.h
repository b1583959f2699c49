#pragma once
// The viewer's camera: orbit (around a target) or fly (free look), both started from the scene
// camera's pose, and frame-to-fit (the whole scene in view). The controller only replaces the
// extracted frame's view; lens, size and everything else stay the scene's.
#include <glm/glm.hpp>

#include "frame/frame_data.h"

namespace specula::viewer {

enum class CameraMode { Scene, Orbit, Fly };  // Scene: the scene file's camera, untouched
const char* camera_mode_name(CameraMode mode);

class CameraController {
 public:
  // Takes the pose of `camera` (its position and view direction); orbits around the point
  // `distance` ahead of it.
  void reset(const frame::CameraData& camera, float distance);

  CameraMode mode() const { return mode_; }
  // Keeps the current pose: fly starts where the orbit was, orbit turns around the point ahead.
  void set_mode(CameraMode mode);

  // Orbit: yaw and pitch around the target (radians); fly: turn the view.
  void rotate(float yaw, float pitch);
  // Orbit: moves the target in the view plane; fly: moves forward (z), right (x), up (y). In
  // metres, scaled by the orbit distance for orbit.
  void move(glm::vec3 delta);
  // Orbit only: distance times `factor`.
  void zoom(float factor);
  // Orbit around the bounds' centre at the distance where a sphere around them fills the
  // vertical field of view (and the horizontal one if narrower).
  void frame_to_fit(const frame::Aabb& bounds, const scene::PerspectiveCamera& lens, float aspect);

  // Replaces the frame camera's position and view (nothing in Scene mode).
  void apply(frame::CameraData& camera) const;

  glm::vec3 position() const;
  glm::vec3 forward() const;
  glm::vec3 target() const { return target_; }
  float distance() const { return distance_; }

 private:
  CameraMode mode_ = CameraMode::Scene;
  glm::vec3 target_{0.0f};
  float distance_ = 1.0f;
  float yaw_ = 0.0f, pitch_ = 0.0f;  // forward = (cos p sin y', sin p, -cos p cos y') with y' = -yaw
  glm::vec3 eye_{0.0f};              // fly mode's position
};

// The union of every draw item's world bounds; an empty box at the origin when there are none.
frame::Aabb scene_bounds(const frame::FrameData& frame);

}  // namespace specula::viewer
