#pragma once
// A scene file being rendered frame after frame: the loaded world, the asset cache and the
// forward renderer, and the frame clock. `specula render`, `specula profile` and the tests use it.
//
//   render::SceneSession session(device, queue, "scenes/cornell-mirror.json", {.width = 320, .height = 180});
//   render::RenderedFrame f = session.render(12);   // animation at frame_time(12)
#include <cstdint>
#include <filesystem>
#include <string>

#include "gpu/device.h"
#include "gpu/queue.h"
#include "render/asset_cache.h"
#include "render/extract.h"
#include "render/forward_renderer.h"
#include "scene/scene_file.h"

namespace specula::render {

// Frame N shows the scene at N / kFramesPerSecond seconds: frames are deterministic, never tied
// to the wall clock.
inline constexpr double kFramesPerSecond = 30.0;
inline float frame_time(uint64_t frame_index) { return float(double(frame_index) / kFramesPerSecond); }

struct SceneSessionOptions {
  uint32_t width = 640, height = 360;
  std::string camera;  // empty: the scene's camera (settings.camera, else the first)
};

class SceneSession {
 public:
  // Throws InputError for a bad scene file or asset.
  SceneSession(const gpu::Device& device, gpu::Queue& queue, const std::filesystem::path& scene_file,
               SceneSessionOptions options);

  // Animates the world to the frame's time and extracts it.
  FrameData extract(uint64_t frame_index);
  RenderedFrame render(uint64_t frame_index, RenderOptions options = {});

  scene::LoadedScene& scene() { return scene_; }
  ForwardRenderer& renderer() { return renderer_; }

 private:
  scene::LoadedScene scene_;
  SceneSessionOptions options_;
  AssetCache assets_;
  ForwardRenderer renderer_;
};

}  // namespace specula::render
