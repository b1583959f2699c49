#include "ecs/entity_allocator.h"

#include <limits>
#include <stdexcept>

namespace specula::ecs {

Entity EntityAllocator::allocate() {
  ++alive_count_;
  if (free_head_ < free_.size()) {
    const std::uint32_t index = free_[free_head_++];
    // Compact the queue once its consumed prefix dominates, so it never grows without bound.
    if (free_head_ > 1024 && free_head_ * 2 > free_.size()) {
      free_.erase(free_.begin(), free_.begin() + static_cast<std::ptrdiff_t>(free_head_));
      free_head_ = 0;
    }
    alive_[index] = 1;
    return Entity{index, generations_[index]};
  }
  if (generations_.size() >= Entity::kInvalidIndex) {
    --alive_count_;
    throw std::length_error("ecs: out of entity slots (2^32 - 1 live entities)");
  }
  const auto index = static_cast<std::uint32_t>(generations_.size());
  generations_.push_back(0);
  alive_.push_back(1);
  return Entity{index, 0};
}

bool EntityAllocator::release(Entity entity) {
  if (!alive(entity)) return false;
  --alive_count_;
  alive_[entity.index] = 0;
  // A slot whose generation would wrap is retired instead of reused: reusing it would let a
  // 2^32-despawns-old id look alive again.
  if (generations_[entity.index] == std::numeric_limits<std::uint32_t>::max()) return true;
  ++generations_[entity.index];
  // FIFO reuse spreads generations over all free slots, so stale ids stay detectable longer.
  free_.push_back(entity.index);
  return true;
}

}  // namespace specula::ecs
