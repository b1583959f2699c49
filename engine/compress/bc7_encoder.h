#pragma once
// BC7 block encoder, modes 1, 5 and 6 (docs/compression.md): each block takes the mode, of those
// its quality level tries, whose decoded block errs least (squared RGBA error). Opaque blocks
// always decode to alpha 255.
#include <cstdint>

#include "compress/bc_format.h"
#include "compress/block_decoder.h"  // bc7_block_mode

namespace specula::compress {

inline constexpr unsigned kBc7Mode1 = 1u << 1;  // two subsets (64 shapes), RGB 6 bits + shared p-bit, 3-bit indices
inline constexpr unsigned kBc7Mode5 = 1u << 5;  // one subset, RGB 7 bits + alpha 8 bits, separate 2-bit indices, rotation
inline constexpr unsigned kBc7Mode6 = 1u << 6;  // one subset, RGBA 7 bits + p-bit per endpoint, 4-bit indices
inline constexpr unsigned kBc7Modes = kBc7Mode1 | kBc7Mode5 | kBc7Mode6;

// `rgba`: 16 texels, row-major. Writes 16 bytes. `modes` narrows the modes tried (tests); a set
// the quality level tries none of falls back to mode 6.
void encode_bc7_block(const uint8_t rgba[64], Quality quality, uint8_t out[16], unsigned modes = kBc7Modes);

}  // namespace specula::compress
