#pragma once
// `specula compress --format auto` (docs/compression.md, "The auto rule"): BC4 for one-channel
// images; BC1 when alpha is opaque everywhere or a 1-bit mask (every alpha 0 or 255, kept as BC1's
// punch-through alpha); otherwise BC3.
#include "compress/bc_format.h"
#include "compress/rgba8_image.h"

namespace specula::compress {

struct AutoChoice {
  Format format;
  bool punch_through_alpha;  // BC1 with transparent texels
};

AutoChoice choose_format(const Rgba8Image& image);

}  // namespace specula::compress
