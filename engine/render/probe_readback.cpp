#include "render/probe_readback.h"

#include <fmt/format.h>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cstring>

#include "gpu/error.h"
#include "render/probe_conversion.h"

namespace specula::render {

envmap::EnvMap read_probe_map(gpu::Queue& queue, const gpu::Texture& texture, envmap::Mapping mapping, int size,
                              uint32_t level) {
  auto fail = [&](const std::string& rule) {
    throw gpu::Error(gpu::ErrorKind::InvalidDescriptor, "Texture", texture.label(), rule);
  };
  const gpu::TextureDescriptor expected = probe_texture_descriptor(mapping, size, texture.label());
  if (texture.format() != expected.format || texture.layer_count() != expected.size.depth_or_array_layers ||
      texture.width() != expected.size.width || texture.height() != expected.size.height)
    fail(fmt::format("read_probe_map wants a {} probe of size {} ({}x{}, {} layers, RGBA16Float), the texture is {}x{}, "
                     "{} layers, {}", envmap::mapping_name(mapping), size, expected.size.width, expected.size.height,
                     expected.size.depth_or_array_layers, texture.width(), texture.height(), texture.layer_count(),
                     gpu::format_info(texture.format()).name));
  if (level >= texture.mip_level_count())
    fail(fmt::format("read_probe_map: level {} does not exist ({} levels)", level, texture.mip_level_count()));

  const int w = int(std::max(1u, texture.width() >> level)), h = int(std::max(1u, texture.height() >> level));
  const int layers = int(texture.layer_count());
  const std::vector<std::byte> bytes = queue.read_texture(texture, level, 0, uint32_t(layers));
  std::vector<uint16_t> halfs(bytes.size() / sizeof(uint16_t));
  std::memcpy(halfs.data(), bytes.data(), halfs.size() * sizeof(uint16_t));

  envmap::EnvMap map{.mapping = mapping};
  for (int layer = 0; layer < layers; ++layer) {
    Image image(w, h, 3);
    const uint16_t* src = halfs.data() + size_t(layer) * w * h * 4;  // tightly packed RGBA texels
    for (size_t t = 0; t < size_t(w) * h; ++t)
      for (int c = 0; c < 3; ++c) image.pixels[t * 3 + c] = glm::unpackHalf1x16(src[t * 4 + c]);
    map.layers.push_back(std::move(image));
  }
  return map;
}

}  // namespace specula::render
