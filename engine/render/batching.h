#pragma once
// How a frame's draws are batched (docs/atlases.md). Every strategy draws the same pixels; they
// differ in how much state the GPU layer changes between draws:
//   none    scene order, one material bind group per material, one draw per item
//   sorted  the same, sorted by pass, pipeline, material, depth (sort_key.h)
//   atlas   base-colour textures in atlas pages (texture_atlas.h), every material's constants in
//           one storage buffer, one bind group per page; the draws of a page become one
//           multi-draw-indirect call (instanced where consecutive draws share a mesh range)
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace specula::gpu { struct Features; }

namespace specula::render {

enum class Batching { None, Sorted, Atlas };

// "none" / "sorted" / "atlas"; throws std::invalid_argument for anything else.
Batching parse_batching(std::string_view text);
std::string_view to_string(Batching batching);

// A bindless strategy (every texture in one descriptor array, indexed per draw from the
// instance's material) is not built: the default device (lavapipe, Mesa 22.3) offers none of
// what it needs, and it could not be tested. What it needs, by Vulkan's feature names, in that
// order: descriptorIndexing, runtimeDescriptorArray (an array sized by the scene),
// shaderSampledImageArrayDynamicIndexing and shaderSampledImageArrayNonUniformIndexing (the
// index differs between the instances of one draw). Returns those `features` lacks.
std::vector<std::string> bindless_lacks(const gpu::Features& features);
// The one line `--batching bindless` fails with on adapter `adapter` of `features`.
std::string bindless_refusal(const std::string& adapter, const gpu::Features& features);

// How a pass binds what a material reads.
enum class MaterialBinding {
  PerMaterial,  // set 1 is the material's own bind group (material_cache.h)
  Atlas,        // set 1 is the page's bind group (batch_buffers.h), draws batched
};

// The atlas pages (atlas/page_composer.h): a gutter of `gutter` texels (0 or a power of two)
// around each texture, and with `clamp_lod` only the levels that gutter keeps exact.
struct AtlasSettings {
  uint32_t gutter = 16;
  bool clamp_lod = true;
  uint32_t max_page_side = 4096;
  friend bool operator==(const AtlasSettings&, const AtlasSettings&) = default;
};

}  // namespace specula::render
