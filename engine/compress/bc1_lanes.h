#pragma once
// The BC1 encoder over many blocks at once: sixteen blocks in the lanes of 16-wide vectors
// (structure of arrays: one vector per texel and channel, a block per lane), so every step of the
// fast and normal fits is one vector operation for sixteen blocks. It decides exactly what
// encode_bc1_block decides, block for block (tests/compress checks it); blocks it has no lane code
// for (single colours, punch-through texels, a singular first fit, the best level) go to
// encode_bc1_block.
#include <cstddef>
#include <cstdint>

#include "compress/bc1_encoder.h"

namespace specula::compress {

// `rgba`: `count` blocks of 16 texels (64 bytes each, as encode_bc1_block reads them). Writes
// `count` blocks of 8 bytes.
void encode_bc1_blocks(const uint8_t* rgba, size_t count, const Bc1Options& options, uint8_t* out);

}  // namespace specula::compress
