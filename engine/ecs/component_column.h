#pragma once
// The type-independent half of a component's sparse set: which entities have the component, where
// each one sits in the dense arrays, the added and changed tick of each, and the log of removals.
// ComponentStorage<T> (component_storage.h) adds the dense array of T that runs parallel to it.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "ecs/entity.h"

namespace specula::ecs {

// One entry of a removal log: `entity` lost the component (or was despawned) at `tick`.
struct Removal {
  Entity entity;
  Tick tick = 0;
};

// Returns the log entries with tick > since. The log is in tick order, so this is a suffix.
std::span<const Removal> removals_after(const std::vector<Removal>& log, Tick since);
// Drops the log entries with tick <= up_to.
void trim_removals(std::vector<Removal>& log, Tick up_to);

class ComponentColumn {
 public:
  // The dense position that means "this entity has no such component".
  static constexpr std::uint32_t kAbsent = 0xFFFFFFFFu;

  virtual ~ComponentColumn() = default;
  ComponentColumn() = default;
  ComponentColumn(const ComponentColumn&) = delete;
  ComponentColumn& operator=(const ComponentColumn&) = delete;

  // Removes the component of `entity` (logging the removal at `tick`); false when it had none.
  virtual bool erase(Entity entity, Tick tick) = 0;

  std::size_t size() const { return entities_.size(); }

  // Dense position of the entity in slot `index`, or kAbsent. Does not check the generation: a
  // World removes every component of a despawned entity, so a slot's entry is always current.
  std::uint32_t find_index(std::uint32_t index) const {
    const std::size_t page = index >> kPageBits;
    if (page >= pages_.size() || !pages_[page]) return kAbsent;
    return pages_[page][index & kPageMask];
  }
  // Dense position of exactly this id (generation included), or kAbsent for a stale id.
  std::uint32_t find(Entity entity) const {
    const std::uint32_t pos = find_index(entity.index);
    return pos != kAbsent && entities_[pos] == entity ? pos : kAbsent;
  }

  std::span<const Entity> entities() const { return entities_; }
  Tick added_tick(std::uint32_t pos) const { return added_[pos]; }
  Tick changed_tick(std::uint32_t pos) const { return changed_[pos]; }
  void stamp_changed(std::uint32_t pos, Tick tick) {
    changed_[pos] = tick;
    note_changed(tick);
  }
  // The two halves of stamp_changed, for loops that stamp many entries with one tick: they call
  // note_changed once after the loop instead of once per entry.
  void stamp_changed_entry(std::uint32_t pos, Tick tick) { changed_[pos] = tick; }
  void note_changed(Tick tick) {
    if (tick > last_changed_) last_changed_ = tick;
  }
  // The latest tick at which any entry was inserted, stamped changed or removed: lets "did
  // anything of this type change since N" answer in O(1).
  Tick last_changed() const { return last_changed_; }
  std::span<const Removal> removed_after(Tick since) const { return removals_after(removals_, since); }
  void trim_removed(Tick up_to) { trim_removals(removals_, up_to); }

 protected:
  // Appends `entity` at dense position size() with both ticks set to `tick`; returns the position.
  std::uint32_t push_entry(Entity entity, Tick tick);
  // Moves the last entry into `pos` and drops the last slot (the caller does the same with its T
  // array), then logs the removal of the entity that was at `pos`.
  void swap_remove_entry(std::uint32_t pos, Tick tick);

 private:
  // Sparse pages of 4096 slots keep memory proportional to the index ranges that hold the component
  // rather than to the largest entity index: a component on a few entities costs a few pages.
  static constexpr std::uint32_t kPageBits = 12;
  static constexpr std::uint32_t kPageSize = 1u << kPageBits;
  static constexpr std::uint32_t kPageMask = kPageSize - 1;

  void set_sparse(std::uint32_t index, std::uint32_t pos);

  std::vector<std::unique_ptr<std::uint32_t[]>> pages_;
  std::vector<Entity> entities_;  // dense: entities_[pos] owns component pos
  std::vector<Tick> added_;       // dense: tick when the component was inserted onto the entity
  std::vector<Tick> changed_;     // dense: tick of the last mutable access (insert included)
  std::vector<Removal> removals_;
  Tick last_changed_ = 0;
};

}  // namespace specula::ecs
