#include <gtest/gtest.h>

#include <algorithm>

#include "ecs/test_components.h"
#include "ecs/world.h"

namespace specula::ecs {
namespace {

using testing::Health;
using testing::Position;
using testing::Velocity;

std::vector<Entity> sorted(std::vector<Entity> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(EcsChangeTick, ClockStartsAtOneAndAdvanceReturnsTheClosedTick) {
  World world;
  EXPECT_EQ(world.tick(), 1u);
  EXPECT_EQ(world.advance_tick(), 1u);
  EXPECT_EQ(world.tick(), 2u);
}

TEST(EcsChangeTick, InsertStampsAddedAndChangedOverwriteOnlyChanged) {
  World world;
  world.advance_tick();  // now 2
  const Entity e = world.spawn(Position{});
  EXPECT_EQ(world.added_tick<Position>(e), 2u);
  EXPECT_EQ(world.changed_tick<Position>(e), 2u);
  world.advance_tick();  // now 3
  world.insert(e, Position{1, 1, 1});
  EXPECT_EQ(world.added_tick<Position>(e), 2u);
  EXPECT_EQ(world.changed_tick<Position>(e), 3u);
  EXPECT_EQ(world.changed_tick<Velocity>(e), 0u);  // absent component: 0
}

TEST(EcsChangeTick, OnlyMutableAccessStamps) {
  World world;
  const Entity e = world.spawn(Position{}, Velocity{});
  const Tick seen = world.advance_tick();
  (void)world.get<Position>(e);
  (void)world.try_get<Position>(e);
  std::as_const(world).each<Position, Velocity>([](const Position&, const Velocity&) {});
  world.each<const Position, const Velocity>([](const Position&, const Velocity&) {});
  EXPECT_FALSE(world.any_changed_since<Position>(seen));
  EXPECT_FALSE(world.any_changed_since<Velocity>(seen));

  world.each<Position, const Velocity>([](Position&, const Velocity&) {});
  EXPECT_EQ(world.changed_since<Position>(seen), std::vector<Entity>{e});
  EXPECT_TRUE(world.changed_since<Velocity>(seen).empty());

  const Tick seen2 = world.advance_tick();
  world.get_mut<Velocity>(e);
  EXPECT_EQ(world.changed_tick<Velocity>(e), seen2 + 1);
  EXPECT_EQ(world.changed_since<Velocity>(seen2), std::vector<Entity>{e});
  EXPECT_TRUE(world.changed_since<Position>(seen2).empty());
  world.try_get_mut<Position>(e);
  EXPECT_EQ(world.changed_since<Position>(seen2), std::vector<Entity>{e});
}

TEST(EcsChangeTick, ChangedAndAddedFiltersSelectByTick) {
  World world;
  std::vector<Entity> ids;
  for (int i = 0; i < 10; ++i) ids.push_back(world.spawn(Position{}, Health{i}));
  const Tick seen = world.advance_tick();
  world.get_mut<Position>(ids[3]);
  world.get_mut<Position>(ids[7]);
  const Entity late = world.spawn(Position{}, Health{99});

  std::vector<Entity> changed;
  world.each<const Health>(Changed<Position>{seen}, [&](Entity e, const Health&) { changed.push_back(e); });
  EXPECT_EQ(sorted(changed), sorted({ids[3], ids[7], late}));  // an insert counts as a change

  std::vector<Entity> added;
  std::as_const(world).each<Position>(Added<Position>{seen}, [&](Entity e, const Position&) { added.push_back(e); });
  EXPECT_EQ(added, std::vector<Entity>{late});
  EXPECT_EQ(world.added_since<Health>(seen), std::vector<Entity>{late});
  EXPECT_EQ(world.added_since<Health>(0).size(), 11u);  // since 0: everything ever added
}

TEST(EcsChangeTick, RemovalsAndDespawnsAreReportedOncePerTickRange) {
  World world;
  const Entity a = world.spawn(Position{}, Health{});
  const Entity b = world.spawn(Position{});
  const Entity c = world.spawn(Position{});
  const Tick t1 = world.advance_tick();
  world.remove<Position>(a);
  world.despawn(b);
  const Tick t2 = world.advance_tick();
  world.despawn(a);

  EXPECT_EQ(world.removed_since<Position>(t1), (std::vector<Entity>{a, b}));
  EXPECT_TRUE(world.removed_since<Position>(t2).empty());
  EXPECT_EQ(world.removed_since<Health>(t1), std::vector<Entity>{a});  // despawn removes Health
  EXPECT_EQ(world.despawned_since(t1), (std::vector<Entity>{b, a}));
  EXPECT_EQ(world.despawned_since(t2), std::vector<Entity>{a});
  EXPECT_TRUE(world.alive(c));

  world.trim_history(t2);  // forget what happened up to and including t2
  EXPECT_EQ(world.despawned_since(0), std::vector<Entity>{a});
  EXPECT_TRUE(world.removed_since<Position>(0).empty());
  EXPECT_EQ(world.removed_since<Health>(0), std::vector<Entity>{a});
}

TEST(EcsChangeTick, RemovalCountsForAnyChangedButNotForChangedSince) {
  // A probe that sees an object vanish must re-render although no remaining component changed.
  World world;
  const Entity e = world.spawn(Position{}, Health{});
  world.spawn(Position{});
  const Tick seen = world.advance_tick();
  EXPECT_FALSE(world.any_changed_since<Position>(seen));
  world.despawn(e);
  EXPECT_TRUE(world.any_changed_since<Position>(seen));
  EXPECT_TRUE(world.changed_since<Position>(seen).empty());
  EXPECT_EQ(world.removed_since<Position>(seen), std::vector<Entity>{e});
  const Tick seen2 = world.advance_tick();
  EXPECT_FALSE(world.any_changed_since<Position>(seen2));
}

// The probe pattern from docs/ecs.md: an on_change probe re-renders in exactly the frames after
// something it can see moved, and never misses a write made after it last looked.
TEST(EcsChangeTick, OnChangeProbeRerendersExactlyAfterMoves) {
  World world;
  const Entity mover = world.spawn(Position{});
  world.spawn(Position{});
  Tick probe_seen = 0;
  std::vector<int> rendered_frames;
  const std::vector<int> move_frames = {0, 3, 4, 8};
  for (int frame = 0; frame < 10; ++frame) {
    // Systems that move things.
    if (std::find(move_frames.begin(), move_frames.end(), frame) != move_frames.end()) {
      world.get_mut<Position>(mover).x += 1;
    }
    // The probe system.
    if (world.any_changed_since<Position>(probe_seen)) {
      rendered_frames.push_back(frame);
      probe_seen = world.advance_tick();  // later writes this frame get a greater stamp
    }
    // A write after the probe looked, in frame 6: must trigger frame 7.
    if (frame == 6) world.get_mut<Position>(mover).y += 1;
    world.advance_tick();  // end of frame
  }
  EXPECT_EQ(rendered_frames, (std::vector<int>{0, 3, 4, 7, 8}));
}

}  // namespace
}  // namespace specula::ecs
