// Batched rendering with textures in atlas pages (MaterialBinding::Atlas, docs/atlases.md),
// tested where atlases are known to fail: mip levels that read across tile borders, repeat and
// mirrored repeat inside a tile (u up to 6), non-power-of-two textures, alpha-masked cut-outs.
// The reference is the same frame drawn with each texture on its own (the sampler's hardware
// addressing and mip selection), compared by OpenImageIO.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "gpu/gpu_test_fixture.h"
#include "render/scene_session.h"
#include "render_test_support.h"

namespace specula::render {
namespace {

// The issue's bound for an atlas frame against separate textures.
constexpr double kMinAtlasPsnrDb = 45.0;

OIIO::ImageBuf image_of(const RenderedFrame& f) {
  OIIO::ImageBuf buf(OIIO::ImageSpec(int(f.width), int(f.height), 4, OIIO::TypeDesc::UINT8), (void*)f.rgba.data());
  OIIO::ImageBuf copy;
  copy.copy(buf);
  return copy;
}

// PSNR of the RGB of two frames (alpha is 1 everywhere in both).
double psnr_db(const RenderedFrame& a, const RenderedFrame& b) {
  const OIIO::ImageBuf ia = image_of(a), ib = image_of(b);
  OIIO::ROI rgb = ia.roi();
  rgb.chbegin = 0, rgb.chend = 3;
  const auto cr = OIIO::ImageBufAlgo::compare(ia, ib, 0.0f, 0.0f, rgb);
  return cr.rms_error > 0 ? 20.0 * std::log10(1.0 / cr.rms_error) : 200.0;
}

RenderOptions batching(Batching b, uint32_t gutter = AtlasSettings{}.gutter, bool clamp_lod = true) {
  RenderOptions o;
  apply_batching(b, o);
  o.atlas.gutter = gutter;
  o.atlas.clamp_lod = clamp_lod;
  return o;
}

class RenderAtlas : public gpu::testing::GpuTest {
 protected:
  // Sorted with separate textures, then atlas, on fresh sessions of the same scene.
  std::pair<RenderedFrame, RenderedFrame> separate_and_atlas(const std::filesystem::path& scene, uint32_t w, uint32_t h,
                                                             uint32_t gutter = AtlasSettings{}.gutter, bool clamp_lod = true) {
    SceneSession separate(device, queue, scene, {.width = w, .height = h});
    SceneSession atlas(device, queue, scene, {.width = w, .height = h});
    return {separate.render(0, batching(Batching::Sorted)), atlas.render(0, batching(Batching::Atlas, gutter, clamp_lod))};
  }
};

TEST_F(RenderAtlas, GalleryMatchesSeparateTextures) {
  const auto [separate, atlas] = separate_and_atlas(testing::source_path("scenes/gallery.json"), 960, 540);
  const double psnr = psnr_db(separate, atlas);
  std::printf("gallery.json: atlas against separate textures %.2f dB, %u pages\n", psnr, atlas.stats.atlas_pages);
  EXPECT_GE(psnr, kMinAtlasPsnrDb);
  EXPECT_LT(atlas.stats.drawn, separate.stats.drawn);
  EXPECT_EQ(atlas.stats.triangles, separate.stats.triangles);
}

TEST_F(RenderAtlas, ManyMaterialsMatchesSeparateTextures) {
  const auto [separate, atlas] = separate_and_atlas(testing::source_path("scenes/many-materials.json"), 960, 540);
  const double psnr = psnr_db(separate, atlas);
  std::printf("many-materials.json: atlas against separate textures %.2f dB, %u pages, %.1f MiB\n", psnr,
              atlas.stats.atlas_pages, double(atlas.stats.atlas_bytes) / (1 << 20));
  EXPECT_GE(psnr, kMinAtlasPsnrDb);
}

// BoxTextured mirrors its texture in u up to u = 6 and clamps v; its image is 211 x 211, so every
// level past 0 has a size that is not half the previous one. Seen close, every face is there.
TEST_F(RenderAtlas, MirroredRepeatUpToSixAndOddSizesMatch) {
  const std::filesystem::path scene = std::filesystem::path(::testing::TempDir()) / "atlas_box.json";
  std::ofstream(scene) << R"({"version": 1,
    "assets": {"gltf": {"box": "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf",
                        "transform": "/usr/share/assimp/models/glTF2/textureTransform/TextureTransformTest.gltf"}},
    "settings": {"ambient": [0.5, 0.5, 0.5], "camera": "camera"},
    "entities": [
      {"name": "box", "transform": {"translation": [-0.5, 0, 0], "rotation": [0, 0.3826834, 0, 0.9238795]}, "mesh": {"asset": "box"}},
      {"name": "transform", "transform": {"translation": [0.9, 0, -0.5], "scale": 0.35}, "mesh": {"asset": "transform"}},
      {"name": "sun", "transform": {"rotation": [-0.5, 0, 0, 0.8660254]}, "light": {"type": "directional", "intensity": 2}},
      {"name": "camera", "transform": {"translation": [0, 0.8, 2.2], "rotation": [-0.2588190, 0, 0, 0.9659258]},
       "camera": {"fov_y_degrees": 55, "near": 0.1, "far": 100}}]})";
  const auto [separate, atlas] = separate_and_atlas(scene, 640, 360);
  const double psnr = psnr_db(separate, atlas);
  std::printf("BoxTextured + TextureTransformTest: atlas against separate textures %.2f dB\n", psnr);
  EXPECT_GE(psnr, kMinAtlasPsnrDb);
}

// TextureTransformTest's sampler has no mipmaps (minFilter LINEAR): however far away, a separate
// texture reads level 0, so its thin arrows alias but stay black. The atlas must not fade them
// toward the texture's mean as it does for mipmapped textures past the page's levels.
TEST_F(RenderAtlas, SamplersWithoutMipmapsStayAtLevelZeroFarAway) {
  const std::filesystem::path scene = std::filesystem::path(::testing::TempDir()) / "atlas_far.json";
  std::ofstream(scene) << R"({"version": 1,
    "assets": {"gltf": {"transform": "/usr/share/assimp/models/glTF2/textureTransform/TextureTransformTest.gltf"}},
    "settings": {"ambient": [0.8, 0.8, 0.8], "camera": "camera"},
    "entities": [
      {"name": "transform", "mesh": {"asset": "transform"}},
      {"name": "camera", "transform": {"translation": [0, 0, 45]}, "camera": {"fov_y_degrees": 40, "near": 0.1, "far": 100}}]})";
  const auto [separate, atlas] = separate_and_atlas(scene, 320, 180);
  const double psnr = psnr_db(separate, atlas);
  std::printf("TextureTransformTest far away: atlas against separate textures %.2f dB\n", psnr);
  EXPECT_GE(psnr, kMinAtlasPsnrDb);
}

// Far away (a small image), objects sample levels >= 1. Without a gutter and with the whole
// chain those levels mix neighbouring tiles; with the default gutter and the chain stopped where
// it stays exact they do not, and what is left is the approximation of the levels past it.
TEST_F(RenderAtlas, BleedingWithoutGutterIsGoneWithGutterAndLodClamp) {
  const std::filesystem::path scene = testing::source_path("scenes/many-materials.json");
  const auto [separate, bleeding] = separate_and_atlas(scene, 480, 270, 0, false);
  SceneSession guarded_session(device, queue, scene, {.width = 480, .height = 270});
  const RenderedFrame guarded = guarded_session.render(0, batching(Batching::Atlas));
  const double bleed_psnr = psnr_db(separate, bleeding), guarded_psnr = psnr_db(separate, guarded);
  std::printf("many-materials.json at 480x270: no gutter, whole chain %.2f dB; gutter %u, clamped %.2f dB\n", bleed_psnr,
              AtlasSettings{}.gutter, guarded_psnr);
  EXPECT_GE(guarded_psnr, 40.0);
  EXPECT_LT(bleed_psnr, guarded_psnr - 6.0) << "levels past 0 should have read other tiles without a gutter";
}

// What batching is for: on 1,000 objects with 100 textured materials, every pass of the frame
// (the probe's faces too) changes bind groups at least 10 times less often and draws at least 5
// times fewer calls than scene order. Counts, not times: times are benchmarks (profile --compare).
TEST_F(RenderAtlas, BatchingCutsBindGroupChangesAndDrawCalls) {
  const std::filesystem::path scene = testing::source_path("scenes/many-materials.json");
  SceneSession none_session(device, queue, scene, {.width = 240, .height = 136});
  SceneSession atlas_session(device, queue, scene, {.width = 240, .height = 136});
  RenderOptions none = batching(Batching::None), atlas = batching(Batching::Atlas);
  none.read_back = atlas.read_back = false;
  const RenderedFrame n = none_session.render(0, none), a = atlas_session.render(0, atlas);
  auto sum = [](const RenderedFrame& f, auto member) {
    uint64_t total = 0;
    for (const gpu::PassReport& p : f.passes) total += p.counters.*member;
    return total;
  };
  const uint64_t n_groups = sum(n, &gpu::PassCounters::bind_group_binds), a_groups = sum(a, &gpu::PassCounters::bind_group_binds);
  const uint64_t n_draws = sum(n, &gpu::PassCounters::draw_calls), a_draws = sum(a, &gpu::PassCounters::draw_calls);
  std::printf("many-materials.json: bind groups %llu -> %llu, draw calls %llu -> %llu, %zu passes\n",
              (unsigned long long)n_groups, (unsigned long long)a_groups, (unsigned long long)n_draws,
              (unsigned long long)a_draws, a.passes.size());
  EXPECT_GE(n.stats.draw_items, 1000u);
  EXPECT_GE(n_groups, 10 * a_groups);
  EXPECT_GE(n_draws, 5 * a_draws);
  EXPECT_EQ(sum(n, &gpu::PassCounters::triangles), sum(a, &gpu::PassCounters::triangles));
}

}  // namespace
}  // namespace specula::render
