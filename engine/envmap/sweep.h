#pragma once
// Direction sweeps for the stability tests and for the GLSL-versus-C++ comparison on the GPU:
// every special direction of the issue (axes, seams, poles, cube edges and corners, paraboloid rim,
// octahedral fold, signed zeros, subnormals, non-unit, zero, NaN, infinity) and seeded random
// directions that are identical on every platform (own generator, no std:: distributions).
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "envmap/mapping.h"

namespace specula::envmap {

struct SpecialDirection {
  std::string name;  // e.g. "cube corner (+,+,-)", "-0.0 z, x>0"
  glm::vec3 vector;  // as passed to forward(): not necessarily unit, possibly not a direction
};

std::vector<SpecialDirection> special_directions();

// `count` directions uniform on the sphere from a SplitMix64 stream seeded with `seed`.
std::vector<glm::vec3> random_directions(size_t count, uint64_t seed);

// The round-trip angle between forward-then-inverse and the (sanitised) input, in radians, with
// forward and inverse in float as the engine runs them. Defined for is_direction() inputs.
double roundtrip_error_rad(Mapping mapping, const glm::vec3& vector);

// Round-trip errors above this count as a failure of the mapping (issue 4); float rounding near the
// worst points (the disc maps' rim) stays below it by a factor of two.
inline constexpr double kRoundtripFailureRad = 1e-3;

// The documented singular set: the directions where a mapping's round trip exceeds
// kRoundtripFailureRad (see docs/mappings.md). Only cylindrical-atan has one: the back half-space
// (z < 0 or z = -0.0) folds onto the front one, d ↦ (-x, y, -z), an error of 2·asin(sqrt(x²+z²)),
// which exceeds the threshold except within 5e-4 rad of the poles. Every other mapping's round
// trip is exact to float rounding everywhere, seams and singular points included.
bool in_documented_singular_set(Mapping mapping, const glm::vec3& vector);

}  // namespace specula::envmap
