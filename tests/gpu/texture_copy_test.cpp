// CommandEncoder::copy_texture_to_texture: the copied region read back against the bytes
// uploaded to the source (and the destination's other texels against their own upload), for a
// region of one mip level and a range of layers; then each rule the copy validates.
#include <cstdint>
#include <random>
#include <vector>

#include "gpu_test_fixture.h"

namespace specula::gpu::testing {
namespace {

constexpr uint32_t kTexelBytes = 4;  // RGBA8Unorm

class TextureCopyTest : public GpuTest {
 protected:
  Texture make(const char* label, Extent3d size, uint32_t levels, TextureUsage usage) {
    return device.create_texture({.label = label, .size = size, .mip_level_count = levels, .format = TextureFormat::RGBA8Unorm,
                                  .usage = usage});
  }
  // Random bytes uploaded to one level of every layer; returned as uploaded (layer-major rows).
  std::vector<uint8_t> fill(const Texture& t, uint32_t level, uint32_t seed) {
    const uint32_t w = std::max(1u, t.width() >> level), h = std::max(1u, t.height() >> level);
    std::vector<uint8_t> bytes(size_t(w) * h * t.layer_count() * kTexelBytes);
    std::mt19937 random(seed);
    for (uint8_t& b : bytes) b = uint8_t(random());
    queue.write_texture({.texture = t, .mip_level = level}, std::as_bytes(std::span(bytes)), {}, {w, h, t.layer_count()});
    return bytes;
  }
  template <typename F>
  void expect_error(ErrorKind kind, const char* fragment, F&& f) {
    try {
      f();
      ADD_FAILURE() << "expected " << to_string(kind);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), kind) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
};

TEST_F(TextureCopyTest, ARegionOfOneLevelAndSomeLayersArrivesByteForByte) {
  const Texture src = make("copy source", {16, 8, 3}, 3, TextureUsage::CopySrc | TextureUsage::CopyDst);
  const Texture dst = make("copy destination", {8, 8, 4}, 2, TextureUsage::CopySrc | TextureUsage::CopyDst);
  const std::vector<uint8_t> source = fill(src, 1, 1);  // level 1: 8 x 4 x 3
  const std::vector<uint8_t> before = fill(dst, 0, 2);  // level 0: 8 x 8 x 4
  // Source level 1, texels (2..6, 1..3) of layers 1..2, to destination level 0 at (1, 4), layers 2..3.
  const Origin3d from{2, 1, 1}, to{1, 4, 2};
  const Extent3d size{5, 3, 2};
  CommandEncoder encoder = device.create_command_encoder({.label = "texture copy"});
  encoder.copy_texture_to_texture({.texture = src, .mip_level = 1, .origin = from}, {.texture = dst, .origin = to}, size);
  queue.submit(encoder.finish());
  const std::vector<std::byte> after = queue.read_texture(dst, 0, 0, 4);
  ASSERT_EQ(after.size(), before.size());
  size_t copied = 0;
  for (uint32_t layer = 0; layer < 4; ++layer)
    for (uint32_t y = 0; y < 8; ++y)
      for (uint32_t x = 0; x < 8; ++x) {
        const bool inside = layer >= to.z && layer < to.z + size.depth_or_array_layers && x >= to.x && x < to.x + size.width &&
                            y >= to.y && y < to.y + size.height;
        const size_t at = ((size_t(layer) * 8 + y) * 8 + x) * kTexelBytes;
        size_t want = at;
        const std::vector<uint8_t>* expected = &before;
        if (inside) {
          const uint32_t sl = layer - to.z + from.z, sx = x - to.x + from.x, sy = y - to.y + from.y;
          want = ((size_t(sl) * 4 + sy) * 8 + sx) * kTexelBytes;
          expected = &source;
          ++copied;
        }
        for (uint32_t c = 0; c < kTexelBytes; ++c)
          ASSERT_EQ(uint8_t(after[at + c]), (*expected)[want + c]) << "layer " << layer << " texel " << x << "," << y;
      }
  EXPECT_EQ(copied, size_t(size.width) * size.height * size.depth_or_array_layers);
}

TEST_F(TextureCopyTest, CopiesAreValidatedAsWebGpuDoes) {
  const Texture src = make("source", {8, 8, 2}, 2, TextureUsage::CopySrc | TextureUsage::CopyDst);
  const Texture sampled = make("sampled only", {8, 8, 2}, 1, TextureUsage::TextureBinding);
  const Texture other_format = device.create_texture(
      {.label = "float", .size = {8, 8}, .format = TextureFormat::RGBA16Float, .usage = TextureUsage::CopyDst});
  CommandEncoder encoder = device.create_command_encoder({.label = "copies"});
  expect_error(ErrorKind::MissingUsage, "'sampled only' lacks usage CopySrc",
               [&] { encoder.copy_texture_to_texture({.texture = sampled}, {.texture = src}, {8, 8, 1}); });
  expect_error(ErrorKind::MissingUsage, "'sampled only' lacks usage CopyDst",
               [&] { encoder.copy_texture_to_texture({.texture = src}, {.texture = sampled}, {8, 8, 1}); });
  expect_error(ErrorKind::InvalidDescriptor, "a copy needs one format",
               [&] { encoder.copy_texture_to_texture({.texture = src}, {.texture = other_format}, {8, 8, 1}); });
  expect_error(ErrorKind::OutOfBounds, "exceeds mip 1 of 'source'",
               [&] { encoder.copy_texture_to_texture({.texture = src, .mip_level = 1}, {.texture = src}, {8, 8, 1}); });
  expect_error(ErrorKind::OutOfBounds, "mip level 2 does not exist",
               [&] { encoder.copy_texture_to_texture({.texture = src, .mip_level = 2}, {.texture = src}, {1, 1, 1}); });
  expect_error(ErrorKind::InvalidDescriptor, "subresources of 'source' overlap", [&] {
    encoder.copy_texture_to_texture({.texture = src}, {.texture = src, .origin = {4, 4, 0}}, {4, 4, 1});
  });
  // Another layer of the same level, and another level of the same texture, do not overlap.
  encoder.copy_texture_to_texture({.texture = src}, {.texture = src, .origin = {0, 0, 1}}, {8, 8, 1});
  encoder.copy_texture_to_texture({.texture = src}, {.texture = src, .mip_level = 1}, {4, 4, 2});
  queue.submit(encoder.finish());
}

}  // namespace
}  // namespace specula::gpu::testing
