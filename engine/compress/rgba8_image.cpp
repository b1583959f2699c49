#include "compress/rgba8_image.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "core/image.h"

namespace specula::compress {

namespace {

// Fills RGBA from 1-4 source channels: grey to RGB, grey+alpha, RGB, RGBA; extra channels dropped.
template <typename Source>
void fill_rgba(Rgba8Image& image, const Source* data, int channels, auto&& to_byte) {
  const size_t n = size_t(image.width) * size_t(image.height);
  for (size_t i = 0; i < n; ++i) {
    const Source* s = data + i * size_t(channels);
    uint8_t* d = image.texels.data() + i * 4;
    if (channels <= 2) {
      d[0] = d[1] = d[2] = to_byte(s[0], false);
      d[3] = channels == 2 ? to_byte(s[1], true) : 255;
    } else {
      for (int c = 0; c < 3; ++c) d[c] = to_byte(s[c], false);
      d[3] = channels >= 4 ? to_byte(s[3], true) : 255;
    }
  }
}

}  // namespace

Rgba8Image tone_map_to_8bit(const std::vector<float>& pixels, int width, int height, int channels) {
  Rgba8Image image(width, height);
  image.source_channels = std::min(channels, 4);
  const size_t n = size_t(width) * size_t(height);
  double luminance = 0;
  for (size_t i = 0; i < n; ++i) {
    const float* p = pixels.data() + i * size_t(channels);
    const float y = channels >= 3 ? 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2] : p[0];
    if (std::isfinite(y)) luminance += std::max(0.0f, y);
  }
  luminance /= double(std::max<size_t>(n, 1));
  const float exposure = luminance > 0 ? float(0.18 / luminance) : 1.0f;
  fill_rgba(image, pixels.data(), channels, [exposure](float v, bool alpha) {
    if (!std::isfinite(v)) v = 0;
    if (alpha) return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    const float x = std::max(0.0f, v) * exposure;
    return uint8_t(std::lround(linear_to_srgb(x / (1.0f + x)) * 255.0f));
  });
  return image;
}

Rgba8Image load_rgba8(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError(path.string(), "file does not exist");
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(path.string(), "cannot open image: " + OIIO::geterror());
  const OIIO::ImageSpec spec = in->spec();
  constexpr int kMaxSide = 32768;
  if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxSide || spec.height > kMaxSide || spec.nchannels <= 0 ||
      spec.nchannels > 64)
    throw InputError(path.string(), fmt::format("unsupported image size {}x{}x{}", spec.width, spec.height, spec.nchannels));
  const size_t values = size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels);
  const bool floating = spec.format.is_floating_point();
  if (floating) {
    std::vector<float> pixels(values);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
      throw InputError(path.string(), "cannot read pixels: " + in->geterror());
    return tone_map_to_8bit(pixels, spec.width, spec.height, spec.nchannels);
  }
  // Integer files: OIIO converts other depths to 8 bits by rescaling (65535 -> 255).
  std::vector<uint8_t> pixels(values);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data()))
    throw InputError(path.string(), "cannot read pixels: " + in->geterror());
  Rgba8Image image(spec.width, spec.height);
  image.source_channels = std::min(spec.nchannels, 4);
  fill_rgba(image, pixels.data(), spec.nchannels, [](uint8_t v, bool) { return v; });
  return image;
}

void read_block(const Rgba8Image& image, int bx, int by, uint8_t rgba[64]) {
  for (int y = 0; y < 4; ++y) {
    const int sy = std::min(by * 4 + y, image.height - 1);
    for (int x = 0; x < 4; ++x) {
      const int sx = std::min(bx * 4 + x, image.width - 1);
      std::memcpy(rgba + (y * 4 + x) * 4, image.at(sx, sy), 4);
    }
  }
}

void write_block(Rgba8Image& image, int bx, int by, const uint8_t rgba[64]) {
  for (int y = 0; y < 4 && by * 4 + y < image.height; ++y)
    for (int x = 0; x < 4 && bx * 4 + x < image.width; ++x)
      std::memcpy(image.at(bx * 4 + x, by * 4 + y), rgba + (y * 4 + x) * 4, 4);
}

}  // namespace specula::compress
