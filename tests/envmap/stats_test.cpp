// Sampling statistics against the analytic values of docs/mappings.md.
#include <gtest/gtest.h>

#include <cmath>

#include "envmap/stats.h"

namespace specula::envmap {
namespace {

constexpr int kSize = 132;              // multiple of 12 so that N and N/2 put the extremes on texel corners
constexpr double kRelativeTolerance = 0.01;  // the 1%
constexpr double kPi = 3.14159265358979323846;

void expect_relative(double got, double expected, const char* what, Mapping m) {
  EXPECT_NEAR(got / expected, 1.0, kRelativeTolerance) << what << " of " << mapping_name(m) << ": " << got;
}

TEST(Envmap, SolidAngleRatiosMatchTheAnalyticValues) {
  const double three_root_three = 3.0 * std::sqrt(3.0);
  const struct {
    Mapping mapping;
    double ratio;
  } cases[] = {{Mapping::Cube, three_root_three},   {Mapping::Octahedral, three_root_three},
               {Mapping::DualParaboloid, 4.0},      {Mapping::Spherical, 1.0},
               {Mapping::Hemispherical, 1.0},       {Mapping::Cylindrical, 1.0}};
  for (const auto& c : cases) {
    const MappingStats s = compute_stats(c.mapping, kSize);
    expect_relative(s.solid_angle_ratio_extrapolated, c.ratio, "extrapolated ratio", c.mapping);
    EXPECT_LE(s.solid_angle_ratio, c.ratio * (1 + 1e-6)) << "texel averages never exceed the pointwise ratio";
  }
}

TEST(Envmap, RawTexelRatioConvergesAtTheDefaultSize) {
  const MappingStats s = compute_stats(Mapping::Octahedral, kDefaultStatsSize);
  expect_relative(s.solid_angle_ratio, 3.0 * std::sqrt(3.0), "raw ratio", Mapping::Octahedral);
}

TEST(Envmap, EquirectRatioIsUnboundedGrowingWithResolution) {
  const double coarse = compute_stats(Mapping::Equirect, kSize / 2).solid_angle_ratio;
  const double fine = compute_stats(Mapping::Equirect, kSize).solid_angle_ratio;
  EXPECT_NEAR(fine / coarse, 2.0, 0.05);  // ∝ 1/sin θ of the polar row ∝ N
}

TEST(Envmap, TexelUseIsPiOverFourForDiscMapsAndOneOtherwise) {
  for (Mapping m : kRobustMappings) {
    const MappingStats s = compute_stats(m, kSize);
    expect_relative(s.texel_use, is_disc_map(m) ? kPi / 4 : 1.0, "texel use", m);
    if (!is_disc_map(m)) {
      EXPECT_NEAR(s.total_solid_angle, 4 * kPi, 1e-6) << mapping_name(m);
    }
  }
}

TEST(Envmap, AnisotropyMatchesTheProjectionsGeometry) {
  // Gnomonic cube face: σ_max/σ_min = 1/cos θ, √3 at a corner. Paraboloids are stereographic,
  // hence conformal: 1. Equal-area disc maps: unbounded at the rim.
  expect_relative(compute_stats(Mapping::Cube, kSize).max_anisotropy, std::sqrt(3.0), "anisotropy", Mapping::Cube);
  expect_relative(compute_stats(Mapping::DualParaboloid, kSize).max_anisotropy, 1.0, "anisotropy",
                  Mapping::DualParaboloid);
  EXPECT_GT(compute_stats(Mapping::Spherical, kSize).max_anisotropy, 10.0);
}

TEST(Envmap, RoundTripOverTexelCentresIsExactExceptForCylindricalAtan) {
  for (Mapping m : kAllMappings) {
    const MappingStats s = compute_stats(m, kSize);
    if (m == Mapping::CylindricalAtan) EXPECT_GT(s.max_roundtrip_error_rad, 3.0);
    else EXPECT_LT(s.max_roundtrip_error_rad, 1e-4) << mapping_name(m);
  }
}

}  // namespace
}  // namespace specula::envmap
