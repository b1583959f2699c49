#pragma once
// Keyframed animation of an entity's local translation and rotation (its Transform), so scenes
// can have moving objects. Sampling is linear in translation and slerp in rotation.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace specula::scene {

struct Keyframe {
  float time_seconds = 0.0f;                   // >= 0, strictly increasing along the track
  glm::vec3 translation{0.0f};                 // replaces Transform::translation, metres
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // replaces Transform::rotation, unit quaternion

  friend bool operator==(const Keyframe&, const Keyframe&) = default;
};

// The entity also has a Transform; its scale and parent are not animated.
struct Animation {
  std::vector<Keyframe> keyframes;  // at least one
  bool loop = false;                // after the last key: start again (true) or hold it (false)

  friend bool operator==(const Animation&, const Animation&) = default;
};

}  // namespace specula::scene
