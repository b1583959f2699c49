#include "render/shader_variant.h"

namespace specula::render {
namespace {

// lit.frag's constant ids.
constexpr uint32_t kMaterialFeaturesId = 0, kLightCountId = 1, kProjectorCountId = 2;

}  // namespace

uint32_t material_features(const MaterialUniforms& u) {
  uint32_t f = 0;
  if (u.flags.x != 0.0f) f |= kBaseColorTexture;
  if (u.emissive_uv_transform_s.w != 0.0f) f |= kEmissiveTexture;
  if (u.metallic_roughness_uv_transform_s.w != 0.0f) f |= kMetallicRoughnessTexture;
  if (u.occlusion_uv_transform_s.w != 0.0f) f |= kOcclusionTexture;
  if (u.normal_uv_transform_s.w != 0.0f) f |= kNormalTexture;
  if (u.flags.z >= 0.0f) f |= kAlphaMask;
  return f;
}

uint32_t ShaderVariant::key() const {
  if (!specialized) return 0;
  // 1 bit specialized, 6 feature bits, 5 bits of lights (0..16), 3 of projectors (0..4), 1 dynamic.
  return 1u | material_features << 1 | lights << (1 + kMaterialFeatureBits) | projectors << (6 + kMaterialFeatureBits) |
         (dynamic_features ? 1u : 0u) << (9 + kMaterialFeatureBits);
}

FrameVariant frame_variant(const frame::FrameData& frame, bool enabled, bool dynamic_features) {
  return {.enabled = enabled, .dynamic_features = dynamic_features, .lights = uint32_t(frame.lights.size()), .projectors = uint32_t(frame.projectors.size())};
}

std::vector<gpu::SpecializationConstant> specialization_constants(const ShaderVariant& v, frame::FaceCulling culling) {
  if (!v.specialized) return {};
  if (v.dynamic_features) return {{kLightCountId, int32_t(v.lights)}, {kProjectorCountId, int32_t(v.projectors)}};
  const uint32_t features = v.material_features | (culling.cull_back ? 0u : kDoubleSidedFeature);
  return {{kMaterialFeaturesId, int32_t(features)}, {kLightCountId, int32_t(v.lights)},
          {kProjectorCountId, int32_t(v.projectors)}};
}

}  // namespace specula::render
