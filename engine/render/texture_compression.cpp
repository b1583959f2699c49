#include "render/texture_compression.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>

#include "compress/texture_cache.h"
#include "core/cache_folder.h"
#include "render/gpu_assets.h"

namespace specula::render {

namespace {

compress::Quality quality_of(scene::TextureQuality q) {
  switch (q) {
    case scene::TextureQuality::Fast: return compress::Quality::Fast;
    case scene::TextureQuality::Normal: return compress::Quality::Normal;
    case scene::TextureQuality::Best: return compress::Quality::Best;
  }
  return compress::Quality::Normal;
}

}  // namespace

std::filesystem::path default_texture_cache() {
  if (const char* folder = std::getenv("SPECULA_TEXTURE_CACHE"); folder && *folder) return folder;
  return user_cache_folder("textures");
}

std::vector<std::optional<compress::TextureRole>> sampled_image_roles(const scene::ImportedScene& asset) {
  std::vector<std::optional<compress::TextureRole>> roles(asset.images.size());
  const auto mark = [&](const scene::TextureRef& ref, compress::TextureRole role) {
    if (!ref.present()) return;
    const int image = asset.textures[size_t(ref.texture)].image;
    if (image < 0) return;
    auto& r = roles[size_t(image)];
    // Alpha read by any material that uses the image decides: it must then be kept.
    if (!r || role == compress::TextureRole::ColourWithAlpha) r = role;
  };
  for (const scene::Material& m : asset.materials) {
    mark(m.base_color_texture, m.alpha_mode == scene::AlphaMode::Opaque ? compress::TextureRole::Colour
                                                                         : compress::TextureRole::ColourWithAlpha);
    mark(m.emissive_texture, compress::TextureRole::Colour);
  }
  return roles;
}

std::optional<compress::TextureRequest> texture_request(const scene::TextureSettings& s) {
  compress::TextureRequest r{.psnr_db = s.psnr_db, .quality = quality_of(s.quality)};
  switch (s.compression) {
    case scene::TextureCompression::None: return std::nullopt;
    case scene::TextureCompression::Auto: break;
    case scene::TextureCompression::Bc1: r.format = compress::Format::Bc1; break;
    case scene::TextureCompression::Bc3: r.format = compress::Format::Bc3; break;
    case scene::TextureCompression::Bc4: r.format = compress::Format::Bc4; break;
    case scene::TextureCompression::Bc5: r.format = compress::Format::Bc5; break;
    case scene::TextureCompression::Bc7: r.format = compress::Format::Bc7; break;
  }
  return r;
}

std::vector<compress::Rgba8Image> rgba8_mips(const scene::ImportedImage& image) {
  std::vector<compress::Rgba8Image> mips;
  for (const scene::MipLevel& level : image.mips) {
    compress::Rgba8Image m;
    m.width = level.width;
    m.height = level.height;
    m.texels = rgba8_texels(level, image.format);
    mips.push_back(std::move(m));
  }
  return mips;
}

TextureCompressor::TextureCompressor(TextureCompressionOptions options)
    : options_(std::move(options)), request_(texture_request(options_.settings)) {}

TextureCompressor::Result TextureCompressor::encode_or_read(const std::vector<compress::Rgba8Image>& mips,
                                                            compress::TextureRole role,
                                                            compress::EncoderCalls& calls) const {
  const uint64_t key = compress::texture_cache_key(mips, role, *request_);
  const std::optional<compress::TextureCache> cache =
      options_.cache_folder.empty() ? std::nullopt : std::optional(compress::TextureCache(options_.cache_folder));
  // A cached encoding is used only if every level has the size its format gives the level.
  const auto fits = [&](const compress::EncodedTexture& t) {
    for (size_t l = 0; t.format && l < mips.size(); ++l)
      if (t.levels[l].size() != compress::compressed_size(*t.format, mips[l].width, mips[l].height)) return false;
    return true;
  };
  if (cache)
    if (auto hit = cache->read(key, mips.size()); hit && fits(*hit)) return {std::move(*hit), Source::Cached};
  Result r{compress::encode_texture(mips, role, *request_, &calls), Source::Encoded};
  if (cache) cache->write(key, r.texture);
  return r;
}

void TextureCompressor::count(const Result& r, const std::string& name) {
  if (r.source == Source::Cached) ++stats_.cache_hits;
  if (r.source == Source::Encoded) ++stats_.textures_encoded;
  if (r.texture.format) stats_.lowest_psnr_db = std::min(stats_.lowest_psnr_db, r.texture.psnr_db);
  if (!r.texture.format) {
    ++stats_.kept_uncompressed;
    if (!r.texture.note.empty()) stats_.notes.push_back(fmt::format("{}: {}", name, r.texture.note));
  }
}

std::map<int, compress::EncodedTexture> TextureCompressor::compress(const scene::ImportedScene& asset) {
  std::map<int, compress::EncodedTexture> out;
  if (!request_) return out;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::optional<compress::TextureRole>> roles = sampled_image_roles(asset);
  std::vector<int> images;
  for (size_t i = 0; i < roles.size(); ++i)
    if (roles[i] && !asset.images[i].mips.empty()) images.push_back(int(i));
  std::vector<Result> results(images.size());
  compress::EncoderCalls calls;
  // One task per texture; compress_image splits each further into block rows.
  tbb::parallel_for(size_t(0), images.size(), [&](size_t k) {
    results[k] = encode_or_read(rgba8_mips(asset.images[size_t(images[k])]), *roles[size_t(images[k])], calls);
  });
  for (size_t k = 0; k < images.size(); ++k) {
    count(results[k], fmt::format("{}: texture \"{}\"", asset.source, asset.images[size_t(images[k])].name));
    out.emplace(images[k], std::move(results[k].texture));
  }
  stats_.blocks_encoded += calls.blocks.load();
  stats_.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

compress::EncodedTexture TextureCompressor::compress_chain(const std::vector<compress::Rgba8Image>& mips,
                                                           compress::TextureRole role, const std::string& name) {
  if (!request_ || mips.empty()) return {.psnr_db = std::numeric_limits<double>::infinity()};
  const auto start = std::chrono::steady_clock::now();
  compress::EncoderCalls calls;
  Result r = encode_or_read(mips, role, calls);
  count(r, name);
  stats_.blocks_encoded += calls.blocks.load();
  stats_.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return std::move(r.texture);
}

}  // namespace specula::render
