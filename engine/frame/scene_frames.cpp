#include "frame/scene_frames.h"

#include "frame/animation_system.h"
#include "frame/extract.h"

namespace specula::frame {

SceneFrames::SceneFrames(const std::filesystem::path& scene_file) : scene_(scene::load_scene(scene_file)) {}
SceneFrames::SceneFrames(scene::LoadedScene scene) : scene_(std::move(scene)) {}

FrameData SceneFrames::frame(const FrameRequest& request) {
  import_assets(scene_.world, assets_);
  const float time = frame_time(request.frame);
  apply_animation(scene_.world, time);
  ExtractOptions options{.frame_index = request.frame, .time_seconds = time, .camera = request.camera};
  if (request.width > 0) options.width = request.width;
  if (request.height > 0) options.height = request.height;
  FrameData frame = extract_frame(scene_.world, scene_.description, assets_, options);
  // Close the tick: changes made before the next frame are stamped newer than this one.
  scene_.world.advance_tick();
  return frame;
}

FrameData load_frame(const std::filesystem::path& scene_file, const FrameRequest& request) {
  return SceneFrames(scene_file).frame(request);
}

}  // namespace specula::frame
