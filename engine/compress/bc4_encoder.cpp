#include "compress/bc4_encoder.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

#include "compress/block_decoder.h"

namespace specula::compress {

namespace {

struct Fit {
  uint8_t e0 = 0, e1 = 0;
  uint8_t indices[16] = {};
  int error = INT_MAX;
};

// Nearest of the eight palette entries for all 16 texels at once, squared error summed. One
// 16-lane vector: the clones take it in one AVX-512 register, two AVX2 ones or four SSE2 ones.
__attribute__((target_clones("avx512f", "avx2", "default")))
int nearest_entries(const uint8_t values[16], const uint8_t palette[8], uint8_t indices[16]) {
  using i16 = int32_t __attribute__((vector_size(64)));
  using u8x16 = uint8_t __attribute__((vector_size(16)));
  u8x16 bytes;
  std::memcpy(&bytes, values, sizeof bytes);
  const i16 v = __builtin_convertvector(bytes, i16);
  i16 best = {}, index = {};
  for (int k = 0; k < 8; ++k) {
    const i16 d = v - int32_t(palette[k]), d2 = d * d;
    const i16 closer = k == 0 ? (i16{} - 1) : d2 < best;
    best = closer ? d2 : best;
    index = closer ? (i16{} + k) : index;
  }
  int error = 0;
  for (int i = 0; i < 16; ++i) error += best[i], indices[i] = uint8_t(index[i]);
  return error;
}

Fit evaluate(const uint8_t values[16], int e0, int e1) {
  Fit fit;
  fit.e0 = uint8_t(e0), fit.e1 = uint8_t(e1);
  const auto p = bc4_palette(fit.e0, fit.e1);
  fit.error = nearest_entries(values, p.data(), fit.indices);
  return fit;
}

void keep_better(Fit& best, const Fit& candidate) {
  if (candidate.error < best.error) best = candidate;
}

// One least-squares step with the indices held: weights of e0 are sevenths (eight-entry mode) or
// fifths (six-entry mode; entries 6 and 7, the fixed 0 and 255, do not depend on the endpoints).
bool refine(const uint8_t values[16], Fit& fit) {
  const bool eight = fit.e0 > fit.e1;
  const int scale = eight ? 7 : 5;
  int aa = 0, ab = 0, bb = 0, ax = 0, bx = 0;
  for (int i = 0; i < 16; ++i) {
    const int k = fit.indices[i];
    if (!eight && k >= 6) continue;
    const int a = k == 0 ? scale : k == 1 ? 0 : scale + 1 - k, b = scale - a;
    aa += a * a, ab += a * b, bb += b * b, ax += a * values[i], bx += b * values[i];
  }
  const int det = aa * bb - ab * ab;
  if (det == 0) return false;
  const float f = float(scale) / float(det);
  int e0 = std::clamp(int(std::lround(float(bb * ax - ab * bx) * f)), 0, 255);
  int e1 = std::clamp(int(std::lround(float(aa * bx - ab * ax) * f)), 0, 255);
  // Keep the mode: the order of the endpoints selects it.
  if (eight ? e0 <= e1 : e0 > e1) std::swap(e0, e1);
  if (eight && e0 == e1) return false;
  const Fit candidate = evaluate(values, e0, e1);
  if (candidate.error >= fit.error) return false;
  fit = candidate;
  return true;
}

void search_neighbourhood(const uint8_t values[16], Fit& best, int radius) {
  for (bool improved = true; improved;) {
    improved = false;
    const int e0 = best.e0, e1 = best.e1;
    for (int d0 = -radius; d0 <= radius; ++d0)
      for (int d1 = -radius; d1 <= radius; ++d1) {
        const int a = e0 + d0, b = e1 + d1;
        if ((d0 == 0 && d1 == 0) || a < 0 || a > 255 || b < 0 || b > 255) continue;
        const Fit candidate = evaluate(values, a, b);
        if (candidate.error < best.error) best = candidate, improved = true;
      }
  }
}

void write_block(const Fit& fit, uint8_t out[8]) {
  uint64_t bits = 0;
  for (int i = 0; i < 16; ++i) bits |= uint64_t(fit.indices[i]) << (3 * i);
  out[0] = fit.e0, out[1] = fit.e1;
  for (int i = 0; i < 6; ++i) out[2 + i] = uint8_t(bits >> (8 * i));
}

}  // namespace

void encode_bc4_block(const uint8_t values[16], Quality quality, uint8_t out[8]) {
  int lo = 255, hi = 0, inner_lo = 255, inner_hi = 0;
  for (int i = 0; i < 16; ++i) {
    lo = std::min<int>(lo, values[i]), hi = std::max<int>(hi, values[i]);
    if (values[i] != 0 && values[i] != 255)
      inner_lo = std::min<int>(inner_lo, values[i]), inner_hi = std::max<int>(inner_hi, values[i]);
  }
  if (lo == hi) return write_block(evaluate(values, lo, hi), out);  // six-entry mode, entry 0 exact
  Fit best = evaluate(values, hi, lo);
  const bool has_extremes = lo == 0 || hi == 255;
  if (quality != Quality::Fast || has_extremes) {
    // Six entries plus exact 0 and 255: wins when the block holds the extremes and little else.
    if (inner_lo > inner_hi) inner_lo = inner_hi = lo == 0 ? 0 : 255;
    keep_better(best, evaluate(values, inner_lo, inner_hi));
  }
  if (quality != Quality::Fast) {
    Fit eight = evaluate(values, hi, lo);
    for (int i = 0; i < 3 && refine(values, eight); ++i) {}
    keep_better(best, eight);
    Fit six = evaluate(values, std::min(inner_lo, inner_hi), inner_hi);
    for (int i = 0; i < 3 && refine(values, six); ++i) {}
    keep_better(best, six);
  }
  if (quality == Quality::Best) search_neighbourhood(values, best, 2);
  write_block(best, out);
}

}  // namespace specula::compress
