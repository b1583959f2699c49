#pragma once
// Mip levels of an 8-bit image down to 1x1: each level averages 2x2 texels of the one above (a
// lone last row or column averages with itself). Colour that is sRGB-encoded is averaged in
// linear light and re-encoded, so mips do not darken; alpha and linear data average as stored.
#include <vector>

#include "compress/rgba8_image.h"

namespace specula::compress {

Rgba8Image half_size(const Rgba8Image& image, bool srgb);
// Level 0 is the image itself.
std::vector<Rgba8Image> mip_chain(const Rgba8Image& image, bool srgb);

}  // namespace specula::compress
