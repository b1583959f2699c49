// `specula profile --texture-compression` as a user runs it, small: the JSON has the documented
// keys (docs/commands/profile.md), BC1 takes an eighth of RGBA8's bytes (4 bits a texel against
// 32; the last levels' partial blocks add a little), a second load encodes nothing, and a setting
// it does not know is one error line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

#include "render_test_support.h"
#include "support/cli.h"

namespace specula::render {
namespace {

using test_support::CliResult;
using test_support::run_specula;

TEST(TextureCompressionCli, ComparesSettingsOnTheSameFrames) {
  const std::string scene = testing::source_path("scenes/many-materials.json").string();
  const CliResult r = run_specula({"profile", scene, "--texture-compression", "none,bc1", "--frames", "2", "--width", "64",
                                   "--height", "36", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"scene", "adapter", "width", "height", "frames", "load_average", "texture_compression"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_EQ(j["texture_compression"].size(), 2u);
  std::map<std::string, nlohmann::json> by;
  for (const auto& s : j["texture_compression"]) {
    for (const char* key : {"compression", "texture_bytes", "atlas_bytes", "gpu_ms", "frame_ms", "psnr_db", "first_load_ms", "second_load_ms",
                            "textures_encoded", "cache_hits", "kept_uncompressed", "second_load_encoded"})
      EXPECT_TRUE(s.contains(key)) << key;
    by[s["compression"].get<std::string>()] = s;
  }
  EXPECT_TRUE(by["none"]["psnr_db"].is_null());  // the reference against itself
  EXPECT_EQ(by["none"]["textures_encoded"].get<int>(), 0);
  const double ratio = by["bc1"]["texture_bytes"].get<double>() / by["none"]["texture_bytes"].get<double>();
  EXPECT_GE(ratio, 4.0 / 32.0);
  EXPECT_LT(ratio, 4.0 / 32.0 * 1.1);
  EXPECT_GT(by["bc1"]["textures_encoded"].get<int>(), 0);
  EXPECT_EQ(by["bc1"]["kept_uncompressed"].get<int>(), 0);
  EXPECT_EQ(by["bc1"]["second_load_encoded"].get<int>(), 0);
  EXPECT_TRUE(by["bc1"]["psnr_db"].is_number());
}

TEST(TextureCompressionCli, AnUnknownSettingIsOneErrorLine) {
  const CliResult r = run_specula({"profile", testing::source_path("scenes/gallery.json").string(),
                                   "--texture-compression", "none,bc6h"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("bc6h"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace specula::render
