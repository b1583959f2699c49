#include <cstring>
#include <utility>

#include "compress/bc7_tables.h"
#include "compress/block_decoder.h"

namespace specula::compress {

namespace {

// The block's 128 bits, read from bit 0 of byte 0 upwards.
class BitReader {
 public:
  explicit BitReader(const uint8_t block[16]) {
    std::memcpy(&low_, block, 8);
    std::memcpy(&high_, block + 8, 8);
  }
  int read(int bits) {
    int value = 0;
    for (int i = 0; i < bits; ++i, ++position_) {
      const uint64_t word = position_ < 64 ? low_ : high_;
      value |= int((word >> (position_ & 63)) & 1) << i;
    }
    return value;
  }

 private:
  uint64_t low_ = 0, high_ = 0;
  int position_ = 0;
};

// An endpoint channel of `bits` bits (p-bit included) widened to 8 by replicating its top bits.
int unquantize(int value, int bits) {
  value <<= 8 - bits;
  return value | (value >> bits);
}

}  // namespace

void decode_bc7_block(const uint8_t block[16], uint8_t rgba[64]) {
  const int mode = bc7_block_mode(block);
  if (mode == 8) {  // reserved: the spec decodes it as zero in every channel
    std::memset(rgba, 0, 64);
    return;
  }
  const bc7::ModeInfo& m = bc7::kModes[size_t(mode)];
  BitReader bits(block);
  bits.read(mode + 1);
  const int partition = bits.read(m.partition_bits);
  const int rotation = bits.read(m.rotation_bits);
  const int index_selection = bits.read(m.index_selection_bits);

  int endpoints[3][2][4] = {};  // subset, endpoint, channel
  for (int ch = 0; ch < 3; ++ch)
    for (int s = 0; s < m.subsets; ++s)
      for (int e = 0; e < 2; ++e) endpoints[s][e][ch] = bits.read(m.colour_bits);
  if (m.alpha_bits)
    for (int s = 0; s < m.subsets; ++s)
      for (int e = 0; e < 2; ++e) endpoints[s][e][3] = bits.read(m.alpha_bits);
  int pbits[3][2] = {};
  if (m.endpoint_pbits)
    for (int s = 0; s < m.subsets; ++s)
      for (int e = 0; e < 2; ++e) pbits[s][e] = bits.read(1);
  if (m.shared_pbits)
    for (int s = 0; s < m.subsets; ++s) pbits[s][0] = pbits[s][1] = bits.read(1);
  const bool has_pbits = m.endpoint_pbits || m.shared_pbits;
  for (int s = 0; s < m.subsets; ++s)
    for (int e = 0; e < 2; ++e) {
      int* c = endpoints[s][e];
      const int p = pbits[s][e];
      for (int ch = 0; ch < 3; ++ch)
        c[ch] = has_pbits ? unquantize((c[ch] << 1) | p, m.colour_bits + 1) : unquantize(c[ch], m.colour_bits);
      if (!m.alpha_bits) c[3] = 255;
      else c[3] = has_pbits ? unquantize((c[3] << 1) | p, m.alpha_bits + 1) : unquantize(c[3], m.alpha_bits);
    }

  int indices[16], indices2[16] = {};
  for (int i = 0; i < 16; ++i) indices[i] = bits.read(m.index_bits - (bc7::is_anchor(m.subsets, partition, i) ? 1 : 0));
  if (m.index2_bits)
    for (int i = 0; i < 16; ++i) indices2[i] = bits.read(m.index2_bits - (i == 0 ? 1 : 0));

  // Modes 4 and 5: colour from the first index set and alpha from the second, or (mode 4's index
  // selection bit) the other way round.
  const bool swapped = index_selection == 1;
  const uint8_t* colour_weights = bc7::weights(swapped ? m.index2_bits : m.index_bits);
  const uint8_t* alpha_weights = bc7::weights(m.index2_bits && !swapped ? m.index2_bits : m.index_bits);
  for (int i = 0; i < 16; ++i) {
    const int s = bc7::subset_of(m.subsets, partition, i);
    const int* e0 = endpoints[s][0];
    const int* e1 = endpoints[s][1];
    const int ci = swapped ? indices2[i] : indices[i];
    const int ai = m.index2_bits && !swapped ? indices2[i] : indices[i];
    uint8_t* out = rgba + 4 * i;
    for (int ch = 0; ch < 3; ++ch) out[ch] = bc7::interpolate(e0[ch], e1[ch], colour_weights[ci]);
    out[3] = bc7::interpolate(e0[3], e1[3], alpha_weights[ai]);
    if (rotation) std::swap(out[3], out[rotation - 1]);  // 1: R, 2: G, 3: B exchanged with A
  }
}

}  // namespace specula::compress
