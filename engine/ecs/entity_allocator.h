#pragma once
// Hands out generational entity ids and recycles the slots of despawned entities.
#include <cstdint>
#include <vector>

#include "ecs/entity.h"

namespace specula::ecs {

class EntityAllocator {
 public:
  // Returns a live id: a recycled slot (oldest free first) with its bumped generation, or a new slot.
  Entity allocate();
  // Kills `entity`; returns false (and changes nothing) when it was not alive.
  bool release(Entity entity);
  bool alive(Entity entity) const {
    return entity.index < generations_.size() && alive_[entity.index] != 0 &&
           generations_[entity.index] == entity.generation;
  }
  std::size_t alive_count() const { return alive_count_; }
  // One past the largest index ever handed out: the range to scan for live entities.
  std::uint32_t index_end() const { return static_cast<std::uint32_t>(generations_.size()); }
  // The live id in slot `index`, or kNullEntity when the slot is free.
  Entity at_index(std::uint32_t index) const {
    if (index >= generations_.size() || alive_[index] == 0) return kNullEntity;
    return Entity{index, generations_[index]};
  }

 private:
  std::vector<std::uint32_t> generations_;  // current generation of each slot
  std::vector<std::uint8_t> alive_;         // 1 while the slot's current generation is alive
  std::vector<std::uint32_t> free_;         // released slots, reused first-in first-out
  std::size_t free_head_ = 0;               // free_[free_head_..] are the slots still free
  std::size_t alive_count_ = 0;
};

}  // namespace specula::ecs
