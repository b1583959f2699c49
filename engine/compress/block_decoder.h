#pragma once
// Decoding one block of each format, exactly as the encoders of this module evaluate their
// candidates. The interpolated palette entries are the formulas of the specification (Microsoft's
// "Texture Block Compression in Direct3D 11" and the S3TC extension text) evaluated exactly and
// rounded to the nearest 8-bit value: BC1 (2*c0 + c1)/3, (c0 + c1)/2; BC4 ((7-i)*e0 + i*e1)/7,
// ((5-i)*e0 + i*e1)/5. Hardware may differ by one step (docs/compression.md). BC7's interpolation
// is exact integer arithmetic in its specification, so every decoder agrees on it.
#include <array>
#include <cstddef>
#include <cstdint>

namespace specula::compress {

// The four palette colours of a BC1 colour block, RGBA8. `four_colour_only`: the BC2/BC3 rule
// (the colour block is always four-colour, whatever the order of its endpoints).
using Bc1Palette = std::array<std::array<uint8_t, 4>, 4>;
// 5:6:5 -> RGB8 by bit replication.
inline std::array<uint8_t, 3> expand_565(uint16_t c) {
  const int r = (c >> 11) & 31, g = (c >> 5) & 63, b = c & 31;
  return {uint8_t((r << 3) | (r >> 2)), uint8_t((g << 2) | (g >> 4)), uint8_t((b << 3) | (b >> 2))};
}

// Inline: the BC1 encoder evaluates a palette for every candidate pair of endpoints.
inline Bc1Palette bc1_palette(uint16_t c0, uint16_t c1, bool four_colour_only) {
  const auto a = expand_565(c0), b = expand_565(c1);
  const bool four = four_colour_only || c0 > c1;
  Bc1Palette p{};
  for (size_t ch = 0; ch < 3; ++ch) {
    p[0][ch] = a[ch];
    p[1][ch] = b[ch];
    if (four) {
      // n/3 rounded to nearest: n/3 is never halfway, so (n + 1)/3 in integers.
      p[2][ch] = uint8_t((2 * a[ch] + b[ch] + 1) / 3);
      p[3][ch] = uint8_t((a[ch] + 2 * b[ch] + 1) / 3);
    } else {
      // (a + b)/2 halfway cases round up; entry 3 is transparent black.
      p[2][ch] = uint8_t((a[ch] + b[ch] + 1) / 2);
      p[3][ch] = 0;
    }
  }
  p[0][3] = p[1][3] = p[2][3] = 255;
  p[3][3] = four ? 255 : 0;
  return p;
}

// The eight values of a BC4 block with endpoints e0, e1.
std::array<uint8_t, 8> bc4_palette(uint8_t e0, uint8_t e1);

// Decoders write 16 texels in row-major order within the block.
void decode_bc1_block(const uint8_t block[8], uint8_t rgba[64], bool four_colour_only = false);
void decode_bc4_block(const uint8_t block[8], uint8_t values[16]);
// BC3: alpha block then colour block. BC5: red block then green block (blue 0, alpha 255).
void decode_bc3_block(const uint8_t block[16], uint8_t rgba[64]);
void decode_bc5_block(const uint8_t block[16], uint8_t rgba[64]);
// The mode of a BC7 block: the position of the lowest set bit of its first byte (8: reserved).
inline int bc7_block_mode(const uint8_t block[16]) {
  int mode = 0;
  while (mode < 8 && !((block[0] >> mode) & 1)) ++mode;
  return mode;
}

// BC7, every mode (bc7_decoder.cpp, the tables in bc7_tables.h); the reserved mode decodes to zero.
void decode_bc7_block(const uint8_t block[16], uint8_t rgba[64]);

}  // namespace specula::compress
