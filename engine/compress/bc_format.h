#pragma once
// The block formats this module encodes (S3TC / BC1-BC5 and BC7, see docs/compression.md) and the three
// quality levels every encoder offers. A block covers 4x4 texels.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace specula::compress {

enum class Format {
  Bc1,  // RGB 5:6:5 endpoints + 2-bit indices; 1-bit (punch-through) alpha in three-colour blocks
  Bc3,  // BC1's colour block (always four-colour) + a BC4 block for alpha
  Bc4,  // one channel: two 8-bit endpoints + 3-bit indices
  Bc5,  // two BC4 blocks: red and green
  Bc7,  // RGBA, eight modes (bc7_tables.h); our encoder writes modes 1, 5 and 6 (bc7_encoder.h)
};

enum class Quality { Fast, Normal, Best };

constexpr int kBlockSide = 4;
constexpr int kBlockTexels = 16;

constexpr size_t block_bytes(Format f) { return f == Format::Bc1 || f == Format::Bc4 ? 8 : 16; }
// How many channels of the RGBA texels a format stores (and its PSNR counts): BC4 R, BC5 RG, BC1/BC3/BC7 RGB (+A).
constexpr int colour_channels(Format f) { return f == Format::Bc4 ? 1 : f == Format::Bc5 ? 2 : 3; }

std::string_view format_name(Format f);    // "bc1", "bc3", "bc4", "bc5", "bc7"
std::string_view quality_name(Quality q);  // "fast", "normal", "best"
std::optional<Format> parse_format(std::string_view name);
std::optional<Quality> parse_quality(std::string_view name);

// Blocks needed to cover `texels` texels along one axis (partial edge blocks included).
constexpr int blocks_along(int texels) { return (texels + kBlockSide - 1) / kBlockSide; }
constexpr size_t compressed_size(Format f, int width, int height) {
  return size_t(blocks_along(width)) * size_t(blocks_along(height)) * block_bytes(f);
}

}  // namespace specula::compress
