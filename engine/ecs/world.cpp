#include "ecs/world.h"

#include "ecs/commands.h"

namespace specula::ecs {

bool World::despawn(Entity entity) {
  if (!alive(entity)) return false;
  forbid_during_iteration("despawn", "", entity);
  for (const auto& storage : storages_) {
    if (storage) storage->erase(entity, tick_);
  }
  entities_.release(entity);
  despawned_.push_back(Removal{entity, tick_});
  return true;
}

std::vector<Entity> World::entities() const {
  std::vector<Entity> result;
  result.reserve(entities_.alive_count());
  for (std::uint32_t index = 0; index < entities_.index_end(); ++index) {
    const Entity entity = entities_.at_index(index);
    if (!entity.is_null()) result.push_back(entity);
  }
  return result;
}

std::vector<Entity> World::despawned_since(Tick since) const {
  std::vector<Entity> result;
  for (const Removal& removal : removals_after(despawned_, since)) result.push_back(removal.entity);
  return result;
}

void World::trim_history(Tick up_to) {
  trim_removals(despawned_, up_to);
  for (const auto& storage : storages_) {
    if (storage) storage->trim_removed(up_to);
  }
}

ApplyStats World::apply(Commands& commands) {
  if (commands.world_ != this) {
    throw EcsError("ecs: apply(commands): the Commands buffer was made for another World");
  }
  forbid_during_iteration("apply", "", kNullEntity);
  // Take the queue first: a command that throws leaves an empty buffer, not a half-run one that
  // would run its first commands twice on the next apply.
  auto queue = std::move(commands.queue_);
  commands.queue_.clear();
  ApplyStats stats;
  for (auto& command : queue) {
    if (command->run(*this)) {
      ++stats.applied;
    } else {
      ++stats.skipped_stale;
    }
  }
  return stats;
}

void World::forbid_during_iteration(std::string_view operation, std::string_view type, Entity entity) const {
  if (iteration_depth_ == 0) return;
  throw_ecs_error(operation, type, entity,
                  "structural change inside World::each; record it in Commands and apply it after the loop");
}

}  // namespace specula::ecs
