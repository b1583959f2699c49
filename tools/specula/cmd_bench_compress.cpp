// specula bench-compress [IMAGE...] [--json] [--chart OUT.svg] [--bits-chart OUT.svg] [--formats bc1,...] [--max-images N] [--threads N]:
// our BC1/BC3/BC4/BC5 encoders at each quality against libsquish, stb_dxt and nvtt on the same images
// (docs/commands/bench-compress.md). Every encoder's blocks are decoded by our decoder; PSNR is
// pooled over every texel of every image; speed is encode time only, one thread and all threads.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "command_registry.h"
#include "compress/bc7_encoder.h"
#include "compress/image_codec.h"
#include "compress/image_error.h"
#include "compress/image_set.h"
#include "compress/peer_encoders.h"
#include "core/error.h"
#include "profile/compression_chart.h"
#include "profile/gnuplot.h"

namespace {

namespace sc = specula::compress;

struct BenchOptions {
  std::vector<std::string> images;
  std::string formats = "bc1,bc3,bc4,bc5,bc7";
  size_t max_images = 0;
  double max_megapixels = -1;  // -1: 8 for the default set, no limit for images given
  int threads = 0;
  bool json = false;
  std::string chart;       // .svg or .png: PSNR against speed per format
  std::string bits_chart;  // .svg or .png: PSNR against bits per texel, every row a point
};

struct Contender {
  std::string encoder, quality;
  sc::BlockEncoder encode;
  std::function<std::vector<uint8_t>(const sc::Rgba8Image&)> encode_image;  // whole-image peers (nvtt)

  std::vector<uint8_t> run(const sc::Rgba8Image& image, sc::Format format, int threads) const {
    return encode_image ? encode_image(image) : sc::compress_image(image, format, encode, {.threads = threads});
  }
};

// A texel-exact image would have infinite PSNR; per-image values are capped for the mean.
constexpr double kPsnrCapDb = 99.0;

std::vector<Contender> contenders(sc::Format format) {
  std::vector<Contender> out;
  for (sc::Quality q : {sc::Quality::Fast, sc::Quality::Normal, sc::Quality::Best})
    out.push_back({"specula", std::string(sc::quality_name(q)), sc::block_encoder(format, {.quality = q})});
  for (auto& peer : sc::peer_encoders(format)) out.push_back({peer.encoder, peer.quality, std::move(peer.encode), std::move(peer.encode_image)});
  return out;
}

// The peers each row is compared with in the same run: speed against stb_dxt's slowest mode,
// quality against libsquish's best.
std::pair<std::string, std::string> speed_peer(sc::Format f) {
  return {"stb_dxt", f == sc::Format::Bc1 || f == sc::Format::Bc3 ? "highqual" : "default"};
}
std::pair<std::string, std::string> quality_peer(sc::Format f) {
  return {"libsquish", f == sc::Format::Bc1 || f == sc::Format::Bc3 ? "cluster_fit" : "default"};
}

nlohmann::json load_average() {
  std::ifstream in("/proc/loadavg");
  double one = 0, five = 0, fifteen = 0;
  in >> one >> five >> fifteen;
  return nlohmann::json::array({one, five, fifteen});
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The single-thread runs are timed by this thread's CPU time: other processes sharing the
// machine (builds, tests) then do not count against whichever encoder happened to run beside them.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

nlohmann::json measure(sc::Format format, const Contender& c, const std::vector<sc::NamedImage>& images, int threads) {
  const int channels = sc::colour_channels(format);
  sc::ErrorSums pooled;
  double psnr_sum = 0, texels = 0, seconds_1t = 0, seconds_all = 0;
  std::map<std::string, int> bc7_modes;  // blocks per BC7 mode
  for (const auto& named : images) {
    const double start = thread_cpu_seconds();
    const auto blocks = c.run(named.image, format, 1);
    seconds_1t += thread_cpu_seconds() - start;
    if (format == sc::Format::Bc7)
      for (size_t b = 0; b < blocks.size(); b += 16) ++bc7_modes[std::to_string(sc::bc7_block_mode(blocks.data() + b))];
    const auto decoded = sc::decompress_image(blocks, named.image.width, named.image.height, format);
    const sc::ErrorSums sums = sc::error_sums(named.image, decoded);
    pooled += sums;
    psnr_sum += std::min(kPsnrCapDb, sums.psnr_db(0, channels));
    texels += double(named.image.width) * named.image.height;
  }
  for (const auto& named : images) {
    const auto start = std::chrono::steady_clock::now();
    (void)c.run(named.image, format, threads);
    seconds_all += seconds_since(start);
  }
  nlohmann::json row = {{"encoder", c.encoder}, {"quality", c.quality}, {"format", sc::format_name(format)},
                        {"pooled_psnr_db", pooled.psnr_db(0, channels)}, {"mean_psnr_db", psnr_sum / double(images.size())},
                        {"mpix_s_1t", texels / 1e6 / seconds_1t}, {"mpix_s_all", texels / 1e6 / seconds_all},
                        {"threads_all", c.encode_image ? 1 : threads > 0 ? threads : int(std::thread::hardware_concurrency())},
                        {"images", images.size()}, {"megapixels", texels / 1e6}, {"load_average", load_average()}};
  if (format == sc::Format::Bc3 || format == sc::Format::Bc7) row["alpha_pooled_psnr_db"] = pooled.psnr_db(3, 1);
  if (format == sc::Format::Bc7) row["bc7_mode_blocks"] = bc7_modes;
  return row;
}

// Ratios against the format's peers, measured in this run.
void add_peer_comparisons(nlohmann::json& rows) {
  const auto find = [&](const std::string& format, const std::pair<std::string, std::string>& who) -> const nlohmann::json* {
    for (const auto& r : rows)
      if (r["format"] == format && r["encoder"] == who.first && r["quality"] == who.second) return &r;
    return nullptr;
  };
  for (auto& r : rows) {
    const sc::Format f = *sc::parse_format(r["format"].get<std::string>());
    if (sc::peer_encoders(f).empty()) {  // BC7: no Debian peer encodes it
      for (const char* key : {"speed_peer", "mpix_s_1t_over_speed_peer", "quality_peer", "pooled_psnr_minus_quality_peer_db"})
        r[key] = nullptr;
      continue;
    }
    const auto speed = speed_peer(f), quality = quality_peer(f);
    const nlohmann::json* s = find(r["format"], speed);
    const nlohmann::json* q = find(r["format"], quality);
    r["speed_peer"] = speed.first + " " + speed.second;
    r["mpix_s_1t_over_speed_peer"] = s ? r["mpix_s_1t"].get<double>() / (*s)["mpix_s_1t"].get<double>() : 0.0;
    r["quality_peer"] = quality.first + " " + quality.second;
    r["pooled_psnr_minus_quality_peer_db"] = q ? r["pooled_psnr_db"].get<double>() - (*q)["pooled_psnr_db"].get<double>() : 0.0;
  }
}

std::vector<sc::Format> parse_formats(const std::string& list) {
  std::vector<sc::Format> formats;
  std::stringstream ss(list);
  for (std::string name; std::getline(ss, name, ',');) {
    const auto f = sc::parse_format(name);
    if (!f) throw specula::InputError("--formats", fmt::format("unknown format '{}' (bc1, bc3, bc4, bc5, bc7)", name));
    formats.push_back(*f);
  }
  if (formats.empty()) throw specula::InputError("--formats", "no formats given");
  return formats;
}

int run_bench(const BenchOptions& o) {
  const auto formats = parse_formats(o.formats);
  // A chart name gnuplot cannot write is refused now, not after minutes of racing.
  for (const std::string& chart : {o.chart, o.bits_chart})
    if (!chart.empty()) (void)specula::profile::gnuplot_terminal(chart, 1, 1);
  std::vector<std::filesystem::path> paths(o.images.begin(), o.images.end());
  if (paths.empty()) paths = sc::default_image_paths();
  if (paths.empty()) throw specula::InputError("bench-compress", "no images given and the default set (blender-data, assimp-testmodels) is not installed");
  // The default set holds about 30 megapixels; libsquish's cluster fit alone would take minutes on
  // all of it, so by default the race takes the set's mixed prefix up to 8 megapixels.
  const double max_megapixels = o.max_megapixels >= 0 ? o.max_megapixels : o.images.empty() ? 8.0 : 0.0;
  const auto images = sc::load_distinct_images(
      paths, o.max_images,
      [](size_t i, size_t n) {
        if (i % 10 == 0 || i == n) fmt::print(stderr, "bench-compress: loaded {}/{} images\n", i, n);
      },
      max_megapixels);
  nlohmann::json rows = nlohmann::json::array();
  for (sc::Format format : formats)
    for (const Contender& c : contenders(format)) {
      rows.push_back(measure(format, c, images, o.threads));
      const auto& r = rows.back();
      fmt::print(stderr, "bench-compress: {} {} {}: {:.2f} dB, {:.1f} Mpix/s (1 thread)\n", sc::format_name(format),
                 c.encoder, c.quality, r["pooled_psnr_db"].get<double>(), r["mpix_s_1t"].get<double>());
    }
  add_peer_comparisons(rows);
  if (!o.chart.empty() || !o.bits_chart.empty()) {
    std::vector<specula::profile::CompressionPoint> points;
    for (const auto& r : rows) {
      const sc::Format f = *sc::parse_format(r["format"].get<std::string>());
      points.push_back({r["format"], r["encoder"], r["quality"], 8.0 * double(sc::block_bytes(f)) / sc::kBlockTexels,
                        r["pooled_psnr_db"], r["mpix_s_1t"]});
    }
    const std::string title = fmt::format("bench-compress: {} images, {:.1f} megapixels, load average {}", images.size(),
                                          rows[0]["megapixels"].get<double>(), rows.back()["load_average"].dump());
    if (!o.chart.empty()) {
      specula::profile::plot_compression(o.chart, points, title);
      fmt::print(stderr, "bench-compress: chart written to {}\n", o.chart);
    }
    if (!o.bits_chart.empty()) {
      specula::profile::plot_compression_bits(o.bits_chart, points, title);
      fmt::print(stderr, "bench-compress: chart written to {}\n", o.bits_chart);
    }
  }
  if (o.json) {
    fmt::print("{}\n", rows.dump(2));
    return 0;
  }
  // Without --json: a Markdown table, so docs/compression.md shows the output as printed.
  const double mp = rows[0]["megapixels"].get<double>();
  fmt::print("{} images, {:.1f} megapixels, {} threads in the all-threads run; load average {}\n\n", images.size(), mp,
             rows[0]["threads_all"].get<int>(), rows.back()["load_average"].dump());
  fmt::print("| format | encoder | quality | pooled PSNR dB | mean PSNR dB | Mpix/s 1 thread | Mpix/s all | 1 thread / speed peer | PSNR - quality peer dB |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : rows) {
    std::string psnr = fmt::format("{:.2f}", r["pooled_psnr_db"].get<double>());
    if (r.contains("alpha_pooled_psnr_db")) psnr += fmt::format(" (alpha {:.2f})", r["alpha_pooled_psnr_db"].get<double>());
    const auto versus = [&](const char* key, const char* form) {
      return r[key].is_null() ? std::string("-") : fmt::format(fmt::runtime(form), r[key].get<double>());
    };
    fmt::print("| {} | {} | {} | {} | {:.2f} | {:.1f} | {:.1f} | {} | {} |\n", r["format"].get<std::string>(),
               r["encoder"].get<std::string>(), r["quality"].get<std::string>(), psnr, r["mean_psnr_db"].get<double>(),
               r["mpix_s_1t"].get<double>(), r["mpix_s_all"].get<double>(), versus("mpix_s_1t_over_speed_peer", "{:.2f}"),
               versus("pooled_psnr_minus_quality_peer_db", "{:+.2f}"));
  }
  return 0;
}

const specula::cli::SpeculaCommand kBenchCompress([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bench-compress", "Race our BC1/BC3/BC4/BC5 encoders against libsquish, stb_dxt and nvtt, and measure our BC7");
  auto o = std::make_shared<BenchOptions>();
  cmd->add_option("IMAGE", o->images, "Images (default: blender-data matcaps and worlds, assimp-testmodels textures)");
  cmd->add_option("--formats", o->formats, "Comma-separated formats")->capture_default_str();
  cmd->add_option("--max-images", o->max_images, "Use at most N distinct images (0: all)")->capture_default_str();
  cmd->add_option("--max-megapixels", o->max_megapixels,
                  "Stop adding images at this many megapixels (0: no limit; default 8 for the default set, none for images given)");
  cmd->add_option("--threads", o->threads, "Threads of the all-threads run (0: every hardware thread)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--json", o->json, "Print a JSON array, one object per encoder and quality");
  cmd->add_option("--chart", o->chart, "Also draw PSNR against speed, a panel per format (.svg or .png)");
  cmd->add_option("--bits-chart", o->bits_chart, "Also draw PSNR against bits per texel, every row a point labelled with its speed (.svg or .png)");
  cmd->callback([o, &exit_code] { exit_code = run_bench(*o); });
});

}  // namespace
