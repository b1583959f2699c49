// `specula compress` and `specula bench-compress` end to end: the auto rule on images made here,
// the output read back by OpenImageIO, PSNR above a block-mean image's, bad input, JSON keys.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "compress/dds.h"
#include "compress/image_error.h"
#include "support/cli.h"
#include "support/files.h"
#include "test_images.h"

namespace sc = specula::compress;
using specula::test_support::run_specula;
using specula::test_support::read_text;

namespace {

std::filesystem::path temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("specula_compress_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

// Writes an 8-bit PNG of `channels` channels; alpha (channel 4 or 2) from `alpha(x, y)`.
std::filesystem::path write_png(const std::string& name, int channels, int (*alpha)(int, int)) {
  const int w = 40, h = 24;
  std::vector<uint8_t> pixels(size_t(w * h * channels));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        const bool is_alpha = (channels == 4 && c == 3) || (channels == 2 && c == 1);
        pixels[size_t((y * w + x) * channels + c)] = uint8_t(is_alpha ? alpha(x, y) : (x * 6 + y * 3 * (c + 1)) & 255);
      }
  const auto path = temp_path(name);
  auto out = OIIO::ImageOutput::create(path.string());
  OIIO::ImageSpec spec(w, h, channels, OIIO::TypeDesc::UINT8);
  EXPECT_TRUE(out->open(path.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) && out->close());
  return path;
}

nlohmann::json compress_json(const std::filesystem::path& in, const std::filesystem::path& out, const std::string& format) {
  const auto r = run_specula({"compress", in.string(), "-o", out.string(), "--format", format, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.output();
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json{};
}

}  // namespace

TEST(CompressCli, AutoPicksTheFormatByChannelsAndAlpha) {
  struct Case {
    std::string name;
    int channels;
    int (*alpha)(int, int);
    std::string format;
    bool punch_through;
  };
  const Case cases[] = {
      {"grey.png", 1, [](int, int) { return 255; }, "bc4", false},
      {"opaque.png", 3, [](int, int) { return 255; }, "bc1", false},
      {"opaque_alpha.png", 4, [](int, int) { return 255; }, "bc1", false},
      {"mask.png", 4, [](int x, int y) { return (x + y) % 5 == 0 ? 0 : 255; }, "bc1", true},
      {"graded.png", 4, [](int x, int) { return x * 6; }, "bc3", false},
  };
  for (const Case& c : cases) {
    const auto in = write_png(c.name, c.channels, c.alpha);
    const auto out = temp_path(c.name + ".dds");
    const auto j = compress_json(in, out, "auto");
    EXPECT_EQ(j["format"], c.format) << c.name;
    EXPECT_EQ(j["punch_through_alpha"], c.punch_through) << c.name;
    EXPECT_EQ(sc::read_dds(out).format, sc::dds_format(*sc::parse_format(c.format))) << c.name;
  }
}

TEST(CompressCli, RealImageBeatsBlockMeansAndHasEveryKey) {
  auto images = specula::compress::testing::small_real_images(1);
  if (images.empty()) GTEST_SKIP() << "blender-data / assimp-testmodels not installed";
  const sc::Rgba8Image& image = images[0].image;
  const double block_mean = sc::error_sums(image, specula::compress::testing::block_mean_image(image)).psnr_db(0, 3);
  const auto out = temp_path("real.dds");
  const auto r = run_specula({"compress", images[0].path, "-o", out.string(), "--format", "bc1", "--mips", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"input", "output", "format", "format_reason", "quality", "srgb", "punch_through_alpha", "width",
                          "height", "mip_levels", "file_bytes", "bits_per_texel", "psnr_db"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["psnr_db"].get<double>(), block_mean + 3.0);
  EXPECT_EQ(j["file_bytes"].get<uintmax_t>(), std::filesystem::file_size(out));
  const sc::DdsTexture t = sc::read_dds(out);
  EXPECT_EQ(t.mip_levels, j["mip_levels"].get<int>());
  EXPECT_TRUE(t.srgb);
  EXPECT_NEAR(j["bits_per_texel"].get<double>(), 4.0, 0.1);
  EXPECT_NE(r.err.find("compress: 100%"), std::string::npos) << r.err;
}

TEST(CompressCli, BadInputIsOneLineNamingTheFileAndWritesNothing) {
  const auto bad = temp_path("not_an_image.png");
  { std::ofstream(bad) << "this is not a PNG"; }
  const auto out = temp_path("bad.dds");
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"compress", bad.string(), "-o", out.string()},
           {"compress", temp_path("missing.png").string(), "-o", out.string()},
           {"compress", write_png("ok.png", 3, [](int, int) { return 255; }).string(), "-o", out.string(), "--format", "bc9"}}) {
    const auto r = run_specula(args);
    EXPECT_EQ(r.exit_code, 2) << r.output();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.err.find(args[1]) != std::string::npos || r.err.find("--format") != std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

// A binary PPM of noise (every block a real fit, so compressing takes seconds): written directly,
// fast, where a PNG encoder would take longer than the compression.
std::filesystem::path write_noise_ppm(const std::string& name, int side) {
  const auto path = temp_path(name);
  std::ofstream out(path, std::ios::binary);
  out << "P6\n" << side << " " << side << "\n255\n";
  std::mt19937 random(7);
  std::vector<char> row(size_t(side) * 3);
  for (int y = 0; y < side; ++y) {
    for (auto& c : row) c = char(random() & 255);
    out.write(row.data(), std::streamsize(row.size()));
  }
  return path;
}

TEST(CompressCli, SigintWhileEncodingLeavesNoFileAndExits130) {
  const auto in = write_noise_ppm("sigint.ppm", 3072);
  const auto out = temp_path("sigint.dds");
  const auto child = specula::test_support::spawn_specula(
      {"compress", in.string(), "-o", out.string(), "--format", "bc1", "--quality", "best", "--mips", "--threads", "1"});
  ASSERT_TRUE(specula::test_support::catches_sigint_within(child.pid, std::chrono::seconds(60)));
  // Signal once it reports progress: the image is read and the blocks are being encoded.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (read_text(child.stderr_path).find("compress:") == std::string::npos && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(::kill(child.pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child.pid, &status, 0), child.pid);
  const std::string err = read_text(child.stderr_path);
  std::filesystem::remove(child.stderr_path);
  EXPECT_NE(err.find("compress:"), std::string::npos) << "the signal came before encoding began: " << err;
  EXPECT_EQ(err.find("100%"), std::string::npos) << "it finished before the signal: " << err;
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(std::filesystem::exists(out));
  // No temporary file of the write either: nothing beside the input but what other tests wrote.
  for (const auto& entry : std::filesystem::directory_iterator(out.parent_path()))
    EXPECT_EQ(entry.path().string().find("sigint.dds"), std::string::npos) << entry.path();
  std::filesystem::remove(in);
}

TEST(BenchCompressCli, PrintsEveryEncoderWithEveryKey) {
  const auto in = write_png("bench.png", 4, [](int x, int) { return x * 6; });
  const auto r = run_specula({"bench-compress", in.string(), "--formats", "bc1,bc3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const auto rows = nlohmann::json::parse(r.out);
  // ours fast/normal/best, squish range/cluster, stb normal/highqual, nvtt fastest (not under
  // AddressSanitizer, nvtt_peer.h)
#if defined(__SANITIZE_ADDRESS__)
  ASSERT_EQ(rows.size(), 2u * 7u);
#else
  ASSERT_EQ(rows.size(), 2u * 8u);
#endif
  for (const auto& row : rows) {
    for (const char* key : {"encoder", "quality", "format", "pooled_psnr_db", "mean_psnr_db", "mpix_s_1t", "mpix_s_all",
                            "threads_all", "images", "megapixels", "load_average", "speed_peer",
                            "mpix_s_1t_over_speed_peer", "quality_peer", "pooled_psnr_minus_quality_peer_db"})
      EXPECT_TRUE(row.contains(key)) << key << " in " << row.dump();
    EXPECT_EQ(row.contains("alpha_pooled_psnr_db"), row["format"] == "bc3");
    EXPECT_EQ(row["load_average"].size(), 3u);
    EXPECT_GT(row["pooled_psnr_db"].get<double>(), 20.0) << row.dump();
  }
}

TEST(BenchCompressCli, ChartHasAPanelPerFormatAndABadNameIsRefusedFirst) {
  const auto in = write_png("chart.png", 4, [](int x, int) { return x * 6; });
  const auto chart = temp_path("race.svg");
  std::filesystem::remove(chart);
  const auto r = run_specula({"bench-compress", in.string(), "--formats", "bc1,bc4", "--chart", chart.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const std::string svg = read_text(chart);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  // gnuplot writes each panel's title as SVG text.
  EXPECT_NE(svg.find("bc1: 4 bits per texel"), std::string::npos);
  EXPECT_NE(svg.find("bc4: 4 bits per texel"), std::string::npos);
  EXPECT_EQ(svg.find("bc3:"), std::string::npos);

  // The bits chart: every row a point labelled with its format, quality and the JSON's speed.
  const auto bits = temp_path("bits.svg");
  std::filesystem::remove(bits);
  const auto j = run_specula({"bench-compress", in.string(), "--formats", "bc1,bc7", "--json", "--bits-chart", bits.string()});
  ASSERT_EQ(j.exit_code, 0) << j.output();
  const std::string bits_svg = read_text(bits);
  for (const auto& row : nlohmann::json::parse(j.out)) {
    char speed[32];
    std::snprintf(speed, sizeof speed, "%.3g", row["mpix_s_1t"].get<double>());
    const std::string label = row["format"].get<std::string>() + "_" + row["quality"].get<std::string>() + "_" + speed;
    EXPECT_NE(bits_svg.find(label), std::string::npos) << label;
    EXPECT_NE(bits_svg.find(row["encoder"].get<std::string>() + " " + row["format"].get<std::string>()), std::string::npos) << row.dump();
  }

  const auto bad = temp_path("race.pdf");
  const auto refused = run_specula({"bench-compress", in.string(), "--formats", "bc1", "--chart", bad.string()});
  EXPECT_EQ(refused.exit_code, 2) << refused.output();
  EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  EXPECT_NE(refused.err.find(bad.string()), std::string::npos) << refused.err;
  EXPECT_EQ(refused.err.find("bench-compress: bc1"), std::string::npos) << "it raced before refusing: " << refused.err;
  EXPECT_FALSE(std::filesystem::exists(bad));
}
