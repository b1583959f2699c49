#include "render/scene_session.h"

#include "render/animation_system.h"

namespace specula::render {

SceneSession::SceneSession(const gpu::Device& device, gpu::Queue& queue, const std::filesystem::path& scene_file,
                           SceneSessionOptions options)
    : scene_(scene::load_scene(scene_file)), options_(std::move(options)), renderer_(device, queue) {}

FrameData SceneSession::extract(uint64_t frame_index) {
  const float t = frame_time(frame_index);
  apply_animation(scene_.world, t);
  FrameData frame = extract_frame(scene_.world, scene_.description, assets_,
                                  {.frame_index = frame_index, .time_seconds = t, .width = options_.width,
                                   .height = options_.height, .camera = options_.camera});
  // Close the tick: changes made before the next extract are stamped newer than this frame.
  scene_.world.advance_tick();
  return frame;
}

RenderedFrame SceneSession::render(uint64_t frame_index, RenderOptions options) {
  if (options.label == "frame") options.label = scene_.description.source.string();
  return renderer_.render(extract(frame_index), options);
}

}  // namespace specula::render
