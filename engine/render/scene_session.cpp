#include "render/scene_session.h"

namespace specula::render {

SceneSession::SceneSession(const gpu::Device& device, gpu::Queue& queue, const std::filesystem::path& scene_file,
                           SceneSessionOptions options)
    : frames_(scene_file), options_(std::move(options)), renderer_(device, queue) {}

frame::FrameData SceneSession::extract(uint64_t frame_index) {
  frame::FrameData frame = frames_.frame(
      {.frame = frame_index, .width = options_.width, .height = options_.height, .camera = options_.camera});
  frame::apply_probe_overrides(frame, options_.probe_overrides);
  return frame;
}

RenderedFrame SceneSession::render(uint64_t frame_index, RenderOptions options) {
  if (options.label == "frame") options.label = frames_.scene().description.source.string();
  return renderer_.render(extract(frame_index), options);
}

}  // namespace specula::render
