// Frames with block-compressed textures against the same frames uncompressed (lavapipe, the
// validation layer on). The bound comes from the textures' own PSNR: the scene is lit by an
// ambient term of 1 alone, so a pixel of the textured face is exactly its filtered texel (sRGB
// decode, times 1, encode), and a filtered texel's error is a convex combination of texel errors,
// whose square is at most the combination of their squares. The frame's MSE is then at most the
// MSE of the texels it samples; those are weighted by screen coverage rather than the pooled
// levels' texel counts, for which the bound allows 3 dB (twice the MSE). Only pixels that show
// a surface are compared.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "gpu/gpu_test_fixture.h"
#include "render/scene_session.h"
#include "support/files.h"

namespace specula::render {
namespace {

constexpr double kCoverageSlackDb = 3.0;

// RGB PSNR of two frames over the pixels where the reference shows a surface (not the black
// background, whose pixels match trivially and would only dilute the error).
double surface_psnr_db(const RenderedFrame& reference, const RenderedFrame& other) {
  double squared = 0, samples = 0;
  for (size_t i = 0; i < reference.rgba.size(); i += 4) {
    const auto at = [](const RenderedFrame& f, size_t k) { return double(std::to_integer<int>(f.rgba[k])); };
    if (at(reference, i) + at(reference, i + 1) + at(reference, i + 2) == 0) continue;
    for (size_t c = 0; c < 3; ++c) {
      const double d = at(reference, i + c) - at(other, i + c);
      squared += d * d, samples += 1;
    }
  }
  return squared > 0 ? 10.0 * std::log10(255.0 * 255.0 * samples / squared) : 200.0;
}

// TextureTransformTest's planes (textures of 128 and 256 texels, so whole 4x4 blocks), lit by
// ambient 1 only; `textures` is the setting.
std::filesystem::path box_scene(const std::string& name, const std::string& textures) {
  const std::filesystem::path scene = test_support::scratch_path(name + ".json");
  std::ofstream(scene) << R"({"version": 1,
    "assets": {"gltf": {"planes": "/usr/share/assimp/models/glTF2/textureTransform/TextureTransformTest.gltf"}},
    "settings": {"ambient": [1, 1, 1], "camera": "camera")" << (textures.empty() ? "" : ", \"textures\": " + textures) << R"(},
    "entities": [
      {"name": "planes", "mesh": {"asset": "planes"}},
      {"name": "camera", "transform": {"translation": [0, 0, 2.3]}, "camera": {"fov_y_degrees": 60, "near": 0.1, "far": 10}}]})";
  return scene;
}

std::filesystem::path fresh_cache(const std::string& name) {
  const auto dir = test_support::scratch_path("compressed-frame-" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

class CompressedFrame : public gpu::testing::GpuTest {};

TEST_F(CompressedFrame, StaysWithinTheBoundTheTexturesPsnrGives) {
  const auto scene = box_scene("compressed_box", "");
  SceneSession plain(device, queue, scene, {.width = 320, .height = 180});
  const RenderedFrame reference = plain.render(0);
  for (const auto compression : {scene::TextureCompression::Bc1, scene::TextureCompression::Bc3}) {
    SceneSession compressed(device, queue, scene,
                            {.width = 320, .height = 180,
                             .texture_compression = scene::TextureSettings{.compression = compression},
                             .texture_cache = fresh_cache("bound")});
    const RenderedFrame frame = compressed.render(0);
    const TextureCompressionStats& stats = compressed.renderer().texture_compression();
    ASSERT_GE(stats.textures_encoded + stats.cache_hits, 2u);
    ASSERT_EQ(stats.kept_uncompressed, 0u);
    const double frame_psnr = surface_psnr_db(reference, frame);
    std::printf("TextureTransformTest, compression %d: texture %.2f dB, frame %.2f dB, %llu bytes against %llu\n",
                int(compression), stats.lowest_psnr_db, frame_psnr, (unsigned long long)frame.stats.texture_bytes,
                (unsigned long long)reference.stats.texture_bytes);
    EXPECT_GE(frame_psnr, stats.lowest_psnr_db - kCoverageSlackDb);
    EXPECT_LT(frame_psnr, 100.0);  // the compressed texture is what was drawn
    // BC1 stores 4 bits a texel, BC3 8, against RGBA8's 32 (partial blocks of the small levels add a little).
    const double bits = compression == scene::TextureCompression::Bc1 ? 4.0 : 8.0;
    EXPECT_NEAR(double(frame.stats.texture_bytes) / double(reference.stats.texture_bytes), bits / 32.0, 0.02);
  }
}

// Atlas pages (--batching atlas) are compressed as a whole, each page's levels one chain: the same
// bound, from the pages' PSNR, against the uncompressed atlas frame.
TEST_F(CompressedFrame, AtlasPagesStayWithinTheBoundTheirPsnrGives) {
  const auto scene = box_scene("compressed_atlas", "");
  RenderOptions atlas;
  apply_batching(Batching::Atlas, atlas);
  SceneSession plain(device, queue, scene, {.width = 320, .height = 180});
  const RenderedFrame reference = plain.render(0, atlas);
  SceneSession compressed(device, queue, scene,
                          {.width = 320, .height = 180,
                           .texture_compression = scene::TextureSettings{.compression = scene::TextureCompression::Bc3},
                           .texture_cache = fresh_cache("atlas")});
  const RenderedFrame frame = compressed.render(0, atlas);
  const TextureCompressionStats& stats = compressed.renderer().atlas_compression();
  ASSERT_EQ(stats.textures_encoded + stats.cache_hits, frame.stats.atlas_pages);
  ASSERT_EQ(stats.kept_uncompressed, 0u);
  const double frame_psnr = surface_psnr_db(reference, frame);
  std::printf("TextureTransformTest atlas, BC3 pages: pages %.2f dB, frame %.2f dB, %llu bytes against %llu\n",
              stats.lowest_psnr_db, frame_psnr, (unsigned long long)frame.stats.atlas_bytes,
              (unsigned long long)reference.stats.atlas_bytes);
  EXPECT_GE(frame_psnr, stats.lowest_psnr_db - kCoverageSlackDb);
  EXPECT_LT(frame_psnr, 100.0);
  EXPECT_NEAR(double(frame.stats.atlas_bytes) / double(reference.stats.atlas_bytes), 8.0 / 32.0, 0.02);
}

TEST_F(CompressedFrame, TheSceneFileSettingAppliesAndTheSessionSwitchesIt) {
  const auto scene = box_scene("auto_box", R"({"compression": "auto", "psnr_db": 20})");
  const auto cache = fresh_cache("switch");
  SceneSession session(device, queue, scene, {.width = 160, .height = 90, .texture_cache = cache});
  EXPECT_EQ(session.texture_compression().compression, scene::TextureCompression::Auto);
  const RenderedFrame compressed = session.render(0);
  const uint32_t textures = session.renderer().texture_compression().textures_encoded;
  EXPECT_GE(textures, 2u);
  EXPECT_EQ(session.renderer().texture_compression().kept_uncompressed, 0u);
  session.set_texture_compression({});
  const RenderedFrame plain = session.render(0);
  EXPECT_EQ(session.renderer().texture_compression().textures_encoded, 0u);
  // BC1 or BC3 (a texture with alpha): at most 8 bits a texel of RGBA8's 32.
  EXPECT_LE(double(compressed.stats.texture_bytes) / double(plain.stats.texture_bytes), 8.0 / 32.0 + 0.02);
  // Back to auto: the texture now comes from the cache.
  session.set_texture_compression({.compression = scene::TextureCompression::Auto, .psnr_db = 20});
  const RenderedFrame again = session.render(0);
  EXPECT_EQ(session.renderer().texture_compression().cache_hits, textures);
  EXPECT_EQ(session.renderer().texture_compression().blocks_encoded, 0u);
  EXPECT_EQ(again.rgba, compressed.rgba);
}

}  // namespace
}  // namespace specula::render
