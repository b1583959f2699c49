#pragma once
// DDS files with the DX10 header extension (Microsoft's "DDS" programming guide: DDS_HEADER,
// DDS_HEADER_DXT10): 2D textures with mip chains, arrays and cube maps, in BC1/BC3/BC4/BC5/BC7 or
// RGBA8. Writing is atomic; reading checks every field it relies on and names the file and byte.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "compress/bc_format.h"

namespace specula::compress {

enum class DdsFormat { Bc1, Bc3, Bc4, Bc5, Bc7, Rgba8 };

std::string_view dds_format_name(DdsFormat f);  // "bc1" ... "rgba8"
DdsFormat dds_format(Format f);
std::optional<Format> block_format(DdsFormat f);  // none for RGBA8
uint32_t dxgi_format(DdsFormat f, bool srgb);     // DXGI_FORMAT_* value
// Bytes of one width x height surface (blocks cover partial edges).
size_t surface_bytes(DdsFormat f, int width, int height);

struct DdsTexture {
  DdsFormat format = DdsFormat::Rgba8;
  bool srgb = false;  // the _SRGB variant of the DXGI format (BC4/BC5 have none)
  int width = 0, height = 0;
  int mip_levels = 1;
  int layers = 1;     // array layers; a cube map has 6 per cube (+X, -X, +Y, -Y, +Z, -Z)
  bool cube = false;  // layers is then a multiple of 6
  // Surfaces in file order: layer by layer, each layer's mips from the largest.
  std::vector<std::vector<uint8_t>> surfaces;

  int mip_width(int mip) const { return std::max(1, width >> mip); }
  int mip_height(int mip) const { return std::max(1, height >> mip); }
  std::vector<uint8_t>& surface(int layer, int mip) { return surfaces[size_t(layer) * size_t(mip_levels) + size_t(mip)]; }
  const std::vector<uint8_t>& surface(int layer, int mip) const {
    return surfaces[size_t(layer) * size_t(mip_levels) + size_t(mip)];
  }
};

// Which header describes the format. Dx10 (the default) holds every texture above. Legacy is the
// older FourCC / bit-mask pixel format (DXT1, DXT5, ATI1, ATI2, 32-bit RGBA masks): no arrays and
// no sRGB flag, but what readers that predate DX10 (OpenImageIO 2.4 for BC1, BC3, RGBA8) read.
// BC7 has no legacy FourCC: Legacy refuses it.
enum class DdsHeader { Dx10, Legacy };

// The whole file as bytes; throws std::invalid_argument if the texture is inconsistent (or, for
// Legacy, an array).
std::vector<uint8_t> encode_dds(const DdsTexture& texture, DdsHeader header = DdsHeader::Dx10);
// Parses a file's bytes, either header; `name` is used in InputError messages ("name: byte 84: ...").
DdsTexture decode_dds(std::span<const uint8_t> bytes, const std::string& name);

void write_dds(const std::filesystem::path& path, const DdsTexture& texture,
               DdsHeader header = DdsHeader::Dx10);  // atomic (temp + rename)
DdsTexture read_dds(const std::filesystem::path& path);

}  // namespace specula::compress
