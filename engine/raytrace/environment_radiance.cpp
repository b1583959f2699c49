#include "raytrace/environment_radiance.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

#include "envmap/direction.h"
#include "envmap/envmap_io.h"
#include "envmap/map_directions.h"

namespace specula::raytrace {

EnvironmentRadiance::EnvironmentRadiance(const std::optional<frame::EnvironmentData>& environment) {
  if (!environment) return;
  envmap::EnvMap map = envmap::load_envmap(environment->image_path, environment->mapping);
  // The scene gives world-from-map; sampling needs map-from-world, its inverse (a rotation).
  map.world_to_map = glm::transpose(glm::mat3_cast(glm::normalize(environment->rotation)));
  map_ = std::move(map);
  intensity_ = environment->intensity;
  pad_layers();
}

EnvironmentRadiance::EnvironmentRadiance(envmap::EnvMap map, float intensity) : map_(std::move(map)), intensity_(intensity) {
  pad_layers();
}

void EnvironmentRadiance::pad_layers() {
  const envmap::EnvMap& map = *map_;
  const int w = map.width(), h = map.height(), channels = map.channels();
  if (w == 0 || h == 0 || channels == 0) {
    map_.reset();  // no texels: black, as before
    return;
  }
  padded_.assign(map.layers.size(), std::vector<float>(size_t(w + 2) * size_t(h + 2) * 3, 0.0f));
  for (int layer = 0; layer < int(map.layers.size()); ++layer)
    for (int y = -1; y <= h; ++y)
      for (int x = -1; x <= w; ++x) {
        // The border texels exactly as envmap::sample reads them.
        const envmap::TexelIndex t = envmap::resolve_texel(map, {layer, x, y});
        const float* texel = map.layers[size_t(t.layer)].at(t.x, t.y);
        float* out = padded_[size_t(layer)].data() + (size_t(y + 1) * size_t(w + 2) + size_t(x + 1)) * 3;
        // A one-channel map is grey: r in all three (what operator() made of it before).
        for (int c = 0; c < 3; ++c) out[c] = channels == 1 ? texel[0] : c < channels ? texel[c] : 0.0f;
      }
}

glm::vec3 EnvironmentRadiance::operator()(const glm::vec3& world_direction) const {
  if (!map_) return glm::vec3(0.0f);
  const envmap::EnvMap& map = *map_;
  const envmap::MapCoord c = envmap::forward(map.mapping, map.world_to_map * envmap::sanitize_direction(world_direction));
  const int w = map.width(), h = map.height();
  // The very arithmetic of envmap's bilinear, on the padded copy.
  const float x = c.uv.x * float(w) - 0.5f, y = c.uv.y * float(h) - 0.5f;
  const float x0f = std::floor(x), y0f = std::floor(y);
  if (!(x0f >= -1.0f && x0f <= float(w - 1) && y0f >= -1.0f && y0f <= float(h - 1)) || c.layer < 0 ||
      c.layer >= int(padded_.size())) {
    // uv outside [0, 1] (or NaN): envmap's own addressing decides.
    const glm::vec4 v = envmap::sample(map, world_direction);
    return intensity_ * (map.channels() == 1 ? glm::vec3(v.r) : glm::vec3(v));
  }
  const int x0 = int(x0f), y0 = int(y0f);
  const float fx = x - float(x0), fy = y - float(y0);
  const size_t stride = size_t(w + 2) * 3;
  const float* p00 = padded_[size_t(c.layer)].data() + size_t(y0 + 1) * stride + size_t(x0 + 1) * 3;
  const float* p01 = p00 + stride;
  const auto at = [](const float* p) { return glm::vec3(p[0], p[1], p[2]); };
  const glm::vec3 v = (at(p00) * (1 - fx) + at(p00 + 3) * fx) * (1 - fy) + (at(p01) * (1 - fx) + at(p01 + 3) * fx) * fy;
  return intensity_ * v;
}

}  // namespace specula::raytrace
