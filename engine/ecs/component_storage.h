#pragma once
// A sparse set for one component type: ComponentColumn's bookkeeping plus a dense array of T, so
// that iterating a component walks contiguous memory.
#include <utility>
#include <vector>

#include "ecs/component_column.h"

namespace specula::ecs {

template <class T>
class ComponentStorage final : public ComponentColumn {
 public:
  // Inserts or overwrites the component of `entity`; either way it is stamped changed at `tick`,
  // and a new component is also stamped added.
  T& insert(Entity entity, T value, Tick tick) {
    const std::uint32_t pos = find(entity);
    if (pos != kAbsent) {
      components_[pos] = std::move(value);
      stamp_changed(pos, tick);
      return components_[pos];
    }
    components_.push_back(std::move(value));
    push_entry(entity, tick);
    return components_.back();
  }

  bool erase(Entity entity, Tick tick) override {
    const std::uint32_t pos = find(entity);
    if (pos == kAbsent) return false;
    if (pos + 1 != components_.size()) components_[pos] = std::move(components_.back());
    components_.pop_back();
    swap_remove_entry(pos, tick);
    return true;
  }

  T& at(std::uint32_t pos) { return components_[pos]; }
  const T& at(std::uint32_t pos) const { return components_[pos]; }
  std::span<const T> components() const { return components_; }

 private:
  std::vector<T> components_;  // dense, parallel to entities()
};

}  // namespace specula::ecs
