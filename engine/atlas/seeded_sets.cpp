#include "atlas/seeded_sets.h"

namespace specula::atlas {

namespace {

constexpr uint32_t kSeed = 13;  // fixed so every run packs the same sets; one per set below

}  // namespace

uint32_t uniform_int(std::mt19937& rng, uint32_t lo, uint32_t hi) {
  const uint64_t span = uint64_t(hi) - lo + 1;
  return lo + uint32_t((uint64_t(uint32_t(rng())) * span) >> 32);
}

std::vector<Size> random_sizes(uint32_t seed, uint32_t count, uint32_t min_side, uint32_t max_side) {
  std::mt19937 rng(seed);
  std::vector<Size> sizes(count);
  for (Size& s : sizes) {
    s.width = uniform_int(rng, min_side, max_side);
    s.height = uniform_int(rng, min_side, max_side);
  }
  return sizes;
}

RectSet uniform_squares_set() { return {"uniform-16-256", random_sizes(kSeed, 200, 16, 256)}; }

RectSet uniform_small_set() { return {"uniform-8-128", random_sizes(kSeed + 1, 1000, 8, 128)}; }

RectSet power_of_two_set() {
  std::mt19937 rng(kSeed + 2);
  RectSet set{"pow2-squares", std::vector<Size>(100)};
  for (Size& s : set.sizes) s.width = s.height = 1u << uniform_int(rng, 5, 9);
  return set;
}

RectSet aspect_set() {
  std::mt19937 rng(kSeed + 3);
  RectSet set{"aspect-1-8", std::vector<Size>(500)};
  for (Size& s : set.sizes) {
    const uint32_t long_side = uniform_int(rng, 16, 256);
    const uint32_t eighths = uniform_int(rng, 8, 64);  // aspect ratio eighths / 8, from 1:1 to 1:8
    const uint32_t short_side = (long_side * 8 + eighths - 1) / eighths;  // rounded up: never past 1:8
    const bool wide = (rng() & 1u) != 0;
    s = wide ? Size{long_side, short_side} : Size{short_side, long_side};
  }
  return set;
}

std::vector<RectSet> seeded_sets() { return {uniform_squares_set(), uniform_small_set(), power_of_two_set(), aspect_set()}; }

}  // namespace specula::atlas
