// Image decoding with OpenImageIO from memory (PNG and JPEG, the two glTF core formats) and mip
// chain generation. Colour images are filtered in linear light, so mips of sRGB textures do not
// darken; alpha is filtered as stored (not premultiplied).
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/image.h"
#include "scene/gltf_convert.h"

namespace specula::scene::detail {
namespace {

// Largest side accepted, checked before allocating: beyond every Vulkan device's
// maxImageDimension2D, so a larger value can only be a corrupt or hostile header.
constexpr int kMaxImageSide = 32768;
constexpr int kRgba = 4;
// 8-bit images store 0..255; 16-bit sources and HDR data stay float.
constexpr float kUnorm8Max = 255.0f;

struct FloatLevel {
  int width = 0, height = 0;
  std::vector<float> rgba;  // linear values (colour channels decoded from sRGB when applicable)
};

// OIIO's reports may span lines; InputError makes them one.
std::string decoder_error(std::string text) { return text.empty() ? "unknown error" : text; }

// The file name OpenImageIO needs to pick a reader, from the image's signature bytes.
const char* format_hint(const std::vector<std::uint8_t>& bytes) {
  static constexpr std::array<std::uint8_t, 4> kPngSignature = {0x89, 'P', 'N', 'G'};
  static constexpr std::array<std::uint8_t, 3> kJpegSignature = {0xFF, 0xD8, 0xFF};
  if (bytes.size() >= 4 && std::equal(kPngSignature.begin(), kPngSignature.end(), bytes.begin())) return "image.png";
  if (bytes.size() >= 3 && std::equal(kJpegSignature.begin(), kJpegSignature.end(), bytes.begin())) return "image.jpg";
  return nullptr;
}

FloatLevel decode(const ConvertContext& c, const std::vector<std::uint8_t>& bytes, std::size_t index, bool& is_8bit) {
  const std::string pointer = fmt::format("/images/{}", index);
  const char* hint = format_hint(bytes);
  if (!hint) fail_at(c.file, pointer, "image is neither PNG nor JPEG (the formats glTF 2.0 allows without extensions)");
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  auto in = OIIO::ImageInput::open(hint, nullptr, &reader);
  if (!in) fail_at(c.file, pointer, "cannot decode image: " + decoder_error(OIIO::geterror()));
  const OIIO::ImageSpec spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxImageSide || spec.height > kMaxImageSide || spec.nchannels <= 0)
    fail_at(c.file, pointer, fmt::format("image of {}x{} with {} channels is out of range", spec.width, spec.height, spec.nchannels));
  is_8bit = spec.format.basetype == OIIO::TypeDesc::UINT8;
  const int channels = spec.nchannels;
  std::vector<float> pixels(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(channels));
  // OIIO 2.4's PNG reader can return true on a truncated file and only record the error.
  const bool read = in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data());
  if (!read || in->has_error()) fail_at(c.file, pointer, "cannot decode image: " + decoder_error(in->geterror()));

  FloatLevel level{spec.width, spec.height, std::vector<float>(std::size_t(spec.width) * std::size_t(spec.height) * kRgba)};
  for (std::size_t p = 0; p < std::size_t(spec.width) * std::size_t(spec.height); ++p) {
    const float* src = &pixels[p * std::size_t(channels)];
    float* dst = &level.rgba[p * kRgba];
    // Grey -> RGB, grey+alpha -> RGB + alpha, RGB -> opaque.
    const bool grey = channels <= 2;
    dst[0] = src[0];
    dst[1] = grey ? src[0] : src[1];
    dst[2] = grey ? src[0] : src[2];
    dst[3] = channels == 2 ? src[1] : channels >= 4 ? src[3] : 1.0f;
  }
  return level;
}

// 2x2 box filter; an odd last row or column is averaged with itself.
FloatLevel downsample(const FloatLevel& src) {
  FloatLevel dst{std::max(1, src.width / 2), std::max(1, src.height / 2), {}};
  dst.rgba.resize(std::size_t(dst.width) * std::size_t(dst.height) * kRgba);
  for (int y = 0; y < dst.height; ++y) {
    const int y0 = std::min(2 * y, src.height - 1), y1 = std::min(2 * y + 1, src.height - 1);
    for (int x = 0; x < dst.width; ++x) {
      const int x0 = std::min(2 * x, src.width - 1), x1 = std::min(2 * x + 1, src.width - 1);
      for (int k = 0; k < kRgba; ++k) {
        auto at = [&](int xx, int yy) { return src.rgba[(std::size_t(yy) * std::size_t(src.width) + std::size_t(xx)) * kRgba + std::size_t(k)]; };
        dst.rgba[(std::size_t(y) * std::size_t(dst.width) + std::size_t(x)) * kRgba + std::size_t(k)] =
            0.25f * (at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1));
      }
    }
  }
  return dst;
}

MipLevel encode(const FloatLevel& level, PixelFormat format, ColorSpace space) {
  MipLevel out{level.width, level.height, {}, {}};
  if (format == PixelFormat::Rgba32Float) {
    out.rgba32f = level.rgba;
    if (space == ColorSpace::Srgb)  // float images hold the file's encoded values, as 8-bit ones do
      for (std::size_t i = 0; i < out.rgba32f.size(); ++i)
        if (i % kRgba != 3) out.rgba32f[i] = linear_to_srgb(out.rgba32f[i]);
    return out;
  }
  out.rgba8.resize(level.rgba.size());
  for (std::size_t i = 0; i < level.rgba.size(); ++i) {
    float v = level.rgba[i];
    if (space == ColorSpace::Srgb && i % kRgba != 3) v = linear_to_srgb(v);
    out.rgba8[i] = std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * kUnorm8Max));
  }
  return out;
}

}  // namespace

std::vector<ImportedImage> decode_images(const ConvertContext& c, const LoadedModel& loaded, const std::vector<ImageUse>& uses,
                                         const GltfImportOptions& options) {
  std::vector<ImportedImage> images(uses.size());
  for (std::size_t u = 0; u < images.size(); ++u) {
    const std::size_t i = uses[u].source;
    const auto& source = c.model.images[i];
    auto& image = images[u];
    image.name = !source.name.empty() ? source.name : !source.uri.empty() && source.uri.rfind("data:", 0) != 0 ? source.uri : fmt::format("image {}", i);
    image.color_space = uses[u].color_space;
    const auto& bytes = loaded.encoded_images[i];
    if (bytes.empty()) fail_at(c.file, fmt::format("/images/{}", i), "image data is missing or empty");
    if (!options.decode_images) continue;
    bool is_8bit = true;
    FloatLevel level = decode(c, bytes, i, is_8bit);
    image.format = is_8bit ? PixelFormat::Rgba8 : PixelFormat::Rgba32Float;
    if (image.color_space == ColorSpace::Srgb)
      for (std::size_t k = 0; k < level.rgba.size(); ++k)
        if (k % kRgba != 3) level.rgba[k] = srgb_to_linear(level.rgba[k]);
    image.mips.push_back(encode(level, image.format, image.color_space));
    while (options.generate_mips && (level.width > 1 || level.height > 1)) {
      level = downsample(level);
      image.mips.push_back(encode(level, image.format, image.color_space));
    }
  }
  return images;
}

}  // namespace specula::scene::detail
