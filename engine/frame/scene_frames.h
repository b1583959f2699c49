#pragma once
// A scene file as a sequence of frames: the loaded world, the imported assets, and the frame
// clock. Each frame imports the glTF files it needs that are new (frame/asset_cache.h), animates
// the world to its time, extracts a FrameData (frame/extract.h) and closes the ECS tick, so
// `on_change` probes see edits made between two frames. The rasterizer
// (render::SceneSession), the tracer, profile and every command read frames through this one
// class, so they all see the same frame of a scene. Frames of one SceneFrames share their
// imported assets, so a TraceScene can update() from one frame to the next instead of rebuilding.
//
//   frame::SceneFrames frames("scenes/cornell-mirror.json");
//   frame::FrameData f = frames.frame({.frame = 12, .width = 320, .height = 180});
#include <cstdint>
#include <filesystem>
#include <string>

#include "frame/asset_cache.h"
#include "frame/frame_data.h"
#include "scene/scene_file.h"

namespace specula::frame {

// Frame N shows the scene at N / kFramesPerSecond seconds: frames are deterministic, never tied
// to the wall clock.
inline constexpr double kFramesPerSecond = 30.0;
inline float frame_time(uint64_t frame_index) { return float(double(frame_index) / kFramesPerSecond); }

struct FrameRequest {
  uint64_t frame = 0;    // frame index; animations at frame_time(frame)
  uint32_t width = 0;    // image size; 0 keeps extract's default
  uint32_t height = 0;
  std::string camera;    // empty: the scene's camera (settings.camera, else the first)
};

class SceneFrames {
 public:
  // Throws InputError for a bad scene file.
  explicit SceneFrames(const std::filesystem::path& scene_file);
  // A scene already loaded (scene::load_scene_text, or a world edited by hand).
  explicit SceneFrames(scene::LoadedScene scene);
  // The asset cache indexes its own entries: a copy would point into the original; a move keeps them.
  SceneFrames(const SceneFrames&) = delete;
  SceneFrames& operator=(const SceneFrames&) = delete;
  SceneFrames(SceneFrames&&) = default;
  SceneFrames& operator=(SceneFrames&&) = default;
  // Throws InputError for a bad asset or an unknown camera.
  FrameData frame(const FrameRequest& request);

  scene::LoadedScene& scene() { return scene_; }
  const scene::LoadedScene& scene() const { return scene_; }

 private:
  scene::LoadedScene scene_;
  AssetCache assets_;
};

// One frame of a scene file.
FrameData load_frame(const std::filesystem::path& scene_file, const FrameRequest& request);

}  // namespace specula::frame
