// `cmake --install` as a packager runs it: the build is installed into a temporary prefix, the
// prefix is moved elsewhere (nothing may point back at the first prefix, nor at the source tree),
// and the installed `specula` renders a bundled scene from an unrelated working directory with no
// SPECULA_SHADER_DIR. Its image must match the build tree's render of the same scene (OpenImageIO's
// comparison), and without its installed shaders it must fail: it read them from the prefix.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "support/cli.h"

namespace specula::testing {
namespace {

namespace fs = std::filesystem;
using test_support::CliResult;
using test_support::run_program;

// Frame 0 of cornell-mirror: its room is a glTF asset beside the scene (scenes/assets), so the
// installed scenes' assets are read too; the safe default probe, so no calibration is measured.
std::vector<std::string> render_args(const fs::path& scene, const fs::path& out) {
  return {"render", scene.string(), "-o", out.string(), "--width", "96", "--height", "54", "--no-calibrate"};
}

TEST(Install, MovedPrefixRendersAsTheBuildTreeDoes) {
  const fs::path work = fs::temp_directory_path() / ("specula_install_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work / "elsewhere");
  const CliResult installed = run_program(
      {.binary = SPECULA_CMAKE_COMMAND, .args = {"--install", SPECULA_BINARY_DIR, "--prefix", (work / "first").string()}});
  ASSERT_EQ(installed.exit_code, 0) << installed.output();
  const fs::path prefix = work / "moved";
  fs::rename(work / "first", prefix);

  const fs::path built_png = work / "build-tree.png", installed_png = work / "installed.png";
  const CliResult build_tree = run_program({.binary = fs::path(SPECULA_BINARY_DIR) / "specula",
                                            .args = render_args(fs::path(SPECULA_SOURCE_DIR) / "scenes/cornell-mirror.json", built_png),
                                            .unset = {"SPECULA_SHADER_DIR"}});
  ASSERT_EQ(build_tree.exit_code, 0) << build_tree.output();
  // Scene and output named relative to the working directory, as a user in another folder would.
  const fs::path scene = fs::relative(prefix / "share/specula/scenes/cornell-mirror.json", work / "elsewhere");
  const CliResult moved = run_program({.binary = prefix / "bin/specula", .args = render_args(scene, "../installed.png"),
                                       .unset = {"SPECULA_SHADER_DIR"}, .directory = work / "elsewhere"});
  ASSERT_EQ(moved.exit_code, 0) << moved.output();

  OIIO::ImageBuf a(built_png.string()), b(installed_png.string());
  const OIIO::ImageBufAlgo::CompareResults cr = OIIO::ImageBufAlgo::compare(a, b, 1.0f / 255.0f, 1.0f / 255.0f);
  ASSERT_FALSE(cr.error) << OIIO::geterror();
  EXPECT_EQ(a.spec().width, 96);
  EXPECT_EQ(b.spec().width, 96);
  EXPECT_EQ(cr.nfail, 0u) << "max difference " << cr.maxerror << " at " << cr.maxx << "," << cr.maxy;

  // The bundled scenes are found beside the moved binary too (`demo` defaults to demo.json there).
  const CliResult demo = run_program({.binary = prefix / "bin/specula",
                                      .args = {"demo", "--width", "32", "--height", "18", "--env-size", "8", "-o", "demo.png"},
                                      .unset = {"SPECULA_SHADER_DIR"}, .directory = work / "elsewhere"});
  EXPECT_EQ(demo.exit_code, 0) << demo.output();

  // Had the binary read the source tree's shaders, this would still render.
  fs::remove_all(prefix / "share/specula/shaders");
  const CliResult without = run_program({.binary = prefix / "bin/specula", .args = render_args(scene, "../without.png"),
                                         .unset = {"SPECULA_SHADER_DIR"}, .directory = work / "elsewhere"});
  EXPECT_NE(without.exit_code, 0);
  EXPECT_NE(without.err.find((prefix / "share/specula/shaders").string()), std::string::npos) << without.output();
  EXPECT_FALSE(fs::exists(work / "without.png"));
  fs::remove_all(work);
}

}  // namespace
}  // namespace specula::testing
