// A texture whose size is not whole 4x4 blocks (211 x 97, and its mip tail down to 1 x 1, whose
// levels under 4 x 4 are one partial block) compressed, uploaded with every level, read back with
// Queue::read_texture block for block, and sampled by lavapipe (texelFetch, nearest) like our
// decoder decodes it: BC7 exactly (its interpolation is integer arithmetic in the spec), BC1 within
// one step (decoders round its thirds differently, docs/compression.md).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "compress/image_codec.h"
#include "compress/mip_chain.h"
#include "gpu/fetch_texels.h"
#include "gpu/gpu_test_fixture.h"

namespace specula::compress {
namespace {

using namespace gpu;

constexpr uint32_t kWidth = 211, kHeight = 97;

Rgba8Image test_image() {
  std::mt19937 rng(97);
  Rgba8Image image{int(kWidth), int(kHeight)};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      uint8_t* t = image.at(x, y);
      t[0] = uint8_t(x * 255 / (image.width - 1));
      t[1] = uint8_t(128 + 100 * std::sin(0.1 * y + 0.05 * x));
      t[2] = uint8_t(rng() % 64 + (x + y) % 192);
      t[3] = uint8_t(y * 255 / (image.height - 1));
    }
  return image;
}

class OddSizeGpu : public testing::GpuTest {};

TEST_F(OddSizeGpu, A211x97TextureAndItsMipTailUploadReadBackAndSampleLikeOurDecoder) {
  const std::vector<Rgba8Image> mips = mip_chain(test_image(), false);
  ASSERT_EQ(mips.back().width, 1);
  for (const auto& [format, gpu_format, tolerance] :
       {std::tuple{Format::Bc7, TextureFormat::Bc7RgbaUnorm, 0.5f}, std::tuple{Format::Bc1, TextureFormat::Bc1RgbaUnorm, 1.5f}}) {
    SCOPED_TRACE(std::string(format_name(format)));
    std::vector<std::vector<uint8_t>> levels;
    for (const auto& m : mips) levels.push_back(compress_image(m, format, {.quality = Quality::Fast}));
    Texture tex = device.create_texture({.label = "odd", .size = {kWidth, kHeight}, .mip_level_count = uint32_t(mips.size()),
                                         .format = gpu_format, .usage = TextureUsage::TextureBinding | TextureUsage::CopyDst | TextureUsage::CopySrc});
    for (uint32_t l = 0; l < mips.size(); ++l)
      queue.write_texture({.texture = tex, .mip_level = l}, std::as_bytes(std::span(levels[l])), {},
                          {uint32_t(mips[l].width), uint32_t(mips[l].height), 1});
    for (uint32_t l = 0; l < mips.size(); ++l) {
      const std::vector<std::byte> back = queue.read_texture(tex, l);
      ASSERT_EQ(back.size(), levels[l].size()) << "level " << l << " (" << mips[l].width << "x" << mips[l].height << ")";
      EXPECT_EQ(std::memcmp(back.data(), levels[l].data(), back.size()), 0) << "level " << l;
    }
    const Rgba8Image ours = decompress_image(levels[0], int(kWidth), int(kHeight), format);
    const std::vector<float> sampled = testing::fetch_texels(device, queue, gpu_format, levels[0], kWidth, kHeight);
    ASSERT_EQ(sampled.size(), ours.texels.size());
    int differing = 0;
    for (size_t i = 0; i < sampled.size(); ++i)
      if (std::abs(sampled[i] * 255.0f - float(ours.texels[i])) > tolerance && ++differing <= 5)
        ADD_FAILURE() << "texel " << i / 4 % kWidth << "," << i / 4 / kWidth << " channel " << i % 4 << ": lavapipe "
                      << sampled[i] * 255.0f << ", ours " << int(ours.texels[i]);
    EXPECT_EQ(differing, 0);
  }
}

}  // namespace
}  // namespace specula::compress
