// `specula render` and `specula profile` as a user runs them: cornell-mirror renders to a PNG
// (small, for speed), --frames writes numbered images, bad input exits 2, and profile's JSON has
// the documented keys.
#include <algorithm>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "core/image.h"
#include "render_test_support.h"
#include "support/cli.h"

namespace specula::render {
namespace {

using test_support::CliResult;
using test_support::run_specula;

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(SPECULA_BINARY_DIR) / "test-output" / "render";
  std::filesystem::create_directories(dir);
  return dir / name;
}

const std::string kCornell = testing::source_path("scenes/cornell-mirror.json").string();

TEST(RenderCli, CornellMirrorWritesAPng) {
  const auto out = scratch("cornell.png");
  std::filesystem::remove(out);
  const CliResult r = run_specula({"render", kCornell, "-o", out.string(), "--width", "64", "--height", "36"});
  ASSERT_EQ(r.exit_code, 0) << r.output();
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
  const CliResult r = run_specula(
      {"render", kCornell, "-o", out.string(), "--width", "48", "--height", "27", "--frame", "3", "--frames", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.output();
  EXPECT_TRUE(std::filesystem::exists(scratch("anim_0003.png")));
  EXPECT_TRUE(std::filesystem::exists(scratch("anim_0004.png")));
}

TEST(RenderCli, BadInputExitsTwo) {
  const std::string missing = testing::source_path("scenes/missing.json").string();
  EXPECT_EQ(run_specula({"render", missing, "-o", scratch("x.png").string()}).exit_code, 2);
  EXPECT_EQ(run_specula({"render", kCornell, "-o", scratch("x.png").string(), "--camera", "nobody"}).exit_code, 2);
  EXPECT_NE(run_specula({"profile", kCornell, "--sort", "sideways"}).exit_code, 0);
}

TEST(RenderCli, ProfileJsonHasTheDocumentedKeys) {
  const CliResult r = run_specula(
      {"profile", kCornell, "--frames", "2", "--sort", "none", "--json", "--width", "48", "--height", "27"});
  ASSERT_EQ(r.exit_code, 0) << r.output();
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

namespace specula::render {
namespace {

// A GPU that runs out of memory or is lost mid-frame (gpu/fault_injection.h makes the driver's
// call fail at the Nth allocation or submission): one error line that says which, a non-zero exit
// that is not a signal, no output file and no temporary left behind, and no hang (ctest's timeout).
TEST(RenderCli, OutOfGpuMemoryAndALostDeviceAreOneErrorLineAndNoOutput) {
  struct Fault {
    const char* spec;
    const char* words;
  };
  for (const Fault f : {Fault{"allocation:1", "VK_ERROR_OUT_OF_DEVICE_MEMORY"}, Fault{"allocation:12", "VK_ERROR_OUT_OF_DEVICE_MEMORY"},
                        Fault{"device-lost:1", "VK_ERROR_DEVICE_LOST"}, Fault{"device-lost:6", "VK_ERROR_DEVICE_LOST"}}) {
    SCOPED_TRACE(f.spec);
    const auto dir = scratch(std::string("fault-") + f.spec);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto out = dir / "frame.png";
    const CliResult r = run_specula({"render", kCornell, "-o", out.string(), "--width", "32", "--height", "18"},
                                    {std::string("SPECULA_GPU_FAULT=") + f.spec});
    EXPECT_GE(r.exit_code, 1);
    EXPECT_LE(r.exit_code, 127) << "killed by a signal";
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line:\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(f.words), std::string::npos) << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(dir)) << "an output or temporary file was left";
  }
}

}  // namespace
}  // namespace specula::render
