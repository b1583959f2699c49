// The trade-off chart drawn by gnuplot: a PNG of the requested size with real content, an SVG
// with the Pareto series, titles that cannot inject commands, and clean errors without gnuplot.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/image.h"
#include "profile/tradeoff_plot.h"
#include "profile_test_support.h"
#include "support/files.h"

namespace specula::profile {
namespace {

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ProfileTradeoffPlot, PngHasTheRequestedSizeAndContent) {
  const auto path = testing::scratch_dir("png") / "tradeoff.png";
  plot_tradeoff(path, testing::sample_results(), "cornell-mirror: probe methods", {.width = 640, .height = 400});
  const Image image = load_image(path);
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 400);
  // Not one colour: count the pixels that differ from the top-left (background) pixel.
  size_t differing = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < std::min(image.channels, 3); ++c)
        if (image.at(x, y)[c] != image.at(0, 0)[c]) {
          ++differing;
          break;
        }
  EXPECT_GT(differing, size_t(640 * 400 / 100));  // axes, grid, points and text: well over 1%
}

TEST(ProfileTradeoffPlot, SvgHasThePointsAndTheParetoSeries) {
  const auto path = testing::scratch_dir("svg") / "tradeoff.svg";
  const std::vector<MethodResult> results = testing::sample_results();
  plot_tradeoff(path, results, "probe methods", {.width = 800, .height = 500});
  const std::string svg = test_support::read_text(path);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count_of(svg, "<"), count_of(svg, ">")) << "unbalanced markup";
  // One group per (mapping, parallax) series, then the Pareto front, then its labels.
  std::set<std::pair<std::string, bool>> series;
  for (const MethodResult& r : results) series.insert({r.mapping, r.parallax});
  EXPECT_EQ(count_of(svg, "<g id=\"gnuplot_plot_"), series.size() + 2);
  const std::string front_id = "<g id=\"gnuplot_plot_" + std::to_string(series.size() + 1) + "\"";
  const size_t front = svg.find(front_id), front_end = svg.find("<g id=\"gnuplot_plot_", front + 1);
  ASSERT_NE(front, std::string::npos);
  const std::string front_group = svg.substr(front, front_end - front);
  EXPECT_NE(front_group.find("Pareto front"), std::string::npos);
  EXPECT_NE(front_group.find("<path"), std::string::npos);  // the connecting line
  EXPECT_NE(svg.find("probe methods"), std::string::npos);
  EXPECT_NE(svg.find("dual-paraboloid + parallax"), std::string::npos);
  EXPECT_NE(svg.find("probe update time per frame (ms)"), std::string::npos);
  EXPECT_NE(svg.find("width=\"800\""), std::string::npos);
}

TEST(ProfileTradeoffPlot, TitleCannotRunCommands) {
  const auto dir = testing::scratch_dir("inject");
  const auto marker = dir / "injected";
  const std::string title = "it's `touch " + marker.string() + "` $(touch " + marker.string() + ") '; system('touch " +
                            marker.string() + "')\nnext";
  plot_tradeoff(dir / "tradeoff.svg", testing::sample_results(), title);
  EXPECT_FALSE(std::filesystem::exists(marker));
  EXPECT_NE(test_support::read_text(dir / "tradeoff.svg").find("it's `touch " + marker.string() + "` $(touch"),
            std::string::npos);
}

// Restores an environment variable when it goes out of scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* v = std::getenv(name)) saved_ = v;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (saved_) ::setenv(name_, saved_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> saved_;
};

// The message of plot_tradeoff's InputError with `dir` as the whole PATH; empty when none. Its
// temporary files go to a scratch TMPDIR, which must be empty again afterwards.
std::string error_with_path(const std::filesystem::path& dir, const std::filesystem::path& output) {
  const auto tmp = testing::scratch_dir(output.parent_path().filename().string() + "-tmp");
  std::string message;
  {
    const ScopedEnv path("PATH", dir.string()), tmpdir("TMPDIR", tmp.string());
    try {
      plot_tradeoff(output, testing::sample_results(), "t");
    } catch (const InputError& e) {
      message = e.what();
    }
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(tmp), {}), 0) << "a temporary directory was left";
  return message;
}

TEST(ProfileTradeoffPlot, MissingGnuplotIsACleanError) {
  const auto dir = testing::scratch_dir("missing");
  const auto path = dir / "tradeoff.png";
  const std::string message = error_with_path(dir, path);  // a PATH with no gnuplot on it
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("tools/setup.sh"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 0) << "a temporary file was left";
}

TEST(ProfileTradeoffPlot, FailingGnuplotIsACleanError) {
  // Stand-ins for gnuplot: one fails with a message, one succeeds without drawing.
  for (const auto& [body, expected] : std::vector<std::pair<std::string, std::string>>{
           {"echo '   ^' >&2; echo '\"chart.gp\" line 3: boom' >&2; exit 3", "exit status 3: \"chart.gp\" line 3: boom"},
           {"exit 0", "gnuplot wrote no chart"}}) {
    const auto dir = testing::scratch_dir("failing");
    const auto bin = dir / "bin";
    std::filesystem::create_directories(bin);
    std::ofstream(bin / "gnuplot") << "#!/bin/sh\n" << body << "\n";
    std::filesystem::permissions(bin / "gnuplot", std::filesystem::perms::owner_all);
    const auto output = dir / "tradeoff.svg";
    const std::string message = error_with_path(bin, output);
    EXPECT_NE(message.find(output.string()), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_FALSE(std::filesystem::exists(output));
  }
}

TEST(ProfileTradeoffPlot, BadRequestsNameTheOutput) {
  const auto dir = testing::scratch_dir("bad");
  for (const auto& [name, results] : std::vector<std::pair<std::string, std::vector<MethodResult>>>{
           {"chart.jpg", testing::sample_results()}, {"chart.png", {}}}) {
    const auto path = dir / name;
    try {
      plot_tradeoff(path, results, "t");
      ADD_FAILURE() << name << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), path.string());
    }
    EXPECT_FALSE(std::filesystem::exists(path));
  }
}

}  // namespace
}  // namespace specula::profile
