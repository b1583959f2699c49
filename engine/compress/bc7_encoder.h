#pragma once
// BC7 block encoder, mode 6 only: one subset, RGBA endpoints of 7 bits plus a p-bit each (so an
// endpoint is 8 bits per channel whose lowest bit its four channels share) and 4-bit indices.
#include <cstdint>

#include "compress/bc_format.h"

namespace specula::compress {

// `rgba`: 16 texels, row-major. Writes 16 bytes.
void encode_bc7_block(const uint8_t rgba[64], Quality quality, uint8_t out[16]);

}  // namespace specula::compress
