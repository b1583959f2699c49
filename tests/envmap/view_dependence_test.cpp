// View dependence, against the environment itself: after the camera turns, a hemispherical map
// built for the old view returns the wrong directions until it is rebuilt, while every
// world-space mapping keeps returning what its resolution allows.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "envmap/mapping.h"
#include "envmap/reference_pattern.h"
#include "envmap/view_dependence.h"

namespace specula::envmap {
namespace {

constexpr int kSize = 64;
// The pattern's wavelength is 18°, so a 30° rotation decorrelates it: an error of the order of its
// contrast (about 0.3). A map read in the right directions errs by its resampling error only: 1 to
// 10% at N = 64, the disc maps' thin rims the worst (docs/mappings.md's accuracy table).
constexpr double kRightDirections = 0.15;

TEST(Envmap, HemisphericalMapGoesStaleWhenTheCameraTurnsAndWorldSpaceMapsDoNot) {
  for (const Mapping mapping : kRobustMappings) {
    const ViewTurnError e = view_turn_error(mapping, reference_pattern, kSize, 30.0f);
    std::printf("30° turn, %s: stale %.4f, rebuilt %.4f\n", std::string(mapping_name(mapping)).c_str(), e.stale, e.fresh);
    EXPECT_LT(e.fresh, kRightDirections) << mapping_name(mapping);
    if (mapping == Mapping::Hemispherical)
      EXPECT_GT(e.stale, 3 * e.fresh) << "a stale eye-space map reads the old view's directions";
    else
      EXPECT_LT(e.stale, kRightDirections) << mapping_name(mapping) << " is indexed in world space";
  }
}

TEST(Envmap, HemisphericalMapIsRightForTheViewItWasBuiltFor) {
  EXPECT_LT(view_turn_error(Mapping::Hemispherical, reference_pattern, kSize, 0.0f, 2000).stale, kRightDirections);
}

TEST(Envmap, TurnedViewRotatesTheViewDirection) {
  // Turned 90° about +y, a camera that looked down -z looks down -x: world -x is eye -z.
  const glm::vec3 eye = turned_view(90.0f) * glm::vec3(-1, 0, 0);
  EXPECT_NEAR(eye.z, -1.0f, 1e-6f);
}

}  // namespace
}  // namespace specula::envmap
