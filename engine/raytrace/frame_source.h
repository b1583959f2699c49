#pragma once
// The FrameData the trace commands read from a scene file: load_scene, the animation at the frame's
// time, then render/extract, the steps render::SceneSession takes, so the tracer sees exactly the
// frame the rasterizer draws. Frames of one SceneFrames share their imported assets, so a
// TraceScene can update() from one frame to the next instead of rebuilding.
#include <cstdint>
#include <filesystem>

#include "render/asset_cache.h"
#include "render/frame_data.h"
#include "scene/scene_file.h"

namespace specula::raytrace {

struct FrameRequest {
  uint64_t frame = 0;    // frame index; animations at render::frame_time(frame)
  uint32_t width = 0;    // image size; 0 keeps extract's default
  uint32_t height = 0;
};

class SceneFrames {
 public:
  // Throws InputError for a bad scene file.
  explicit SceneFrames(const std::filesystem::path& scene_file);
  // Throws InputError for a bad asset.
  render::FrameData frame(const FrameRequest& request);

 private:
  scene::LoadedScene scene_;
  render::AssetCache assets_;
};

// One frame of a scene file.
render::FrameData load_frame(const std::filesystem::path& scene_file, const FrameRequest& request);

}  // namespace specula::raytrace
