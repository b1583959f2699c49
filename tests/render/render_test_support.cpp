#include "render_test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include "frame/frustum.h"

namespace specula::render::testing {

std::shared_ptr<const scene::ImportedScene> quad_asset() {
  auto s = std::make_shared<scene::ImportedScene>();
  s->source = "test quad";
  scene::Primitive p;
  p.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  p.normals.assign(4, glm::vec3(0, 0, 1));
  p.uv0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  p.indices = {0, 1, 2, 0, 2, 3};
  s->meshes.push_back({"quad", {p}});
  scene::Node node;
  node.name = "quad";
  node.mesh = 0;
  s->nodes.push_back(node);
  s->root_nodes = {0};
  return s;
}

frame::FrameData frame_looking_at_origin(uint32_t width, uint32_t height, float distance, float fov_y_degrees) {
  frame::FrameData f;
  f.camera.position = {0, 0, distance};
  f.camera.view = glm::lookAt(f.camera.position, glm::vec3(0), glm::vec3(0, 1, 0));
  f.camera.lens.fov_y_degrees = fov_y_degrees;
  f.camera.lens.near = 0.1f;
  f.camera.lens.far = 100.0f;
  f.camera.width = width;
  f.camera.height = height;
  f.camera.aspect = float(width) / float(height);
  return f;
}

frame::DrawItem quad_item(const std::shared_ptr<const scene::ImportedScene>& asset, const glm::mat4& world, glm::vec3 base) {
  frame::DrawItem d;
  d.asset = asset;
  d.world = world;
  d.material.base_color_factor = glm::vec4(base, 1.0f);
  d.material.double_sided = true;
  d.world_bounds = frame::transform_aabb(world, frame::bounds_of(asset->meshes[0].primitives[0].positions));
  return d;
}

std::filesystem::path source_path(const std::filesystem::path& relative) {
  return std::filesystem::path(SPECULA_SOURCE_DIR) / relative;
}

}  // namespace specula::render::testing
