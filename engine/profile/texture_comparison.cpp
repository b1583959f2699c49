#include "profile/texture_comparison.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "core/measurement.h"
#include "render/scene_session.h"

namespace specula::profile {
namespace {

// PSNR of the RGB of two sRGB-encoded RGBA8 frames of one size.
double frame_psnr_db(const render::RenderedFrame& a, const render::RenderedFrame& b) {
  double squared = 0;
  size_t samples = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double d = double(std::to_integer<int>(a.rgba[i])) - double(std::to_integer<int>(b.rgba[i]));
    squared += d * d;
    ++samples;
  }
  if (squared <= 0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 * double(samples) / squared);
}

// A folder of its own under the system's temporary directory.
std::filesystem::path fresh_temporary_folder() {
  std::random_device seed;
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("specula-texture-cache-{:016x}",
                                                                        (uint64_t(seed()) << 32) | seed());
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

std::vector<TextureCompressionResult> compare_texture_compression(const gpu::Device& device, gpu::Queue& queue,
                                                                  const std::filesystem::path& scene,
                                                                  const TextureComparisonOptions& options) {
  const bool temporary = options.cache_folder.empty();
  const std::filesystem::path cache = temporary ? fresh_temporary_folder() : options.cache_folder;
  struct Remove {
    std::filesystem::path dir;
    ~Remove() {
      std::error_code ignored;
      if (!dir.empty()) std::filesystem::remove_all(dir, ignored);
    }
  } remove{temporary ? cache : std::filesystem::path()};

  const size_t n = options.settings.size();
  std::vector<std::unique_ptr<render::SceneSession>> sessions;
  std::vector<TextureCompressionResult> results(n);
  for (size_t s = 0; s < n; ++s) {
    sessions.push_back(std::make_unique<render::SceneSession>(
        device, queue, scene, render::SceneSessionOptions{.width = options.width, .height = options.height, .texture_cache = cache}));
    scene::TextureSettings t = sessions[s]->texture_compression();  // the file's budget and quality
    t.compression = options.settings[s];
    sessions[s]->set_texture_compression(t);
    results[s].compression = options.settings[s];
  }
  std::vector<std::vector<double>> gpu_ms(n), frame_ms(n);
  std::vector<render::RenderedFrame> last(n);
  const uint64_t frames = std::max<uint64_t>(options.frames, 2);
  for (uint64_t f = 0; f < frames; ++f) {
    for (size_t s = 0; s < n; ++s) {
      render::RenderOptions o = options.base;
      o.read_back = f + 1 == frames;
      const auto start = std::chrono::steady_clock::now();
      render::RenderedFrame frame = sessions[s]->render(f, o);
      device.poll(true);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      results[s].texture_bytes = frame.stats.texture_bytes;
      results[s].atlas_bytes = frame.stats.atlas_bytes;
      if (f == 0) continue;
      double gpu = 0;
      for (const gpu::PassReport& p : frame.passes) gpu += std::max(0.0, p.gpu_time_ms);
      gpu_ms[s].push_back(gpu);
      frame_ms[s].push_back(ms);
      if (o.read_back) last[s] = std::move(frame);
    }
    if (options.progress) options.progress("frame " + std::to_string(f + 1) + " of " + std::to_string(frames));
  }
  for (size_t s = 0; s < n; ++s) {
    TextureCompressionResult& r = results[s];
    const render::TextureCompressionStats& first = sessions[s]->renderer().texture_compression();
    r.gpu_ms = median(gpu_ms[s]);
    r.frame_ms = median(frame_ms[s]);
    r.psnr_db = frame_psnr_db(last[0], last[s]);
    r.first_load_ms = first.ms;
    r.textures_encoded = first.textures_encoded;
    r.cache_hits = first.cache_hits;
    r.kept_uncompressed = first.kept_uncompressed;
    r.notes = first.notes;
    // A second load: a new session on the same cache, its first frame prepares every texture.
    render::SceneSession second(device, queue, scene,
                                {.width = options.width, .height = options.height,
                                 .texture_compression = sessions[s]->texture_compression(), .texture_cache = cache});
    render::RenderOptions o = options.base;
    o.read_back = false;
    second.render(0, o);
    device.poll(true);
    r.second_load_ms = second.renderer().texture_compression().ms;
    r.second_load_encoded = second.renderer().texture_compression().textures_encoded;
  }
  return results;
}

}  // namespace specula::profile
