#pragma once
// The base-colour textures of a frame's materials in atlas pages (docs/atlases.md): one tile per
// distinct (image, wrap modes), its mip chain from the image's own levels and its gutter filled
// as its sampler continues the image (atlas/page_composer.h). Batched passes sample a tile with
// the wrap done in the shader inside the tile rectangle (shaders/forward/batch.glsl) and one
// clamp-to-edge sampler per filter mode. Built once by MaxRects (atlas.md); textures added later
// (a newly loaded object, a material's texture changed) go into live pages (atlas/live_pages.h):
// the skyline packer places each without moving a tile, and only its tile's texels are uploaded,
// into a live page with room or a new one. The pages are rebuilt when a texture leaves the set,
// the settings change or the pages are compressed. When the scene compresses its textures, each
// page is compressed too: tiles sit on the gutter's grid (16 texels by default) or, for a smaller
// gutter, the 4x4 block grid (ComposeOptions::block_align), so at level 0 (and with the default
// gutter at levels 0-2) no 4x4 block holds texels of two tiles (docs/compression.md says what
// happens past them).
#include <glm/glm.hpp>

#include <compare>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "atlas/live_pages.h"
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

  // Pages for every texture of `textures` (duplicates allowed). Textures new since the last call
  // join live pages, the rest stays where it is (uploading nothing); the pages are remade only
  // when a texture left the set, the settings changed, the pages are compressed or a new texture
  // does not fit a live page. Returns whether any tile or page changed.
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
  // Bumped by every change: bind groups over the pages and tile rectangles are stale when it changed.
  uint64_t generation() const { return generation_; }
  uint64_t rebuilds() const { return rebuilds_; }  // every page made anew (the first build included)

 private:
  compress::EncodedTexture compress_page(const atlas::ComposedPage& page, uint32_t level_count, const std::string& name);
  // `added` (none in tiles_ yet) into the live pages; false, changing nothing, when one does not
  // fit a live page or live pages would not have the pages' level count.
  bool add_live(std::span<const AtlasTexture> added);
  // A new page's texture, all its levels uploaded (`levels[L]`: level L's texels, or blocks).
  void add_page(uint32_t side, std::span<const std::vector<uint8_t>> levels, gpu::TextureFormat format);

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
  uint64_t rebuilds_ = 0;
  std::optional<atlas::LivePages> live_;  // made at the first texture added after a build
  uint32_t live_first_page_ = 0;          // live page p is page live_first_page_ + p
};

}  // namespace specula::render
