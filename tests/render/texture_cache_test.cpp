// The on-disk cache of encoded textures (render/texture_compression.h, compress/texture_cache.h):
// a second load of the same asset reads files and runs no block encoder (counted), a corrupt or
// truncated cache file is ignored, recompressed and rewritten, and what comes back from the cache
// is block for block what the encoders made.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "compress/mip_chain.h"
#include "compress/texture_cache.h"
#include "render/texture_compression.h"
#include "support/files.h"

namespace specula::render {
namespace {

// An asset with one base-colour image (sRGB, its mip chain) used by one opaque material.
scene::ImportedScene textured_asset(int side) {
  compress::Rgba8Image image(side, side);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      uint8_t* t = image.at(x, y);
      t[0] = uint8_t(x * 255 / side), t[1] = uint8_t((x ^ y) * 7), t[2] = uint8_t(y * 255 / side), t[3] = 255;
    }
  scene::ImportedScene asset;
  asset.source = "built-in test asset";
  scene::ImportedImage& im = asset.images.emplace_back();
  im.name = "gradient";
  im.color_space = scene::ColorSpace::Srgb;
  for (const compress::Rgba8Image& level : compress::mip_chain(image, true))
    im.mips.push_back({.width = level.width, .height = level.height, .rgba8 = level.texels});
  asset.textures.push_back({.image = 0});
  scene::Material m;
  m.base_color_texture.texture = 0;
  asset.materials.push_back(m);
  return asset;
}

std::filesystem::path fresh_folder(const std::string& name) {
  const auto dir = test_support::scratch_path("texture-cache-" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TextureCompressionOptions bc1_into(const std::filesystem::path& folder) {
  return {.settings = {.compression = scene::TextureCompression::Bc1}, .cache_folder = folder};
}

std::vector<std::filesystem::path> cache_files(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder)) files.push_back(e.path());
  return files;
}

TEST(TextureCache, SecondLoadReadsTheFileAndEncodesNothing) {
  const auto folder = fresh_folder("second_load");
  const scene::ImportedScene asset = textured_asset(64);
  TextureCompressor first(bc1_into(folder));
  const auto encoded = first.compress(asset);
  ASSERT_EQ(encoded.size(), 1u);
  ASSERT_TRUE(encoded.at(0).format.has_value());
  EXPECT_EQ(first.stats().textures_encoded, 1u);
  EXPECT_GT(first.stats().blocks_encoded, 0u);
  ASSERT_EQ(cache_files(folder).size(), 1u);

  TextureCompressor second(bc1_into(folder));  // a new load: nothing shared but the folder
  const auto cached = second.compress(asset);
  EXPECT_EQ(second.stats().blocks_encoded, 0u);
  EXPECT_EQ(second.stats().textures_encoded, 0u);
  EXPECT_EQ(second.stats().cache_hits, 1u);
  ASSERT_EQ(cached.size(), 1u);
  EXPECT_EQ(cached.at(0).format, encoded.at(0).format);
  EXPECT_EQ(cached.at(0).levels, encoded.at(0).levels);

  // Another request is another file: the cache never answers for a different encoding.
  TextureCompressor other({.settings = {.compression = scene::TextureCompression::Bc3}, .cache_folder = folder});
  other.compress(asset);
  EXPECT_GT(other.stats().blocks_encoded, 0u);
  EXPECT_EQ(cache_files(folder).size(), 2u);
}

TEST(TextureCache, ACorruptFileIsRecompressedAndRewritten) {
  const auto folder = fresh_folder("corrupt");
  const scene::ImportedScene asset = textured_asset(32);
  TextureCompressor first(bc1_into(folder));
  const auto encoded = first.compress(asset);
  const std::filesystem::path file = cache_files(folder).at(0);
  const auto size = std::filesystem::file_size(file);
  for (const bool truncate : {false, true}) {
    SCOPED_TRACE(truncate ? "truncated" : "one byte flipped");
    if (truncate) {
      std::filesystem::resize_file(file, size / 2);
    } else {
      std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(std::streamoff(size / 2));
      const char flipped = char(0x5a);
      f.write(&flipped, 1);
    }
    TextureCompressor again(bc1_into(folder));
    const auto redone = again.compress(asset);
    EXPECT_EQ(again.stats().cache_hits, 0u);
    EXPECT_EQ(again.stats().textures_encoded, 1u);
    EXPECT_GT(again.stats().blocks_encoded, 0u);
    EXPECT_EQ(redone.at(0).levels, encoded.at(0).levels);
    EXPECT_EQ(std::filesystem::file_size(file), size);  // rewritten whole
    TextureCompressor after(bc1_into(folder));
    after.compress(asset);
    EXPECT_EQ(after.stats().cache_hits, 1u);
  }
}

TEST(TextureCache, NothingIsEncodedOrWrittenWhenCompressionIsNone) {
  const auto folder = fresh_folder("none");
  TextureCompressor none({.cache_folder = folder});
  EXPECT_TRUE(none.compress(textured_asset(16)).empty());
  EXPECT_FALSE(std::filesystem::exists(folder));
}

}  // namespace
}  // namespace specula::render
