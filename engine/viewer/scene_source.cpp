#include "viewer/scene_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <system_error>

#include "scene/scene_file.h"
#include "viewer/camera_controller.h"

namespace specula::viewer {
namespace {

// The sky of the bundled scenes (scenes/demo.json), from blender-data.
constexpr const char* kSky = "/usr/share/blender/datafiles/studiolights/world/sunset.exr";

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

bool is_gltf(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".gltf" || ext == ".glb";
}

std::string default_scene_text(const std::filesystem::path& model, const frame::Aabb& bounds) {
  const glm::vec3 c = 0.5f * (bounds.min + bounds.max);
  const float radius = std::max(0.5f * glm::length(bounds.max - bounds.min), 1e-2f);
  const float distance = radius / std::sin(glm::radians(25.0f));  // fills the 50 degree field of view
  std::error_code ec;
  const bool sky = std::filesystem::exists(kSky, ec);
  std::string assets = fmt::format("\"gltf\": {{\"model\": {}}}", json_string(std::filesystem::absolute(model).string()));
  if (sky) assets += fmt::format(", \"images\": {{\"sky\": {}}}", json_string(kSky));
  return fmt::format(
      R"({{"version": 1, "assets": {{{}}},
  "settings": {{"ambient": [0.13, 0.13, 0.13], "camera": "camera"}},
  "entities": [
    {}{{"name": "model", "mesh": {{"asset": "model"}}}},
    {{"name": "probe", "transform": {{"translation": [{}, {}, {}]}},
     "probe": {{"mapping": "cube", "size": 128, "near": {}, "far": {}, "update": "once"}}}},
    {{"name": "camera", "transform": {{"translation": [{}, {}, {}]}},
     "camera": {{"fov_y_degrees": 50, "near": {}, "far": {}}}}},
    {{"name": "sun", "transform": {{"rotation": [-0.4, 0.3, 0.1, 0.8602325]}}, "light": {{"type": "directional", "intensity": 2.5}}}}
  ]}})",
      assets, sky ? R"({"name": "sky", "environment": {"image": "sky", "mapping": "equirect"}}, )" : "", c.x, c.y, c.z,
      radius * 0.01f, radius * 100.0f, c.x, c.y, c.z + distance, radius * 0.01f, distance + radius * 100.0f);
}

std::filesystem::file_time_type SceneSource::stamp() const {
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(path_, ec);
  return ec ? std::filesystem::file_time_type{} : t;
}

bool SceneSource::changed() {
  const auto t = stamp();
  if (t == loaded_) return false;
  loaded_ = t;
  return true;
}

std::unique_ptr<LoadedView> SceneSource::load(const gpu::Device& device, gpu::Queue& queue,
                                              const std::optional<scene::TextureSettings>& textures) {
  loaded_ = stamp();
  const auto view_of = [&](frame::SceneFrames frames) {
    render::TextureCompressionOptions compression{.settings = textures.value_or(frames.scene().description.settings.textures),
                                                  .cache_folder = render::default_texture_cache()};
    return std::make_unique<LoadedView>(std::move(frames), std::move(compression), device, queue);
  };
  if (!is_gltf(path_)) {
    frame::SceneFrames frames(path_);
    frames.frame({.frame = 0, .width = 16, .height = 16});  // imports the assets: a bad one fails now
    return view_of(std::move(frames));
  }
  // The model's bounds come from a first import; the default scene is then built around them.
  const std::filesystem::path text_path = path_.parent_path() / (path_.stem().string() + ".view.json");
  frame::SceneFrames probe_frames(scene::load_scene_text(default_scene_text(path_, {}), text_path));
  const frame::Aabb bounds = scene_bounds(probe_frames.frame({.frame = 0, .width = 16, .height = 16}));
  frame::SceneFrames frames(scene::load_scene_text(default_scene_text(path_, bounds), text_path));
  frames.frame({.frame = 0, .width = 16, .height = 16});
  return view_of(std::move(frames));
}

}  // namespace specula::viewer
