#pragma once
// Squared-error sums between an image and its decoded blocks, and PSNR from them. Sums over
// several images pool into one MSE ("pooled PSNR": every texel of every image weighs the same).
#include <array>
#include <cstdint>

#include "compress/rgba8_image.h"

namespace specula::compress {

struct ErrorSums {
  std::array<double, 4> squared{};  // per channel R, G, B, A
  double texels = 0;

  ErrorSums& operator+=(const ErrorSums& o);
  // PSNR over channels [first, first + count) for 8-bit peak 255; infinity when exact.
  double psnr_db(int first, int count) const;
};

ErrorSums error_sums(const Rgba8Image& reference, const Rgba8Image& decoded);

}  // namespace specula::compress
