// Iterates 1M entities with two components and reports the time per entity. Not part of CI
// (label benchmark). Run: build/<dir>/tests/ecs/ecs_benchmark --gtest_also_run_disabled_tests
// or ctest --test-dir build/<dir> -L benchmark -R EcsBenchmark -V
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "ecs/world.h"

namespace specula::ecs {
namespace {

struct Transform {
  float position[3] = {0, 0, 0};
  float rotation[4] = {0, 0, 0, 1};
  float scale[3] = {1, 1, 1};
};
struct Velocity {
  float linear[3] = {1, 2, 3};
};

constexpr int kEntities = 1'000'000;
constexpr int kRepeats = 7;  // report the best of several runs, the usual guard against noise

template <class Body>
double best_ns_per_entity(Body&& body) {
  double best = 1e30;
  for (int r = 0; r < kRepeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    body();
    const auto stop = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(stop - start).count() / kEntities);
  }
  return best;
}

TEST(EcsBenchmark, Iterate1MEntitiesWithTwoComponents) {
  World world;
  for (int i = 0; i < kEntities; ++i) world.spawn(Transform{}, Velocity{});
  // Some entities with only one of the two, so the query has to check membership.
  for (int i = 0; i < kEntities / 10; ++i) world.spawn(Transform{});

  std::size_t visited = 0;
  const double mutable_ns = best_ns_per_entity([&] {
    visited = 0;
    world.each<Transform, const Velocity>([&](Transform& t, const Velocity& v) {
      t.position[0] += v.linear[0] * 0.016f;
      t.position[1] += v.linear[1] * 0.016f;
      t.position[2] += v.linear[2] * 0.016f;
      ++visited;
    });
  });
  ASSERT_EQ(visited, static_cast<std::size_t>(kEntities));

  double checksum = 0;
  const double const_ns = best_ns_per_entity([&] {
    std::as_const(world).each<Transform, Velocity>(
        [&](const Transform& t, const Velocity& v) { checksum += t.position[0] * v.linear[0]; });
  });
  EXPECT_GT(checksum, 0.0);

  std::printf("ecs_iterate_ns_per_entity: %.3f\n", mutable_ns);
  std::printf("ecs_iterate_const_ns_per_entity: %.3f\n", const_ns);
}

}  // namespace
}  // namespace specula::ecs
