#include "compress/bc1_tables.h"

#include <cstdlib>

namespace specula::compress::bc1 {

namespace {

template <int Bits>
int expand(int c) {
  return Bits == 5 ? expand5(c) : expand6(c);
}

template <int Bits>
void fill_nearest(std::array<uint8_t, 256>& table) {
  for (int v = 0; v < 256; ++v) {
    int best = 0, best_error = 1 << 30;
    for (int c = 0; c < (1 << Bits); ++c)
      if (const int e = std::abs(expand<Bits>(c) - v); e < best_error) best_error = e, best = c;
    table[size_t(v)] = uint8_t(best);
  }
}

// The pair minimising |interpolated - v|, ties to the closer endpoints (less error if the other
// texels of a nearly uniform block land on an endpoint). Same rounding as block_decoder.cpp.
template <int Bits>
void fill_below(std::array<uint8_t, 256>& table) {
  for (int v = 0; v < 256; ++v) {
    int c = 0;
    while (c + 1 < (1 << Bits) && expand<Bits>(c + 1) <= v) ++c;
    table[size_t(v)] = uint8_t(c);
  }
}

template <int Bits, bool ThreeColour>
void fill_single(std::array<EndpointPair, 256>& table) {
  for (int v = 0; v < 256; ++v) {
    int best_error = 1 << 30;
    for (int a = 0; a < (1 << Bits); ++a)
      for (int b = 0; b < (1 << Bits); ++b) {
        const int ea = expand<Bits>(a), eb = expand<Bits>(b);
        const int mid = ThreeColour ? (ea + eb + 1) / 2 : (2 * ea + eb + 1) / 3;
        const int error = std::abs(mid - v) * 1024 + std::abs(ea - eb);
        if (error < best_error) best_error = error, table[size_t(v)] = {uint8_t(a), uint8_t(b)};
      }
  }
}

Tables make_tables() {
  Tables t;
  fill_nearest<5>(t.nearest5);
  fill_nearest<6>(t.nearest6);
  fill_below<5>(t.below5);
  fill_below<6>(t.below6);
  fill_single<5, false>(t.single4_5);
  fill_single<6, false>(t.single4_6);
  fill_single<5, true>(t.single3_5);
  fill_single<6, true>(t.single3_6);
  return t;
}

}  // namespace

const Tables& tables() {
  static const Tables t = make_tables();
  return t;
}

}  // namespace specula::compress::bc1
