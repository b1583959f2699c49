// Block-compressed textures through the GPU, as glGetCompressedTexImage reads them back: a DDS
// file's every mip level and cube face (or array layer) uploaded to a BC texture of the device,
// read back with Queue::read_texture, comes back block for block, and the file written from the
// read-back equals the original byte for byte. The blocks are random bytes (every bit pattern is
// a valid BC block), so nothing is special-cased. Level 0 is 24 x 24 (cubes) or 24 x 12 (a whole
// number of blocks, as WebGPU requires); the levels below (6 x 6, 3 x 3, 6 x 3, 3 x 1, 1 x 1) are
// partial blocks.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "compress/dds.h"
#include "gpu/gpu_test_fixture.h"

namespace specula::compress {
namespace {

using gpu::TextureFormat;

class DdsGpu : public gpu::testing::GpuTest {};

TextureFormat device_format(DdsFormat f, bool srgb) {
  switch (f) {
    case DdsFormat::Bc1: return srgb ? TextureFormat::Bc1RgbaUnormSrgb : TextureFormat::Bc1RgbaUnorm;
    case DdsFormat::Bc3: return srgb ? TextureFormat::Bc3RgbaUnormSrgb : TextureFormat::Bc3RgbaUnorm;
    case DdsFormat::Bc4: return TextureFormat::Bc4RUnorm;
    case DdsFormat::Bc5: return TextureFormat::Bc5RgUnorm;
    case DdsFormat::Bc7: return srgb ? TextureFormat::Bc7RgbaUnormSrgb : TextureFormat::Bc7RgbaUnorm;
    case DdsFormat::Rgba8: return srgb ? TextureFormat::RGBA8UnormSrgb : TextureFormat::RGBA8Unorm;
  }
  return TextureFormat::Undefined;
}

int mip_count(int width, int height) {
  int levels = 1;
  while ((width | height) >> levels) ++levels;
  return levels;
}

DdsTexture random_texture(DdsFormat format, bool srgb, int width, int height, int layers, bool cube, uint32_t seed) {
  DdsTexture t{.format = format, .srgb = srgb, .width = width, .height = height,
               .mip_levels = mip_count(width, height), .layers = layers, .cube = cube};
  std::mt19937 rng(seed);
  for (int layer = 0; layer < layers; ++layer)
    for (int mip = 0; mip < t.mip_levels; ++mip) {
      std::vector<uint8_t> bytes(surface_bytes(format, t.mip_width(mip), t.mip_height(mip)));
      for (uint8_t& b : bytes) b = uint8_t(rng());
      t.surfaces.push_back(std::move(bytes));
    }
  return t;
}

TEST_F(DdsGpu, EveryLevelAndFaceComesBackBlockForBlockAndTheFileUnchanged) {
  struct Case {
    DdsFormat format;
    bool srgb;
    int layers;
    bool cube;
  };
  for (const Case c : {Case{DdsFormat::Bc1, true, 6, true}, Case{DdsFormat::Bc3, false, 6, true},
                       Case{DdsFormat::Bc4, false, 2, false}, Case{DdsFormat::Bc5, false, 6, true},
                       Case{DdsFormat::Bc7, true, 6, true}, Case{DdsFormat::Bc7, false, 3, false},
                       Case{DdsFormat::Rgba8, false, 1, false}}) {
    SCOPED_TRACE(std::string(dds_format_name(c.format)));
    const std::vector<uint8_t> file = encode_dds(random_texture(c.format, c.srgb, 24, c.cube ? 24 : 12, c.layers, c.cube, 5));
    const DdsTexture read = decode_dds(file, "original.dds");
    gpu::Texture texture = device.create_texture(
        {.label = "dds round trip", .size = {uint32_t(read.width), uint32_t(read.height), uint32_t(read.layers)},
         .mip_level_count = uint32_t(read.mip_levels), .format = device_format(read.format, read.srgb),
         .usage = gpu::TextureUsage::TextureBinding | gpu::TextureUsage::CopyDst | gpu::TextureUsage::CopySrc});
    for (int layer = 0; layer < read.layers; ++layer)
      for (int mip = 0; mip < read.mip_levels; ++mip) {
        const std::vector<uint8_t>& s = read.surface(layer, mip);
        queue.write_texture({.texture = texture, .mip_level = uint32_t(mip), .origin = {0, 0, uint32_t(layer)}},
                            std::as_bytes(std::span(s)), {},
                            {uint32_t(read.mip_width(mip)), uint32_t(read.mip_height(mip)), 1});
      }
    DdsTexture back = read;
    for (int layer = 0; layer < read.layers; ++layer)
      for (int mip = 0; mip < read.mip_levels; ++mip) {
        const std::vector<std::byte> bytes = queue.read_texture(texture, uint32_t(mip), uint32_t(layer));
        std::vector<uint8_t>& s = back.surface(layer, mip);
        ASSERT_EQ(bytes.size(), s.size()) << "layer " << layer << " mip " << mip;
        std::memcpy(s.data(), bytes.data(), s.size());
        EXPECT_EQ(s, read.surface(layer, mip)) << "layer " << layer << " mip " << mip;
      }
    EXPECT_EQ(encode_dds(back), file);
  }
}

}  // namespace
}  // namespace specula::compress
