#pragma once
// Where an entity sits: a local TRS transform relative to an optional parent entity.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "ecs/entity.h"

namespace specula::scene {

// A local transform; the world transform is parent's world * translate * rotate * scale.
// Conventions are glTF's: metres, right-handed, +Y up; a camera, light or projector without its
// own pose looks down its local -Z.
struct Transform {
  glm::vec3 translation{0.0f};                   // metres, in the parent's frame
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};    // unit quaternion (glm order: w, x, y, z); kept
                                                 // as the file wrote it (unit within 1e-3), so
                                                 // normalise before building a matrix
  glm::vec3 scale{1.0f};                         // per axis, non-zero (negative mirrors)
  ecs::Entity parent = ecs::kNullEntity;         // kNullEntity: a root of the scene

  friend bool operator==(const Transform&, const Transform&) = default;
};

}  // namespace specula::scene
