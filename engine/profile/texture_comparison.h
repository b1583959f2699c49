#pragma once
// `specula profile --texture-compression none,auto` (docs/compression.md, "In the engine"): one
// scene rendered with each texture compression setting, each by its own session, frames
// interleaved as in compare_batching. Per setting: the bytes of the glTF textures on the GPU, the
// median GPU and frame time over frames 1 .. N-1, the last frame's PSNR against the first
// setting's (the reference, usually none), and what the first and a second load of the textures
// cost (the second a fresh session, reading the cache the first one filled).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gpu/device.h"
#include "gpu/queue.h"
#include "render/forward_renderer.h"
#include "scene/texture_settings.h"

namespace specula::profile {

struct TextureCompressionResult {
  scene::TextureCompression compression = scene::TextureCompression::None;
  uint64_t texture_bytes = 0;
  uint64_t atlas_bytes = 0;         // with --batching atlas: the pages (compressed as the textures are)
  double gpu_ms = 0, frame_ms = 0;  // medians over frames 1 .. N-1
  double psnr_db = 0;               // last frame against the first setting's last frame (infinity: equal)
  double first_load_ms = 0;         // texture encoding (or cache reads) of the first session
  double second_load_ms = 0;        // the same in a second session, on the cache the first filled
  uint32_t textures_encoded = 0, cache_hits = 0, kept_uncompressed = 0;  // of the first session
  uint32_t second_load_encoded = 0;                                      // of the second: 0 when cached
  std::vector<std::string> notes;
};

struct TextureComparisonOptions {
  uint64_t frames = 10;  // at least 2
  uint32_t width = 960, height = 540;
  render::RenderOptions base;
  std::vector<scene::TextureCompression> settings{scene::TextureCompression::None, scene::TextureCompression::Auto};
  // Where encoded textures are cached; empty: a fresh temporary folder, removed afterwards, so
  // the first load encodes.
  std::filesystem::path cache_folder;
  std::function<void(const std::string&)> progress;
};

std::vector<TextureCompressionResult> compare_texture_compression(const gpu::Device& device, gpu::Queue& queue,
                                                                  const std::filesystem::path& scene,
                                                                  const TextureComparisonOptions& options);

}  // namespace specula::profile
