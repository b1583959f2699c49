// `specula mappings --stats --json`: the keys the issue names, and analytic values via the CLI.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace {

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  pclose(pipe);
  return out;
}

TEST(Envmap, MappingsStatsJsonHasTheIssuesKeysAndAnalyticValues) {
  const std::string specula = SPECULA_BINARY_DIR "/specula";
  if (!std::filesystem::exists(specula)) GTEST_SKIP() << "specula not built";
  const auto all = nlohmann::json::parse(run(specula + " mappings --stats --json --size 132"));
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
  const int status = std::system((specula + " convert x.exr -o y.exr --from cubic --to cube 2>/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

}  // namespace
