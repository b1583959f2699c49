#pragma once
// The constant tables of BC7 (Khronos Data Format Specification, "BPTC"; D3D11 functional spec,
// "BC7 format"): the mode descriptions, the interpolation weights, the partition shapes and the
// anchor texels whose index drops its top bit.
#include <array>
#include <cstddef>
#include <cstdint>

namespace specula::compress::bc7 {

struct ModeInfo {
  int subsets;
  int partition_bits;
  int rotation_bits;
  int index_selection_bits;
  int colour_bits;    // per endpoint channel, before any p-bit
  int alpha_bits;     // 0: alpha is 255
  int endpoint_pbits; // one p-bit per endpoint
  int shared_pbits;   // one p-bit per subset, shared by its two endpoints
  int index_bits;
  int index2_bits;    // modes 4 and 5: the second index set (alpha, or colour when swapped)
};

inline constexpr std::array<ModeInfo, 8> kModes{{
    {3, 4, 0, 0, 4, 0, 1, 0, 3, 0},
    {2, 6, 0, 0, 6, 0, 0, 1, 3, 0},
    {3, 6, 0, 0, 5, 0, 0, 0, 2, 0},
    {2, 6, 0, 0, 7, 0, 1, 0, 2, 0},
    {1, 0, 2, 1, 5, 6, 0, 0, 2, 3},
    {1, 0, 2, 0, 7, 8, 0, 0, 2, 2},
    {1, 0, 0, 0, 7, 7, 1, 0, 4, 0},
    {2, 6, 0, 0, 5, 5, 1, 0, 2, 0},
}};

// Weights out of 64 of endpoint 1 for 2-, 3- and 4-bit indices.
inline constexpr std::array<uint8_t, 4> kWeights2{0, 21, 43, 64};
inline constexpr std::array<uint8_t, 8> kWeights3{0, 9, 18, 27, 37, 46, 55, 64};
inline constexpr std::array<uint8_t, 16> kWeights4{0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64};

inline const uint8_t* weights(int index_bits) {
  return index_bits == 2 ? kWeights2.data() : index_bits == 3 ? kWeights3.data() : kWeights4.data();
}

// ((64 - w) * e0 + w * e1 + 32) >> 6, the spec's interpolation.
inline uint8_t interpolate(int e0, int e1, int weight) {
  return uint8_t(((64 - weight) * e0 + weight * e1 + 32) >> 6);
}

// Subset of texel i of each partition shape: two subsets, bit i; three subsets, bits 2i and 2i+1.
extern const std::array<uint16_t, 64> kPartitions2;
extern const std::array<uint32_t, 64> kPartitions3;
// The anchor texel of subset 1 of two, and of subsets 1 and 2 of three (subset 0's is texel 0).
extern const std::array<uint8_t, 64> kAnchor2;
extern const std::array<uint8_t, 64> kAnchor3Second;
extern const std::array<uint8_t, 64> kAnchor3Third;

inline int subset_of(int subsets, int partition, int texel) {
  if (subsets == 1) return 0;
  if (subsets == 2) return (kPartitions2[size_t(partition)] >> texel) & 1;
  return int(kPartitions3[size_t(partition)] >> (2 * texel)) & 3;
}

inline bool is_anchor(int subsets, int partition, int texel) {
  if (texel == 0) return true;
  if (subsets == 2) return texel == kAnchor2[size_t(partition)];
  if (subsets == 3) return texel == kAnchor3Second[size_t(partition)] || texel == kAnchor3Third[size_t(partition)];
  return false;
}

}  // namespace specula::compress::bc7
