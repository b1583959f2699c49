#pragma once
// Entity ids and the logical clock that change detection uses. Both are plain values: copy them,
// store them in components, compare them; the World decides whether an id is still alive.
#include <compare>
#include <cstdint>
#include <functional>

namespace specula::ecs {

// A generational id: `index` names a slot that the World reuses after a despawn, `generation`
// counts how often that slot has been reused. An id whose generation no longer matches its slot
// is stale, so an old id can never reach the new entity that took its slot.
struct Entity {
  static constexpr std::uint32_t kInvalidIndex = 0xFFFFFFFFu;

  std::uint32_t index = kInvalidIndex;
  std::uint32_t generation = 0;

  constexpr bool is_null() const { return index == kInvalidIndex; }
  // One 64-bit value (generation in the high half) for hashing and serialization.
  constexpr std::uint64_t to_bits() const {
    return (std::uint64_t{generation} << 32) | std::uint64_t{index};
  }
  static constexpr Entity from_bits(std::uint64_t bits) {
    return Entity{static_cast<std::uint32_t>(bits), static_cast<std::uint32_t>(bits >> 32)};
  }
  friend constexpr bool operator==(Entity, Entity) = default;
  friend constexpr auto operator<=>(Entity a, Entity b) { return a.to_bits() <=> b.to_bits(); }
};

// The id that names no entity; never alive.
inline constexpr Entity kNullEntity{};

// The World's logical clock. Every component write is stamped with the World's current tick;
// World::advance_tick() closes a tick so that later writes get a strictly greater stamp. 64 bits
// so that the clock never wraps (2^64 ticks at a million ticks a second is 500,000 years), which
// keeps every comparison a plain `>`.
using Tick = std::uint64_t;

}  // namespace specula::ecs

template <>
struct std::hash<specula::ecs::Entity> {
  std::size_t operator()(specula::ecs::Entity e) const noexcept {
    return std::hash<std::uint64_t>{}(e.to_bits());
  }
};
