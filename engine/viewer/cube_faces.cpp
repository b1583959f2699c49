#include "viewer/cube_faces.h"

#include <algorithm>
#include <cstdint>

#include "envmap/resample.h"

namespace specula::viewer {

Image cube_faces_strip(const envmap::EnvMap& map) {
  if (map.layers.empty()) return {};
  const envmap::EnvMap cube = map.mapping == envmap::Mapping::Cube ? map : envmap::resample(map, envmap::Mapping::Cube, map.height());
  const int side = cube.width(), channels = cube.channels();
  Image strip(side * 6, side, channels);
  for (int face = 0; face < 6; ++face)
    for (int y = 0; y < side; ++y)
      std::copy_n(cube.layers[face].at(0, y), size_t(side) * channels, strip.at(face * side, y));
  return strip;
}

std::vector<std::byte> srgb_bytes(const Image& image) {
  std::vector<std::byte> out(size_t(image.width) * image.height * 4);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 4; ++c) {
        const float v = c < image.channels ? image.at(x, y)[c] : 1.0f;
        const float e = c == 3 ? 1.0f : linear_to_srgb(std::clamp(v, 0.0f, 1.0f));
        out[(size_t(y) * image.width + x) * 4 + c] = std::byte(uint8_t(e * 255.0f + 0.5f));
      }
  return out;
}

}  // namespace specula::viewer
