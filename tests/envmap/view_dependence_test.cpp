// View dependence: hemispherical maps must be rebuilt when the camera turns, spherical maps not.
#include <gtest/gtest.h>

#include "envmap/reference_pattern.h"
#include "envmap/view_dependence.h"

namespace specula::envmap {
namespace {

constexpr int kSize = 64;

TEST(Envmap, HemisphericalMapGoesStaleWhenTheCameraTurnsAndSphericalDoesNot) {
  const double hemispherical = view_turn_error(Mapping::Hemispherical, reference_pattern, kSize, 30.0f);
  const double spherical = view_turn_error(Mapping::Spherical, reference_pattern, kSize, 30.0f);
  std::printf("30° turn: hemispherical %.4f, spherical %.3g\n", hemispherical, spherical);
  // The pattern's wavelength is 18°, so a 30° rotation decorrelates it: error of order its contrast.
  EXPECT_GT(hemispherical, 0.2);
  EXPECT_LT(spherical, 1e-6);
}

TEST(Envmap, HemisphericalMapIsExactForTheViewItWasBuiltFor) {
  EXPECT_LT(view_turn_error(Mapping::Hemispherical, reference_pattern, kSize, 0.0f, 2000), 1e-6);
}

TEST(Envmap, TurnedViewRotatesTheViewDirection) {
  // Turned 90° about +y, a camera that looked down -z looks down -x: world -x is eye -z.
  const glm::vec3 eye = turned_view(90.0f) * glm::vec3(-1, 0, 0);
  EXPECT_NEAR(eye.z, -1.0f, 1e-6f);
}

}  // namespace
}  // namespace specula::envmap
