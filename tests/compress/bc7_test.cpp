// BC7: our decoder against the specification's mode 6 layout and interpolation, evaluated here
// on hand-packed blocks; our mode-6 encoder on real images against our BC1 encoder at the same
// quality level (both decoded by our decoders; bc7_gpu_test.cpp checks the BC7 one against
// lavapipe).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "compress/bc7_encoder.h"
#include "compress/bc7_tables.h"
#include "compress/block_decoder.h"
#include "compress/image_codec.h"
#include "compress/image_error.h"
#include "test_images.h"

namespace sc = specula::compress;

namespace {

// Appends `bits` bits of `value` to a 128-bit block, least significant first (the spec's order).
struct Packer {
  uint8_t block[16] = {};
  int position = 0;
  void put(int value, int bits) {
    for (int i = 0; i < bits; ++i, ++position)
      if ((value >> i) & 1) block[position / 8] = uint8_t(block[position / 8] | (1 << (position % 8)));
  }
};

// The spec's mode 6 weights (round(64 * i / 15) as the spec lists them) and its interpolation.
constexpr int kWeights[16] = {0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64};

sc::Rgba8Image bc7_round_trip(const sc::Rgba8Image& image, sc::Quality quality) {
  sc::Rgba8Image decoded(image.width, image.height);
  uint8_t texels[64], block[16], back[64];
  for (int by = 0; by < sc::blocks_along(image.height); ++by)
    for (int bx = 0; bx < sc::blocks_along(image.width); ++bx) {
      sc::read_block(image, bx, by, texels);
      sc::encode_bc7_block(texels, quality, block);
      sc::decode_bc7_block(block, back);
      sc::write_block(decoded, bx, by, back);
    }
  return decoded;
}

}  // namespace

TEST(Bc7Decoder, Mode6FollowsTheSpecLayoutAndInterpolation) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    int code[2][4], pbit[2], index[16];
    for (auto& e : code)
      for (int& c : e) c = int(rng() % 128);
    for (int& p : pbit) p = int(rng() % 2);
    for (int& i : index) i = int(rng() % 16);
    index[0] &= 7;  // the anchor index is stored in 3 bits
    Packer p;
    p.put(1 << 6, 7);
    for (int ch = 0; ch < 4; ++ch) p.put(code[0][ch], 7), p.put(code[1][ch], 7);
    p.put(pbit[0], 1), p.put(pbit[1], 1);
    p.put(index[0], 3);
    for (int t = 1; t < 16; ++t) p.put(index[t], 4);
    ASSERT_EQ(p.position, 128);
    uint8_t rgba[64];
    sc::decode_bc7_block(p.block, rgba);
    for (int t = 0; t < 16; ++t)
      for (int ch = 0; ch < 4; ++ch) {
        const int e0 = 2 * code[0][ch] + pbit[0], e1 = 2 * code[1][ch] + pbit[1];
        const int expected = ((64 - kWeights[index[t]]) * e0 + kWeights[index[t]] * e1 + 32) / 64;
        ASSERT_EQ(rgba[4 * t + ch], expected) << "trial " << trial << " texel " << t << " channel " << ch;
      }
  }
}

TEST(Bc7Decoder, ReservedModeDecodesToZero) {
  uint8_t block[16] = {};
  for (int i = 1; i < 16; ++i) block[i] = uint8_t(37 * i);
  uint8_t rgba[64];
  sc::decode_bc7_block(block, rgba);
  for (int i = 0; i < 64; ++i) ASSERT_EQ(rgba[i], 0) << i;
}

TEST(Bc7Encoder, Mode6BlocksDecodeCloseToTheirTexels) {
  // Random smooth gradients with alpha: one subset fits them, so every texel is near.
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    uint8_t texels[64], block[16], back[64];
    int a[4], b[4];
    for (int ch = 0; ch < 4; ++ch) a[ch] = int(rng() % 256), b[ch] = int(rng() % 256);
    for (int t = 0; t < 16; ++t)
      for (int ch = 0; ch < 4; ++ch) texels[4 * t + ch] = uint8_t(a[ch] + (b[ch] - a[ch]) * t / 15);
    sc::encode_bc7_block(texels, sc::Quality::Normal, block, sc::kBc7Mode6);
    ASSERT_EQ(block[0] & 0x7f, 0x40) << "mode 6";
    sc::decode_bc7_block(block, back);
    for (int i = 0; i < 64; ++i) ASSERT_NEAR(back[i], texels[i], 6) << "trial " << trial << " byte " << i;
  }
}

int squared_error(const uint8_t a[64], const uint8_t b[64]) {
  int e = 0;
  for (int i = 0; i < 64; ++i) e += (a[i] - b[i]) * (a[i] - b[i]);
  return e;
}

TEST(Bc7Encoder, Mode1FitsTwoGradientsOfAPartitionShape) {
  // Each subset of a random partition shape a gradient of its own direction (opaque): no line
  // through the block fits both, two subsets do.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const int partition = int(rng() % 64);
    int base[2][3], step[2][3];
    for (int s = 0; s < 2; ++s)
      for (int ch = 0; ch < 3; ++ch) base[s][ch] = 60 + int(rng() % 130), step[s][ch] = int(rng() % 9) - 4;
    uint8_t texels[64], block[16], back[64];
    for (int t = 0; t < 16; ++t) {
      const int s = specula::compress::bc7::subset_of(2, partition, t);
      for (int ch = 0; ch < 3; ++ch) texels[4 * t + ch] = uint8_t(base[s][ch] + step[s][ch] * t);
      texels[4 * t + 3] = 255;
    }
    sc::encode_bc7_block(texels, sc::Quality::Normal, block, sc::kBc7Mode1);
    ASSERT_EQ(sc::bc7_block_mode(block), 1);
    sc::decode_bc7_block(block, back);
    for (int i = 0; i < 64; ++i) ASSERT_NEAR(back[i], texels[i], 8) << "trial " << trial << " partition " << partition << " byte " << i;
  }
}

TEST(Bc7Encoder, Mode5FitsAlphaThatVariesApartFromColour) {
  // Colour graded along x, alpha along y (rotation 0); then red apart from green and blue with
  // alpha opaque (the rotation that gives red the separate indices, tried by best).
  std::mt19937 rng(6);
  for (int trial = 0; trial < 100; ++trial) {
    const bool rotated = trial % 2 == 1;
    int base[4], step[4];
    for (int ch = 0; ch < 4; ++ch) base[ch] = 40 + int(rng() % 150), step[ch] = int(rng() % 17) - 8;
    uint8_t texels[64], block[16], back[64];
    for (int t = 0; t < 16; ++t) {
      const int x = t % 4, y = t / 4;
      for (int ch = 0; ch < 4; ++ch) texels[4 * t + ch] = uint8_t(base[ch] + step[ch] * ((ch == 3) != rotated ? y : x) * (ch == 0 && rotated ? 0 : 1));
      if (rotated) texels[4 * t + 0] = uint8_t(base[0] + step[0] * y), texels[4 * t + 3] = 255;
    }
    sc::encode_bc7_block(texels, sc::Quality::Best, block, sc::kBc7Mode5);
    ASSERT_EQ(sc::bc7_block_mode(block), 5);
    sc::decode_bc7_block(block, back);
    for (int i = 0; i < 64; ++i) ASSERT_NEAR(back[i], texels[i], 8) << "trial " << trial << " byte " << i;
  }
}

TEST(Bc7Encoder, EachBlockTakesTheModeThatErrsLeast) {
  // Blocks of real images: the block of all modes errs no more than each mode's alone (the
  // errors measured by decoding), at every level, and each of the three modes wins somewhere.
  const auto images = specula::compress::testing::small_real_images(2);
  if (images.empty()) GTEST_SKIP() << "blender-data / assimp-testmodels not installed";
  int wins[9] = {};
  for (sc::Quality q : {sc::Quality::Fast, sc::Quality::Normal, sc::Quality::Best})
    for (const auto& named : images)
      for (int by = 0; by < sc::blocks_along(named.image.height); by += 3)
        for (int bx = 0; bx < sc::blocks_along(named.image.width); bx += 3) {
          uint8_t texels[64], block[16], back[64];
          sc::read_block(named.image, bx, by, texels);
          sc::encode_bc7_block(texels, q, block);
          sc::decode_bc7_block(block, back);
          const int chosen = squared_error(texels, back);
          ++wins[sc::bc7_block_mode(block)];
          for (unsigned mode : {sc::kBc7Mode1, sc::kBc7Mode5, sc::kBc7Mode6}) {
            sc::encode_bc7_block(texels, q, block, mode);
            sc::decode_bc7_block(block, back);
            ASSERT_LE(chosen, squared_error(texels, back)) << sc::quality_name(q) << " block " << bx << "," << by << " mode mask " << mode;
          }
        }
  std::printf("blocks won: mode 1 %d, mode 5 %d, mode 6 %d\n", wins[1], wins[5], wins[6]);
  for (int mode : {1, 5, 6}) EXPECT_GT(wins[mode], 0) << "mode " << mode;
}

TEST(Bc7Encoder, SingleColourBlocksDecodeExactly) {
  // Every value in every channel, at every level: mode 5's single-colour path stores them exactly.
  for (sc::Quality q : {sc::Quality::Fast, sc::Quality::Normal, sc::Quality::Best})
    for (int v = 0; v < 256; ++v) {
      const uint8_t colour[4] = {uint8_t(v), uint8_t(255 - v), uint8_t(v * 7 % 256), uint8_t(v * 13 % 256)};
      uint8_t texels[64], block[16], back[64];
      for (int i = 0; i < 64; ++i) texels[i] = colour[i % 4];
      sc::encode_bc7_block(texels, q, block);
      sc::decode_bc7_block(block, back);
      for (int i = 0; i < 64; ++i) ASSERT_EQ(back[i], texels[i]) << sc::quality_name(q) << " value " << v << " byte " << i;
    }
}

TEST(Bc7Encoder, AboveBc1AtEveryQualityOnRealImages) {
  const auto images = specula::compress::testing::small_real_images(4);
  if (images.size() < 4) GTEST_SKIP() << "blender-data / assimp-testmodels not installed";
  double previous = 0;
  for (sc::Quality q : {sc::Quality::Fast, sc::Quality::Normal, sc::Quality::Best}) {
    sc::ErrorSums bc1, bc7;
    for (const auto& named : images) {
      const auto blocks = sc::compress_image(named.image, sc::Format::Bc1, {.quality = q});
      bc1 += sc::error_sums(named.image, sc::decompress_image(blocks, named.image.width, named.image.height, sc::Format::Bc1));
      bc7 += sc::error_sums(named.image, bc7_round_trip(named.image, q));
    }
    const double bc1_db = bc1.psnr_db(0, 3), bc7_db = bc7.psnr_db(0, 3);
    std::printf("%s: pooled RGB PSNR bc1 %.2f dB, bc7 %.2f dB; bc7 alpha %.2f dB\n", std::string(sc::quality_name(q)).c_str(),
                bc1_db, bc7_db, bc7.psnr_db(3, 1));
    EXPECT_GT(bc7_db, bc1_db + 1.0) << sc::quality_name(q);
    EXPECT_GE(bc7_db, previous) << sc::quality_name(q) << " is worse than the level below";
    previous = bc7_db;
  }
}

TEST(Bc7Encoder, OpaqueImagesDecodeWithAlpha255Everywhere) {
  // The real images that are opaque, and opaque noise (blocks whose colours no line fits, where
  // an encoder is most tempted to trade alpha for colour precision).
  std::vector<sc::Rgba8Image> opaque;
  for (auto& named : specula::compress::testing::small_real_images(8)) {
    bool all = true;
    for (size_t i = 3; i < named.image.texels.size(); i += 4) all = all && named.image.texels[i] == 255;
    if (all) opaque.push_back(std::move(named.image));
  }
  std::mt19937 rng(11);
  sc::Rgba8Image noise(64, 64);
  for (size_t i = 0; i < noise.texels.size(); ++i) noise.texels[i] = i % 4 == 3 ? 255 : uint8_t(rng() % 256);
  opaque.push_back(noise);
  for (sc::Quality q : {sc::Quality::Fast, sc::Quality::Normal, sc::Quality::Best})
    for (size_t n = 0; n < opaque.size(); ++n) {
      const auto& image = opaque[n];
      const auto blocks = sc::compress_image(image, sc::Format::Bc7, {.quality = q});
      const auto decoded = sc::decompress_image(blocks, image.width, image.height, sc::Format::Bc7);
      size_t below = 0;
      for (size_t i = 3; i < decoded.texels.size(); i += 4) below += decoded.texels[i] != 255;
      EXPECT_EQ(below, 0u) << "image " << n << " of " << opaque.size() << " at " << sc::quality_name(q) << ": texels with alpha below 255";
    }
}
