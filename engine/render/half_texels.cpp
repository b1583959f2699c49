#include "render/half_texels.h"

#include <glm/gtc/packing.hpp>

namespace specula::render {

std::vector<uint16_t> rgba16f_texels(const Image& image) {
  std::vector<uint16_t> halfs(size_t(image.width) * size_t(image.height) * 4);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.at(x, y);
      uint16_t* o = &halfs[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
      for (int c = 0; c < 4; ++c) o[c] = glm::packHalf1x16(c < image.channels ? p[c] : (c == 3 ? 1.0f : p[0]));
    }
  return halfs;
}

}  // namespace specula::render
