#pragma once
// The FrameData the trace commands read from a scene file: load_scene, the animation at the frame's
// time, then render/extract, the steps render::SceneSession takes, so the tracer sees exactly the
// frame the rasterizer draws.
#include <cstdint>
#include <filesystem>

#include "render/frame_data.h"

namespace specula::raytrace {

struct FrameRequest {
  uint64_t frame = 0;    // frame index; animations at render::frame_time(frame)
  uint32_t width = 0;    // image size; 0 keeps extract's default
  uint32_t height = 0;
};

// Throws InputError for a bad scene file or asset.
render::FrameData load_frame(const std::filesystem::path& scene_file, const FrameRequest& request);

}  // namespace specula::raytrace
