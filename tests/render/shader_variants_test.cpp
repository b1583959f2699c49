// Shader variants against the uber-shader (RenderOptions::shader_variants off): the same frame of
// every scene that uses a feature lit.frag specializes (normal, metallic-roughness, emissive and
// base-colour textures, alpha mask, lights, projectors, probes read by sharp, glossy and blended
// mirrors; occlusion textures and double-sided materials on an edited frame) renders byte for byte the same; the pipelines a frame makes
// are one per feature set its materials have, with the features read from the scene's materials
// (not from the renderer's uniforms).
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <tuple>

#include "frame/scene_frames.h"
#include "gpu/gpu_test_fixture.h"
#include "render/forward_renderer.h"
#include "render_test_support.h"

namespace specula::render {
namespace {

constexpr uint32_t kWidth = 128, kHeight = 72;

class RenderShaderVariants : public gpu::testing::GpuTest {
 protected:
  frame::FrameData load(const char* scene) {
    return frame::load_frame(testing::source_path(std::string("scenes/") + scene), {.width = kWidth, .height = kHeight});
  }
};

// The features a material has, from the scene's description of it.
uint32_t features_of(const scene::Material& m) {
  return (m.base_color_texture.present() ? kBaseColorTexture : 0u) | (m.emissive_texture.present() ? kEmissiveTexture : 0u) |
         (m.metallic_roughness_texture.present() ? kMetallicRoughnessTexture : 0u) |
         (m.occlusion_texture.present() ? kOcclusionTexture : 0u) | (m.normal_texture.present() ? kNormalTexture : 0u) |
         (m.alpha_mode == scene::AlphaMode::Mask ? kAlphaMask : 0u);
}

size_t differing_bytes(const RenderedFrame& a, const RenderedFrame& b) {
  size_t n = 0;
  for (size_t i = 0; i < std::min(a.rgba.size(), b.rgba.size()); ++i) n += a.rgba[i] != b.rgba[i];
  return n;
}

class RenderShaderVariantsScene : public RenderShaderVariants, public ::testing::WithParamInterface<const char*> {};

TEST_P(RenderShaderVariantsScene, ImagesEqualTheUberShadersByteForByte) {
  const frame::FrameData frame = load(GetParam());
  ForwardRenderer specialized(device, queue), uber(device, queue);
  const RenderedFrame on = specialized.render(frame, {.shader_variants = true});
  const RenderedFrame off = uber.render(frame, {.shader_variants = false});
  ASSERT_EQ(on.rgba.size(), size_t(kWidth) * kHeight * 4);
  EXPECT_EQ(differing_bytes(on, off), 0u) << GetParam();
  // Variants were really used: more pipelines than the uber-shader's face-culling variants, or
  // at least specialized ones.
  bool any_specialized = false;
  for (const SurfaceVariant& v : specialized.surface_variants()) any_specialized |= v.variant.specialized;
  EXPECT_TRUE(any_specialized);
  for (const SurfaceVariant& v : uber.surface_variants()) EXPECT_FALSE(v.variant.specialized) << v.pipelines;
  std::printf("%s: %u pipelines specialized, %u not\n", GetParam(), on.stats.surface_pipelines, off.stats.surface_pipelines);
}

INSTANTIATE_TEST_SUITE_P(Scenes, RenderShaderVariantsScene,
                         ::testing::Values("normal-maps.json", "metal-rough.json", "emissive.json", "lamps.json",
                                           "projector.json", "probe-blend.json", "glossy.json", "many-materials.json"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           name = name.substr(0, name.find('.'));
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// No bundled scene has an occlusion texture or a double-sided material: some of many-materials'
// textured materials get their base-colour image as occlusion (with an ambient term for it to
// darken), some become double-sided, and variants still draw what the uber-shader draws. The
// edit must change the image, or the comparison would not reach those paths.
TEST_F(RenderShaderVariants, OcclusionTexturesAndDoubleSidedMaterialsDrawAsTheUberShaderDoes) {
  const frame::FrameData original = load("many-materials.json");
  frame::FrameData frame = original;
  frame.ambient = glm::vec3(0.5f);
  size_t occluded = 0, double_sided = 0;
  for (size_t i = 0; i < frame.draws.size(); ++i) {
    scene::Material& m = frame.draws[i].material;
    if (m.base_color_texture.present() && i % 2 == 0) {
      m.occlusion_texture = m.base_color_texture;
      ++occluded;
    }
    if (i % 3 == 0 && !m.double_sided) {
      m.double_sided = true;
      ++double_sided;
    }
  }
  ASSERT_GT(occluded, 0u);
  ASSERT_GT(double_sided, 0u);
  ForwardRenderer specialized(device, queue), uber(device, queue), plain(device, queue);
  const RenderedFrame on = specialized.render(frame, {.shader_variants = true});
  EXPECT_EQ(differing_bytes(on, uber.render(frame, {.shader_variants = false})), 0u);
  frame::FrameData lit_only = original;
  lit_only.ambient = frame.ambient;
  EXPECT_GT(differing_bytes(on, plain.render(lit_only, {.shader_variants = true})), 0u) << "the edit changed nothing";
  bool occlusion_variant = false, double_sided_variant = false;
  for (const SurfaceVariant& v : specialized.surface_variants()) {
    occlusion_variant |= (v.variant.material_features & kOcclusionTexture) != 0;
    double_sided_variant |= v.variant.specialized && !v.culling.cull_back;
  }
  EXPECT_TRUE(occlusion_variant && double_sided_variant);
}

// Batched (atlas) passes draw every material of a batch with one pipeline: it takes the frame's
// light and projector counts and reads the features from the material table, and draws the same
// image as the uber-shader.
TEST_F(RenderShaderVariants, BatchedPassesTakeTheFramesCountsAndDrawTheSameImage) {
  for (const char* scene : {"many-materials.json", "gallery.json"}) {
    const frame::FrameData frame = load(scene);
    RenderOptions on{.shader_variants = true}, off{.shader_variants = false};
    apply_batching(Batching::Atlas, on);
    apply_batching(Batching::Atlas, off);
    ForwardRenderer specialized(device, queue), uber(device, queue);
    const RenderedFrame a = specialized.render(frame, on);
    EXPECT_EQ(differing_bytes(a, uber.render(frame, off)), 0u) << scene;
    size_t batched = 0;
    for (const SurfaceVariant& v : specialized.surface_variants()) {
      if (v.pipelines.find("batched") == std::string::npos) continue;
      ++batched;
      EXPECT_TRUE(v.variant.specialized && v.variant.dynamic_features) << scene << ": " << v.pipelines;
      EXPECT_EQ(v.variant.lights, frame.lights.size()) << scene;
      EXPECT_EQ(v.variant.projectors, frame.projectors.size()) << scene;
    }
    EXPECT_GT(batched, 0u) << scene;
  }
}

// The camera's lit pipelines are exactly one per (feature set, face culling) of the frame's
// non-mirror items, each specialized for the frame's light and projector counts; with variants
// off, one per face culling, none specialized.
TEST_F(RenderShaderVariants, PipelinesAreThoseOfTheFeatureSetsTheFrameDraws) {
  for (const char* scene : {"normal-maps.json"}) {
    const frame::FrameData frame = load(scene);
    std::set<std::pair<uint32_t, uint32_t>> expected;  // (features, culling index)
    std::set<uint32_t> cullings;
    for (const frame::DrawItem& item : frame.draws) {
      if (item.is_mirror()) continue;
      expected.insert({features_of(item.material), frame::face_culling(item).index()});
      cullings.insert(frame::face_culling(item).index());
    }
    std::set<uint32_t> feature_sets;
    for (const auto& e : expected) feature_sets.insert(e.first);
    ASSERT_GE(feature_sets.size(), 2u) << scene << ": needs two kinds of material to mean something";

    ForwardRenderer renderer(device, queue);
    const uint32_t first_frame_pipelines = renderer.render(frame, {.shader_variants = true}).stats.surface_pipelines;
    std::set<std::pair<uint32_t, uint32_t>> made;
    size_t lit = 0;
    for (const SurfaceVariant& v : renderer.surface_variants()) {
      if (v.pipelines != "camera lit") continue;
      ++lit;
      EXPECT_TRUE(v.variant.specialized);
      EXPECT_EQ(v.variant.lights, frame.lights.size());
      EXPECT_EQ(v.variant.projectors, frame.projectors.size());
      made.insert({v.variant.material_features, v.culling.index()});
    }
    EXPECT_EQ(made, expected) << scene;
    EXPECT_EQ(lit, expected.size()) << scene;
    // A second frame makes nothing new.
    EXPECT_EQ(renderer.render(frame, {.shader_variants = true}).stats.surface_pipelines, first_frame_pipelines);

    ForwardRenderer uber(device, queue);
    uber.render(frame, {.shader_variants = false});
    std::set<uint32_t> uber_cullings;
    for (const SurfaceVariant& v : uber.surface_variants()) {
      if (v.pipelines != "camera lit") continue;
      EXPECT_FALSE(v.variant.specialized);
      uber_cullings.insert(v.culling.index());
    }
    EXPECT_EQ(uber_cullings, cullings) << scene;
  }
}

// A frame whose light count changes gets a new variant for it once; going back reuses the first.
TEST_F(RenderShaderVariants, ALightCountChangeMakesOneNewVariantOnce) {
  frame::FrameData frame = load("lamps.json");
  ASSERT_GE(frame.lights.size(), 2u);
  ForwardRenderer renderer(device, queue), uber(device, queue);
  const uint32_t all = renderer.render(frame, {}).stats.surface_pipelines;
  frame::FrameData fewer = frame;
  fewer.lights.pop_back();
  const RenderedFrame one_less = renderer.render(fewer, {});
  EXPECT_GT(one_less.stats.surface_pipelines, all);
  EXPECT_EQ(differing_bytes(one_less, uber.render(fewer, {.shader_variants = false})), 0u);
  EXPECT_EQ(renderer.render(frame, {}).stats.surface_pipelines, one_less.stats.surface_pipelines);
  EXPECT_EQ(renderer.render(fewer, {}).stats.surface_pipelines, one_less.stats.surface_pipelines);
}

}  // namespace
}  // namespace specula::render
