// `specula demo`: the README's first command writes an image of the requested size, and bad
// arguments exit non-zero without leaving a file. (What the demo's passes render is covered by the
// GPU tests: multiview cube faces, sampling, counters.)
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "support/cli.h"

namespace specula::testing {
namespace {

using test_support::run_specula;

std::filesystem::path temp_path(const char* name) {
  return std::filesystem::temp_directory_path() / (std::string("specula_cli_") + std::to_string(::getpid()) + "_" + name);
}

TEST(DemoCliTest, WritesAnImageOfTheRequestedSize) {
  const auto out = temp_path("demo.png");
  const auto run = run_specula({"demo", "--width", "160", "--height", "90", "--env-size", "16", "-o", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.output();
  auto in = OIIO::ImageInput::open(out.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 160);
  EXPECT_EQ(in->spec().height, 90);
  std::filesystem::remove(out);
}

TEST(DemoCliTest, BadArgumentsFailWithoutWritingAFile) {
  const auto out = temp_path("bad.png");
  EXPECT_EQ(run_specula({"demo", "--width", "0", "-o", out.string()}).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_NE(run_specula({"demo", "-o", "/proc/no/such/dir/x.png"}).exit_code, 0);
}

}  // namespace
}  // namespace specula::testing
