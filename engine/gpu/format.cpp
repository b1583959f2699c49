#include "gpu/format.h"

#include <array>

namespace specula::gpu {
namespace {

using F = TextureFormat;
constexpr SampleType kU = SampleType::Uint;
constexpr SampleType kD = SampleType::Depth;
constexpr SampleType kF = SampleType::Float;

// One row per format; the order follows the enum (checked below).
constexpr std::array kFormats = {
    FormatInfo{F::Undefined, "undefined", VK_FORMAT_UNDEFINED, 1, 1, 0},
    FormatInfo{F::R8Unorm, "r8unorm", VK_FORMAT_R8_UNORM, 1, 1, 1},
    FormatInfo{F::RG8Unorm, "rg8unorm", VK_FORMAT_R8G8_UNORM, 1, 1, 2},
    FormatInfo{F::RGBA8Unorm, "rgba8unorm", VK_FORMAT_R8G8B8A8_UNORM, 1, 1, 4},
    FormatInfo{F::RGBA8UnormSrgb, "rgba8unorm-srgb", VK_FORMAT_R8G8B8A8_SRGB, 1, 1, 4, false, false, true},
    FormatInfo{F::BGRA8Unorm, "bgra8unorm", VK_FORMAT_B8G8R8A8_UNORM, 1, 1, 4},
    FormatInfo{F::BGRA8UnormSrgb, "bgra8unorm-srgb", VK_FORMAT_B8G8R8A8_SRGB, 1, 1, 4, false, false, true},
    FormatInfo{F::R16Float, "r16float", VK_FORMAT_R16_SFLOAT, 1, 1, 2},
    FormatInfo{F::RG16Float, "rg16float", VK_FORMAT_R16G16_SFLOAT, 1, 1, 4},
    FormatInfo{F::RGBA16Float, "rgba16float", VK_FORMAT_R16G16B16A16_SFLOAT, 1, 1, 8},
    FormatInfo{F::R32Float, "r32float", VK_FORMAT_R32_SFLOAT, 1, 1, 4},
    FormatInfo{F::RG32Float, "rg32float", VK_FORMAT_R32G32_SFLOAT, 1, 1, 8},
    FormatInfo{F::RGBA32Float, "rgba32float", VK_FORMAT_R32G32B32A32_SFLOAT, 1, 1, 16},
    FormatInfo{F::R32Uint, "r32uint", VK_FORMAT_R32_UINT, 1, 1, 4, false, false, false, kU},
    FormatInfo{F::RG32Uint, "rg32uint", VK_FORMAT_R32G32_UINT, 1, 1, 8, false, false, false, kU},
    FormatInfo{F::RGBA32Uint, "rgba32uint", VK_FORMAT_R32G32B32A32_UINT, 1, 1, 16, false, false, false, kU},
    FormatInfo{F::RGB10A2Unorm, "rgb10a2unorm", VK_FORMAT_A2B10G10R10_UNORM_PACK32, 1, 1, 4},
    FormatInfo{F::RG11B10Ufloat, "rg11b10ufloat", VK_FORMAT_B10G11R11_UFLOAT_PACK32, 1, 1, 4},
    FormatInfo{F::Depth16Unorm, "depth16unorm", VK_FORMAT_D16_UNORM, 1, 1, 2, true, false, false, kD},
    FormatInfo{F::Depth32Float, "depth32float", VK_FORMAT_D32_SFLOAT, 1, 1, 4, true, false, false, kD},
    FormatInfo{F::Depth24PlusStencil8, "depth24plus-stencil8", VK_FORMAT_D24_UNORM_S8_UINT, 1, 1, 4, true, true, false, kD},
    FormatInfo{F::Depth32FloatStencil8, "depth32float-stencil8", VK_FORMAT_D32_SFLOAT_S8_UINT, 1, 1, 8, true, true, false, kD},
    FormatInfo{F::Bc1RgbaUnorm, "bc1-rgba-unorm", VK_FORMAT_BC1_RGBA_UNORM_BLOCK, 4, 4, 8},
    FormatInfo{F::Bc1RgbaUnormSrgb, "bc1-rgba-unorm-srgb", VK_FORMAT_BC1_RGBA_SRGB_BLOCK, 4, 4, 8, false, false, true},
    FormatInfo{F::Bc2RgbaUnorm, "bc2-rgba-unorm", VK_FORMAT_BC2_UNORM_BLOCK, 4, 4, 16},
    FormatInfo{F::Bc2RgbaUnormSrgb, "bc2-rgba-unorm-srgb", VK_FORMAT_BC2_SRGB_BLOCK, 4, 4, 16, false, false, true},
    FormatInfo{F::Bc3RgbaUnorm, "bc3-rgba-unorm", VK_FORMAT_BC3_UNORM_BLOCK, 4, 4, 16},
    FormatInfo{F::Bc3RgbaUnormSrgb, "bc3-rgba-unorm-srgb", VK_FORMAT_BC3_SRGB_BLOCK, 4, 4, 16, false, false, true},
    FormatInfo{F::Bc4RUnorm, "bc4-r-unorm", VK_FORMAT_BC4_UNORM_BLOCK, 4, 4, 8},
    FormatInfo{F::Bc4RSnorm, "bc4-r-snorm", VK_FORMAT_BC4_SNORM_BLOCK, 4, 4, 8},
    FormatInfo{F::Bc5RgUnorm, "bc5-rg-unorm", VK_FORMAT_BC5_UNORM_BLOCK, 4, 4, 16},
    FormatInfo{F::Bc5RgSnorm, "bc5-rg-snorm", VK_FORMAT_BC5_SNORM_BLOCK, 4, 4, 16},
    FormatInfo{F::Bc6hRgbUfloat, "bc6h-rgb-ufloat", VK_FORMAT_BC6H_UFLOAT_BLOCK, 4, 4, 16},
    FormatInfo{F::Bc6hRgbFloat, "bc6h-rgb-float", VK_FORMAT_BC6H_SFLOAT_BLOCK, 4, 4, 16},
    FormatInfo{F::Bc7RgbaUnorm, "bc7-rgba-unorm", VK_FORMAT_BC7_UNORM_BLOCK, 4, 4, 16},
    FormatInfo{F::Bc7RgbaUnormSrgb, "bc7-rgba-unorm-srgb", VK_FORMAT_BC7_SRGB_BLOCK, 4, 4, 16, false, false, true},
    FormatInfo{F::Etc2Rgb8Unorm, "etc2-rgb8unorm", VK_FORMAT_ETC2_R8G8B8_UNORM_BLOCK, 4, 4, 8},
    FormatInfo{F::Etc2Rgba8Unorm, "etc2-rgba8unorm", VK_FORMAT_ETC2_R8G8B8A8_UNORM_BLOCK, 4, 4, 16},
    FormatInfo{F::EacR11Unorm, "eac-r11unorm", VK_FORMAT_EAC_R11_UNORM_BLOCK, 4, 4, 8},
    FormatInfo{F::Astc4x4Unorm, "astc-4x4-unorm", VK_FORMAT_ASTC_4x4_UNORM_BLOCK, 4, 4, 16},
    FormatInfo{F::Astc8x8Unorm, "astc-8x8-unorm", VK_FORMAT_ASTC_8x8_UNORM_BLOCK, 8, 8, 16},
};

constexpr bool table_follows_enum() {
  for (size_t i = 0; i < kFormats.size(); ++i)
    if (size_t(kFormats[i].format) != i) return false;
  return true;
}
static_assert(table_follows_enum(), "kFormats rows must follow the TextureFormat enum order");

}  // namespace

const FormatInfo& format_info(TextureFormat format) { return kFormats[size_t(format)]; }

std::span<const FormatInfo> all_formats() { return std::span(kFormats).subspan(1); }

std::optional<TextureFormat> parse_format(std::string_view name) {
  for (const auto& f : all_formats())
    if (f.name == name) return f.format;
  return std::nullopt;
}

uint64_t bytes_per_row(TextureFormat format, uint32_t width) {
  const auto& f = format_info(format);
  return uint64_t((width + f.block_width - 1) / f.block_width) * f.block_bytes;
}

uint32_t block_rows(TextureFormat format, uint32_t height) {
  const auto& f = format_info(format);
  return (height + f.block_height - 1) / f.block_height;
}

}  // namespace specula::gpu
