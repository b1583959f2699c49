// `specula view` as a user runs it, under Xvfb with lavapipe and SPECULA_VALIDATION=1 (a
// validation message makes specula exit non-zero, failing the test). The screenshot read from
// the swapchain image equals `specula render` of the same frame within 1/255 (read back with
// OIIO); scripted input moves the camera (a full orbit turn comes back to the scene's image) and
// shows the panel; resize and minimise cycles stay clean. Skipped only when xvfb-run is missing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "support/cli.h"
#include "support/files.h"
#include "view_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kDemo = std::string(SPECULA_SOURCE_DIR) + "/scenes/demo.json";
const std::string kGallery = std::string(SPECULA_SOURCE_DIR) + "/scenes/gallery.json";

using specula::test_support::max_difference;
using specula::test_support::Pixels;
using specula::test_support::read_png;
using specula::test_support::run_view;
using specula::test_support::ViewResult;
using specula::test_support::write_events;

fs::path scratch(const std::string& name) { return specula::test_support::view_scratch(name); }

class ViewCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
      GTEST_SKIP() << "xvfb-run is not installed (Debian xvfb; tools/setup.sh installs it)";
  }
};

fs::path render_reference(uint64_t frame, const std::string& name) {
  const fs::path out = scratch(name);
  const auto r = specula::test_support::run_specula(
      {"render", kDemo, "--width", "320", "--height", "180", "--frame", std::to_string(frame), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.output();
  return out;
}

TEST_F(ViewCli, ScreenshotThroughTheSwapchainEqualsRender) {
  const fs::path shot = scratch("demo-view.png");
  fs::remove(shot);
  const ViewResult v = run_view({kDemo, "--width", "320", "--height", "180", "--frames", "5", "--screenshot", shot.string()}, "equal");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const Pixels view = read_png(shot), render = read_png(render_reference(4, "demo-render-4.png"));
  ASSERT_EQ(view.width, 320);
  ASSERT_EQ(view.height, 180);
  ASSERT_EQ(render.width, 320);
  EXPECT_LE(max_difference(view, render), 1);
}

// The panel's batching choice reaches the renderer: with `batching atlas` scripted, the swapchain
// screenshot of the gallery (textured, where atlas and separate textures differ by more than
// 1/255 in places) equals `specula render --batching atlas`; a strategy that does not exist is refused.
TEST_F(ViewCli, ScriptedBatchingAtlasEqualsRenderWithAtlas) {
  const fs::path shot = scratch("gallery-view-atlas.png"), ref = scratch("gallery-render-atlas-4.png");
  const fs::path events = write_events("atlas.txt", "0 batching atlas\n");
  const ViewResult v = run_view({kGallery, "--width", "320", "--height", "180", "--frames", "5", "--input", events.string(),
                                 "--screenshot", shot.string()}, "atlas");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  ASSERT_EQ(specula::test_support::run_specula({"render", kGallery, "--width", "320", "--height", "180", "--frame", "4",
                                                "--batching", "atlas", "-o", ref.string()}).exit_code, 0);
  EXPECT_LE(max_difference(read_png(shot), read_png(ref)), 1);
  const fs::path bad = write_events("bad-batching.txt", "0 batching sideways\n");
  const ViewResult b = run_view({kDemo, "--width", "64", "--height", "36", "--frames", "2", "--input", bad.string()}, "bad-batching");
  EXPECT_NE(b.exit_code, 0);
  EXPECT_NE(b.err.find("batching takes none, sorted or atlas"), std::string::npos) << b.err;
}

TEST_F(ViewCli, ScriptedOrbitMovesTheCameraAndAFullTurnComesBack) {
  const fs::path turned = scratch("orbit-half.png"), full = scratch("orbit-full.png");
  const fs::path half_events = write_events("half.txt", "0 orbit 3.14159265 0\n");
  const fs::path full_events = write_events("full.txt", "0 orbit 3.14159265 0\n1 orbit 3.14159265 0\n");
  ASSERT_EQ(run_view({kDemo, "--width", "320", "--height", "180", "--frames", "5", "--input", half_events.string(),
                      "--screenshot", turned.string()}, "half").exit_code, 0);
  const ViewResult v = run_view({kDemo, "--width", "320", "--height", "180", "--frames", "5", "--input",
                                 full_events.string(), "--screenshot", full.string()}, "full");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const Pixels reference = read_png(render_reference(4, "demo-render-4b.png"));
  EXPECT_GT(max_difference(read_png(turned), reference), 64);  // looking the other way
  EXPECT_LE(max_difference(read_png(full), reference), 2);     // float round trip of the pose
}

TEST_F(ViewCli, ScriptedPanelCoversOnlyItsCorner) {
  const fs::path shot = scratch("panel.png");
  // The scripted screenshot keeps the panel; ImGui places it at (8, 8), 330 wide.
  const fs::path events = write_events("panel.txt", "0 panel show\n4 screenshot " + shot.string() + "\n");
  const ViewResult v = run_view({kDemo, "--width", "640", "--height", "360", "--frames", "5", "--no-panel", "--input",
                                 events.string()}, "panel");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const fs::path ref = scratch("demo-render-panel.png");
  ASSERT_EQ(specula::test_support::run_specula(
                {"render", kDemo, "--width", "640", "--height", "360", "--frame", "4", "-o", ref.string()}).exit_code, 0);
  const Pixels panel = read_png(shot), render = read_png(ref);
  ASSERT_EQ(panel.width, 640);
  EXPECT_LE(max_difference(panel, render, false, 0, 0, 345, 360), 1);  // outside the panel: the scene
  EXPECT_GT(max_difference(panel, render, true, 8, 8, 338, 100), 64);  // inside: the panel's text and frame
}

TEST_F(ViewCli, ResizeAndMinimiseCyclesRaiseNoValidationMessage) {
  const fs::path shot = scratch("resized.png");
  const fs::path events = write_events(
      "resize.txt", "1 resize 200 120\n3 minimise\n5 restore\n6 resize 360 200\n8 minimise\n9 restore\n10 resize 240 160\n"
                    "12 key H\n13 panel show\n");
  const ViewResult v = run_view({kDemo, "--width", "320", "--height", "180", "--frames", "16", "--input", events.string(),
                                 "--screenshot", shot.string()}, "resize");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_EQ(v.err.find("validation"), std::string::npos) << v.err;
  const Pixels p = read_png(shot);
  EXPECT_EQ(p.width, 240);  // the swapchain followed the last resize
  EXPECT_EQ(p.height, 160);
}

// Waits up to 30 s for `text` to appear in the file.
bool wait_for(const fs::path& file, const std::string& text) {
  for (int i = 0; i < 300; ++i) {
    if (specula::test_support::read_text(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

TEST_F(ViewCli, HotReloadShowsABadEditAndTakesTheNextGoodOne) {
  const fs::path scene = specula::test_support::copy_scene(kDemo, "hot.json");
  const std::string text = specula::test_support::read_text(scene);
  ViewResult v;
  const fs::path pid_file = scratch("hot.pid"), err = scratch("hot.stderr");
  fs::remove(pid_file);
  fs::remove(err);  // before the thread starts, so no earlier run's stderr is read as this one's
  std::thread viewer([&] { v = run_view({scene.string(), "--width", "64", "--height", "36"}, "hot", pid_file); });
  const bool started = wait_for(err, "view: showing");
  std::string bad = text;
  bad.replace(bad.find("\"intensity\": 2.5"), 16, "\"intensity\": \"x\"");
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a new modification time, even at 1 s resolution
  std::ofstream(scene) << bad;
  const bool failed = wait_for(err, "reload failed");
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  std::ofstream(scene) << text;
  const bool reloaded = wait_for(err, "view: reloaded");
  // The viewer runs until closed: stop the process this test started (SIGTERM: specula exits 130).
  const std::string pid = specula::test_support::read_text(pid_file);
  if (!pid.empty()) std::system(("kill " + pid).c_str());
  viewer.join();
  EXPECT_EQ(v.exit_code, 130) << v.err;
  EXPECT_TRUE(started);
  EXPECT_TRUE(failed);
  EXPECT_TRUE(reloaded);
  EXPECT_NE(specula::test_support::read_text(err).find("hot.json:24:"), std::string::npos);
}

TEST_F(ViewCli, BadInputScriptNamesFileLineAndColumn) {
  const fs::path events = write_events("bad.txt", "0 key F\n2 orbit 0.1 sideways\n");
  const ViewResult v = run_view({kDemo, "--frames", "2", "--input", events.string()}, "bad");
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_NE(v.err.find(events.string() + ":2:13: expected a number, found 'sideways'"), std::string::npos) << v.err;
}

}  // namespace
