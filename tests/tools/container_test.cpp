// The Containerfile builds the image docs/baking.md's recipes run (specula:latest), and `specula`
// on its PATH renders a bundled scene as the build tree's `specula` does (OpenImageIO's
// comparison, within 1/255). Label `container`: slow (a Debian 12 image with every package and a
// build of `specula`), so the presets leave it out. Run with podman or docker where one works;
// skipped, with the reason, where neither does.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/cli.h"

namespace specula::testing {
namespace {

namespace fs = std::filesystem;
using test_support::CliResult;
using test_support::run_program;

// `name` found on PATH, or empty.
fs::path on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / name).c_str(), X_OK) == 0) return fs::path(dir) / name;
  return {};
}

// The first of podman and docker that answers `info` (a docker client without a daemon does not);
// `why` collects what each said.
fs::path working_engine(std::string& why) {
  for (const char* name : {"podman", "docker"}) {
    const fs::path engine = on_path(name);
    if (engine.empty()) {
      why += std::string(name) + ": not installed; ";
      continue;
    }
    const CliResult info = run_program({.binary = engine, .args = {"info"}});
    if (info.exit_code == 0) return engine;
    why += std::string(name) + " info: " + info.err.substr(0, info.err.find('\n')) + "; ";
  }
  return {};
}

// The image the Containerfile starts FROM.
std::string base_image() {
  std::ifstream file(SPECULA_SOURCE_DIR "/Containerfile");
  for (std::string line; std::getline(file, line);)
    if (line.starts_with("FROM ")) return line.substr(5);
  return {};
}

constexpr const char* kScene = "/usr/local/share/specula/scenes/cornell-mirror.json";
const std::vector<std::string> kRenderArgs = {"--width", "96", "--height", "54", "--no-calibrate"};

TEST(Container, ImageRendersAsTheBuildTreeDoes) {
  std::string why;
  const fs::path engine = working_engine(why);
  if (engine.empty()) GTEST_SKIP() << "no working podman or docker: " << why;
  const bool podman = engine.filename() == "podman";
  // A machine that has not the base image and cannot pull it (no registry) cannot build any image:
  // that is not the Containerfile's fault.
  const std::string base = base_image();
  ASSERT_FALSE(base.empty()) << "no FROM line in the Containerfile";
  if (run_program({.binary = engine, .args = {"image", "inspect", base}}).exit_code != 0) {
    const CliResult pulled = run_program({.binary = engine, .args = {"pull", base}});
    if (pulled.exit_code != 0) GTEST_SKIP() << "no " << base << " image, and pulling it failed: " << pulled.err.substr(0, 300);
  }
  const fs::path work = fs::temp_directory_path() / ("specula_container_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);

  // podman builds with chroot isolation: RUN steps need no namespaces, so it also works nested.
  std::vector<std::string> build = {"build", "-t", "specula:latest", "-f", SPECULA_SOURCE_DIR "/Containerfile", SPECULA_SOURCE_DIR};
  if (podman) build.insert(build.begin() + 1, {"--isolation", "chroot"});
  const CliResult built = run_program({.binary = engine, .args = build});
  ASSERT_EQ(built.exit_code, 0) << built.output().substr(built.output().size() > 4000 ? built.output().size() - 4000 : 0);

  // The recipes' way: a container of the image, `specula` from its PATH, output on a volume.
  std::vector<std::string> run = {"run", "--rm", "-v", work.string() + ":/out", "specula:latest", "specula", "render", kScene, "-o", "/out/image.png"};
  run.insert(run.end(), kRenderArgs.begin(), kRenderArgs.end());
  CliResult ran = run_program({.binary = engine, .args = run});
  if (ran.exit_code != 0 && podman && ran.err.find("OCI permission denied") != std::string::npos) {
    // Where the runtime may not start a container (inside another sandbox), the same command runs
    // as a RUN step of an image built from specula:latest: the image's own files and PATH, chroot.
    std::string step = std::string("FROM localhost/specula:latest\nRUN specula render ") + kScene + " -o /out/image.png";
    for (const std::string& a : kRenderArgs) step += " " + a;
    std::ofstream(work / "Containerfile.run") << step << "\n";
    std::printf("container: %s could not start a container (%s); rendering in a RUN step instead\n",
                engine.c_str(), ran.err.substr(0, ran.err.find('\n')).c_str());
    ran = run_program({.binary = engine,
                       .args = {"build", "--isolation", "chroot", "--no-cache", "-v", work.string() + ":/out", "-f",
                                (work / "Containerfile.run").string(), work.string()}});
  }
  ASSERT_EQ(ran.exit_code, 0) << ran.output();

  std::vector<std::string> host_args = {"render", SPECULA_SOURCE_DIR "/scenes/cornell-mirror.json", "-o", (work / "host.png").string()};
  host_args.insert(host_args.end(), kRenderArgs.begin(), kRenderArgs.end());
  const CliResult host = run_program({.binary = fs::path(SPECULA_BINARY_DIR) / "specula", .args = host_args,
                                      .unset = {"SPECULA_SHADER_DIR"}});
  ASSERT_EQ(host.exit_code, 0) << host.output();
  OIIO::ImageBuf a((work / "host.png").string()), b((work / "image.png").string());
  const OIIO::ImageBufAlgo::CompareResults cr = OIIO::ImageBufAlgo::compare(a, b, 1.0f / 255.0f, 1.0f / 255.0f);
  ASSERT_FALSE(cr.error) << OIIO::geterror();
  EXPECT_EQ(b.spec().width, 96);
  EXPECT_EQ(cr.nfail, 0u) << "max difference " << cr.maxerror << " at " << cr.maxx << "," << cr.maxy;
  fs::remove_all(work);
}

}  // namespace
}  // namespace specula::testing
