#include <gtest/gtest.h>

#include "ecs/world.h"

namespace specula::ecs {
namespace {

struct FrameTime {
  double seconds = 0;
};
struct Settings {
  int probe_faces_per_frame = 1;
};

TEST(EcsResource, InsertReadReplaceRemove) {
  World world;
  EXPECT_EQ(world.try_resource<FrameTime>(), nullptr);
  EXPECT_THROW(world.resource<FrameTime>(), EcsError);
  FrameTime& time = world.insert_resource(FrameTime{0.016});
  world.insert_resource(Settings{2});  // another resource must not move the first
  EXPECT_EQ(&world.resource<FrameTime>(), &time);
  time.seconds = 0.033;
  EXPECT_EQ(std::as_const(world).resource<FrameTime>().seconds, 0.033);
  world.insert_resource(FrameTime{1.0});
  EXPECT_EQ(world.resource<FrameTime>().seconds, 1.0);
  EXPECT_TRUE(world.remove_resource<FrameTime>());
  EXPECT_FALSE(world.remove_resource<FrameTime>());
  EXPECT_EQ(world.resource<Settings>().probe_faces_per_frame, 2);
}

}  // namespace
}  // namespace specula::ecs
