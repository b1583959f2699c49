#pragma once
// How a frame's draws are batched (docs/atlases.md). Every strategy draws the same pixels; they
// differ in how much state the GPU layer changes between draws:
//   none    scene order, one material bind group per material, one draw per item
//   sorted  the same, sorted by pass, pipeline, material, depth (sort_key.h)
//   atlas   base-colour textures in atlas pages (texture_atlas.h), every material's constants in
//           one storage buffer, one bind group per page; the draws of a page become one
//           multi-draw-indirect call (instanced where consecutive draws share a mesh range)
#include <cstdint>
#include <string_view>

namespace specula::render {

enum class Batching { None, Sorted, Atlas };

// "none" / "sorted" / "atlas"; throws std::invalid_argument for anything else.
Batching parse_batching(std::string_view text);
std::string_view to_string(Batching batching);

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
