#pragma once
// The World owns every entity, component and resource. Components are plain structs stored in one
// sparse set per type; systems are free functions that call World::each. See docs/ecs.md.
//
//   World world;
//   Entity box = world.spawn(Transform{}, MeshInstance{.mesh = 3});
//   world.each<Transform, const MeshInstance>([](Entity, Transform& t, const MeshInstance&) {...});
//   const Tick seen = world.advance_tick();
//   ... later: if (world.any_changed_since<Transform>(seen)) rerender_probe();
#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "ecs/component_storage.h"
#include "ecs/component_type.h"
#include "ecs/ecs_error.h"
#include "ecs/entity.h"
#include "ecs/entity_allocator.h"
#include "ecs/query_filter.h"
#include "ecs/query_loop.h"

namespace specula::ecs {

class Commands;

// What World::apply did with a Commands buffer.
struct ApplyStats {
  std::size_t applied = 0;
  // Commands whose entity had been despawned by the time they ran (for example two systems both
  // despawning the same entity); they are dropped, not errors.
  std::size_t skipped_stale = 0;
};

class World {
 public:
  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept = default;
  World& operator=(World&&) noexcept = default;
  ~World() = default;

  // ---- Entities -------------------------------------------------------------------------------

  // A new live entity without components. Never touches component storage, so it is allowed
  // inside World::each (Commands::spawn relies on that).
  Entity spawn() { return entities_.allocate(); }
  // A new entity with these components, all stamped added and changed at tick().
  template <class... Cs>
  Entity spawn(Cs&&... components);
  // Removes every component of `entity` (each logged as a removal of its type) and logs the
  // despawn; false for a stale or null id. Structural: not allowed inside World::each.
  bool despawn(Entity entity);
  bool alive(Entity entity) const { return entities_.alive(entity); }
  std::size_t entity_count() const { return entities_.alive_count(); }
  // Every live entity in ascending index order.
  std::vector<Entity> entities() const;

  // ---- Components -----------------------------------------------------------------------------

  // Adds or overwrites T on `entity`; stamps changed (and added when new). Throws EcsError for a
  // stale id, and for a new component inside World::each (an overwrite is allowed there).
  template <class T>
  ComponentOf<T>& insert(Entity entity, T&& component);
  // Removes T from `entity` and logs the removal; false when stale or without T. Structural.
  template <class T>
  bool remove(Entity entity);
  template <class T>
  bool has(Entity entity) const {
    const auto* storage = find_storage<T>();
    return storage != nullptr && storage->find(entity) != ComponentColumn::kAbsent;
  }
  // Read access, never stamps. Throws EcsError when the id is stale or the entity lacks T.
  template <class T>
  const T& get(Entity entity) const;
  // Write access: stamps T's changed tick with tick() at the call. Throws like get().
  template <class T>
  T& get_mut(Entity entity);
  // nullptr instead of throwing; try_get_mut stamps only when it returns a component.
  template <class T>
  const T* try_get(Entity entity) const;
  template <class T>
  T* try_get_mut(Entity entity);
  // How many entities have T, and which (in storage order, which removals permute).
  template <class T>
  std::size_t count() const {
    const auto* storage = find_storage<T>();
    return storage == nullptr ? 0 : storage->size();
  }
  template <class T>
  std::span<const Entity> entities_with() const {
    const auto* storage = find_storage<T>();
    return storage == nullptr ? std::span<const Entity>{} : storage->entities();
  }

  // ---- Queries --------------------------------------------------------------------------------

  // Calls fn(Entity, T&...) or fn(T&...) for every entity that has all of Ts. A const-qualified
  // type (`each<const Mesh, Transform>`) is fetched read-only; every other type is stamped changed
  // for each visited entity, as if get_mut had been called. Inside fn, do not add or remove
  // components or despawn (EcsError): record that in Commands and apply it after the loop.
  template <class... Ts, class Fn>
  void each(Fn&& fn);
  // The same, visiting only entities that pass a Changed<U> or Added<U> filter.
  template <class... Ts, class Filter, class Fn>
  void each(const Filter& filter, Fn&& fn);
  // Read-only queries on a const World: every type is fetched as const, nothing is stamped.
  template <class... Ts, class Fn>
  void each(Fn&& fn) const;
  template <class... Ts, class Filter, class Fn>
  void each(const Filter& filter, Fn&& fn) const;

  // ---- Change ticks ---------------------------------------------------------------------------

  // The tick that writes are stamped with now. Starts at 1, so tick 0 means "before anything".
  Tick tick() const { return tick_; }
  // Closes the current tick and returns it: everything written so far has a stamp <= the
  // returned value and everything written from now on a stamp > it. Call it once per frame; an
  // observer that wants to see exactly the writes after a point calls it there too.
  Tick advance_tick() { return tick_++; }
  // The tick T was added to / last mutably accessed on `entity`; 0 when the entity lacks T.
  template <class T>
  Tick added_tick(Entity entity) const;
  template <class T>
  Tick changed_tick(Entity entity) const;
  // True when some T was inserted, mutably accessed or removed (despawns included) after
  // `since`. O(1).
  template <class T>
  bool any_changed_since(Tick since) const;
  // The entities whose T has changed (resp. added) tick > since.
  template <class T>
  std::vector<Entity> changed_since(Tick since) const;
  template <class T>
  std::vector<Entity> added_since(Tick since) const;
  // Entities that lost T after `since` (remove<T> or despawn), in the order it happened. An entity
  // that lost T and got it back is in both this list and added_since.
  template <class T>
  std::vector<Entity> removed_since(Tick since) const;
  // Entities despawned after `since`, in despawn order.
  std::vector<Entity> despawned_since(Tick since) const;
  // Forgets removal and despawn records with tick <= up_to, so the logs do not grow forever. Pass
  // the oldest tick any system will still ask about.
  void trim_history(Tick up_to);

  // ---- Deferred changes -----------------------------------------------------------------------

  // Runs the commands in the order they were recorded and empties the buffer. Structural: not
  // allowed inside World::each. Throws EcsError when `commands` was made for another World.
  ApplyStats apply(Commands& commands);

  // ---- Resources (one value per type, outside any entity) -------------------------------------

  template <class R>
  ComponentOf<R>& insert_resource(R&& resource);
  // Throws EcsError when there is no R.
  template <class R>
  R& resource();
  template <class R>
  const R& resource() const;
  template <class R>
  R* try_resource();
  template <class R>
  const R* try_resource() const;
  template <class R>
  bool remove_resource();

 private:
  template <class T>
  const ComponentStorage<ComponentOf<T>>* find_storage() const;
  template <class T>
  ComponentStorage<ComponentOf<T>>* find_storage();
  template <class T>
  ComponentStorage<ComponentOf<T>>& storage_for_insert();
  template <class T>
  std::uint32_t position_or_throw(std::string_view operation, Entity entity) const;
  // Throws EcsError when called inside World::each.
  void forbid_during_iteration(std::string_view operation, std::string_view type, Entity entity) const;
  template <class U>
  detail::TickFilter bind(const Changed<U>& filter) const {
    return {find_storage<U>(), filter.since, false};
  }
  template <class U>
  detail::TickFilter bind(const Added<U>& filter) const {
    return {find_storage<U>(), filter.since, true};
  }
  static detail::NoFilter bind(const detail::NoFilter& filter) { return filter; }
  template <class... Ts, class Filter, class Fn>
  static void run_query(typename detail::QueryLoop<Ts...>::Storages storages, const Filter& filter,
                        Tick stamp, Fn& fn);

  // Counts nested World::each calls; structural changes check it.
  class IterationScope {
   public:
    explicit IterationScope(const World& world) : world_(world) { ++world_.iteration_depth_; }
    ~IterationScope() { --world_.iteration_depth_; }
    IterationScope(const IterationScope&) = delete;
    IterationScope& operator=(const IterationScope&) = delete;

   private:
    const World& world_;
  };

  EntityAllocator entities_;
  std::vector<std::unique_ptr<ComponentColumn>> storages_;  // indexed by type_id<T>()
  std::vector<std::shared_ptr<void>> resources_;            // indexed by type_id<R>()
  std::vector<Removal> despawned_;
  Tick tick_ = 1;
  mutable int iteration_depth_ = 0;
};

}  // namespace specula::ecs

#include "ecs/world_templates.h"
