#include "envmap/env_map.h"

#include <algorithm>
#include <cmath>

#include "envmap/map_directions.h"

namespace specula::envmap {

EnvMap make_envmap(Mapping mapping, int size, int channels) {
  EnvMap map;
  map.mapping = mapping;
  const LayerExtent extent = layer_extent(mapping, size);
  map.layers.assign(size_t(layer_count(mapping)), Image(extent.width, extent.height, channels));
  return map;
}

namespace {

int wrap(int i, int n) { return ((i % n) + n) % n; }

}  // namespace

// Where a bilinear tap (possibly one texel outside the layer) actually reads.
TexelIndex resolve_texel(const EnvMap& map, TexelIndex tap, bool seamless_cube) {
  const int w = map.width(), h = map.height();
  const bool inside = tap.x >= 0 && tap.x < w && tap.y >= 0 && tap.y < h;
  if (inside) return tap;
  switch (map.mapping) {
    case Mapping::Equirect:
    case Mapping::Cylindrical:
    case Mapping::CylindricalAtan:
      return {tap.layer, wrap(tap.x, w), std::clamp(tap.y, 0, h - 1)};
    case Mapping::Octahedral: {
      // Mirrored borders: crossing an edge of the square lands on the same edge, mirrored about its
      // midpoint (both halves of an edge are the same directions of the lower hemisphere).
      int x = tap.x, y = tap.y;
      if (x < 0 || x >= w) {
        x = x < 0 ? 0 : w - 1;
        y = h - 1 - y;
      }
      if (y < 0 || y >= h) {
        y = y < 0 ? 0 : h - 1;
        x = w - 1 - x;
      }
      return {tap.layer, std::clamp(x, 0, w - 1), std::clamp(y, 0, h - 1)};
    }
    case Mapping::Cube:
      if (seamless_cube) {
        // The texel centre beyond the edge, through the extended face plane, is a direction that
        // belongs to the neighbouring face: read that face's texel.
        const glm::vec2 uv((float(tap.x) + 0.5f) / float(w), (float(tap.y) + 0.5f) / float(h));
        const MapCoord c = forward(Mapping::Cube, inverse(Mapping::Cube, tap.layer, uv));
        return {c.layer, std::clamp(int(c.uv.x * float(w)), 0, w - 1), std::clamp(int(c.uv.y * float(h)), 0, h - 1)};
      }
      [[fallthrough]];
    default:
      return {tap.layer, std::clamp(tap.x, 0, w - 1), std::clamp(tap.y, 0, h - 1)};
  }
}

namespace {

glm::vec4 fetch(const EnvMap& map, TexelIndex tap) {
  const Image& image = map.layers[size_t(tap.layer)];
  const float* p = image.at(tap.x, tap.y);
  glm::vec4 v(0.0f);
  for (int c = 0; c < std::min(image.channels, 4); ++c) v[c] = p[c];
  return v;
}

glm::vec4 bilinear(const EnvMap& map, const MapCoord& c, bool seamless_cube) {
  const float x = c.uv.x * float(map.width()) - 0.5f;
  const float y = c.uv.y * float(map.height()) - 0.5f;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  auto at = [&](int dx, int dy) { return fetch(map, resolve_texel(map, {c.layer, x0 + dx, y0 + dy}, seamless_cube)); };
  return (at(0, 0) * (1 - fx) + at(1, 0) * fx) * (1 - fy) + (at(0, 1) * (1 - fx) + at(1, 1) * fx) * fy;
}

MapCoord locate(const EnvMap& map, const glm::vec3& world_direction) {
  return forward(map.mapping, map.world_to_map * sanitize_direction(world_direction));
}

}  // namespace

glm::vec4 sample(const EnvMap& map, const glm::vec3& world_direction) {
  return bilinear(map, locate(map, world_direction), true);
}

glm::vec4 sample_cube_clamped_faces(const EnvMap& map, const glm::vec3& world_direction) {
  return bilinear(map, locate(map, world_direction), false);
}

}  // namespace specula::envmap
