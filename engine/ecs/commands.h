#pragma once
// A buffer of structural changes recorded while iterating and applied at a sync point with
// World::apply, so that systems never add, remove or despawn under a running query.
//
//   Commands commands(world);
//   world.each<const Health>([&](Entity e, const Health& h) { if (h.hp <= 0) commands.despawn(e); });
//   world.apply(commands);
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "ecs/world.h"

namespace specula::ecs {

class Commands {
 public:
  explicit Commands(World& world) : world_(&world) {}

  // Reserves a live id now (allowed during iteration: it touches no component storage) so that
  // later commands and other components can refer to it; the entity has no components until
  // apply. Dropping the buffer without applying it leaves that entity alive and empty.
  Entity spawn() { return world_->spawn(); }
  // The same, with components that are inserted (stamped added) at apply.
  template <class... Cs>
  Entity spawn(Cs&&... components) {
    const Entity entity = spawn();
    (insert(entity, std::forward<Cs>(components)), ...);
    return entity;
  }
  // At apply: World::insert; skipped when the entity is no longer alive.
  template <class T>
  void insert(Entity entity, T&& component) {
    push([entity, value = ComponentOf<T>(std::forward<T>(component))](World& world) mutable {
      if (!world.alive(entity)) return false;
      world.insert(entity, std::move(value));
      return true;
    });
  }
  // At apply: World::remove<T>; skipped when the entity is no longer alive.
  template <class T>
  void remove(Entity entity) {
    push([entity](World& world) {
      if (!world.alive(entity)) return false;
      world.remove<T>(entity);
      return true;
    });
  }
  // At apply: World::despawn; skipped when the entity is no longer alive.
  void despawn(Entity entity) {
    push([entity](World& world) { return world.despawn(entity); });
  }

  std::size_t size() const { return queue_.size(); }
  bool empty() const { return queue_.empty(); }

 private:
  friend class World;

  // A type-erased command that, unlike std::function, may own a move-only component. run()
  // returns false when the command's entity was stale at apply.
  struct Command {
    virtual ~Command() = default;
    virtual bool run(World& world) = 0;
  };
  template <class Fn>
  struct CommandFn final : Command {
    explicit CommandFn(Fn f) : fn(std::move(f)) {}
    bool run(World& world) override { return fn(world); }
    Fn fn;
  };
  template <class Fn>
  void push(Fn fn) {
    queue_.push_back(std::make_unique<CommandFn<Fn>>(std::move(fn)));
  }

  World* world_;
  std::vector<std::unique_ptr<Command>> queue_;
};

}  // namespace specula::ecs
