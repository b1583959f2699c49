// The primitive state of each face-culling variant (render/surface_pipelines.h): back faces are
// culled for single-sided materials only, and a mirrored mesh reverses the pass's front face,
// whichever winding the pass starts from (counter-clockwise for the camera, clockwise for cube
// faces and the front paraboloid half).
#include <gtest/gtest.h>

#include <set>
#include <variant>

#include "render/frame_uniforms.h"
#include "render/surface_pipelines.h"

namespace specula::render {
namespace {

using gpu::CullMode;
using gpu::FrontFace;

TEST(RenderSurfacePipelines, VariantsCullSingleSidedBackFacesAndMirrorTheWinding) {
  for (FrontFace pass : {FrontFace::Ccw, FrontFace::Cw}) {
    const FrontFace reversed = pass == FrontFace::Ccw ? FrontFace::Cw : FrontFace::Ccw;
    const gpu::PrimitiveState plain = face_culling_state({.cull_back = true, .mirrored = false}, pass);
    EXPECT_EQ(plain.cull_mode, CullMode::Back);
    EXPECT_EQ(plain.front_face, pass);
    const gpu::PrimitiveState mirrored = face_culling_state({.cull_back = true, .mirrored = true}, pass);
    EXPECT_EQ(mirrored.cull_mode, CullMode::Back);
    EXPECT_EQ(mirrored.front_face, reversed);
    const gpu::PrimitiveState both_sides = face_culling_state({.cull_back = false, .mirrored = true}, pass);
    EXPECT_EQ(both_sides.cull_mode, CullMode::None);
    EXPECT_EQ(both_sides.front_face, reversed);  // gl_FrontFacing still tells the shader which side
  }
}

// Every variant a frame can ask for has its own key (the pipeline cache's), and the unspecialized
// one none of theirs.
TEST(RenderShaderVariant, KeysAreDistinct) {
  std::set<uint32_t> keys = {ShaderVariant{}.key()};
  size_t variants = 1;
  for (uint32_t f = 0; f < (1u << kMaterialFeatureBits); ++f)
    for (uint32_t lights = 0; lights <= kMaxLights; ++lights)
      for (uint32_t projectors = 0; projectors <= kMaxProjectors; ++projectors, ++variants)
        keys.insert(ShaderVariant{.specialized = true, .material_features = f, .lights = lights, .projectors = projectors}.key());
  // Batched variants (features read per draw) apart from every per-material one.
  for (uint32_t lights = 0; lights <= kMaxLights; ++lights)
    for (uint32_t projectors = 0; projectors <= kMaxProjectors; ++projectors, ++variants)
      keys.insert(ShaderVariant{.specialized = true, .dynamic_features = true, .lights = lights, .projectors = projectors}.key());
  EXPECT_EQ(keys.size(), variants);
}

// The constants lit.frag reads: ids 0..2, double-sided from the face culling (not culling back
// faces), nothing at all for the unspecialized variant.
TEST(RenderShaderVariant, ConstantsCarryFeaturesCountsAndDoubleSidedness) {
  EXPECT_TRUE(specialization_constants({}, {}).empty());
  const ShaderVariant v{.specialized = true, .material_features = kNormalTexture | kAlphaMask, .lights = 3, .projectors = 1};
  for (bool cull_back : {true, false}) {
    const std::vector<gpu::SpecializationConstant> c = specialization_constants(v, {.cull_back = cull_back});
    ASSERT_EQ(c.size(), 3u);
    EXPECT_EQ(c[0].id, 0u);
    EXPECT_EQ(std::get<int32_t>(c[0].value), int32_t(16 | 32 | (cull_back ? 0 : 64)));  // lit.frag's FEATURE_* values
    EXPECT_EQ(c[1].id, 1u);
    EXPECT_EQ(std::get<int32_t>(c[1].value), 3);
    EXPECT_EQ(c[2].id, 2u);
    EXPECT_EQ(std::get<int32_t>(c[2].value), 1);
  }
}

// A material's features as lit.frag would read its uniforms.
TEST(RenderShaderVariant, MaterialFeaturesFollowTheUniforms) {
  MaterialUniforms u;
  EXPECT_EQ(material_features(u), 0u);
  u.flags.x = 1.0f;
  u.flags.z = 0.5f;
  u.normal_uv_transform_s.w = 1.0f;
  EXPECT_EQ(material_features(u), uint32_t(kBaseColorTexture | kAlphaMask | kNormalTexture));
  u = MaterialUniforms{};
  u.emissive_uv_transform_s.w = 1.0f;
  u.metallic_roughness_uv_transform_s.w = 1.0f;
  u.occlusion_uv_transform_s.w = 1.0f;
  EXPECT_EQ(material_features(u), uint32_t(kEmissiveTexture | kMetallicRoughnessTexture | kOcclusionTexture));
}

}  // namespace
}  // namespace specula::render
