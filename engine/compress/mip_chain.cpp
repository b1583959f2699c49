#include "compress/mip_chain.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/image.h"

namespace specula::compress {

Rgba8Image half_size(const Rgba8Image& image, bool srgb) {
  Rgba8Image out(std::max(1, image.width / 2), std::max(1, image.height / 2));
  out.source_channels = image.source_channels;
  const auto& decode = srgb_byte_to_linear_table();
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const int x0 = std::min(2 * x, image.width - 1), x1 = std::min(2 * x + 1, image.width - 1);
      const int y0 = std::min(2 * y, image.height - 1), y1 = std::min(2 * y + 1, image.height - 1);
      const uint8_t* t[4] = {image.at(x0, y0), image.at(x1, y0), image.at(x0, y1), image.at(x1, y1)};
      uint8_t* d = out.at(x, y);
      for (int c = 0; c < 4; ++c) {
        if (srgb && c < 3) {
          const float mean = (decode[t[0][c]] + decode[t[1][c]] + decode[t[2][c]] + decode[t[3][c]]) * 0.25f;
          d[c] = uint8_t(std::lround(linear_to_srgb(mean) * 255.0f));
        } else {
          d[c] = uint8_t((t[0][c] + t[1][c] + t[2][c] + t[3][c] + 2) / 4);
        }
      }
    }
  return out;
}

std::vector<Rgba8Image> mip_chain(const Rgba8Image& image, bool srgb) {
  std::vector<Rgba8Image> levels{image};
  while (levels.back().width > 1 || levels.back().height > 1) levels.push_back(half_size(levels.back(), srgb));
  return levels;
}

}  // namespace specula::compress
