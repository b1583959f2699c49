#include <gtest/gtest.h>

#include <set>

#include "ecs/commands.h"
#include "ecs/test_components.h"
#include "ecs/world.h"

namespace specula::ecs {
namespace {

using testing::Health;
using testing::Position;
using testing::Tag;
using testing::Velocity;

// Entities 0..n-1; i has Position when i%2==0, Velocity when i%3==0, Health when i%5==0.
struct Fixture {
  World world;
  std::vector<Entity> ids;
  explicit Fixture(int n) {
    for (int i = 0; i < n; ++i) {
      const Entity e = world.spawn();
      ids.push_back(e);
      if (i % 2 == 0) world.insert(e, Position{float(i), 0, 0});
      if (i % 3 == 0) world.insert(e, Velocity{0, float(i), 0});
      if (i % 5 == 0) world.insert(e, Health{i});
    }
  }
};

TEST(EcsQuery, VisitsExactlyTheEntitiesWithAllComponents) {
  Fixture f(300);
  std::set<std::uint32_t> visited;
  f.world.each<Position, Velocity>([&](Entity e, Position& p, Velocity& v) {
    EXPECT_TRUE(visited.insert(e.index).second) << "visited twice";
    EXPECT_EQ(p.x, float(e.index));  // the components belong to the entity passed
    EXPECT_EQ(v.y, float(e.index));
  });
  std::set<std::uint32_t> expected;
  for (std::uint32_t i = 0; i < 300; i += 6) expected.insert(i);
  EXPECT_EQ(visited, expected);

  std::size_t triple = 0;
  f.world.each<Health, Position, Velocity>([&](const Health&, const Position&, const Velocity&) { ++triple; });
  EXPECT_EQ(triple, 10u);  // multiples of 30 below 300
}

TEST(EcsQuery, ResultDoesNotDependOnWhichSetIsSmallest) {
  // Same membership both ways round: first Position is the small set, then Velocity.
  for (const bool position_small : {true, false}) {
    World world;
    std::set<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < 200; ++i) {
      const Entity e = world.spawn();
      const bool rare = i % 10 == 0;
      if (position_small ? rare : true) world.insert(e, Position{});
      if (position_small ? true : rare) world.insert(e, Velocity{});
      if (rare) expected.insert(i);
    }
    std::set<std::uint32_t> visited;
    world.each<Velocity, Position>([&](Entity e, Velocity&, Position&) { visited.insert(e.index); });
    EXPECT_EQ(visited, expected) << "position_small=" << position_small;
  }
}

TEST(EcsQuery, WritesThroughQueryAreVisible) {
  Fixture f(60);
  f.world.each<Position, const Velocity>([](Position& p, const Velocity& v) { p.y = v.y + 1; });
  for (std::uint32_t i = 0; i < 60; ++i) {
    const Position* p = f.world.try_get<Position>(f.ids[i]);
    if (!p) continue;
    EXPECT_EQ(p->y, i % 3 == 0 ? float(i) + 1 : 0.0f) << i;
  }
}

TEST(EcsQuery, ConstWorldQueryAndMissingStorageVisitNothingWrong) {
  Fixture f(30);
  const World& view = f.world;
  float sum = 0;
  view.each<Position>([&](Entity, const Position& p) { sum += p.x; });
  EXPECT_EQ(sum, 210.0f);  // 0+2+...+28
  int visits = 0;
  f.world.each<Position, Tag>([&](Position&, Tag&) { ++visits; });  // nobody has Tag
  EXPECT_EQ(visits, 0);
}

TEST(EcsQuery, StructuralChangeInsideEachThrowsAndLeavesTheWorldUsable) {
  Fixture f(20);
  const Entity victim = f.ids[4];
  EXPECT_THROW(f.world.each<Position>([&](Position&) { f.world.despawn(victim); }), EcsError);
  EXPECT_THROW(f.world.each<Position>([&](Entity e, Position&) { f.world.insert(e, Tag{}); }), EcsError);
  EXPECT_THROW(f.world.each<Position>([&](Entity e, Position&) { f.world.remove<Position>(e); }), EcsError);
  EXPECT_TRUE(f.world.alive(victim));
  EXPECT_EQ(f.world.count<Position>(), 10u);
  EXPECT_EQ(f.world.count<Tag>(), 0u);
  // Overwriting an existing component and spawning are not structural, and after the throws the
  // iteration guard is released again.
  f.world.each<Position>([&](Entity e, Position&) { f.world.insert(e, Position{-1, 0, 0}); });
  f.world.despawn(victim);
  EXPECT_FALSE(f.world.alive(victim));
  EXPECT_EQ(f.world.get<Position>(f.ids[0]).x, -1.0f);
}

TEST(EcsQuery, CommandsRecordedDuringEachApplyAfterIt) {
  Fixture f(100);
  Commands commands(f.world);
  std::vector<Entity> spawned;
  f.world.each<const Health>([&](Entity e, const Health& h) {
    if (h.hp % 2 == 0) commands.despawn(e);  // 0, 10, ..., 90
    spawned.push_back(commands.spawn(Tag{}, Health{-1}));
  });
  EXPECT_EQ(f.world.count<Health>(), 20u);  // nothing applied yet
  EXPECT_EQ(f.world.count<Tag>(), 0u);
  const ApplyStats stats = f.world.apply(commands);
  EXPECT_EQ(stats.applied, 10u + 2u * 20u);
  EXPECT_EQ(stats.skipped_stale, 0u);
  EXPECT_TRUE(commands.empty());
  EXPECT_EQ(f.world.count<Tag>(), 20u);
  EXPECT_EQ(f.world.count<Health>(), 10u + 20u);
  for (const Entity e : spawned) EXPECT_EQ(f.world.get<Health>(e).hp, -1);
  for (int i = 0; i < 100; i += 10) EXPECT_FALSE(f.world.alive(f.ids[i])) << i;
}

}  // namespace
}  // namespace specula::ecs
