#pragma once
// World transforms of every entity with a Transform: parent's world * T * R * S, through the
// whole parent chain (scene files forbid cycles; a cycle here throws instead of looping).
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include <unordered_map>

#include "ecs/world.h"

namespace specula::frame {

struct WorldTransform {
  glm::mat4 world{1.0f};
  ecs::Tick changed_tick = 0;  // newest Transform change along the chain
};

// The local matrix of one Transform (rotation normalised first).
glm::mat4 local_matrix(const glm::vec3& translation, const glm::quat& rotation, const glm::vec3& scale);

// Keyed by entity; entities without a Transform are absent (and a parent without one counts as
// the identity).
std::unordered_map<ecs::Entity, WorldTransform> world_transforms(const ecs::World& world);

}  // namespace specula::frame
