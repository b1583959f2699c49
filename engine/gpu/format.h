#pragma once
// Texture formats (WebGPU names) and what each one is: its Vulkan format, block size for
// compressed formats, aspect and sample type. What a device can do with a format is reported by
// Adapter::format_capabilities (adapter.h).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace specula::gpu {

enum class TextureFormat {
  Undefined,
  R8Unorm, RG8Unorm, RGBA8Unorm, RGBA8UnormSrgb, BGRA8Unorm, BGRA8UnormSrgb,
  R16Float, RG16Float, RGBA16Float, R32Float, RG32Float, RGBA32Float, R32Uint, RG32Uint, RGBA32Uint,
  RGB10A2Unorm, RG11B10Ufloat,
  Depth16Unorm, Depth32Float, Depth24PlusStencil8, Depth32FloatStencil8,
  Bc1RgbaUnorm, Bc1RgbaUnormSrgb, Bc2RgbaUnorm, Bc2RgbaUnormSrgb, Bc3RgbaUnorm, Bc3RgbaUnormSrgb,
  Bc4RUnorm, Bc4RSnorm, Bc5RgUnorm, Bc5RgSnorm, Bc6hRgbUfloat, Bc6hRgbFloat, Bc7RgbaUnorm, Bc7RgbaUnormSrgb,
  Etc2Rgb8Unorm, Etc2Rgba8Unorm, EacR11Unorm, Astc4x4Unorm, Astc8x8Unorm,
};

enum class SampleType { Float, Depth, Uint, Sint };

struct FormatInfo {
  TextureFormat format;
  std::string_view name;
  VkFormat vk;
  uint32_t block_width = 1;   // texels per block; 1 for uncompressed formats
  uint32_t block_height = 1;
  uint32_t block_bytes = 4;   // bytes per block (per texel when uncompressed)
  bool depth = false;
  bool stencil = false;
  bool srgb = false;
  SampleType sample_type = SampleType::Float;
  bool compressed() const { return block_width > 1; }
};

const FormatInfo& format_info(TextureFormat format);
std::span<const FormatInfo> all_formats();  // every format except Undefined
std::optional<TextureFormat> parse_format(std::string_view name);

// Bytes one row of `width` texels takes (whole blocks for compressed formats), and the row count.
uint64_t bytes_per_row(TextureFormat format, uint32_t width);
uint32_t block_rows(TextureFormat format, uint32_t height);

}  // namespace specula::gpu
