// Our BC7 decoder against lavapipe's (a decoder we did not write): random blocks of every mode,
// the reserved mode and blocks of our encoder at each quality level are uploaded as a
// VK_FORMAT_BC7_UNORM_BLOCK texture, fetched texel by texel (nearest) in a compute shader, read
// back and compared with what decode_bc7_block makes of the same blocks (the encoder's blocks
// cover modes 1, 5 with its rotations, and 6). BC7's interpolation is
// integer arithmetic in the spec, so they must agree exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "compress/bc7_encoder.h"
#include "compress/block_decoder.h"
#include "compress/rgba8_image.h"
#include "gpu/fetch_texels.h"
#include "gpu/gpu_test_fixture.h"

namespace specula::compress {
namespace {

using namespace gpu;

constexpr uint32_t kWidth = 64, kHeight = 32;  // 16 x 8 blocks
constexpr size_t kBlocks = (kWidth / 4) * (kHeight / 4);

// Half the blocks random bits with the mode field of each mode in turn (and one reserved block,
// mode bits all zero); the other half our encoder's blocks of a synthetic image: gradients,
// noise, flat colours and graded alpha, at fast, normal and best, each mode of the encoder alone
// and all of them.
std::vector<uint8_t> test_blocks() {
  std::mt19937 rng(14);
  std::vector<uint8_t> blocks(16 * kBlocks);
  size_t b = 0;
  for (; b < kBlocks / 2; ++b) {
    uint8_t* block = blocks.data() + 16 * b;
    for (int i = 0; i < 16; ++i) block[i] = uint8_t(rng());
    const int mode = int(b % 8);
    block[0] = uint8_t((block[0] & ~((2 << mode) - 1)) | (1 << mode));
    if (b == 5) block[0] = 0;
  }
  const Quality levels[] = {Quality::Fast, Quality::Normal, Quality::Best};
  for (int k = 0; b < kBlocks; ++b, ++k) {
    uint8_t texels[64];
    for (int t = 0; t < 16; ++t)
      for (int ch = 0; ch < 4; ++ch) {
        const int kind = k % 4;
        const int value = kind == 0   ? (t * 17 + ch * 60 + k * 7) % 256
                          : kind == 1 ? int(rng() % 256)
                          : kind == 2 ? (ch * 90 + k * 13) % 256
                                      : (ch == 3 ? t * 16 : int(128 + 100 * std::sin(t + ch + k)));
        texels[4 * t + ch] = uint8_t(value);
      }
    const unsigned modes[] = {kBc7Modes, kBc7Mode1, kBc7Mode5, kBc7Mode6};
    encode_bc7_block(texels, levels[k % 3], blocks.data() + 16 * b, modes[(k / 3) % 4]);
  }
  return blocks;
}

class Bc7Gpu : public testing::GpuTest {};

TEST_F(Bc7Gpu, LavapipeDecodesEveryModeAndOurEncoderLikeOurDecoder) {
  const std::vector<uint8_t> blocks = test_blocks();
  int encoded_modes[9] = {};
  for (size_t b = kBlocks / 2; b < kBlocks; ++b) ++encoded_modes[bc7_block_mode(blocks.data() + 16 * b)];
  for (int mode : {1, 5, 6}) EXPECT_GT(encoded_modes[mode], 0) << "no encoded block of mode " << mode;
  Rgba8Image ours{int(kWidth), int(kHeight)};
  for (uint32_t by = 0; by < kHeight / 4; ++by)
    for (uint32_t bx = 0; bx < kWidth / 4; ++bx) {
      uint8_t rgba[64];
      decode_bc7_block(blocks.data() + 16 * (by * (kWidth / 4) + bx), rgba);
      write_block(ours, int(bx), int(by), rgba);
    }
  const std::vector<float> gpu = testing::fetch_texels(device, queue, TextureFormat::Bc7RgbaUnorm, blocks, kWidth, kHeight);
  ASSERT_EQ(gpu.size(), size_t(kWidth) * kHeight * 4);
  int differing = 0;
  for (size_t i = 0; i < gpu.size(); ++i) {
    const size_t texel = i / 4, x = texel % kWidth, y = texel / kWidth;
    const size_t block = (y / 4) * (kWidth / 4) + x / 4;
    const float expected = float(ours.texels[i]);
    if (std::abs(gpu[i] * 255.0f - expected) > 0.5f) ++differing;
    EXPECT_NEAR(gpu[i] * 255.0f, expected, 0.5f) << "block " << block << " (mode byte " << int(blocks[16 * block])
                                                   << ") texel " << x % 4 + 4 * (y % 4) << " channel " << i % 4;
  }
  std::printf("channels differing from lavapipe: %d of %zu\n", differing, gpu.size());
}

}  // namespace
}  // namespace specula::compress
