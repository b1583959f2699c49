#pragma once
// The rectangle sets `specula bench-atlas` and tests/atlas pack when given no files, generated
// from fixed seeds. std::mt19937's output is fixed by the C++ standard but the standard library's
// distributions are not, so the sizes are drawn with the integer arithmetic below: the same sets
// on every platform and compiler.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "atlas/pack_types.h"

namespace specula::atlas {

struct RectSet {
  std::string name;
  std::vector<Size> sizes;
};

// Uniform in [lo, hi] from one 32-bit draw (multiply and shift: a bias below 2^-24 for these ranges).
uint32_t uniform_int(std::mt19937& rng, uint32_t lo, uint32_t hi);

RectSet uniform_squares_set();  // "uniform-16-256": 200 sizes, width and height each U[16,256]
RectSet uniform_small_set();    // "uniform-8-128": 1,000 sizes, each side U[8,128]
RectSet power_of_two_set();     // "pow2-squares": 100 squares of side 2^k, k U[5,9] (32..512)
RectSet aspect_set();           // "aspect-1-8": 500 sizes, long side U[16,256], aspect U[1,8] in eighths

// The four above, in that order.
std::vector<RectSet> seeded_sets();

// `count` sizes with sides U[min_side, max_side] from `seed`: random sets for tests.
std::vector<Size> random_sizes(uint32_t seed, uint32_t count, uint32_t min_side, uint32_t max_side);

}  // namespace specula::atlas
