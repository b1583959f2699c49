#include "compress/auto_format.h"

namespace specula::compress {

AutoChoice choose_format(const Rgba8Image& image) {
  if (image.source_channels == 1) return {Format::Bc4, false};
  bool opaque = true, binary = true;
  for (size_t i = 3; i < image.texels.size(); i += 4) {
    const uint8_t a = image.texels[i];
    opaque = opaque && a == 255;
    binary = binary && (a == 0 || a == 255);
  }
  if (opaque) return {Format::Bc1, false};
  if (binary) return {Format::Bc1, true};
  return {Format::Bc3, false};
}

}  // namespace specula::compress
