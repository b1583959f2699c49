#include "compress/image_error.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace specula::compress {

ErrorSums& ErrorSums::operator+=(const ErrorSums& o) {
  for (size_t c = 0; c < 4; ++c) squared[c] += o.squared[c];
  texels += o.texels;
  return *this;
}

double ErrorSums::psnr_db(int first, int count) const {
  double sum = 0;
  for (int c = first; c < first + count; ++c) sum += squared[size_t(c)];
  const double mse = sum / (texels * count);
  if (mse <= 0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

ErrorSums error_sums(const Rgba8Image& reference, const Rgba8Image& decoded) {
  if (reference.width != decoded.width || reference.height != decoded.height)
    throw std::invalid_argument("error_sums: images of different sizes");
  ErrorSums sums;
  uint64_t squared[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < reference.texels.size(); ++i) {
    const int d = int(reference.texels[i]) - int(decoded.texels[i]);
    squared[i & 3] += uint64_t(d * d);
  }
  for (size_t c = 0; c < 4; ++c) sums.squared[c] = double(squared[c]);
  sums.texels = double(reference.width) * double(reference.height);
  return sums;
}

}  // namespace specula::compress
