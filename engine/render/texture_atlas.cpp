#include "render/texture_atlas.h"

#include <algorithm>
#include <stdexcept>

#include "atlas/page_composer.h"
#include "core/error.h"
#include "render/gpu_assets.h"

namespace specula::render {
namespace {

using namespace specula::gpu;

atlas::EdgeRule edge_rule(scene::Wrap wrap) {
  switch (wrap) {
    case scene::Wrap::Repeat: return atlas::EdgeRule::Repeat;
    case scene::Wrap::MirroredRepeat: return atlas::EdgeRule::Mirror;
    case scene::Wrap::ClampToEdge: return atlas::EdgeRule::Clamp;
  }
  return atlas::EdgeRule::Repeat;
}

}  // namespace

TextureAtlas::TextureAtlas(const Device& device, Queue& queue, TextureCompressionOptions compression)
    : device_(device), queue_(queue), compressor_(std::move(compression)) {}

bool TextureAtlas::prepare(std::span<const AtlasTexture> textures, const AtlasSettings& settings, const std::string& where) {
  std::vector<AtlasTexture> wanted(textures.begin(), textures.end());
  std::sort(wanted.begin(), wanted.end());
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
  const bool same_set = !pages_.empty() && wanted.size() == tiles_.size() &&
                        std::equal(wanted.begin(), wanted.end(), tiles_.begin(),
                                   [](const AtlasTexture& a, const auto& entry) { return a == entry.first; });
  if (same_set && settings == settings_) return false;

  // Each texture's levels as 8-bit texels (kept alive until the pages are composed).
  std::vector<std::vector<std::vector<uint8_t>>> texels(wanted.size());
  std::vector<atlas::TileSource> sources(wanted.size());
  for (size_t i = 0; i < wanted.size(); ++i) {
    const scene::ImportedImage& image = wanted[i].asset->images[size_t(wanted[i].image)];
    for (const scene::MipLevel& level : image.mips) {
      texels[i].push_back(rgba8_texels(level, image.format));
      sources[i].levels.push_back({uint32_t(level.width), uint32_t(level.height), texels[i].back()});
    }
    sources[i].wrap_u = edge_rule(wanted[i].wrap_u);
    sources[i].wrap_v = edge_rule(wanted[i].wrap_v);
  }
  if (sources.empty()) {  // no textured material: one white page, so that set 1 always has one
    static const std::vector<uint8_t> white(4 * 4 * 4, 255);
    sources.push_back({.levels = {{4, 4, white}}});
  }
  const uint32_t max_side = std::min(settings.max_page_side, device_.limits().max_texture_dimension_2d);
  atlas::ComposedAtlas composed;
  try {
    composed = atlas::compose_atlas(sources, {.gutter = settings.gutter, .clamp_lod = settings.clamp_lod, .max_side = max_side,
                                              .block_align = compressor_.enabled()});
  } catch (const atlas::PackError& e) {
    throw InputError(where, std::string("texture atlas: ") + e.what());
  }

  pages_.clear();
  page_views_.clear();
  bytes_ = 0;
  for (size_t p = 0; p < composed.pages.size(); ++p) {
    const atlas::ComposedPage& page = composed.pages[p];
    const compress::EncodedTexture encoded = compress_page(page, composed.level_count, "atlas page " + std::to_string(p));
    const TextureFormat format =
        encoded.format ? block_texture_format(*encoded.format, true) : TextureFormat::RGBA8UnormSrgb;
    Texture t = device_.create_texture({.label = "atlas page " + std::to_string(p), .size = {page.side, page.side},
                                        .mip_level_count = composed.level_count, .format = format,
                                        .usage = TextureUsage::TextureBinding | TextureUsage::CopyDst});
    for (uint32_t l = 0; l < composed.level_count; ++l) {
      const uint32_t side = std::max(1u, page.side >> l);
      const std::vector<uint8_t>& data = encoded.format ? encoded.levels[l] : page.levels[l];
      queue_.write_texture({.texture = t, .mip_level = l}, std::as_bytes(std::span(data)), {}, {side, side, 1});
      bytes_ += data.size();
    }
    page_views_.push_back(t.create_view());
    pages_.push_back(std::move(t));
  }
  tiles_.clear();
  texture_bytes_ = 0;
  for (size_t i = 0; i < wanted.size(); ++i) {
    for (const std::vector<uint8_t>& level : texels[i]) texture_bytes_ += level.size();
    const atlas::Placement& at = composed.placements[i];
    const float side = float(composed.pages[at.page].side);
    const atlas::Rgba8Level& l0 = sources[i].levels[0];
    tiles_[wanted[i]] = {at.page, glm::vec4(float(at.x) / side, float(at.y) / side, float(l0.width) / side,
                                            float(l0.height) / side)};
  }
  level_count_ = composed.level_count;
  settings_ = settings;
  ++generation_;
  return true;
}

compress::EncodedTexture TextureAtlas::compress_page(const atlas::ComposedPage& page, uint32_t level_count,
                                                    const std::string& name) {
  if (!compressor_.enabled()) return {};
  std::vector<compress::Rgba8Image> mips;
  for (uint32_t l = 0; l < level_count; ++l) {
    compress::Rgba8Image m;
    m.width = m.height = int(std::max(1u, page.side >> l));
    m.texels = page.levels[l];
    mips.push_back(std::move(m));
  }
  // Alpha is read where the batched shader cuts out or blends; keep it wherever a page has any.
  bool opaque = true;
  for (size_t i = 3; i < mips[0].texels.size() && opaque; i += 4) opaque = mips[0].texels[i] == 255;
  return compressor_.compress_chain(mips, opaque ? compress::TextureRole::Colour : compress::TextureRole::ColourWithAlpha,
                                    name);
}

const AtlasTile& TextureAtlas::tile(const AtlasTexture& texture) const {
  const auto it = tiles_.find(texture);
  if (it == tiles_.end()) throw std::logic_error("texture atlas: a texture that prepare() was not given");
  return it->second;
}

}  // namespace specula::render
