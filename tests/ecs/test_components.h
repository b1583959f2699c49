#pragma once
// Plain components shared by the ECS tests.
#include <memory>

namespace specula::ecs::testing {

struct Position {
  float x = 0, y = 0, z = 0;
};
struct Velocity {
  float x = 0, y = 0, z = 0;
};
struct Health {
  int hp = 100;
};
struct Tag {};
// Move-only, to check that storage and Commands never copy.
struct Owned {
  std::unique_ptr<int> value;
};

}  // namespace specula::ecs::testing
