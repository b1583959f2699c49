// Block-level properties of the encoders: punch-through alpha, partial edge blocks, and
// single-colour blocks against the best endpoints found here by brute force over the spec's formula.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "compress/bc1_encoder.h"
#include "compress/bc4_encoder.h"
#include "compress/block_decoder.h"
#include "compress/image_codec.h"

namespace sc = specula::compress;

namespace {

sc::Rgba8Image noisy_image(int w, int h, uint32_t seed, bool binary_alpha) {
  std::mt19937 rng(seed);
  sc::Rgba8Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* t = image.at(x, y);
      t[0] = uint8_t(std::clamp(x * 9 + int(rng() % 40), 0, 255));
      t[1] = uint8_t(std::clamp(y * 7 + int(rng() % 40), 0, 255));
      t[2] = uint8_t(rng() % 256);
      t[3] = binary_alpha ? ((rng() % 3 == 0) ? 0 : 255) : 255;
    }
  return image;
}

}  // namespace

TEST(Bc1Encoder, PunchThroughKeepsTransparentTexelsTransparent) {
  const sc::Rgba8Image image = noisy_image(64, 64, 3, true);
  for (sc::Quality q : {sc::Quality::Fast, sc::Quality::Normal, sc::Quality::Best}) {
    const auto blocks = sc::compress_image(image, sc::Format::Bc1, {.quality = q, .punch_through_alpha = true});
    const auto decoded = sc::decompress_image(blocks, 64, 64, sc::Format::Bc1);
    for (size_t i = 3; i < image.texels.size(); i += 4)
      ASSERT_EQ(decoded.texels[i], image.texels[i]) << sc::quality_name(q) << " texel " << i / 4;
  }
}

TEST(Bc1Encoder, WithoutPunchThroughEveryTexelIsOpaque) {
  const sc::Rgba8Image image = noisy_image(32, 32, 4, true);
  const auto decoded = sc::decompress_image(sc::compress_image(image, sc::Format::Bc1, {.quality = sc::Quality::Best}), 32,
                                            32, sc::Format::Bc1);
  for (size_t i = 3; i < decoded.texels.size(); i += 4) ASSERT_EQ(decoded.texels[i], 255) << "texel " << i / 4;
}

// A 6x5 image is stored as 2x2 blocks whose missing texels repeat the edge: the same blocks as
// an 8x8 image padded by replication here.
TEST(BlockEncoders, PartialEdgeBlocksReplicateEdgeTexels) {
  const sc::Rgba8Image image = noisy_image(6, 5, 5, false);
  sc::Rgba8Image padded(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) std::copy_n(image.at(std::min(x, 5), std::min(y, 4)), 4, padded.at(x, y));
  for (sc::Format f : {sc::Format::Bc1, sc::Format::Bc3, sc::Format::Bc4, sc::Format::Bc5}) {
    const auto partial = sc::compress_image(image, f, {.quality = sc::Quality::Normal, .threads = 1});
    ASSERT_EQ(partial.size(), 4 * sc::block_bytes(f));
    EXPECT_EQ(partial, sc::compress_image(padded, f, {.quality = sc::Quality::Normal, .threads = 1})) << sc::format_name(f);
    const auto decoded = sc::decompress_image(partial, 6, 5, f);
    EXPECT_EQ(decoded.width, 6);
    EXPECT_EQ(decoded.height, 5);
  }
}

TEST(BlockEncoders, ThreadCountDoesNotChangeTheBlocks) {
  const sc::Rgba8Image image = noisy_image(123, 77, 6, false);
  for (sc::Format f : {sc::Format::Bc1, sc::Format::Bc3, sc::Format::Bc4, sc::Format::Bc5})
    EXPECT_EQ(sc::compress_image(image, f, {.threads = 1}), sc::compress_image(image, f, {.threads = 0})) << sc::format_name(f);
}

// For a block of one grey value the least error any BC1 block reaches is found by trying every
// pair of red endpoints (5 bits) with the spec's (2*c0 + c1)/3 and (c0 + c1)/2 entries.
TEST(Bc1Encoder, SingleColourBlocksReachTheBruteForceOptimum) {
  const auto expand5 = [](int v) { return v * 8 + v / 4; };  // bit replication
  for (int grey = 0; grey < 256; ++grey) {
    int best = 1 << 30;
    for (int a = 0; a < 32; ++a)
      for (int b = 0; b < 32; ++b) {
        const double ea = expand5(a), eb = expand5(b);
        for (double v : {ea, std::round((2 * ea + eb) / 3), std::floor((ea + eb) / 2 + 0.5)})
          best = std::min(best, int(std::abs(v - grey)));
      }
    uint8_t rgba[64], block[8], decoded[64];
    for (int i = 0; i < 16; ++i) rgba[4 * i] = uint8_t(grey), rgba[4 * i + 1] = 0, rgba[4 * i + 2] = 0, rgba[4 * i + 3] = 255;
    sc::encode_bc1_block(rgba, {.quality = sc::Quality::Normal}, block);
    sc::decode_bc1_block(block, decoded);
    for (int i = 0; i < 16; ++i) {
      ASSERT_EQ(std::abs(decoded[4 * i] - grey), best) << "grey " << grey;
      ASSERT_EQ(decoded[4 * i + 3], 255);
    }
  }
}

// BC4's eight-entry mode reaches every value of a two-valued block exactly.
TEST(Bc4Encoder, TwoValuedBlocksAreExact) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 500; ++trial) {
    const uint8_t a = uint8_t(rng()), b = uint8_t(rng());
    uint8_t values[16], block[8], decoded[16];
    for (int i = 0; i < 16; ++i) values[i] = (rng() & 1) ? a : b;
    sc::encode_bc4_block(values, sc::Quality::Fast, block);
    sc::decode_bc4_block(block, decoded);
    for (int i = 0; i < 16; ++i) ASSERT_EQ(decoded[i], values[i]) << int(a) << " " << int(b);
  }
}
