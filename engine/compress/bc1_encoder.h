#pragma once
// BC1 colour-block encoder (docs/compression.md, "How our encoders work"). Endpoints start on the
// block's principal axis and are refined by least squares over the index assignment; errors are
// integer squared RGB differences against the block as our decoder (block_decoder.h) decodes it.
#include <cstdint>

#include "compress/bc_format.h"

namespace specula::compress {

struct Bc1Options {
  Quality quality = Quality::Normal;
  // Texels with alpha < 128 become transparent (index 3 of a three-colour block); others opaque.
  bool punch_through_alpha = false;
  // BC2/BC3 colour blocks decode as four-colour whatever the endpoint order: never emit three-colour.
  bool four_colour_only = false;
};

// `rgba`: 16 texels, row-major, 4 bytes each. Writes 8 bytes.
void encode_bc1_block(const uint8_t rgba[64], const Bc1Options& options, uint8_t out[8]);

}  // namespace specula::compress
