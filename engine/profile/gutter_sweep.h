#pragma once
// `specula atlas-gutters` (docs/atlases.md): what an atlas gutter buys. The scene's frame drawn
// with separate textures is the reference; then with atlas pages of each gutter size (the LOD
// clamped to the levels the gutter keeps exact), and once without a gutter and with the whole
// chain (what bleeding looks like). Per configuration: PSNR against the reference, an error map,
// the pages' memory against the separate textures', and the median frame time.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gpu/device.h"
#include "gpu/queue.h"
#include "render/forward_renderer.h"

namespace specula::profile {

struct GutterResult {
  uint32_t gutter = 0;
  bool clamp_lod = true;  // false: the whole chain, tiles bleed
  double psnr_db = 0;     // RGB of the 8-bit frame against the separate-texture frame
  double memory_ratio = 0;  // atlas pages' bytes / the textures' bytes as separate textures
  uint64_t atlas_bytes = 0;
  double frame_ms = 0;      // median over the timed frames, GPU work included
  std::filesystem::path error_map;  // |atlas - separate| x 8, grey
};

struct GutterSweep {
  double separate_frame_ms = 0;
  uint64_t texture_bytes = 0;
  std::vector<GutterResult> results;
};

struct GutterSweepOptions {
  std::vector<uint32_t> gutters{1, 2, 4, 8, 16, 32};
  uint32_t width = 960, height = 540;
  uint32_t timed_frames = 5;
  std::filesystem::path output_dir;  // error maps, the chart, results.json
  std::function<void(const std::string&)> progress;
};

GutterSweep sweep_gutters(const gpu::Device& device, gpu::Queue& queue, const std::filesystem::path& scene,
                          const GutterSweepOptions& options);

// PSNR, y, against gutter size, x, one point per clamped configuration, labelled with its memory
// ratio and frame time; the unclamped, gutterless frame as a dashed line. .svg or .png.
void plot_gutter_sweep(const std::filesystem::path& output, const GutterSweep& sweep, const std::string& title);

}  // namespace specula::profile
