#pragma once
// A full mip chain for an 8-bit sRGB RGBA image, each level a 2x2 box filter of the one above,
// averaged in linear light (averaging encoded values would darken edges).
#include <cstdint>
#include <vector>

namespace specula::render {

struct MipLevel {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4, sRGB-encoded colour, linear alpha
};

// Level 0 is `base` itself; the chain ends at 1x1.
std::vector<MipLevel> build_srgb_mip_chain(MipLevel base);

}  // namespace specula::render
