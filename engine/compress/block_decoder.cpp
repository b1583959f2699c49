#include "compress/block_decoder.h"

namespace specula::compress {

std::array<uint8_t, 8> bc4_palette(uint8_t e0, uint8_t e1) {
  std::array<uint8_t, 8> p{e0, e1, 0, 0, 0, 0, 0, 0};
  if (e0 > e1) {
    for (int i = 1; i <= 6; ++i) p[size_t(i + 1)] = uint8_t(((7 - i) * e0 + i * e1 + 3) / 7);
  } else {
    for (int i = 1; i <= 4; ++i) p[size_t(i + 1)] = uint8_t(((5 - i) * e0 + i * e1 + 2) / 5);
    p[6] = 0;
    p[7] = 255;
  }
  return p;
}

void decode_bc1_block(const uint8_t block[8], uint8_t rgba[64], bool four_colour_only) {
  const uint16_t c0 = uint16_t(block[0] | (block[1] << 8)), c1 = uint16_t(block[2] | (block[3] << 8));
  const Bc1Palette p = bc1_palette(c0, c1, four_colour_only);
  const uint32_t indices = uint32_t(block[4]) | (uint32_t(block[5]) << 8) | (uint32_t(block[6]) << 16) |
                           (uint32_t(block[7]) << 24);
  for (int i = 0; i < 16; ++i) {
    const auto& c = p[(indices >> (2 * i)) & 3];
    for (int ch = 0; ch < 4; ++ch) rgba[4 * i + ch] = c[size_t(ch)];
  }
}

void decode_bc4_block(const uint8_t block[8], uint8_t values[16]) {
  const auto p = bc4_palette(block[0], block[1]);
  uint64_t bits = 0;
  for (int i = 0; i < 6; ++i) bits |= uint64_t(block[2 + i]) << (8 * i);
  for (int i = 0; i < 16; ++i) values[i] = p[(bits >> (3 * i)) & 7];
}

void decode_bc3_block(const uint8_t block[16], uint8_t rgba[64]) {
  uint8_t alpha[16];
  decode_bc4_block(block, alpha);
  decode_bc1_block(block + 8, rgba, true);
  for (int i = 0; i < 16; ++i) rgba[4 * i + 3] = alpha[i];
}

void decode_bc5_block(const uint8_t block[16], uint8_t rgba[64]) {
  uint8_t red[16], green[16];
  decode_bc4_block(block, red);
  decode_bc4_block(block + 8, green);
  for (int i = 0; i < 16; ++i) {
    rgba[4 * i + 0] = red[i];
    rgba[4 * i + 1] = green[i];
    rgba[4 * i + 2] = 0;
    rgba[4 * i + 3] = 255;
  }
}

}  // namespace specula::compress
