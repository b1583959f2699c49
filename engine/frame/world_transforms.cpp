#include "frame/world_transforms.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <stdexcept>

#include "scene/transform.h"

namespace specula::frame {
namespace {

using Cache = std::unordered_map<ecs::Entity, WorldTransform>;

const WorldTransform& resolve(const ecs::World& world, ecs::Entity entity, Cache& cache, int depth) {
  if (auto it = cache.find(entity); it != cache.end()) return it->second;
  // A chain longer than the entity count must contain a cycle.
  if (depth > int(world.entity_count())) throw std::runtime_error("world_transforms: cycle in Transform parents");
  const scene::Transform& t = world.get<scene::Transform>(entity);
  WorldTransform out{local_matrix(t.translation, t.rotation, t.scale), world.changed_tick<scene::Transform>(entity)};
  if (!t.parent.is_null() && world.has<scene::Transform>(t.parent)) {
    const WorldTransform& parent = resolve(world, t.parent, cache, depth + 1);
    out.world = parent.world * out.world;
    out.changed_tick = std::max(out.changed_tick, parent.changed_tick);
  }
  return cache.emplace(entity, out).first->second;
}

}  // namespace

glm::mat4 local_matrix(const glm::vec3& translation, const glm::quat& rotation, const glm::vec3& scale) {
  return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(glm::normalize(rotation)) *
         glm::scale(glm::mat4(1.0f), scale);
}

std::unordered_map<ecs::Entity, WorldTransform> world_transforms(const ecs::World& world) {
  Cache cache;
  for (ecs::Entity e : world.entities_with<scene::Transform>()) resolve(world, e, cache, 0);
  return cache;
}

}  // namespace specula::frame
