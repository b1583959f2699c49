#include "test_scenes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "envmap/map_directions.h"

namespace specula::raytrace::test {

std::shared_ptr<scene::ImportedScene> asset_from_mesh(const frame::MeshData& mesh) {
  auto asset = std::make_shared<scene::ImportedScene>();
  scene::Mesh m;
  m.primitives.push_back(frame::to_primitive(mesh));
  asset->meshes.push_back(std::move(m));
  return asset;
}

frame::MeshData make_quad(float half) {
  frame::MeshData q;
  const glm::vec3 n(0, 1, 0);
  q.vertices = {{{-half, 0, -half}, n, {0, 0}}, {{half, 0, -half}, n, {1, 0}},
                {{half, 0, half}, n, {1, 1}},   {{-half, 0, half}, n, {0, 1}}};
  q.indices = {0, 2, 1, 0, 3, 2};  // counter-clockwise seen from +y
  return q;
}

frame::DrawItem draw_of(std::shared_ptr<const scene::ImportedScene> asset, const glm::mat4& world,
                         const glm::vec3& base_color, const glm::vec3& emissive) {
  frame::DrawItem d;
  d.asset = std::move(asset);
  d.world = world;
  d.material.base_color_factor = glm::vec4(base_color, 1.0f);
  d.material.emissive_factor = emissive;
  return d;
}

frame::CameraData look_at_camera(const glm::vec3& eye, const glm::vec3& target, uint32_t width, uint32_t height,
                                  float fov_y_degrees) {
  frame::CameraData c;
  c.position = eye;
  c.view = glm::lookAtRH(eye, target, glm::vec3(0, 1, 0));
  c.lens.fov_y_degrees = fov_y_degrees;
  c.lens.near = 0.1f;
  c.lens.far = 100.0f;
  c.width = width;
  c.height = height;
  c.aspect = float(width) / float(height);
  return c;
}

envmap::EnvMap uniform_envmap(envmap::Mapping mapping, int size, const glm::vec3& radiance) {
  envmap::EnvMap map = envmap::make_envmap(mapping, size, 3);
  for (Image& layer : map.layers)
    for (size_t i = 0; i < layer.pixels.size(); i += 3) {
      layer.pixels[i] = radiance.r;
      layer.pixels[i + 1] = radiance.g;
      layer.pixels[i + 2] = radiance.b;
    }
  return map;
}

envmap::EnvMap gradient_envmap(int size) {
  envmap::EnvMap map = envmap::make_envmap(envmap::Mapping::Equirect, size, 3);
  Image& layer = map.layers[0];
  for (int y = 0; y < layer.height; ++y)
    for (int x = 0; x < layer.width; ++x) {
      const glm::vec2 uv((x + 0.5f) / float(layer.width), (y + 0.5f) / float(layer.height));
      const glm::vec3 d = envmap::inverse<float>(envmap::Mapping::Equirect, 0, uv);
      float* p = layer.at(x, y);
      p[0] = 0.5f + 0.5f * d.x;
      p[1] = 0.5f + 0.5f * d.y;
      p[2] = 0.5f + 0.5f * d.z;
    }
  return map;
}

bool between_objects(const Tracer& tracer, const glm::vec3& origin, const glm::vec3& d, float t_near, float t_far) {
  const auto seen = [&](const glm::vec3& direction) -> std::optional<uint32_t> {
    const auto visible = tracer.visible_hit({origin, direction}, t_near, t_far, {});
    if (!visible) return std::nullopt;
    return visible->hit.instance;
  };
  const std::optional<uint32_t> centre = seen(d);
  const glm::vec3 side = glm::normalize(glm::cross(d, std::abs(d.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(d, side);
  for (const glm::vec3& turn : {side, -side, up, -up})
    if (seen(glm::normalize(d + 1e-3f * turn)) != centre) return true;
  return false;
}

}  // namespace specula::raytrace::test
