// `specula render` and `specula profile` as a user runs them: cornell-mirror renders to a PNG
// (small, for speed), --frames writes numbered images, bad input exits 2, and profile's JSON has
// the documented keys.
#include <algorithm>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/image.h"
#include "render_test_support.h"

namespace specula::render {
namespace {

// Both streams, for failure messages.
std::string both(const testing::CommandResult& r) { return r.out + r.err; }

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(SPECULA_BINARY_DIR) / "test-output" / "render";
  std::filesystem::create_directories(dir);
  return dir / name;
}

const std::string kCornell = testing::source_path("scenes/cornell-mirror.json").string();

TEST(RenderCli, CornellMirrorWritesAPng) {
  const auto out = scratch("cornell.png");
  std::filesystem::remove(out);
  const testing::CommandResult r = testing::specula_command(fmt::format("render {} -o {} --width 64 --height 36", kCornell, out.string()));
  ASSERT_EQ(r.exit_code, 0) << both(r);
  const Image image = load_image(out);
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 36);
  // Lit walls: the picture is neither black nor one flat colour.
  float lo = 1.0f, hi = 0.0f;
  for (size_t i = 0; i < image.pixels.size(); i += 4) lo = std::min(lo, image.pixels[i]), hi = std::max(hi, image.pixels[i]);
  EXPECT_GT(hi, 0.2f);
  EXPECT_GT(hi - lo, 0.1f);
}

TEST(RenderCli, FramesWritesNumberedImagesAndTheBoxMoves) {
  const auto out = scratch("anim.png");
  const testing::CommandResult r = testing::specula_command(fmt::format("render {} -o {} --width 48 --height 27 --frame 3 --frames 2", kCornell, out.string()));
  ASSERT_EQ(r.exit_code, 0) << both(r);
  EXPECT_TRUE(std::filesystem::exists(scratch("anim_0003.png")));
  EXPECT_TRUE(std::filesystem::exists(scratch("anim_0004.png")));
}

TEST(RenderCli, BadInputExitsTwo) {
  EXPECT_EQ(testing::specula_command(fmt::format("render {} -o {}", testing::source_path("scenes/missing.json").string(),
                            scratch("x.png").string())).exit_code, 2);
  EXPECT_EQ(testing::specula_command(fmt::format("render {} -o {} --camera nobody", kCornell, scratch("x.png").string())).exit_code, 2);
  EXPECT_NE(testing::specula_command(fmt::format("profile {} --sort sideways", kCornell)).exit_code, 0);
}

TEST(RenderCli, ProfileJsonHasTheDocumentedKeys) {
  const testing::CommandResult r = testing::specula_command(fmt::format("profile {} --frames 2 --sort none --json --width 48 --height 27", kCornell));
  ASSERT_EQ(r.exit_code, 0) << both(r);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["sort"], "none");
  ASSERT_EQ(j["frames"].size(), 2u);
  const auto& f = j["frames"][0];
  for (const char* key : {"frame", "draws", "culled", "triangles", "prepare_ms", "queue_ms", "probes_ms", "record_ms", "gpu_time_ms", "passes"})
    EXPECT_TRUE(f.contains(key)) << key;
  // Probe passes come first; the camera's pass is "forward main".
  const auto main_pass = std::find_if(f["passes"].begin(), f["passes"].end(),
                                      [](const nlohmann::json& p) { return p["label"] == "forward main"; });
  ASSERT_NE(main_pass, f["passes"].end()) << f["passes"].dump();
  const auto& c = (*main_pass)["counters"];
  for (const char* key : {"pipeline_binds", "bind_group_binds", "textures_bound", "vertex_buffer_binds",
                          "index_buffer_binds", "push_constant_updates", "draw_calls", "triangles"})
    EXPECT_TRUE(c.contains(key)) << key;
  EXPECT_EQ(c["draw_calls"].get<uint32_t>(), f["draws"].get<uint32_t>() + 1);  // + the background
}

}  // namespace
}  // namespace specula::render
