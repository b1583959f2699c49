// `specula mappings --stats --json`: the keys the issue names, and analytic values via the CLI.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "support/cli.h"

namespace {

using specula::test_support::run_specula;

TEST(Envmap, MappingsStatsJsonHasTheIssuesKeysAndAnalyticValues) {
  const std::string specula = SPECULA_BINARY_DIR "/specula";
  if (!std::filesystem::exists(specula)) GTEST_SKIP() << "specula not built";
  const auto all = nlohmann::json::parse(run_specula({"mappings", "--stats", "--json", "--size", "132"}).out);
  ASSERT_EQ(all.size(), 8u);
  for (const auto& entry : all)
    for (const char* key : {"mapping", "solid_angle_ratio", "max_anisotropy", "texel_use", "max_roundtrip_error_rad"})
      EXPECT_TRUE(entry.contains(key)) << key;
  for (const auto& entry : all) {
    if (entry["mapping"] == "cube") {
      EXPECT_NEAR(entry["solid_angle_ratio_extrapolated"].get<double>() / (3 * std::sqrt(3.0)), 1.0, 0.01);
    }
  }
}

TEST(Envmap, ConvertRejectsAnUnknownMappingWithExitCodeTwo) {
  const std::string specula = SPECULA_BINARY_DIR "/specula";
  if (!std::filesystem::exists(specula)) GTEST_SKIP() << "specula not built";
  EXPECT_EQ(run_specula({"convert", "x.exr", "-o", "y.exr", "--from", "cubic", "--to", "cube"}).exit_code, 2);
}

}  // namespace
