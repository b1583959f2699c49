#include <gtest/gtest.h>

#include <unordered_set>

#include "ecs/entity_allocator.h"
#include "ecs/world.h"

namespace specula::ecs {
namespace {

TEST(EcsEntity, BitsRoundTripAndNullIsNeverAlive) {
  const Entity e{123456, 789};
  EXPECT_EQ(e.to_bits(), (std::uint64_t{789} << 32) | 123456u);
  EXPECT_EQ(Entity::from_bits(e.to_bits()), e);
  EXPECT_TRUE(kNullEntity.is_null());
  World world;
  EXPECT_FALSE(world.alive(kNullEntity));
  EXPECT_FALSE(world.alive(Entity{0, 0}));  // never handed out
}

TEST(EcsEntity, FreshIdsAreDistinctAndAlive) {
  EntityAllocator allocator;
  std::unordered_set<Entity> seen;
  for (int i = 0; i < 1000; ++i) {
    const Entity e = allocator.allocate();
    EXPECT_TRUE(allocator.alive(e));
    EXPECT_TRUE(seen.insert(e).second);
  }
  EXPECT_EQ(allocator.alive_count(), 1000u);
}

TEST(EcsEntity, ReusedSlotGetsNewGenerationAndOldIdIsStale) {
  EntityAllocator allocator;
  const Entity first = allocator.allocate();
  ASSERT_TRUE(allocator.release(first));
  EXPECT_FALSE(allocator.alive(first));
  EXPECT_FALSE(allocator.release(first));  // double release is refused
  const Entity second = allocator.allocate();
  EXPECT_EQ(second.index, first.index);
  EXPECT_EQ(second.generation, first.generation + 1);
  EXPECT_TRUE(allocator.alive(second));
  EXPECT_FALSE(allocator.alive(first));
  EXPECT_EQ(allocator.alive_count(), 1u);
}

TEST(EcsEntity, FreeSlotsAreReusedOldestFirst) {
  EntityAllocator allocator;
  const Entity a = allocator.allocate();
  const Entity b = allocator.allocate();
  const Entity c = allocator.allocate();
  allocator.release(b);
  allocator.release(a);
  allocator.release(c);
  EXPECT_EQ(allocator.allocate().index, b.index);
  EXPECT_EQ(allocator.allocate().index, a.index);
  EXPECT_EQ(allocator.allocate().index, c.index);
  EXPECT_EQ(allocator.allocate().index, 3u);  // free list empty: a new slot
}

TEST(EcsEntity, ManyRecyclesKeepEveryOldIdStale) {
  EntityAllocator allocator;
  std::vector<Entity> dead;
  Entity e = allocator.allocate();
  for (int i = 0; i < 5000; ++i) {
    dead.push_back(e);
    allocator.release(e);
    e = allocator.allocate();
  }
  for (const Entity old : dead) EXPECT_FALSE(allocator.alive(old));
  EXPECT_TRUE(allocator.alive(e));
  EXPECT_EQ(e.generation, 5000u);
}

TEST(EcsEntity, WorldListsLiveEntitiesInIndexOrder) {
  World world;
  const Entity a = world.spawn();
  const Entity b = world.spawn();
  const Entity c = world.spawn();
  world.despawn(b);
  EXPECT_EQ(world.entities(), (std::vector<Entity>{a, c}));
  EXPECT_EQ(world.entity_count(), 2u);
}

}  // namespace
}  // namespace specula::ecs
