#pragma once
// The loop behind World::each: walk the smallest of the queried sparse sets, look the entity up in
// the others, apply the tick filter, stamp the mutably fetched components and call the system.
// Internal to the ecs module; include ecs/world.h instead.
#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "ecs/component_storage.h"
#include "ecs/query_filter.h"

namespace specula::ecs::detail {

// `const T` in a query fetches through a const storage: read-only, never stamped changed.
template <class T>
using StorageFor = std::conditional_t<std::is_const_v<T>, const ComponentStorage<std::remove_const_t<T>>,
                                      ComponentStorage<T>>;

template <class... Ts>
inline constexpr bool kAllDistinct = true;
template <class T, class... Rest>
inline constexpr bool kAllDistinct<T, Rest...> =
    (!std::is_same_v<ComponentOf<T>, ComponentOf<Rest>> && ...) && kAllDistinct<Rest...>;

struct NoFilter {
  static constexpr bool accepts(Entity) { return true; }
};

// A Changed<T> or Added<T> resolved against a World: the column of T (null when no entity has T,
// so nothing passes), the tick, and which of the two ticks it reads.
struct TickFilter {
  const ComponentColumn* column = nullptr;
  Tick since = 0;
  bool on_added = false;

  bool accepts(Entity entity) const {
    if (column == nullptr) return false;
    const std::uint32_t pos = column->find_index(entity.index);
    if (pos == ComponentColumn::kAbsent) return false;
    return (on_added ? column->added_tick(pos) : column->changed_tick(pos)) > since;
  }
};

template <class Fn, class... Args>
void call_system(Fn& fn, Entity entity, Args&... components) {
  // Systems may take the entity first (Bevy's `Entity` in a query) or just the components.
  if constexpr (std::is_invocable_v<Fn&, Entity, Args&...>) {
    fn(entity, components...);
  } else {
    static_assert(std::is_invocable_v<Fn&, Args&...>,
                  "World::each: the callable must take (Entity, T&...) or (T&...), with const T& "
                  "for const-qualified query types");
    fn(components...);
  }
}

template <class... Ts>
class QueryLoop {
 public:
  using Storages = std::tuple<StorageFor<Ts>*...>;

  template <class Filter, class Fn>
  static void run(const Storages& storages, const Filter& filter, Tick stamp, Fn& fn) {
    run_driven(storages, filter, stamp, fn, std::index_sequence_for<Ts...>{});
  }

 private:
  static constexpr std::size_t kCount = sizeof...(Ts);

  template <class Filter, class Fn, std::size_t... I>
  static void run_driven(const Storages& storages, const Filter& filter, Tick stamp, Fn& fn,
                         std::index_sequence<I...> seq) {
    // Drive by the smallest set: every entity of the result is in it, and the others are
    // checked by an O(1) sparse lookup.
    const std::array<std::size_t, kCount> sizes{std::get<I>(storages)->size()...};
    std::size_t driver = 0;
    for (std::size_t i = 1; i < kCount; ++i) {
      if (sizes[i] < sizes[driver]) driver = i;
    }
    ((driver == I ? walk<I>(storages, filter, stamp, fn, seq) : void()), ...);
  }

  template <std::size_t D, class Filter, class Fn, std::size_t... I>
  static void walk(const Storages& storages, const Filter& filter, Tick stamp, Fn& fn,
                   std::index_sequence<I...>) {
    const auto entities = std::get<D>(storages)->entities();
    const std::size_t count = entities.size();
    bool visited_any = false;
    for (std::size_t j = 0; j < count; ++j) {
      const Entity entity = entities[j];
      std::array<std::uint32_t, kCount> pos{};
      const bool has_all =
          ((pos[I] = (I == D) ? static_cast<std::uint32_t>(j) : std::get<I>(storages)->find_index(entity.index),
            pos[I] != ComponentColumn::kAbsent) &&
           ...);
      if (!has_all || !filter.accepts(entity)) continue;
      visited_any = true;
      (stamp_if_mutable<Ts>(std::get<I>(storages), pos[I], stamp), ...);
      call_system(fn, entity, std::get<I>(storages)->at(pos[I])...);
    }
    if (visited_any) (note_if_mutable<Ts>(std::get<I>(storages), stamp), ...);
  }

  template <class T>
  static void stamp_if_mutable(StorageFor<T>* storage, std::uint32_t pos, Tick stamp) {
    if constexpr (!std::is_const_v<T>) storage->stamp_changed_entry(pos, stamp);
  }
  template <class T>
  static void note_if_mutable(StorageFor<T>* storage, Tick stamp) {
    if constexpr (!std::is_const_v<T>) storage->note_changed(stamp);
  }
};

}  // namespace specula::ecs::detail
