#pragma once
// A scene file rendered frame after frame: its frames (frame/scene_frames.h, the same frames the
// tracer reads) drawn by one forward renderer. `specula render`, `specula profile` and the tests
// use it.
//
//   render::SceneSession session(device, queue, "scenes/cornell-mirror.json", {.width = 320, .height = 180});
//   render::RenderedFrame f = session.render(12);   // animation at frame::frame_time(12)
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frame/probe_override.h"
#include "frame/scene_frames.h"
#include "gpu/device.h"
#include "gpu/queue.h"
#include "render/forward_renderer.h"

namespace specula::render {

struct SceneSessionOptions {
  uint32_t width = 640, height = 360;
  std::string camera;  // empty: the scene's camera (settings.camera, else the first)
  // Applied to every frame after extraction: the methods error budgets chose
  // (profile/probe_calibration.h).
  std::vector<frame::ProbeOverride> probe_overrides;
  // Replaces the scene file's settings.textures (how glTF textures are compressed at load):
  // `specula profile --texture-compression`, and a viewer that switches it.
  std::optional<scene::TextureSettings> texture_compression;
  // Where encoded textures are cached; empty: render::default_texture_cache().
  std::filesystem::path texture_cache;
};

class SceneSession {
 public:
  // Throws InputError for a bad scene file or asset.
  SceneSession(const gpu::Device& device, gpu::Queue& queue, const std::filesystem::path& scene_file,
               SceneSessionOptions options);

  // Animates the world to the frame's time and extracts it.
  frame::FrameData extract(uint64_t frame_index);
  RenderedFrame render(uint64_t frame_index, RenderOptions options = {});

  scene::LoadedScene& scene() { return frames_.scene(); }
  ForwardRenderer& renderer() { return *renderer_; }
  // The texture compression in effect: the override, else the scene file's setting.
  scene::TextureSettings texture_compression() const;
  // Switches it: the renderer is made anew, so the textures are prepared again (from the cache
  // where an earlier load encoded them). Nothing happens when it is the one in effect.
  void set_texture_compression(const scene::TextureSettings& settings);

 private:
  TextureCompressionOptions texture_options() const;

  const gpu::Device& device_;
  gpu::Queue& queue_;
  frame::SceneFrames frames_;
  SceneSessionOptions options_;
  std::unique_ptr<ForwardRenderer> renderer_;
};

}  // namespace specula::render
