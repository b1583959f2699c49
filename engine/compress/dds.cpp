#include "compress/dds.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"

namespace specula::compress {

namespace {

// DDS_HEADER (124 bytes after the 4-byte magic) and DDS_HEADER_DXT10 (20 bytes): offsets in the file.
constexpr size_t kMagicBytes = 4, kHeaderBytes = 124, kDx10Bytes = 20;
constexpr size_t kDataOffset = kMagicBytes + kHeaderBytes + kDx10Bytes;
constexpr uint32_t kFlagCaps = 0x1, kFlagHeight = 0x2, kFlagWidth = 0x4, kFlagPitch = 0x8, kFlagPixelFormat = 0x1000,
                   kFlagMipCount = 0x20000, kFlagLinearSize = 0x80000;
constexpr uint32_t kPixelFourCc = 0x4, kPixelRgb = 0x40, kPixelAlpha = 0x1;
constexpr uint32_t kMaskR = 0x000000FF, kMaskG = 0x0000FF00, kMaskB = 0x00FF0000, kMaskA = 0xFF000000;
constexpr uint32_t kCapsComplex = 0x8, kCapsTexture = 0x1000, kCapsMipmap = 0x400000;
constexpr uint32_t kCaps2Cubemap = 0x200, kCaps2AllFaces = 0xFC00;
constexpr uint32_t kDimensionTexture2d = 3, kMiscTextureCube = 0x4;
constexpr int kMaxSide = 32768;

constexpr uint32_t four_cc(const char (&s)[5]) {
  return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 | uint32_t(uint8_t(s[3])) << 24;
}

void put32(std::vector<uint8_t>& out, size_t offset, uint32_t v) {
  for (int i = 0; i < 4; ++i) out[offset + size_t(i)] = uint8_t(v >> (8 * i));
}

uint32_t get32(std::span<const uint8_t> in, size_t offset) {
  return uint32_t(in[offset]) | uint32_t(in[offset + 1]) << 8 | uint32_t(in[offset + 2]) << 16 | uint32_t(in[offset + 3]) << 24;
}

constexpr DdsFormat kAll[] = {DdsFormat::Bc1, DdsFormat::Bc3, DdsFormat::Bc4, DdsFormat::Bc5, DdsFormat::Bc7, DdsFormat::Rgba8};

// The FourCC of each block format in legacy headers (ATI1/ATI2: BC4/BC5 before DX10); 0 for RGBA8
// and BC7 (which came with DX10 and has none).
uint32_t legacy_four_cc(DdsFormat f) {
  switch (f) {
    case DdsFormat::Bc1: return four_cc("DXT1");
    case DdsFormat::Bc3: return four_cc("DXT5");
    case DdsFormat::Bc4: return four_cc("ATI1");
    case DdsFormat::Bc5: return four_cc("ATI2");
    case DdsFormat::Bc7: return 0;
    case DdsFormat::Rgba8: return 0;
  }
  return 0;
}

void check(const DdsTexture& t) {
  if (t.width < 1 || t.height < 1 || t.width > kMaxSide || t.height > kMaxSide)
    throw std::invalid_argument("DDS texture size out of range");
  const int max_mips = std::bit_width(unsigned(std::max(t.width, t.height)));
  if (t.mip_levels < 1 || t.mip_levels > max_mips) throw std::invalid_argument("DDS mip count out of range");
  if (t.layers < 1 || (t.cube && t.layers % 6 != 0)) throw std::invalid_argument("DDS layer count invalid");
  if (t.cube && t.width != t.height) throw std::invalid_argument("DDS cube faces must be square");
  if (t.surfaces.size() != size_t(t.layers) * size_t(t.mip_levels)) throw std::invalid_argument("DDS surface count mismatch");
  for (int layer = 0; layer < t.layers; ++layer)
    for (int mip = 0; mip < t.mip_levels; ++mip)
      if (t.surface(layer, mip).size() != surface_bytes(t.format, t.mip_width(mip), t.mip_height(mip)))
        throw std::invalid_argument("DDS surface size mismatch");
}

}  // namespace

std::string_view dds_format_name(DdsFormat f) {
  if (f == DdsFormat::Rgba8) return "rgba8";
  return format_name(*block_format(f));
}

DdsFormat dds_format(Format f) {
  switch (f) {
    case Format::Bc1: return DdsFormat::Bc1;
    case Format::Bc3: return DdsFormat::Bc3;
    case Format::Bc4: return DdsFormat::Bc4;
    case Format::Bc5: return DdsFormat::Bc5;
    case Format::Bc7: return DdsFormat::Bc7;
  }
  return DdsFormat::Rgba8;
}

std::optional<Format> block_format(DdsFormat f) {
  switch (f) {
    case DdsFormat::Bc1: return Format::Bc1;
    case DdsFormat::Bc3: return Format::Bc3;
    case DdsFormat::Bc4: return Format::Bc4;
    case DdsFormat::Bc5: return Format::Bc5;
    case DdsFormat::Bc7: return Format::Bc7;
    case DdsFormat::Rgba8: return std::nullopt;
  }
  return std::nullopt;
}

uint32_t dxgi_format(DdsFormat f, bool srgb) {
  switch (f) {
    case DdsFormat::Bc1: return srgb ? 72 : 71;    // DXGI_FORMAT_BC1_UNORM(_SRGB)
    case DdsFormat::Bc3: return srgb ? 78 : 77;    // DXGI_FORMAT_BC3_UNORM(_SRGB)
    case DdsFormat::Bc4: return 80;                // DXGI_FORMAT_BC4_UNORM
    case DdsFormat::Bc5: return 83;                // DXGI_FORMAT_BC5_UNORM
    case DdsFormat::Bc7: return srgb ? 99 : 98;    // DXGI_FORMAT_BC7_UNORM(_SRGB)
    case DdsFormat::Rgba8: return srgb ? 29 : 28;  // DXGI_FORMAT_R8G8B8A8_UNORM(_SRGB)
  }
  return 0;
}

size_t surface_bytes(DdsFormat f, int width, int height) {
  if (const auto bf = block_format(f)) return compressed_size(*bf, width, height);
  return size_t(width) * size_t(height) * 4;
}

std::vector<uint8_t> encode_dds(const DdsTexture& t, DdsHeader header) {
  check(t);
  const bool dx10 = header == DdsHeader::Dx10;
  if (!dx10 && (t.layers > (t.cube ? 6 : 1))) throw std::invalid_argument("legacy DDS headers cannot hold texture arrays");
  if (!dx10 && t.format == DdsFormat::Bc7) throw std::invalid_argument("legacy DDS headers cannot hold BC7");
  const size_t data_offset = dx10 ? kDataOffset : kMagicBytes + kHeaderBytes;
  size_t total = data_offset;
  for (const auto& s : t.surfaces) total += s.size();
  std::vector<uint8_t> out(data_offset, 0);
  out.reserve(total);
  const bool compressed = t.format != DdsFormat::Rgba8;
  put32(out, 0, four_cc("DDS "));
  put32(out, 4, uint32_t(kHeaderBytes));
  put32(out, 8, kFlagCaps | kFlagHeight | kFlagWidth | kFlagPixelFormat | kFlagMipCount |
                    (compressed ? kFlagLinearSize : kFlagPitch));
  put32(out, 12, uint32_t(t.height));
  put32(out, 16, uint32_t(t.width));
  put32(out, 20, compressed ? uint32_t(t.surface(0, 0).size()) : uint32_t(t.width) * 4);
  put32(out, 24, 0);  // depth
  put32(out, 28, uint32_t(t.mip_levels));
  put32(out, 76, 32);  // DDS_PIXELFORMAT.dwSize
  if (dx10) {
    put32(out, 80, kPixelFourCc);
    put32(out, 84, four_cc("DX10"));
  } else if (compressed) {
    put32(out, 80, kPixelFourCc);
    put32(out, 84, legacy_four_cc(t.format));
  } else {
    put32(out, 80, kPixelRgb | kPixelAlpha);
    put32(out, 88, 32);
    put32(out, 92, kMaskR), put32(out, 96, kMaskG), put32(out, 100, kMaskB), put32(out, 104, kMaskA);
  }
  const bool complex = t.mip_levels > 1 || t.layers > 1;
  put32(out, 108, kCapsTexture | (complex ? kCapsComplex : 0) | (t.mip_levels > 1 ? kCapsMipmap : 0));
  put32(out, 112, t.cube ? kCaps2Cubemap | kCaps2AllFaces : 0);
  if (dx10) {
    put32(out, 128, dxgi_format(t.format, t.srgb));
    put32(out, 132, kDimensionTexture2d);
    put32(out, 136, t.cube ? kMiscTextureCube : 0);
    put32(out, 140, uint32_t(t.cube ? t.layers / 6 : t.layers));
    put32(out, 144, 0);  // alpha mode unknown
  }
  for (const auto& s : t.surfaces) out.insert(out.end(), s.begin(), s.end());
  return out;
}

DdsTexture decode_dds(std::span<const uint8_t> in, const std::string& name) {
  const auto fail = [&](size_t byte, const std::string& what) { return InputError(name, fmt::format("byte {}: {}", byte, what)); };
  if (in.size() < kMagicBytes || get32(in, 0) != four_cc("DDS ")) throw fail(0, "not a DDS file (no 'DDS ' magic)");
  if (in.size() < kMagicBytes + kHeaderBytes) throw fail(in.size(), fmt::format("file ends inside the header ({} bytes)", in.size()));
  if (get32(in, 4) != kHeaderBytes) throw fail(4, fmt::format("header size {} (must be 124)", get32(in, 4)));
  if (get32(in, 76) != 32) throw fail(76, "pixel format size must be 32");
  DdsTexture t;
  t.height = int(std::min<uint32_t>(get32(in, 12), kMaxSide + 1));
  t.width = int(std::min<uint32_t>(get32(in, 16), kMaxSide + 1));
  if (t.height < 1 || t.height > kMaxSide) throw fail(12, fmt::format("height {} out of range 1..{}", get32(in, 12), kMaxSide));
  if (t.width < 1 || t.width > kMaxSide) throw fail(16, fmt::format("width {} out of range 1..{}", get32(in, 16), kMaxSide));
  const uint32_t mips = (get32(in, 8) & kFlagMipCount) ? std::max<uint32_t>(1, get32(in, 28)) : 1;
  if (mips > uint32_t(std::bit_width(unsigned(std::max(t.width, t.height)))))
    throw fail(28, fmt::format("{} mip levels for {}x{}", mips, t.width, t.height));
  t.mip_levels = int(mips);
  const uint32_t pixel_flags = get32(in, 80), code = get32(in, 84);
  const bool dx10 = (pixel_flags & kPixelFourCc) && code == four_cc("DX10");
  size_t offset = kMagicBytes + kHeaderBytes;
  if (dx10) {
    if (in.size() < kDataOffset) throw fail(in.size(), "file ends inside the DX10 header");
    offset = kDataOffset;
    const uint32_t dxgi = get32(in, 128);
    bool known = false;
    for (DdsFormat f : kAll)
      for (bool srgb : {false, true})
        if (!known && dxgi_format(f, srgb) == dxgi) t.format = f, t.srgb = srgb, known = true;  // UNORM first
    if (!known) throw fail(128, fmt::format("DXGI format {} is not one of BC1, BC3, BC4, BC5, BC7, R8G8B8A8", dxgi));
    if (get32(in, 132) != kDimensionTexture2d)
      throw fail(132, fmt::format("resource dimension {} (only 2D textures, 3)", get32(in, 132)));
    t.cube = (get32(in, 136) & kMiscTextureCube) != 0;
    const uint32_t array_size = get32(in, 140);
    if (array_size < 1 || array_size > 2048) throw fail(140, fmt::format("array size {} out of range 1..2048", array_size));
    t.layers = int(array_size) * (t.cube ? 6 : 1);
  } else {
    bool known = false;
    if (pixel_flags & kPixelFourCc) {
      for (DdsFormat f : kAll)
        if (legacy_four_cc(f) != 0 && legacy_four_cc(f) == code) t.format = f, known = true;
      if (!known) throw fail(84, "FourCC is not DX10, DXT1, DXT5, ATI1 or ATI2");
    } else if ((pixel_flags & kPixelRgb) && get32(in, 88) == 32 && get32(in, 92) == kMaskR && get32(in, 96) == kMaskG &&
               get32(in, 100) == kMaskB && get32(in, 104) == kMaskA) {
      t.format = DdsFormat::Rgba8;
    } else {
      throw fail(80, "pixel format is neither a FourCC nor 32-bit RGBA (R in the low byte)");
    }
    const uint32_t caps2 = get32(in, 112);
    t.cube = (caps2 & kCaps2Cubemap) != 0;
    if (t.cube && (caps2 & kCaps2AllFaces) != kCaps2AllFaces) throw fail(112, "cube map without all six faces");
    t.layers = t.cube ? 6 : 1;
  }
  if (t.cube && t.width != t.height) throw fail(16, "cube map faces are not square");
  for (int layer = 0; layer < t.layers; ++layer)
    for (int mip = 0; mip < t.mip_levels; ++mip) {
      const size_t bytes = surface_bytes(t.format, t.mip_width(mip), t.mip_height(mip));
      if (in.size() - offset < bytes)
        throw fail(in.size(), fmt::format("file ends inside layer {} mip {} (needs {} more bytes)", layer, mip,
                                          bytes - (in.size() - offset)));
      t.surfaces.emplace_back(in.begin() + std::ptrdiff_t(offset), in.begin() + std::ptrdiff_t(offset + bytes));
      offset += bytes;
    }
  return t;
}

void write_dds(const std::filesystem::path& path, const DdsTexture& texture, DdsHeader header) {
  const std::vector<uint8_t> bytes = encode_dds(texture, header);
  write_atomically(path, [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out.flush()) throw InputError(path.string(), "cannot write the file");
  });
}

DdsTexture read_dds(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open the file");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_dds(bytes, path.string());
}

}  // namespace specula::compress
