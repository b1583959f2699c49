#pragma once
// Prepare's block compression of glTF textures (docs/compression.md, "In the engine"): when an
// asset is first prepared, every image the renderer samples (base colour, emissive) is encoded
// in parallel (oneTBB), every level of the import's mip chain, as the scene's `textures` setting
// asks, or read from the on-disk cache where an earlier load encoded it.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compress/texture_encoding.h"
#include "scene/gltf_scene.h"
#include "scene/texture_settings.h"

namespace specula::render {

struct TextureCompressionOptions {
  scene::TextureSettings settings;
  std::filesystem::path cache_folder;  // empty: nothing cached
};

struct TextureCompressionStats {
  uint64_t blocks_encoded = 0;     // block encoder calls (auto counts every candidate it tried)
  uint32_t textures_encoded = 0;   // textures that went through the encoders
  uint32_t cache_hits = 0;         // textures read from the cache instead
  uint32_t kept_uncompressed = 0;  // textures no allowed format stores (within the budget), or not whole 4x4 blocks
  double ms = 0.0;                 // wall time of the encoding and cache reads
  double lowest_psnr_db = 0.0;     // of the textures stored compressed (infinity: none was)
  std::vector<std::string> notes;  // one line per texture kept uncompressed, naming it
};

// $SPECULA_TEXTURE_CACHE when set (tests), else user_cache_folder("textures").
std::filesystem::path default_texture_cache();

// What each image of the asset is for (compress::TextureRole), from the materials that use it;
// nullopt for images the renderer never samples (only base colour and emissive are sampled).
std::vector<std::optional<compress::TextureRole>> sampled_image_roles(const scene::ImportedScene& asset);

// The scene's setting as an encoding request; nullopt for TextureCompression::None.
std::optional<compress::TextureRequest> texture_request(const scene::TextureSettings& settings);

// The 8-bit mip chain of an imported image, as the encoders read it.
std::vector<compress::Rgba8Image> rgba8_mips(const scene::ImportedImage& image);

class TextureCompressor {
 public:
  explicit TextureCompressor(TextureCompressionOptions options);

  bool enabled() const { return request_.has_value(); }
  const TextureCompressionOptions& options() const { return options_; }
  // The encoding of each sampled image of `asset`, by image index (nothing when disabled).
  std::map<int, compress::EncodedTexture> compress(const scene::ImportedScene& asset);
  // One mip chain (an atlas page's levels), cached like the images; `name` for its log line.
  // Disabled: uncompressed.
  compress::EncodedTexture compress_chain(const std::vector<compress::Rgba8Image>& mips, compress::TextureRole role,
                                          const std::string& name);
  const TextureCompressionStats& stats() const { return stats_; }

 private:
  enum class Source { Encoded, Cached };
  struct Result {
    compress::EncodedTexture texture;
    Source source = Source::Encoded;
  };
  // Thread-safe: reads and writes only its own cache file; `calls` is atomic.
  Result encode_or_read(const std::vector<compress::Rgba8Image>& mips, compress::TextureRole role,
                        compress::EncoderCalls& calls) const;
  void count(const Result& result, const std::string& name);

  TextureCompressionOptions options_;
  std::optional<compress::TextureRequest> request_;
  TextureCompressionStats stats_{.lowest_psnr_db = std::numeric_limits<double>::infinity()};
};

}  // namespace specula::render
