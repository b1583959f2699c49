#include "raytrace/frame_source.h"

#include "render/animation_system.h"
#include "render/asset_cache.h"
#include "render/extract.h"
#include "render/scene_session.h"
#include "scene/scene_file.h"

namespace specula::raytrace {

render::FrameData load_frame(const std::filesystem::path& scene_file, const FrameRequest& request) {
  scene::LoadedScene scene = scene::load_scene(scene_file);
  render::AssetCache assets;
  const float time = render::frame_time(request.frame);
  render::apply_animation(scene.world, time);  // as SceneSession::extract does, so both see one frame
  render::ExtractOptions options{.frame_index = request.frame, .time_seconds = time};
  if (request.width > 0) options.width = request.width;
  if (request.height > 0) options.height = request.height;
  return render::extract_frame(scene.world, scene.description, assets, options);
}

}  // namespace specula::raytrace
