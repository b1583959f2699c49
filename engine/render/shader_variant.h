#pragma once
// Shader variants of the forward surface shader: one pipeline per material feature set and frame
// light and projector counts, with those folded in as specialization constants
// (shaders/forward/lit.frag's MATERIAL_FEATURES, LIGHT_COUNT, PROJECTOR_COUNT). On llvmpipe an
// untaken uniform branch still runs, masked, and a loop over a uniform count runs its body once
// more: the uber-shader pays every texture tap of every feature any material could have. A
// variant compiles out what its materials lack and unrolls the loops over the frame's lights.
// Unspecialized (RenderOptions::shader_variants off) the shader reads the same choices from the
// uniforms: the two compute the same images (docs/rendering.md). Batched passes draw many
// materials with one pipeline, so theirs take the frame's counts but read the features per draw.
#include <cstdint>
#include <vector>

#include "frame/face_culling.h"
#include "frame/frame_data.h"
#include "gpu/pipeline.h"
#include "render/frame_uniforms.h"

namespace specula::render {

// lit.frag's FEATURE_* bits, as a material's uniforms (pack_material_uniforms) describe it.
enum MaterialFeature : uint32_t {
  kBaseColorTexture = 1u << 0,
  kEmissiveTexture = 1u << 1,
  kMetallicRoughnessTexture = 1u << 2,
  kOcclusionTexture = 1u << 3,
  kNormalTexture = 1u << 4,
  kAlphaMask = 1u << 5,
};
inline constexpr uint32_t kMaterialFeatureBits = 6;
// lit.frag's FEATURE_DOUBLE_SIDED: taken from the face-culling variant (a double-sided material is
// the one whose back faces are not culled), so it is no part of the material's key.
inline constexpr uint32_t kDoubleSidedFeature = 1u << kMaterialFeatureBits;

// What lit.frag would decide from these uniforms at run time.
uint32_t material_features(const MaterialUniforms& uniforms);

// The variant of one surface pipeline.
struct ShaderVariant {
  bool specialized = false;        // false: no constants; the shader reads everything from uniforms
  uint32_t material_features = 0;  // MaterialFeature bits (< 1 << kMaterialFeatureBits)
  bool dynamic_features = false;   // true: the features are read from each draw's material (batched)
  uint32_t lights = 0;             // the frame's light count (<= kMaxLights)
  uint32_t projectors = 0;         // and projector count (<= kMaxProjectors)

  // Distinct for distinct variants; 0 is the unspecialized one.
  uint32_t key() const;
  friend bool operator==(const ShaderVariant&, const ShaderVariant&) = default;
};

// What every surface pipeline of a frame specializes for: the frame's counts, or nothing (`enabled` false).
struct FrameVariant {
  bool enabled = false;
  bool dynamic_features = false;  // batched passes: one pipeline for every material of the batch
  uint32_t lights = 0, projectors = 0;

  // The variant drawing a material with `features` in this frame.
  ShaderVariant of(uint32_t features) const {
    if (!enabled) return {};
    if (dynamic_features) return {.specialized = true, .dynamic_features = true, .lights = lights, .projectors = projectors};
    return {.specialized = true, .material_features = features, .lights = lights, .projectors = projectors};
  }
};
FrameVariant frame_variant(const frame::FrameData& frame, bool enabled, bool dynamic_features);

// lit.frag's specialization constants for `variant` drawn with `culling` (none when unspecialized).
std::vector<gpu::SpecializationConstant> specialization_constants(const ShaderVariant& variant, frame::FaceCulling culling);

}  // namespace specula::render
