// The example of docs/ecs.md, kept compiling and checked: if this test changes, update the doc.
#include <gtest/gtest.h>

#include <cstdint>

#include "ecs/commands.h"

namespace specula::ecs {
namespace {

struct Transform {
  float position[3];
  float rotation[4] = {0, 0, 0, 1};
};
struct MeshInstance {
  std::uint32_t mesh = 0;
};
struct Lifetime {
  float seconds_left = 1;
};

void age(World& world, Commands& commands, float dt) {
  world.each<Lifetime>([&](Entity e, Lifetime& life) {
    life.seconds_left -= dt;
    if (life.seconds_left <= 0) commands.despawn(e);
  });
}

TEST(EcsDocsExample, FrameLoopWithProbeAndDeferredDespawn) {
  World world;
  const Entity box = world.spawn(Transform{{0, 1, 0}}, MeshInstance{3});
  const Entity spark = world.spawn(Transform{{5, 0, 0}}, Lifetime{0.05f});  // dies in frame 2 or 3
  Commands commands(world);
  Tick probe_seen = 0;
  int probe_renders = 0;
  int draws = 0;
  for (int frame = 0; frame < 100; ++frame) {
    if (frame < 10) world.get_mut<Transform>(box).position[0] += 0.1f;  // moves for 10 frames
    age(world, commands, 1 / 60.0f);
    world.apply(commands);
    if (world.any_changed_since<Transform>(probe_seen)) {
      ++probe_renders;
      probe_seen = world.advance_tick();
    }
    world.each<const Transform, const MeshInstance>(
        [&](Entity, const Transform&, const MeshInstance& m) { draws += m.mesh == 3 ? 1 : 0; });
    world.advance_tick();
  }
  EXPECT_EQ(probe_renders, 10);  // frames 0..9; the spark dies among them
  EXPECT_EQ(draws, 100);
  EXPECT_FALSE(world.alive(spark));
  EXPECT_NEAR(world.get<Transform>(box).position[0], 1.0f, 1e-5f);
}

TEST(EcsDocsExample, DespawnAloneTriggersTheProbe) {
  World world;
  const Entity spark = world.spawn(Transform{{5, 0, 0}}, Lifetime{0.03f});  // dies in frame 1
  world.spawn(Transform{{0, 0, 0}});
  Commands commands(world);
  const Tick probe_seen = world.advance_tick();
  std::vector<int> frames_with_change;
  for (int frame = 0; frame < 4; ++frame) {
    age(world, commands, 1 / 60.0f);
    world.apply(commands);
    if (world.any_changed_since<Transform>(probe_seen)) frames_with_change.push_back(frame);
    world.advance_tick();
  }
  EXPECT_FALSE(world.alive(spark));
  EXPECT_EQ(frames_with_change, (std::vector<int>{1, 2, 3}));  // never reset: stays true
}

}  // namespace
}  // namespace specula::ecs
