#include "render/mip_chain.h"

#include <algorithm>
#include <cmath>

#include "core/image.h"

namespace specula::render {

std::vector<MipLevel> build_srgb_mip_chain(MipLevel base) {
  std::vector<MipLevel> chain;
  chain.push_back(std::move(base));
  while (chain.back().width > 1 || chain.back().height > 1) {
    const MipLevel& src = chain.back();
    MipLevel dst{std::max(1u, src.width / 2), std::max(1u, src.height / 2), {}};
    dst.rgba.resize(size_t(dst.width) * dst.height * 4);
    for (uint32_t y = 0; y < dst.height; ++y)
      for (uint32_t x = 0; x < dst.width; ++x)
        for (int c = 0; c < 4; ++c) {
          float sum = 0;
          for (uint32_t dy = 0; dy < 2; ++dy)
            for (uint32_t dx = 0; dx < 2; ++dx) {
              const uint32_t sx = std::min(src.width - 1, 2 * x + dx), sy = std::min(src.height - 1, 2 * y + dy);
              const float v = float(src.rgba[(size_t(sy) * src.width + sx) * 4 + c]) / 255.0f;
              sum += c < 3 ? srgb_to_linear(v) : v;
            }
          const float avg = sum / 4.0f;
          const float encoded = c < 3 ? linear_to_srgb(avg) : avg;
          dst.rgba[(size_t(y) * dst.width + x) * 4 + c] = uint8_t(std::lround(std::clamp(encoded, 0.0f, 1.0f) * 255.0f));
        }
    chain.push_back(std::move(dst));
  }
  return chain;
}

}  // namespace specula::render
