#include "raytrace/frame_source.h"

#include "render/animation_system.h"
#include "render/extract.h"
#include "render/scene_session.h"

namespace specula::raytrace {

SceneFrames::SceneFrames(const std::filesystem::path& scene_file) : scene_(scene::load_scene(scene_file)) {}

render::FrameData SceneFrames::frame(const FrameRequest& request) {
  const float time = render::frame_time(request.frame);
  render::apply_animation(scene_.world, time);  // as SceneSession::extract does, so both see one frame
  render::ExtractOptions options{.frame_index = request.frame, .time_seconds = time};
  if (request.width > 0) options.width = request.width;
  if (request.height > 0) options.height = request.height;
  return render::extract_frame(scene_.world, scene_.description, assets_, options);
}

render::FrameData load_frame(const std::filesystem::path& scene_file, const FrameRequest& request) {
  return SceneFrames(scene_file).frame(request);
}

}  // namespace specula::raytrace
