#pragma once
// Dynamic reflection probes on the GPU: the probe textures of every mapping, and the compute pass
// that makes any mapping from the probe's rendered cube (docs/mappings.md, docs/probes.md).
//
// A probe is rendered into a cube (RGBA16Float, 6 layers in Vulkan's face order +x,-x,+y,-y,+z,-z,
// linear radiance, full mip chain). Every other mapping is made from that cube by
// ProbeConverter::convert, then ProbeMipBuilder (probe_mips.h) rebuilds its mip chain.
//
// LOD rule of the conversion (shaders/probes/convert_cube.comp): a target texel of solid angle Ω_t
// reads the cube at λ = ½·log2(Ω_t / Ω_c), Ω_c = (2/N)²·m³ the solid angle of the level-0 cube texel
// in that direction (N the face size, m the largest |component| of the unit direction), trilinearly.
// A level-L cube texel covers 4^L level-0 texels, so λ is the level whose texels have the target
// texel's area: smaller targets prefilter instead of aliasing, larger ones (λ < 0) read level 0
// bilinearly. The rule is isotropic: where a target texel is long and thin (panorama poles, disc
// rims) its long side is under-filtered; Ω_t comes from central differences of envmap_inverse half
// a texel either side of the centre.
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "envmap/mapping.h"
#include "gpu/command_encoder.h"
#include "gpu/device.h"
#include "gpu/pipeline.h"
#include "gpu/sampler.h"
#include "gpu/texture.h"

namespace specula::render {

inline constexpr gpu::TextureFormat kProbeFormat = gpu::TextureFormat::RGBA16Float;

// Throws gpu::Error(InvalidDescriptor) naming the texture unless it is kProbeFormat with usage
// TextureBinding | StorageBinding: what a compute pass reading and writing a probe's levels needs.
// `work` names the pass in the message ("probe mips", "probe prefiltering").
void require_probe_compute_texture(const gpu::Texture& texture, std::string_view work);

// Mip levels of a full chain for a w×h image: floor(log2(max(w, h))) + 1.
uint32_t full_mip_count(uint32_t width, uint32_t height);

// The descriptor of a probe texture of `mapping`: envmap::layer_extent(mapping, size) per layer,
// envmap::layer_count(mapping) layers, kProbeFormat, full mip chain, usage
// TextureBinding | RenderAttachment | StorageBinding | CopySrc. Callers that upload (tests, baked
// probes) add CopyDst. Throws gpu::Error naming `label` for size < 1.
gpu::TextureDescriptor probe_texture_descriptor(envmap::Mapping mapping, int size, const std::string& label);
gpu::Texture create_probe_texture(const gpu::Device& device, envmap::Mapping mapping, int size, const std::string& label);
// Bytes of all layers and levels of such a texture.
uint64_t probe_texture_bytes(envmap::Mapping mapping, int size);

class ProbeConverter {
 public:
  explicit ProbeConverter(const gpu::Device& device);

  // Records one compute pass filling level 0 of every layer of `target` (a probe texture of
  // `mapping`) from `cube` (a probe texture of mapping cube, its mip chain built): for each texel
  // centre uv of layer L, d_map = envmap_inverse(mapping, L, uv), d_world = world_from_map · d_map,
  // radiance = the cube sampled seamlessly along d_world at the LOD rule above; alpha is 1. Texels
  // whose centre lies outside a disc map's disc (envmap::is_disc_map: hemispherical, spherical,
  // dual-paraboloid) are a gutter with alpha 0: the radiance just past the rim (dual-paraboloid:
  // its formula continued into the other half; the sphere maps: the rim point), so that bilinear
  // lookups at the rim do not read black. Hemispherical probes pass the camera's world-from-eye
  // rotation (and are converted again when it turns); the others pass identity. Levels 1.. of
  // `target` are left alone: build them with ProbeMipBuilder. Throws gpu::Error naming the
  // texture's label when a texture does not fit (format, layers, size, usage, cube == target).
  void convert(gpu::CommandEncoder& encoder, const gpu::Texture& cube, const gpu::Texture& target,
               envmap::Mapping mapping, const glm::mat3& world_from_map);

 private:
  gpu::Device device_;
  gpu::BindGroupLayout layout_;
  gpu::ComputePipeline pipeline_;
  gpu::Sampler sampler_;  // trilinear, clamp (cube views filter seamlessly across faces anyway)
};

}  // namespace specula::render
