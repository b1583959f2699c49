#pragma once
// Definitions of World's member templates; included at the end of ecs/world.h, never directly.
#include <type_traits>

namespace specula::ecs {

// ---- Storage lookup ------------------------------------------------------------------------------

template <class T>
const ComponentStorage<ComponentOf<T>>* World::find_storage() const {
  const std::size_t id = type_id<T>();
  if (id >= storages_.size() || !storages_[id]) return nullptr;
  return static_cast<const ComponentStorage<ComponentOf<T>>*>(storages_[id].get());
}

template <class T>
ComponentStorage<ComponentOf<T>>* World::find_storage() {
  return const_cast<ComponentStorage<ComponentOf<T>>*>(std::as_const(*this).find_storage<T>());
}

template <class T>
ComponentStorage<ComponentOf<T>>& World::storage_for_insert() {
  const std::size_t id = type_id<T>();
  if (id >= storages_.size()) storages_.resize(id + 1);
  if (!storages_[id]) storages_[id] = std::make_unique<ComponentStorage<ComponentOf<T>>>();
  return static_cast<ComponentStorage<ComponentOf<T>>&>(*storages_[id]);
}

template <class T>
std::uint32_t World::position_or_throw(std::string_view operation, Entity entity) const {
  if (!alive(entity)) throw_ecs_error(operation, type_name<T>(), entity, "entity is not alive (stale or null id)");
  const auto* storage = find_storage<T>();
  const std::uint32_t pos = storage == nullptr ? ComponentColumn::kAbsent : storage->find(entity);
  if (pos == ComponentColumn::kAbsent) throw_ecs_error(operation, type_name<T>(), entity, "entity has no such component");
  return pos;
}

// ---- Entities and components ---------------------------------------------------------------------

template <class... Cs>
Entity World::spawn(Cs&&... components) {
  const Entity entity = spawn();
  (insert(entity, std::forward<Cs>(components)), ...);
  return entity;
}

template <class T>
ComponentOf<T>& World::insert(Entity entity, T&& component) {
  using C = ComponentOf<T>;
  static_assert(std::is_move_constructible_v<C>, "components are plain movable structs");
  if (!alive(entity)) throw_ecs_error("insert", type_name<C>(), entity, "entity is not alive (stale or null id)");
  if (iteration_depth_ > 0 && !has<C>(entity)) forbid_during_iteration("insert", type_name<C>(), entity);
  return storage_for_insert<C>().insert(entity, C(std::forward<T>(component)), tick_);
}

template <class T>
bool World::remove(Entity entity) {
  auto* storage = find_storage<T>();
  if (storage == nullptr || storage->find(entity) == ComponentColumn::kAbsent) return false;
  forbid_during_iteration("remove", type_name<T>(), entity);
  return storage->erase(entity, tick_);
}

template <class T>
const T& World::get(Entity entity) const {
  const std::uint32_t pos = position_or_throw<T>("get", entity);  // first: throws when there is no storage
  return find_storage<T>()->at(pos);
}

template <class T>
T& World::get_mut(Entity entity) {
  const std::uint32_t pos = position_or_throw<T>("get_mut", entity);
  auto* storage = find_storage<T>();
  storage->stamp_changed(pos, tick_);
  return storage->at(pos);
}

template <class T>
const T* World::try_get(Entity entity) const {
  const auto* storage = find_storage<T>();
  if (storage == nullptr) return nullptr;
  const std::uint32_t pos = storage->find(entity);
  return pos == ComponentColumn::kAbsent ? nullptr : &storage->at(pos);
}

template <class T>
T* World::try_get_mut(Entity entity) {
  auto* storage = find_storage<T>();
  if (storage == nullptr) return nullptr;
  const std::uint32_t pos = storage->find(entity);
  if (pos == ComponentColumn::kAbsent) return nullptr;
  storage->stamp_changed(pos, tick_);
  return &storage->at(pos);
}

// ---- Queries -------------------------------------------------------------------------------------

template <class... Ts, class Filter, class Fn>
void World::run_query(typename detail::QueryLoop<Ts...>::Storages storages, const Filter& filter,
                      Tick stamp, Fn& fn) {
  static_assert(sizeof...(Ts) > 0, "World::each needs at least one component type");
  static_assert((!std::is_reference_v<Ts> && ...), "World::each takes component types, not references");
  static_assert(detail::kAllDistinct<Ts...>, "World::each: a component type appears twice");
  const bool all_present = std::apply([](auto*... s) { return ((s != nullptr) && ...); }, storages);
  if (!all_present) return;  // some type has no storage yet, so no entity has all of them
  detail::QueryLoop<Ts...>::run(storages, filter, stamp, fn);
}

template <class... Ts, class Fn>
void World::each(Fn&& fn) {
  each<Ts...>(detail::NoFilter{}, std::forward<Fn>(fn));
}

template <class... Ts, class Filter, class Fn>
void World::each(const Filter& filter, Fn&& fn) {
  const auto bound = bind(filter);
  IterationScope scope(*this);
  run_query<Ts...>({find_storage<Ts>()...}, bound, tick_, fn);
}

template <class... Ts, class Fn>
void World::each(Fn&& fn) const {
  each<Ts...>(detail::NoFilter{}, std::forward<Fn>(fn));
}

template <class... Ts, class Filter, class Fn>
void World::each(const Filter& filter, Fn&& fn) const {
  const auto bound = bind(filter);
  IterationScope scope(*this);
  run_query<const ComponentOf<Ts>...>({find_storage<Ts>()...}, bound, tick_, fn);
}

// ---- Change ticks --------------------------------------------------------------------------------

template <class T>
Tick World::added_tick(Entity entity) const {
  const auto* storage = find_storage<T>();
  const std::uint32_t pos = storage == nullptr ? ComponentColumn::kAbsent : storage->find(entity);
  return pos == ComponentColumn::kAbsent ? 0 : storage->added_tick(pos);
}

template <class T>
Tick World::changed_tick(Entity entity) const {
  const auto* storage = find_storage<T>();
  const std::uint32_t pos = storage == nullptr ? ComponentColumn::kAbsent : storage->find(entity);
  return pos == ComponentColumn::kAbsent ? 0 : storage->changed_tick(pos);
}

template <class T>
bool World::any_changed_since(Tick since) const {
  const auto* storage = find_storage<T>();
  return storage != nullptr && storage->last_changed() > since;
}

template <class T>
std::vector<Entity> World::changed_since(Tick since) const {
  std::vector<Entity> result;
  each<T>(Changed<T>{since}, [&](Entity entity, const ComponentOf<T>&) { result.push_back(entity); });
  return result;
}

template <class T>
std::vector<Entity> World::added_since(Tick since) const {
  std::vector<Entity> result;
  each<T>(Added<T>{since}, [&](Entity entity, const ComponentOf<T>&) { result.push_back(entity); });
  return result;
}

template <class T>
std::vector<Entity> World::removed_since(Tick since) const {
  std::vector<Entity> result;
  if (const auto* storage = find_storage<T>()) {
    for (const Removal& removal : storage->removed_after(since)) result.push_back(removal.entity);
  }
  return result;
}

// ---- Resources -----------------------------------------------------------------------------------

template <class R>
ComponentOf<R>& World::insert_resource(R&& resource) {
  using C = ComponentOf<R>;
  const std::size_t id = type_id<C>();
  if (id >= resources_.size()) resources_.resize(id + 1);
  // A shared_ptr<void> keeps the right deleter and a stable address, so references handed out by
  // resource<R>() survive inserting other resources.
  auto value = std::make_shared<C>(std::forward<R>(resource));
  C& ref = *value;
  resources_[id] = std::move(value);
  return ref;
}

template <class R>
const R* World::try_resource() const {
  const std::size_t id = type_id<R>();
  if (id >= resources_.size() || !resources_[id]) return nullptr;
  return static_cast<const R*>(resources_[id].get());
}

template <class R>
R* World::try_resource() {
  return const_cast<R*>(std::as_const(*this).try_resource<R>());
}

template <class R>
const R& World::resource() const {
  const R* value = try_resource<R>();
  if (value == nullptr) throw_ecs_error("resource", type_name<R>(), kNullEntity, "no such resource");
  return *value;
}

template <class R>
R& World::resource() {
  return const_cast<R&>(std::as_const(*this).resource<R>());
}

template <class R>
bool World::remove_resource() {
  const std::size_t id = type_id<R>();
  if (id >= resources_.size() || !resources_[id]) return false;
  resources_[id].reset();
  return true;
}

}  // namespace specula::ecs
