// Our block decoders against the specification's formulas, evaluated here independently in
// floating point on hand-built blocks, and against libsquish's decoder on arbitrary blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "compress/block_decoder.h"
#include "compress/peer_encoders.h"

namespace sc = specula::compress;

namespace {

// 8-bit widening of a 5- or 6-bit endpoint by bit replication (the top bits repeated below), as
// D3D and the decoders in use widen it: v * 2^(8-bits) + v / 2^(2*bits-8), in integers.
int expand(int v, int bits) { return v * (1 << (8 - bits)) + v / (1 << (2 * bits - 8)); }
int interpolate(double a, double b, double wa, double wb, double d) { return int(std::lround((wa * a + wb * b) / d)); }

void put_bc1(uint8_t block[8], uint16_t c0, uint16_t c1, uint32_t indices) {
  block[0] = uint8_t(c0), block[1] = uint8_t(c0 >> 8), block[2] = uint8_t(c1), block[3] = uint8_t(c1 >> 8);
  for (int i = 0; i < 4; ++i) block[4 + i] = uint8_t(indices >> (8 * i));
}

}  // namespace

TEST(Bc1Decoder, FourColourBlockFollowsTheSpecFormulas) {
  const int r0 = 31, g0 = 40, b0 = 3, r1 = 2, g1 = 9, b1 = 30;  // c0 > c1: four-colour
  const uint16_t c0 = uint16_t(r0 << 11 | g0 << 5 | b0), c1 = uint16_t(r1 << 11 | g1 << 5 | b1);
  uint8_t block[8];
  put_bc1(block, c0, c1, 0b11100100u * 0x01010101u);  // indices 0 1 2 3 repeated
  uint8_t rgba[64];
  sc::decode_bc1_block(block, rgba);
  const double e0[3] = {double(expand(r0, 5)), double(expand(g0, 6)), double(expand(b0, 5))};
  const double e1[3] = {double(expand(r1, 5)), double(expand(g1, 6)), double(expand(b1, 5))};
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 3; ++c) {
      const int index = i % 4;
      const int expected = index == 0   ? int(e0[c])
                           : index == 1 ? int(e1[c])
                           : index == 2 ? interpolate(e0[c], e1[c], 2, 1, 3)
                                        : interpolate(e0[c], e1[c], 1, 2, 3);
      EXPECT_EQ(rgba[4 * i + c], expected) << "texel " << i << " channel " << c;
      EXPECT_EQ(rgba[4 * i + 3], 255);
    }
}

// Every pair of red and of green endpoints, so every rounding case of n/3 and n/2 occurs.
TEST(Bc1Decoder, EveryEndpointPairFollowsTheSpecFormulas) {
  for (int v0 = 0; v0 < 64; ++v0)
    for (int v1 = 0; v1 < 64; ++v1) {
      const int r0 = v0 & 31, r1 = v1 & 31;
      const uint16_t c0 = uint16_t(r0 << 11 | v0 << 5), c1 = uint16_t(r1 << 11 | v1 << 5);
      uint8_t block[8], rgba[64];
      put_bc1(block, c0, c1, 0b11100100u * 0x01010101u);
      sc::decode_bc1_block(block, rgba);
      const double e0[2] = {double(expand(r0, 5)), double(expand(v0, 6))};
      const double e1[2] = {double(expand(r1, 5)), double(expand(v1, 6))};
      for (int c = 0; c < 2; ++c) {
        if (c0 > c1) {
          ASSERT_EQ(rgba[4 * 2 + c], interpolate(e0[c], e1[c], 2, 1, 3)) << v0 << " " << v1;
          ASSERT_EQ(rgba[4 * 3 + c], interpolate(e0[c], e1[c], 1, 2, 3)) << v0 << " " << v1;
        } else {
          ASSERT_EQ(rgba[4 * 2 + c], int(std::floor((e0[c] + e1[c]) / 2.0 + 0.5))) << v0 << " " << v1;
          ASSERT_EQ(rgba[4 * 3 + c], 0);
        }
      }
    }
}

TEST(Bc1Decoder, ThreeColourBlockHasMidpointAndTransparentBlack) {
  const uint16_t c0 = uint16_t(3 << 11 | 10 << 5 | 7), c1 = uint16_t(20 << 11 | 50 << 5 | 29);  // c0 <= c1
  uint8_t block[8], rgba[64];
  put_bc1(block, c0, c1, 0b11100100u * 0x01010101u);
  sc::decode_bc1_block(block, rgba);
  const int e0[3] = {expand(3, 5), expand(10, 6), expand(7, 5)}, e1[3] = {expand(20, 5), expand(50, 6), expand(29, 5)};
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(rgba[4 * 0 + c], e0[c]);
    EXPECT_EQ(rgba[4 * 1 + c], e1[c]);
    // Halfway values round up ((a + b) / 2 exactly half when a + b is odd).
    EXPECT_EQ(rgba[4 * 2 + c], int(std::floor((e0[c] + e1[c]) / 2.0 + 0.5)));
    EXPECT_EQ(rgba[4 * 3 + c], 0);
  }
  EXPECT_EQ(rgba[4 * 2 + 3], 255);
  EXPECT_EQ(rgba[4 * 3 + 3], 0);
}

TEST(Bc3Decoder, ColourBlockIsFourColourWhateverTheOrder) {
  const uint16_t c0 = uint16_t(3 << 11), c1 = uint16_t(30 << 11);  // c0 < c1 would be three-colour in BC1
  uint8_t block[16] = {}, rgba[64];
  block[0] = 255, block[1] = 255;  // alpha endpoints equal: every alpha 255 (indices 0)
  put_bc1(block + 8, c0, c1, 0xFFFFFFFFu);  // every texel index 3
  sc::decode_bc3_block(block, rgba);
  EXPECT_EQ(rgba[0], interpolate(expand(3, 5), expand(30, 5), 1, 2, 3));
  EXPECT_EQ(rgba[3], 255);
}

TEST(Bc4Decoder, BothModesFollowTheSpecFormulas) {
  for (const auto& [e0, e1] : {std::pair{200, 13}, std::pair{13, 200}, std::pair{7, 7}, std::pair{255, 0}}) {
    uint8_t block[8] = {uint8_t(e0), uint8_t(e1)};
    uint64_t bits = 0;
    for (int i = 0; i < 16; ++i) bits |= uint64_t(i % 8) << (3 * i);
    for (int i = 0; i < 6; ++i) block[2 + i] = uint8_t(bits >> (8 * i));
    uint8_t values[16];
    sc::decode_bc4_block(block, values);
    for (int i = 0; i < 16; ++i) {
      const int k = i % 8;
      int expected;
      if (k == 0) expected = e0;
      else if (k == 1) expected = e1;
      else if (e0 > e1) expected = interpolate(e0, e1, 8 - k, k - 1, 7);
      else if (k <= 5) expected = interpolate(e0, e1, 6 - k, k - 1, 5);
      else expected = k == 6 ? 0 : 255;
      EXPECT_EQ(values[i], expected) << "e0 " << e0 << " e1 " << e1 << " index " << k;
    }
  }
}

// libsquish's decoder truncates where ours rounds: they may differ by one step, never more.
// libsquish 1.15 encodes BC4/BC5 but its Decompress does not decode them (it reads the block as
// BC1); OpenImageIO's decoder checks ours for those (dds_test.cpp).
TEST(BlockDecoders, AgreeWithLibsquishWithinOneStep) {
  std::mt19937 rng(7);
  for (sc::Format format : {sc::Format::Bc1, sc::Format::Bc3}) {
    int differing = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      uint8_t block[16];
      for (auto& b : block) b = uint8_t(rng());
      uint8_t ours[64], theirs[64];
      if (format == sc::Format::Bc1) sc::decode_bc1_block(block, ours);
      else sc::decode_bc3_block(block, ours);
      sc::squish_decode_block(format, block, theirs);
      for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 4; ++c) {
          const int a = ours[4 * i + c], b = theirs[4 * i + c];
          ASSERT_LE(std::abs(a - b), 1) << sc::format_name(format) << " trial " << trial << " texel " << i << " channel " << c;
          differing += a != b;
        }
    }
    RecordProperty(std::string(sc::format_name(format)) + "_values_one_step_apart", differing);
  }
}
