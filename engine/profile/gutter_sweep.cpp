#include "profile/gutter_sweep.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/image.h"
#include "core/measurement.h"
#include "profile/child_process.h"
#include "profile/gnuplot.h"
#include "render/scene_session.h"

namespace specula::profile {
namespace {

double psnr_db(const render::RenderedFrame& a, const render::RenderedFrame& b) {
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i + 3 < a.rgba.size(); i += 4)
    for (size_t c = 0; c < 3; ++c, ++n) {
      const double d = (double(uint8_t(a.rgba[i + c])) - double(uint8_t(b.rgba[i + c]))) / 255.0;
      sum += d * d;
    }
  const double mse = n ? sum / double(n) : 0.0;
  return mse > 0 ? 10.0 * std::log10(1.0 / mse) : 200.0;
}

void write_error_map(const std::filesystem::path& path, const render::RenderedFrame& a, const render::RenderedFrame& b) {
  Image map(int(a.width), int(a.height), 3);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const size_t i = (size_t(y) * a.width + size_t(x)) * 4;
      int worst = 0;
      for (size_t c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(uint8_t(a.rgba[i + c])) - int(uint8_t(b.rgba[i + c]))));
      float* p = map.at(x, y);
      p[0] = p[1] = p[2] = std::min(1.0f, 8.0f * float(worst) / 255.0f);
    }
  save_image(path, map, Encoding::Linear);
}

// Frame 0 read back, then the median time of `frames` more (GPU work waited for).
std::pair<render::RenderedFrame, double> render_and_time(const gpu::Device& device, render::SceneSession& session,
                                                         render::RenderOptions options, uint32_t frames) {
  render::RenderedFrame first = session.render(0, options);
  options.read_back = false;
  std::vector<double> times;
  for (uint32_t f = 1; f <= frames; ++f) {
    const auto start = std::chrono::steady_clock::now();
    session.render(f, options);
    device.poll(true);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return {std::move(first), median(times)};
}

}  // namespace

GutterSweep sweep_gutters(const gpu::Device& device, gpu::Queue& queue, const std::filesystem::path& scene,
                          const GutterSweepOptions& options) {
  const render::SceneSessionOptions size{options.width, options.height};
  GutterSweep sweep;
  render::SceneSession separate_session(device, queue, scene, size);
  render::RenderOptions separate_options;
  render::apply_batching(render::Batching::Sorted, separate_options);
  auto [separate, separate_ms] = render_and_time(device, separate_session, separate_options, options.timed_frames);
  sweep.separate_frame_ms = separate_ms;
  std::vector<std::pair<uint32_t, bool>> configs{{0, false}};
  for (uint32_t g : options.gutters) configs.emplace_back(g, true);
  for (const auto& [gutter, clamp] : configs) {
    if (options.progress) options.progress(fmt::format("gutter {}{}", gutter, clamp ? "" : ", whole chain"));
    render::SceneSession session(device, queue, scene, size);
    render::RenderOptions o;
    render::apply_batching(render::Batching::Atlas, o);
    o.atlas.gutter = gutter;
    o.atlas.clamp_lod = clamp;
    auto [frame, ms] = render_and_time(device, session, o, options.timed_frames);
    GutterResult r{.gutter = gutter, .clamp_lod = clamp, .psnr_db = psnr_db(separate, frame),
                   .memory_ratio = frame.stats.atlas_texture_bytes ? double(frame.stats.atlas_bytes) / double(frame.stats.atlas_texture_bytes) : 0.0,
                   .atlas_bytes = frame.stats.atlas_bytes, .frame_ms = ms};
    sweep.texture_bytes = frame.stats.atlas_texture_bytes;
    if (!options.output_dir.empty()) {
      r.error_map = options.output_dir / fmt::format("error-gutter-{}{}.png", gutter, clamp ? "" : "-whole-chain");
      write_error_map(r.error_map, separate, frame);
    }
    sweep.results.push_back(r);
  }
  return sweep;
}

void plot_gutter_sweep(const std::filesystem::path& output, const GutterSweep& sweep, const std::string& title) {
  const std::string term = gnuplot_terminal(output, 800, 480);
  TempDir dir("specula-gutters-");
  std::string data;
  double bleed = 0;
  for (const GutterResult& r : sweep.results) {
    if (!r.clamp_lod) {
      bleed = r.psnr_db;
      continue;
    }
    data += fmt::format("{} {} \"{:.1f}x memory, {:.0f} ms\"\n", r.gutter, r.psnr_db, r.memory_ratio, r.frame_ms);
  }
  write_chart_file(dir.path() / "gutters.dat", data, output);
  const std::filesystem::path chart = dir.path() / ("chart" + output.extension().string());
  write_chart_file(
      dir.path() / "chart.gp",
      fmt::format("set terminal {}\nset output {}\nset title {}\nset xlabel 'gutter (texels; levels kept: log2(gutter) + 1)'\n"
                  "set ylabel 'PSNR against separate textures (dB)'\nset logscale x 2\nset grid\nset key bottom right\n"
                  "set offsets graph 0.05, graph 0.25, graph 0.1, graph 0.1\n"
                  "plot {} using 1:2 with linespoints pt 7 lw 2 title 'gutter, LOD clamped', "
                  "'' using 1:2:3 with labels offset 0,1.2 notitle, "
                  "{:.3f} with lines dt 2 lw 2 title {}\n",
                  term, gnuplot_quote(chart.string()), gnuplot_quote(title),
                  gnuplot_quote((dir.path() / "gutters.dat").string()), bleed,
                  gnuplot_quote(fmt::format("no gutter, whole chain ({:.1f} dB)", bleed))),
      output);
  finish_chart(dir.path() / "chart.gp", chart, output);
}

}  // namespace specula::profile
