#include <gtest/gtest.h>

#include "ecs/commands.h"
#include "ecs/test_components.h"

namespace specula::ecs {
namespace {

using testing::Health;
using testing::Owned;
using testing::Position;

TEST(EcsCommands, RunInRecordedOrder) {
  World world;
  const Entity e = world.spawn(Health{1});
  Commands commands(world);
  commands.insert(e, Health{2});
  commands.remove<Health>(e);
  commands.insert(e, Health{3});
  EXPECT_EQ(commands.size(), 3u);
  EXPECT_EQ(world.get<Health>(e).hp, 1);
  world.apply(commands);
  EXPECT_EQ(world.get<Health>(e).hp, 3);
  EXPECT_EQ(world.removed_since<Health>(0), std::vector<Entity>{e});
}

TEST(EcsCommands, SpawnedIdIsUsableBeforeApplyAndComponentsStampAtApply) {
  World world;
  Commands commands(world);
  const Entity parent = commands.spawn(Position{1, 2, 3});
  EXPECT_TRUE(world.alive(parent));
  EXPECT_FALSE(world.has<Position>(parent));
  const Tick before_apply = world.advance_tick();
  world.apply(commands);
  EXPECT_EQ(world.get<Position>(parent).z, 3.0f);
  EXPECT_EQ(world.added_tick<Position>(parent), before_apply + 1);
}

TEST(EcsCommands, CommandsOnDespawnedEntitiesAreSkippedAndCounted) {
  World world;
  const Entity e = world.spawn(Health{});
  Commands commands(world);
  commands.despawn(e);
  commands.despawn(e);  // two systems both kill it
  commands.insert(e, Health{5});
  commands.remove<Health>(e);
  const ApplyStats stats = world.apply(commands);
  EXPECT_EQ(stats.applied, 1u);
  EXPECT_EQ(stats.skipped_stale, 3u);
  EXPECT_FALSE(world.alive(e));
  EXPECT_EQ(world.count<Health>(), 0u);
}

TEST(EcsCommands, MoveOnlyComponentsTravelThroughTheBuffer) {
  World world;
  Commands commands(world);
  const Entity e = commands.spawn(Owned{std::make_unique<int>(42)});
  world.apply(commands);
  EXPECT_EQ(*world.get<Owned>(e).value, 42);
}

TEST(EcsCommands, ApplyRejectsAnotherWorldsBufferAndApplyInsideEach) {
  World world;
  World other;
  Commands foreign(other);
  EXPECT_THROW(world.apply(foreign), EcsError);
  const Entity e = world.spawn(Health{});
  Commands commands(world);
  commands.despawn(e);
  EXPECT_THROW(world.each<Health>([&](Health&) { world.apply(commands); }), EcsError);
  EXPECT_TRUE(world.alive(e));
  world.apply(commands);
  EXPECT_FALSE(world.alive(e));
}

}  // namespace
}  // namespace specula::ecs
