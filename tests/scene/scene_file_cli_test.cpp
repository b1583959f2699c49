// `specula scene-check`: a valid scene prints its summary and exits 0; a bad one prints one
// `error: file:line:column: pointer: message` line and exits 2.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli.h"
#include "support/files.h"

namespace {

using specula::test_support::CliResult;
using specula::test_support::run_specula;

const std::filesystem::path kDataDir = std::filesystem::path(SPECULA_SOURCE_DIR) / "tests/scene/data/scene_files";

TEST(SceneFileCli, ValidSceneSummaryCountsComponents) {
  const CliResult r = run_specula({"scene-check", "--json", (kDataDir / "full.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["entities"], 12);
  EXPECT_EQ(j["gltfAssets"], 1);
  EXPECT_EQ(j["imageAssets"], 2);
  EXPECT_EQ(j["cameras"], 2);
  EXPECT_EQ(j["lights"], 3);
  EXPECT_EQ(j["probes"], 1);
  EXPECT_EQ(j["projectors"], 2);
  EXPECT_EQ(j["animations"], 1);
  EXPECT_EQ(j["environment"], "sky");
}

TEST(SceneFileCli, BadSceneExitsTwoWithOneErrorLine) {
  const auto dir = specula::test_support::scratch_path("scene-file-cli");
  std::filesystem::create_directories(dir);
  const auto file = dir / "bad.json";
  std::ofstream(file) << "{\n  \"entities\": [{\"name\": \"p\", \"probe\": {\"size\": -4}}]\n}\n";
  const CliResult r = run_specula({"scene-check", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output(), "error: " + file.string() + ":2:48: /entities/0/probe/size: must be in 1..4096, got -4\n");
}

}  // namespace
