#pragma once
// Comparing written frames as a user sees them: 8-bit files read as stored, and PSNR over a
// pixel mask (raytrace/reflective_mask.h's mirror pixels), as error budgets measure.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/image.h"

namespace specula::test_support {

// The stored 8-bit values as they are (display values), whatever colour space the file claims:
// core's load_image would linearize some files and not others.
inline Image display_values(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    ADD_FAILURE() << "cannot open " << path;
    return {};
  }
  const OIIO::ImageSpec& spec = in->spec();
  Image img(spec.width, spec.height, spec.nchannels);
  std::vector<uint8_t> bytes(img.pixels.size());
  EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, bytes.data())) << path;
  for (size_t i = 0; i < bytes.size(); ++i) img.pixels[i] = float(bytes[i]) / 255.0f;
  return img;
}

// PSNR of two 8-bit images over the mask, as the calibration measures (RGB, values in 0..1).
inline double masked_psnr(const Image& a, const Image& b, const std::vector<uint8_t>& mask) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    for (int c = 0; c < 3; ++c) {
      const double d = double(a.pixels[i * size_t(a.channels) + size_t(c)]) - double(b.pixels[i * size_t(b.channels) + size_t(c)]);
      sum += d * d;
    }
    ++n;
  }
  EXPECT_GT(n, 0u);
  const double mse = n ? sum / double(3 * n) : 0.0;
  return mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : INFINITY;
}

}  // namespace specula::test_support
