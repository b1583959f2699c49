// BC1 and BC3 blocks with known endpoints are uploaded with Queue::write_texture, fetched texel by
// texel in a compute shader, and compared with what OpenImageIO's DDS reader (an independent
// decoder) makes of a DDS file holding the same blocks: within 1/255.
#include <OpenImageIO/imageio.h>

#include <random>

#include "dds_file.h"
#include "fetch_texels.h"
#include "gpu_test_fixture.h"
#include "support/files.h"

namespace specula::gpu::testing {
namespace {

constexpr uint32_t kSize = 8;  // 2 x 2 blocks

void put16(std::vector<uint8_t>& b, uint16_t v) { b.push_back(uint8_t(v)), b.push_back(uint8_t(v >> 8)); }
void put32(std::vector<uint8_t>& b, uint32_t v) { put16(b, uint16_t(v)), put16(b, uint16_t(v >> 16)); }

// Colour blocks: 4-colour mode (c0 > c1), 3-colour + transparent mode (c0 <= c1), mixed, random.
std::vector<uint8_t> colour_blocks(std::mt19937& rng, bool allow_three_colour) {
  std::vector<uint8_t> b;
  auto block = [&](uint16_t c0, uint16_t c1, uint32_t indices) { put16(b, c0), put16(b, c1), put32(b, indices); };
  block(0xF800, 0x001F, 0xE4E4E4E4);  // red -> blue, indices 0,1,2,3 per row
  if (allow_three_colour) block(0x07E0, 0xFFFF, 0x1B1B1B1B);  // green < white: index 3 is transparent black
  else block(0xFFFF, 0x07E0, 0x1B1B1B1B);
  block(0x8410, 0x001F, 0xAAAA5555);
  block(uint16_t(rng() | 0x8000), uint16_t(rng() & 0x7FFF), uint32_t(rng()));
  return b;
}

std::vector<uint8_t> bc3_blocks(std::mt19937& rng) {
  const std::vector<uint8_t> colours = colour_blocks(rng, false);
  std::vector<uint8_t> b;
  const uint8_t alpha_endpoints[4][2] = {{255, 0}, {16, 240}, {200, 100}, {uint8_t(rng()), uint8_t(rng())}};
  for (int i = 0; i < 4; ++i) {
    b.push_back(alpha_endpoints[i][0]);
    b.push_back(alpha_endpoints[i][1]);
    const uint64_t indices = (uint64_t(rng()) << 16) ^ rng();  // 48 bits of 3-bit indices
    for (int k = 0; k < 6; ++k) b.push_back(uint8_t(indices >> (8 * k)));
    b.insert(b.end(), colours.begin() + 8 * i, colours.begin() + 8 * (i + 1));
  }
  return b;
}

class BcUploadTest : public GpuTest {
 protected:
  std::vector<float> sample_on_gpu(TextureFormat format, const std::vector<uint8_t>& blocks) {
    return fetch_texels(device, queue, format, blocks, kSize, kSize);
  }

  std::vector<uint8_t> decode_with_oiio(const char* fourcc, const std::vector<uint8_t>& blocks) {
    const auto path = test_support::scratch_path(std::string("bc-") + fourcc + ".dds");
    write_dds(path, kSize, kSize, fourcc, blocks);
    auto in = OIIO::ImageInput::open(path.string());
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    EXPECT_EQ(in->spec().nchannels, 4);
    std::vector<uint8_t> pixels(kSize * kSize * 4);
    EXPECT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, pixels.data()));
    std::filesystem::remove(path);
    return pixels;
  }

  void compare(const std::vector<float>& gpu, const std::vector<uint8_t>& reference) {
    ASSERT_EQ(gpu.size(), reference.size());
    int differing = 0;
    for (size_t i = 0; i < gpu.size(); ++i) {
      EXPECT_NEAR(gpu[i] * 255.0f, float(reference[i]), 1.0f + 1e-3f) << "texel " << i / 4 << " channel " << i % 4;
      if (std::abs(gpu[i] * 255.0f - float(reference[i])) > 0.5f) ++differing;
    }
    std::printf("channels differing by one step: %d of %zu\n", differing, gpu.size());
  }
};

TEST_F(BcUploadTest, Bc1MatchesOiioDdsDecoder) {
  std::mt19937 rng(1);
  const std::vector<uint8_t> blocks = colour_blocks(rng, true);
  const std::vector<uint8_t> reference = decode_with_oiio("DXT1", blocks);
  // The reference itself covers the transparent texel of the 3-colour block.
  bool has_transparent = false;
  for (size_t i = 3; i < reference.size(); i += 4) has_transparent |= reference[i] == 0;
  EXPECT_TRUE(has_transparent);
  compare(sample_on_gpu(TextureFormat::Bc1RgbaUnorm, blocks), reference);
}

TEST_F(BcUploadTest, Bc3MatchesOiioDdsDecoder) {
  std::mt19937 rng(2);
  const std::vector<uint8_t> blocks = bc3_blocks(rng);
  compare(sample_on_gpu(TextureFormat::Bc3RgbaUnorm, blocks), decode_with_oiio("DXT5", blocks));
}

}  // namespace
}  // namespace specula::gpu::testing
