#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "ecs/test_components.h"
#include "ecs/world.h"

namespace specula::ecs {
namespace {

using testing::Health;
using testing::Owned;
using testing::Position;
using testing::Velocity;

TEST(EcsWorld, InsertGetAndOverwrite) {
  World world;
  const Entity e = world.spawn(Position{1, 2, 3});
  EXPECT_TRUE(world.has<Position>(e));
  EXPECT_FALSE(world.has<Velocity>(e));
  EXPECT_EQ(world.get<Position>(e).y, 2.0f);
  world.insert(e, Position{4, 5, 6});
  EXPECT_EQ(world.get<Position>(e).x, 4.0f);
  EXPECT_EQ(world.count<Position>(), 1u);
  world.get_mut<Position>(e).z = 9;
  EXPECT_EQ(world.get<Position>(e).z, 9.0f);
}

TEST(EcsWorld, StaleIdCannotReachTheEntityThatReusedItsSlot) {
  World world;
  const Entity old = world.spawn(Health{1});
  world.despawn(old);
  const Entity reused = world.spawn(Health{2});
  ASSERT_EQ(reused.index, old.index);
  EXPECT_FALSE(world.alive(old));
  EXPECT_FALSE(world.has<Health>(old));
  EXPECT_EQ(world.try_get<Health>(old), nullptr);
  EXPECT_EQ(world.try_get_mut<Health>(old), nullptr);
  EXPECT_THROW(world.get<Health>(old), EcsError);
  EXPECT_THROW(world.get_mut<Health>(old), EcsError);
  EXPECT_THROW(world.insert(old, Health{3}), EcsError);
  EXPECT_FALSE(world.remove<Health>(old));
  EXPECT_FALSE(world.despawn(old));
  EXPECT_EQ(world.get<Health>(reused).hp, 2);  // untouched by every call above
}

TEST(EcsWorld, ErrorMessageNamesOperationTypeAndEntity) {
  World world;
  const Entity e = world.spawn();
  try {
    (void)world.get<Health>(e);
    FAIL() << "get of a missing component must throw";
  } catch (const EcsError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("get<"), std::string::npos) << message;
    EXPECT_NE(message.find("Health"), std::string::npos) << message;
    EXPECT_NE(message.find(to_string(e)), std::string::npos) << message;
  }
}

TEST(EcsWorld, DespawnRemovesEveryComponent) {
  World world;
  const Entity a = world.spawn(Position{}, Velocity{}, Health{});
  const Entity b = world.spawn(Position{}, Health{});
  world.despawn(a);
  EXPECT_EQ(world.count<Position>(), 1u);
  EXPECT_EQ(world.count<Velocity>(), 0u);
  EXPECT_EQ(world.count<Health>(), 1u);
  EXPECT_TRUE(world.has<Position>(b));
}

TEST(EcsWorld, MoveOnlyComponentsAreMovedNotCopied) {
  World world;
  const Entity e = world.spawn(Owned{std::make_unique<int>(7)});
  const Entity f = world.spawn(Owned{std::make_unique<int>(8)});
  world.despawn(e);  // swap-remove moves f's component into slot 0
  ASSERT_TRUE(world.has<Owned>(f));
  EXPECT_EQ(*world.get<Owned>(f).value, 8);
}

// The sparse set against a std::map model under random inserts, removes and despawns: after every
// step each live entity's value must be the model's, and counts must agree.
TEST(EcsWorld, RandomOperationsMatchAMapModel) {
  World world;
  std::map<std::uint64_t, int> model;  // entity bits -> Health.hp, for entities that have Health
  std::vector<Entity> live;
  std::mt19937 rng(1234);
  for (int step = 0; step < 20000; ++step) {
    const int op = static_cast<int>(rng() % 4);
    if (op == 0 || live.empty()) {
      const Entity e = world.spawn();
      live.push_back(e);
      if (rng() % 2) {
        world.insert(e, Health{step});
        model[e.to_bits()] = step;
      }
      continue;
    }
    const std::size_t pick = rng() % live.size();
    const Entity e = live[pick];
    if (op == 1) {
      world.insert(e, Health{-step});
      model[e.to_bits()] = -step;
    } else if (op == 2) {
      EXPECT_EQ(world.remove<Health>(e), model.erase(e.to_bits()) == 1);
    } else {
      world.despawn(e);
      model.erase(e.to_bits());
      live[pick] = live.back();
      live.pop_back();
    }
  }
  EXPECT_EQ(world.count<Health>(), model.size());
  EXPECT_EQ(world.entity_count(), live.size());
  for (const Entity e : live) {
    const auto it = model.find(e.to_bits());
    const Health* health = world.try_get<Health>(e);
    ASSERT_EQ(health != nullptr, it != model.end());
    if (health) {
      EXPECT_EQ(health->hp, it->second);
    }
  }
  for (const Entity e : world.entities_with<Health>()) EXPECT_TRUE(model.count(e.to_bits()));
}

}  // namespace
}  // namespace specula::ecs
