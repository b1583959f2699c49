#include "render/scene_session.h"

namespace specula::render {

SceneSession::SceneSession(const gpu::Device& device, gpu::Queue& queue, const std::filesystem::path& scene_file,
                           SceneSessionOptions options)
    : device_(device), queue_(queue), frames_(scene_file), options_(std::move(options)),
      renderer_(std::make_unique<ForwardRenderer>(device, queue, texture_options())) {}

scene::TextureSettings SceneSession::texture_compression() const {
  return options_.texture_compression.value_or(frames_.scene().description.settings.textures);
}

TextureCompressionOptions SceneSession::texture_options() const {
  return {.settings = texture_compression(),
          .cache_folder = options_.texture_cache.empty() ? default_texture_cache() : options_.texture_cache};
}

void SceneSession::set_texture_compression(const scene::TextureSettings& settings) {
  if (settings == texture_compression()) return;
  options_.texture_compression = settings;
  renderer_ = std::make_unique<ForwardRenderer>(device_, queue_, texture_options());
}

frame::FrameData SceneSession::extract(uint64_t frame_index) {
  frame::FrameData frame = frames_.frame(
      {.frame = frame_index, .width = options_.width, .height = options_.height, .camera = options_.camera});
  frame::apply_probe_overrides(frame, options_.probe_overrides);
  return frame;
}

RenderedFrame SceneSession::render(uint64_t frame_index, RenderOptions options) {
  if (options.label == "frame") options.label = frames_.scene().description.source.string();
  return renderer_->render(extract(frame_index), options);
}

}  // namespace specula::render
