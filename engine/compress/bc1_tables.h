#pragma once
// Lookup tables of the BC1 encoder, built once: the nearest 5- and 6-bit endpoint code of each
// 8-bit value (nearest after bit replication, as the decoder expands it), and for single-colour
// blocks the endpoint pair whose interpolated entry comes closest to each 8-bit value.
#include <array>
#include <cstdint>

namespace specula::compress::bc1 {

struct EndpointPair {
  uint8_t e0 = 0, e1 = 0;
};

struct Tables {
  std::array<uint8_t, 256> nearest5{}, nearest6{};
  // The largest code whose expansion is at most the value: with the next code up, the pair around it.
  std::array<uint8_t, 256> below5{}, below6{};
  // Four-colour blocks: (2*e0 + e1)/3 (palette index 2); three-colour blocks: (e0 + e1)/2 (index 2).
  std::array<EndpointPair, 256> single4_5{}, single4_6{}, single3_5{}, single3_6{};
};

const Tables& tables();

inline int expand5(int c) { return (c << 3) | (c >> 2); }
inline int expand6(int c) { return (c << 2) | (c >> 4); }
inline uint16_t pack565(int r5, int g6, int b5) { return uint16_t((r5 << 11) | (g6 << 5) | b5); }

}  // namespace specula::compress::bc1
