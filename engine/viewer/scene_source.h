#pragma once
// What `specula view` shows: a scene file, or a bare glTF model in a default scene (a camera that
// frames it, the bundled sky when blender-data is installed, a sun, and a probe at the model's
// centre for its reflective materials). Each load makes a fresh SceneFrames and renderer, so
// nothing of a replaced scene (imported assets, GPU copies) is reused by mistake. The file is
// watched by its modification time.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "frame/scene_frames.h"
#include "gpu/device.h"
#include "gpu/queue.h"
#include "render/forward_renderer.h"
#include "render/texture_compression.h"
#include "scene/texture_settings.h"

namespace specula::viewer {

struct LoadedView {
  frame::SceneFrames frames;
  render::TextureCompressionOptions textures;  // how the renderer compresses the scene's textures
  render::ForwardRenderer renderer;
  LoadedView(frame::SceneFrames f, render::TextureCompressionOptions t, const gpu::Device& device, gpu::Queue& queue)
      : frames(std::move(f)), textures(std::move(t)), renderer(device, queue, textures) {}
};

bool is_gltf(const std::filesystem::path& path);
// The default scene's text for a model whose world bounds are [min, max].
std::string default_scene_text(const std::filesystem::path& model, const frame::Aabb& bounds);

class SceneSource {
 public:
  explicit SceneSource(std::filesystem::path path) : path_(std::move(path)) {}
  // Throws InputError for a bad scene or model; also extracts one frame, so a bad asset fails here.
  // `textures` replaces the scene file's settings.textures (the panel's choice), as
  // render::SceneSessionOptions::texture_compression does for `specula render`.
  std::unique_ptr<LoadedView> load(const gpu::Device& device, gpu::Queue& queue,
                                   const std::optional<scene::TextureSettings>& textures = std::nullopt);
  // True once after each change of the file's modification time since the last load.
  bool changed();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::file_time_type stamp() const;
  std::filesystem::path path_;
  std::filesystem::file_time_type loaded_{};
};

}  // namespace specula::viewer
