// Resampling (specula convert): exactness on constants, accuracy against an analytic environment,
// and the documented round-trip bounds equirect → mapping → equirect (docs/mappings.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "envmap/envmap_io.h"
#include "envmap/map_directions.h"
#include "envmap/reference_pattern.h"
#include "envmap/resample.h"
#include "envmap/sweep.h"
#include "support/files.h"

namespace specula::envmap {
namespace {

constexpr int kEquirectSize = 64;  // 128×64 lat-long: small enough for a fast test
// CC0 lat-long HDRI from Debian's blender-data; SPECULA_ENVMAP_WORLD picks another one to measure.
const char* world_file() {
  const char* chosen = std::getenv("SPECULA_ENVMAP_WORLD");
  return chosen ? chosen : "/usr/share/blender/datafiles/studiolights/world/courtyard.exr";
}

TEST(Envmap, ResamplingAConstantEnvironmentIsExact) {
  for (Mapping m : kAllMappings) {
    const EnvMap map = resample([](const glm::vec3&) { return glm::vec4(0.3f, 2.0f, 7.5f, 1.0f); }, 3, m, 8);
    for (const Image& layer : map.layers)
      for (size_t i = 0; i < layer.pixels.size(); i += 3) {
        ASSERT_NEAR(layer.pixels[i], 0.3f, 1e-6f) << mapping_name(m);
        ASSERT_NEAR(layer.pixels[i + 2], 7.5f, 1e-5f) << mapping_name(m);
      }
  }
}

// Sampling the resampled map against the analytic pattern in 20k random directions.
double analytic_relative_rms(Mapping m, int size) {
  const EnvMap map = resample(reference_pattern, 3, m, size);
  double difference = 0, energy = 0;
  for (const glm::vec3& d : random_directions(20000, 9)) {
    const glm::vec3 expected(reference_pattern(d)), got(sample(map, d));
    difference += glm::dot(got - expected, got - expected);
    energy += glm::dot(expected, expected);
  }
  return std::sqrt(difference / energy);
}

// Relative RMS measured at matched resolution (docs/mappings.md) plus about 15% margin. For
// cylindrical-atan the numbers are LOWER bounds: its back half-space is the front one mirrored.
struct Bound {
  Mapping mapping;
  double analytic;   // vs the analytic pattern, about 2·128² texels
  double roundtrip;  // courtyard.exr, 128×64 equirect → mapping → equirect
};
constexpr Bound kBounds[] = {
    {Mapping::Cylindrical, 0.019, 0.20},   {Mapping::CylindricalAtan, 0.10, 0.50}, {Mapping::Hemispherical, 0.040, 0.30},
    {Mapping::Spherical, 0.040, 0.30},     {Mapping::Cube, 0.0095, 0.21},          {Mapping::DualParaboloid, 0.0125, 0.235},
    {Mapping::Equirect, 0.011, 0.215},     {Mapping::Octahedral, 0.0115, 0.22},
};

void expect_within(Mapping m, double error, double bound) {
  if (m == Mapping::CylindricalAtan) EXPECT_GT(error, bound) << "the textbook form should fail visibly";
  else EXPECT_LT(error, bound) << mapping_name(m);
}

TEST(Envmap, ResampledAnalyticEnvironmentStaysUnderTheDocumentedBound) {
  const double texels = 2.0 * kEquirectSize * kEquirectSize * 4;  // a 256×128 lat-long's worth
  for (const Bound& b : kBounds) {
    const double error = analytic_relative_rms(b.mapping, size_for_texel_count(b.mapping, texels));
    std::printf("analytic %-17s %.5f\n", std::string(mapping_name(b.mapping)).c_str(), error);
    expect_within(b.mapping, error, b.analytic);
  }
}

TEST(Envmap, EquirectRoundTripThroughEachMappingStaysUnderTheDocumentedBound) {
  if (!std::filesystem::exists(world_file())) GTEST_SKIP() << "needs Debian's blender-data (" << world_file() << ")";
  const EnvMap hdri = load_envmap(world_file(), Mapping::Equirect);
  const EnvMap reference = resample(hdri, Mapping::Equirect, kEquirectSize);
  const double texels = 2.0 * kEquirectSize * kEquirectSize;
  for (const Bound& b : kBounds) {
    const EnvMap there = resample(reference, b.mapping, size_for_texel_count(b.mapping, texels));
    const EnvMap back = resample(there, Mapping::Equirect, kEquirectSize);
    const double error = equirect_relative_rms(reference.layers[0], back.layers[0]);
    std::printf("roundtrip %-17s %.5f\n", std::string(mapping_name(b.mapping)).c_str(), error);
    expect_within(b.mapping, error, b.roundtrip);
  }
}

TEST(Envmap, CubeMapsSurviveEveryFileLayout) {
  const EnvMap cube = resample(reference_pattern, 3, Mapping::Cube, 8);
  const auto dir = test_support::scratch_path("envmap-layouts");
  std::filesystem::create_directories(dir);
  const struct {
    const char* file;
    CubeLayout layout;
  } cases[] = {{"sub.exr", CubeLayout::Subimages}, {"cross.exr", CubeLayout::HorizontalCross}, {"six.exr", CubeLayout::SixFiles}};
  for (const auto& c : cases) {
    save_envmap(dir / c.file, cube, c.layout);
    const EnvMap back = load_envmap(dir / c.file, Mapping::Cube);
    ASSERT_EQ(back.layers.size(), 6u) << c.file;
    for (int f = 0; f < 6; ++f) EXPECT_EQ(back.layers[size_t(f)].pixels, cube.layers[size_t(f)].pixels) << c.file << " face " << f;
  }
  std::filesystem::remove_all(dir);
}

TEST(Envmap, AMalformedCubeFileIsRejectedWithItsName) {
  const auto path = test_support::scratch_path("envmap-not-a-cube.exr");
  save_image(path, Image(10, 7, 3));
  try {
    load_envmap(path, Mapping::Cube);
    FAIL() << "accepted a 10x7 image as a cube map";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace specula::envmap
