// The lane BC1 encoder (bc1_lanes.h, sixteen blocks per vector) against the scalar one
// (encode_bc1_block) block for block: the same bytes on real images and on synthetic blocks of
// every kind the two take different paths for (noise, gradients, nearly uniform, two colours,
// single colours), at every level and in both the BC1 and the BC3 (four-colour only) rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "compress/bc1_encoder.h"
#include "compress/bc1_lanes.h"
#include "compress/rgba8_image.h"
#include "test_images.h"

namespace sc = specula::compress;

namespace {

std::vector<uint8_t> synthetic_blocks(size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> rgba(64 * count);
  const auto channel = [&](int v) { return uint8_t(std::clamp(v, 0, 255)); };
  for (size_t block = 0; block < count; ++block) {
    uint8_t* t = rgba.data() + 64 * block;
    int a[3], b[3];
    for (int c = 0; c < 3; ++c) a[c] = int(rng() % 256), b[c] = int(rng() % 256);
    const int kind = int(rng() % 6), noise = 1 + int(rng() % 24);
    for (int i = 0; i < 16; ++i) {
      const float s = float(i) / 15.0f;
      for (int c = 0; c < 3; ++c) {
        int v = 0;
        switch (kind) {
          case 0: v = int(rng() % 256); break;                                                     // noise
          case 1: v = int(float(a[c]) + s * float(b[c] - a[c])) + int(rng() % noise) - noise / 2; break;  // gradient
          case 2: v = a[c] + int(rng() % 5) - 2; break;                                             // nearly uniform
          case 3: v = (rng() & 1) ? a[c] : b[c]; break;                                             // two colours
          case 4: v = a[c]; break;                                                                  // one colour
          case 5: v = a[0] + int(rng() % noise); break;                                             // grey
        }
        t[4 * i + c] = channel(v);
      }
      t[4 * i + 3] = uint8_t(rng());  // ignored: no punch-through in these options
    }
  }
  return rgba;
}

std::vector<uint8_t> real_blocks() {
  std::vector<uint8_t> rgba;
  for (const auto& named : specula::compress::testing::small_real_images(6)) {
    const sc::Rgba8Image& image = named.image;
    for (int by = 0; by < sc::blocks_along(image.height); ++by)
      for (int bx = 0; bx < sc::blocks_along(image.width); ++bx) {
        rgba.resize(rgba.size() + 64);
        sc::read_block(image, bx, by, rgba.data() + rgba.size() - 64);
      }
  }
  return rgba;
}

// The first block where the lane encoder differs from the scalar one, or -1.
long first_difference(const std::vector<uint8_t>& rgba, const sc::Bc1Options& options) {
  const size_t count = rgba.size() / 64;
  std::vector<uint8_t> lanes(8 * count), scalar(8 * count);
  sc::encode_bc1_blocks(rgba.data(), count, options, lanes.data());
  for (size_t i = 0; i < count; ++i) sc::encode_bc1_block(rgba.data() + 64 * i, options, scalar.data() + 8 * i);
  for (size_t i = 0; i < count; ++i)
    if (std::memcmp(lanes.data() + 8 * i, scalar.data() + 8 * i, 8) != 0) return long(i);
  return -1;
}

}  // namespace

TEST(Bc1Lanes, SameBlocksAsTheScalarEncoder) {
  // 4099 blocks: the last group of sixteen is partial.
  const std::vector<uint8_t> synthetic = synthetic_blocks(4099, 21), real = real_blocks();
  for (sc::Quality q : {sc::Quality::Fast, sc::Quality::Normal, sc::Quality::Best})
    for (bool four_colour_only : {false, true}) {
      const sc::Bc1Options options{.quality = q, .four_colour_only = four_colour_only};
      EXPECT_EQ(first_difference(synthetic, options), -1) << sc::quality_name(q) << " four_colour_only " << four_colour_only;
      if (!real.empty()) {
        EXPECT_EQ(first_difference(real, options), -1) << "real images, " << sc::quality_name(q) << " four_colour_only "
                                                         << four_colour_only;
      }
    }
  if (real.empty()) GTEST_SKIP() << "blender-data / assimp-testmodels not installed: synthetic blocks only";
}
