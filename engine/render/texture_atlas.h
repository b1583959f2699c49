#pragma once
// The base-colour textures of a frame's materials in atlas pages (docs/atlases.md): one tile per
// distinct (image, wrap modes), its mip chain from the image's own levels and its gutter filled
// as its sampler continues the image (atlas/page_composer.h). Batched passes sample a tile with
// the wrap done in the shader inside the tile rectangle (shaders/forward/batch.glsl) and one
// clamp-to-edge sampler per filter mode. Rebuilt only when the set of textures or the settings
// change, so a steady scene builds it once. When the scene compresses its textures, each page is
// compressed too: tiles sit on the gutter's grid (16 texels by default) or, for a smaller gutter,
// the 4x4 block grid (ComposeOptions::block_align), so at level 0 (and with the default gutter at
// levels 0-2) no 4x4 block holds texels of two tiles (docs/compression.md says what happens past them).
#include <glm/glm.hpp>

#include <compare>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "atlas/page_composer.h"
#include "gpu/device.h"
#include "gpu/queue.h"
#include "render/batching.h"
#include "render/texture_compression.h"
#include "scene/gltf_scene.h"

namespace specula::render {

// A texture as a tile sees it: which image of which asset, and how it wraps.
struct AtlasTexture {
  const scene::ImportedScene* asset = nullptr;
  int image = -1;
  scene::Wrap wrap_u = scene::Wrap::Repeat, wrap_v = scene::Wrap::Repeat;
  friend auto operator<=>(const AtlasTexture&, const AtlasTexture&) = default;
};

struct AtlasTile {
  uint32_t page = 0;
  glm::vec4 rect{0.0f, 0.0f, 1.0f, 1.0f};  // the texture's level-0 texels in page uv: xy origin, zw extent
};

class TextureAtlas {
 public:
  // `compression`: the pages are block-compressed as the scene's textures setting asks
  // (texture_compression.h), each page with its levels as one chain.
  TextureAtlas(const gpu::Device& device, gpu::Queue& queue, TextureCompressionOptions compression = {});

  // Pages for every texture of `textures` (duplicates allowed); remade only when that set or the
  // settings differ from the last call. Returns whether it remade them.
  bool prepare(std::span<const AtlasTexture> textures, const AtlasSettings& settings, const std::string& where);
  // The tile of a texture given to the last prepare().
  const AtlasTile& tile(const AtlasTexture& texture) const;
  size_t page_count() const { return pages_.size(); }
  const gpu::TextureView& page(size_t index) const { return page_views_[index]; }
  uint32_t level_count() const { return level_count_; }
  uint64_t bytes() const { return bytes_; }  // every level of every page (block bytes when compressed)
  const TextureCompressionStats& compression_stats() const { return compressor_.stats(); }
  // What the same textures take as separate textures: every level of each, RGBA8.
  uint64_t texture_bytes() const { return texture_bytes_; }
  // Bumped by every rebuild: bind groups over the pages are stale when it changed.
  uint64_t generation() const { return generation_; }

 private:
  compress::EncodedTexture compress_page(const atlas::ComposedPage& page, uint32_t level_count, const std::string& name);

  const gpu::Device& device_;
  gpu::Queue& queue_;
  TextureCompressor compressor_;
  AtlasSettings settings_;
  std::map<AtlasTexture, AtlasTile> tiles_;
  std::vector<gpu::Texture> pages_;
  std::vector<gpu::TextureView> page_views_;
  uint32_t level_count_ = 1;
  uint64_t bytes_ = 0;
  uint64_t texture_bytes_ = 0;
  uint64_t generation_ = 0;
};

}  // namespace specula::render
