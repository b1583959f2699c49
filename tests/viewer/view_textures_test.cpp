// The panel's texture compression as `--input` scripts drive it, under Xvfb with lavapipe and the
// validation layer (view_support.h). The reference is `specula render` of a scene file that says
// the same in settings.textures (the render path from a file; the viewer's override not involved).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "support/cli.h"
#include "support/files.h"
#include "view_support.h"

namespace {

namespace fs = std::filesystem;
using namespace specula::test_support;

const std::string kMaterials = std::string(SPECULA_SOURCE_DIR) + "/scenes/many-materials.json";
const std::pair<std::string, std::string> kBc1 = {"\"settings\": {", "\"settings\": {\"textures\": {\"compression\": \"bc1\"}, "};

class ViewTextures : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
      GTEST_SKIP() << "xvfb-run is not installed (Debian xvfb; tools/setup.sh installs it)";
    // The viewer and render share this test's texture cache, not the user's.
    setenv("SPECULA_TEXTURE_CACHE", scratch_path("view-texture-cache").c_str(), 1);
  }
  void TearDown() override { fs::remove_all(scratch_path("view-texture-cache")); }
};

Pixels render_frame(const fs::path& scene, const std::string& name) {
  const fs::path out = view_scratch(name);
  const CliResult r = run_specula({"render", scene.string(), "--width", "320", "--height", "180", "--frame", "4", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.output();
  return read_png(out);
}

// Frames 0..4 of `scene` with `events`, the last one saved with the panel hidden.
Pixels view_frame(const fs::path& scene, const std::string& name, const std::string& events) {
  const fs::path shot = view_scratch(name + ".png");
  fs::remove(shot);
  const ViewResult v = run_view({scene.string(), "--width", "320", "--height", "180", "--frames", "5", "--input",
                                 write_events(name + ".events", events).string(), "--screenshot", shot.string()},
                                name);
  EXPECT_EQ(v.exit_code, 0) << v.err;
  return read_png(shot);
}

// BC1 picked in the viewer draws what a file asking for BC1 draws, and not what the uncompressed
// textures draw; picking none again draws the uncompressed frame.
TEST_F(ViewTextures, CompressionPickedInTheViewerEqualsRenderOfTheFileWithThatSetting) {
  const Pixels bc1 = render_frame(copy_scene(kMaterials, "materials-bc1.json", {kBc1}), "materials-bc1-4.png");
  const Pixels plain = render_frame(kMaterials, "materials-4.png");
  ASSERT_EQ(bc1.width, 320);
  ASSERT_EQ(plain.width, 320);
  EXPECT_GT(max_difference(bc1, plain), 8) << "BC1 should visibly change many-materials' textures";
  const Pixels picked = view_frame(kMaterials, "pick-bc1", "0 compression bc1\n");
  ASSERT_EQ(picked.width, 320);
  EXPECT_LE(max_difference(picked, bc1), 1);
  const Pixels back = view_frame(kMaterials, "pick-bc1-none", "0 compression bc1\n2 compression none\n");
  ASSERT_EQ(back.width, 320);
  EXPECT_LE(max_difference(back, plain), 1);
}

// A scene file's own settings.textures is shown as `specula render` shows it.
TEST_F(ViewTextures, TheSceneFilesCompressionIsShownAsRenderShowsIt) {
  const fs::path scene = copy_scene(kMaterials, "materials-bc1-file.json", {kBc1});
  const Pixels viewed = view_frame(scene, "file-bc1", "");
  ASSERT_EQ(viewed.width, 320);
  EXPECT_LE(max_difference(viewed, render_frame(scene, "materials-bc1-file-4.png")), 1);
}

TEST_F(ViewTextures, AnUnknownCompressionIsOneErrorAtItsColumn) {
  const fs::path events = write_events("bad-compression.events", "0 compression bc1\n1 compression bc6h\n");
  const ViewResult v = run_view({kMaterials, "--width", "64", "--height", "36", "--frames", "3", "--input", events.string()},
                                "bad-compression");
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_NE(v.err.find(events.string() + ":2:15: compression takes none, auto, bc1"), std::string::npos) << v.err;
}

}  // namespace
