#pragma once
// BC4 single-channel block encoder, also BC3's alpha block and each half of BC5. Both block modes
// are tried: eight entries between the endpoints (e0 > e1), or six plus exact 0 and 255 (e0 <= e1).
#include <cstdint>

#include "compress/bc_format.h"

namespace specula::compress {

// `values`: 16 texels of one channel, row-major. Writes 8 bytes.
void encode_bc4_block(const uint8_t values[16], Quality quality, uint8_t out[8]);

}  // namespace specula::compress
