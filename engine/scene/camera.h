#pragma once
// A perspective camera component. Named PerspectiveCamera because scene::Camera is the glTF
// import record (gltf_scene.h); this is the ECS component a renderer looks through.
#include <optional>

namespace specula::scene {

// Looks down the entity's local -Z with +Y up (glTF convention), from its Transform.
struct PerspectiveCamera {
  float fov_y_degrees = 60.0f;        // full vertical field of view, in (0, 180)
  std::optional<float> aspect;        // width / height; nullopt ("auto") = the viewport's
  float near = 0.1f;                  // metres, > 0
  float far = 1000.0f;                // metres, > near

  friend bool operator==(const PerspectiveCamera&, const PerspectiveCamera&) = default;
};

}  // namespace specula::scene
