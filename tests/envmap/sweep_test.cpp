// Stability: every special direction and many random ones, through every mapping.
#include <gtest/gtest.h>

#include <cmath>

#include "envmap/map_directions.h"
#include "envmap/sweep.h"

namespace specula::envmap {
namespace {

constexpr size_t kRandomCount = 200000;  // enough to hit every face/fold, fast on one core

bool valid_coord(Mapping m, const MapCoord& c) {
  return c.layer >= 0 && c.layer < layer_count(m) && c.uv.x >= 0 && c.uv.x <= 1 && c.uv.y >= 0 && c.uv.y <= 1;
}

std::vector<glm::vec3> sweep_vectors() {
  std::vector<glm::vec3> v = random_directions(kRandomCount, 42);
  for (const auto& s : special_directions()) v.push_back(s.vector);
  return v;
}

TEST(Envmap, SweepNeverLeavesNaNOrUvOutsideTheTexture) {
  const auto vectors = sweep_vectors();
  for (Mapping m : kAllMappings)
    for (const glm::vec3& v : vectors) {
      const MapCoord c = forward(m, v);
      ASSERT_FALSE(std::isnan(c.uv.x) || std::isnan(c.uv.y)) << mapping_name(m);
      ASSERT_TRUE(valid_coord(m, c)) << mapping_name(m) << " " << v.x << "," << v.y << "," << v.z;
      const glm::vec3 back = inverse(m, c.layer, c.uv);
      ASSERT_FALSE(std::isnan(back.x) || std::isnan(back.y) || std::isnan(back.z)) << mapping_name(m);
      ASSERT_NEAR(glm::length(back), 1.0f, 1e-6f) << mapping_name(m);
    }
}

TEST(Envmap, NonDirectionsGiveThePlusZFallback) {
  int checked = 0;
  for (const auto& s : special_directions()) {
    if (is_direction(s.vector)) continue;
    ++checked;
    for (Mapping m : kAllMappings) {
      const MapCoord got = forward(m, s.vector), plus_z = forward(m, glm::vec3(0, 0, 1));
      EXPECT_EQ(got.layer, plus_z.layer) << s.name;
      EXPECT_EQ(got.uv, plus_z.uv) << s.name << " " << mapping_name(m);
    }
  }
  EXPECT_GE(checked, 8);  // zero, -0, subnormal-only, NaN and infinity cases
}

TEST(Envmap, RoundtripFailuresAreExactlyTheDocumentedSingularSet) {
  const auto vectors = sweep_vectors();
  for (Mapping m : kAllMappings) {
    size_t failures = 0;
    for (const glm::vec3& v : vectors) {
      if (!is_direction(v)) continue;
      const bool failed = roundtrip_error_rad(m, v) > kRoundtripFailureRad;
      failures += failed;
      ASSERT_EQ(failed, in_documented_singular_set(m, v))
          << mapping_name(m) << " " << v.x << "," << v.y << "," << v.z << " error " << roundtrip_error_rad(m, v);
    }
    if (m == Mapping::CylindricalAtan) EXPECT_GT(failures, kRandomCount / 3);  // about half the sphere
    else EXPECT_EQ(failures, 0u) << mapping_name(m);
  }
}

TEST(Envmap, CylindricalAtanMirrorsTheBackHalfSpace) {
  // d ↦ (-x, y, -z): the error is 2 asin(sqrt(x² + z²)), π for -z.
  EXPECT_NEAR(roundtrip_error_rad(Mapping::CylindricalAtan, {0, 0, -1}), 3.14159265, 1e-5);
  EXPECT_NEAR(roundtrip_error_rad(Mapping::CylindricalAtan, {0.6f, 0.8f, -0.0f}), 2 * std::asin(0.6), 1e-5);
  EXPECT_LT(roundtrip_error_rad(Mapping::CylindricalAtan, {0.6f, 0.8f, 0.0f}), 1e-6);
  EXPECT_LT(roundtrip_error_rad(Mapping::Cylindrical, {0.6f, 0.8f, -0.0f}), 1e-6);
}

TEST(Envmap, RandomDirectionsAreSeededAndUnit) {
  const auto a = random_directions(1000, 3), b = random_directions(1000, 3), c = random_directions(1000, 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  glm::dvec3 mean(0);
  for (const auto& d : random_directions(100000, 5)) {
    ASSERT_NEAR(glm::length(d), 1.0f, 1e-6f);
    mean += glm::dvec3(d);
  }
  EXPECT_LT(glm::length(mean / 100000.0), 0.01);  // uniform: mean ≈ 0 (σ ≈ 0.0018)
}

}  // namespace
}  // namespace specula::envmap
