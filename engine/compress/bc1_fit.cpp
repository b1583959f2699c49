#include "compress/bc1_fit.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "compress/bc1_tables.h"
#include "compress/block_decoder.h"

namespace specula::compress::bc1 {

namespace {

// Rounds to the nearest integer in 0..255 (adding 0.5 and truncating is exact once clamped).
int clamp_byte(float v) { return int(std::clamp(v, 0.0f, 255.0f) + 0.5f); }

}  // namespace

uint16_t quantise(float r, float g, float b) {
  const Tables& t = tables();
  return pack565(t.nearest5[size_t(clamp_byte(r))], t.nearest6[size_t(clamp_byte(g))], t.nearest5[size_t(clamp_byte(b))]);
}

Fit evaluate(const Block& block, uint16_t c0, uint16_t c1, bool three_colour, bool four_colour_only) {
  if (three_colour ? c0 > c1 : c0 < c1) std::swap(c0, c1);
  const Bc1Palette p = bc1_palette(c0, c1, four_colour_only);
  // Equal endpoints outside BC3 decode as three-colour: entry 3 is black there, so leave it out.
  const bool three_entries = three_colour || (c0 == c1 && !four_colour_only);
  // Four texels per vector (GCC/Clang vector extensions: SSE2 on x86-64, NEON on ARM). An entry
  // left out sits far outside the colour cube, so no texel picks it.
  using f4 = float __attribute__((vector_size(16)));
  using i4 = int32_t __attribute__((vector_size(16)));
  f4 pr[4], pg[4], pb[4];
  for (int k = 0; k < 4; ++k) {
    const bool unused = k == 3 && three_entries;
    pr[k] = f4{} + (unused ? 1e4f : float(p[size_t(k)][0]));
    pg[k] = f4{} + (unused ? 1e4f : float(p[size_t(k)][1]));
    pb[k] = f4{} + (unused ? 1e4f : float(p[size_t(k)][2]));
  }
  f4 error = {};
  alignas(16) int32_t index[16];
  for (int j = 0; j < 16; j += 4) {
    f4 r, g, b, w;
    std::memcpy(&r, block.r + j, sizeof r);
    std::memcpy(&g, block.g + j, sizeof g);
    std::memcpy(&b, block.b + j, sizeof b);
    std::memcpy(&w, block.weight + j, sizeof w);
    f4 best = (r - pr[0]) * (r - pr[0]) + (g - pg[0]) * (g - pg[0]) + (b - pb[0]) * (b - pb[0]);
    i4 chosen = {};
    for (int k = 1; k < 4; ++k) {
      const f4 d = (r - pr[k]) * (r - pr[k]) + (g - pg[k]) * (g - pg[k]) + (b - pb[k]) * (b - pb[k]);
      const i4 closer = d < best;
      best = closer ? d : best;
      chosen = closer ? (i4{} + k) : chosen;
    }
    error += best * w;
    std::memcpy(index + j, &chosen, sizeof chosen);
  }
  Fit fit;
  fit.c0 = c0;
  fit.c1 = c1;
  fit.three_colour = three_entries && !four_colour_only;
  for (int i = 0; i < 16; ++i) fit.indices[i] = uint8_t(block.weight[i] != 0 ? index[i] : 3);
  fit.error = int(error[0] + error[1] + error[2] + error[3]);
  return fit;
}

namespace {

// Per palette entry: how many opaque texels chose it and the sum of their values per channel.
struct IndexHistogram {
  int count[4] = {0, 0, 0, 0};
  int sum[4][3] = {};
};

IndexHistogram histogram(const Block& block, const uint8_t indices[16]) {
  IndexHistogram h;
  for (int i = 0; i < 16; ++i) {
    if (block.weight[i] == 0) continue;
    const int k = indices[i];
    ++h.count[k];
    h.sum[k][0] += int(block.r[i]), h.sum[k][1] += int(block.g[i]), h.sum[k][2] += int(block.b[i]);
  }
  return h;
}

// Error of one channel with the indices held, up to a constant: sum over entries of
// n*p^2 - 2*p*S, with each entry p decoded exactly as block_decoder.h does.
int channel_error(const IndexHistogram& h, int ch, int e0, int e1, bool three_colour) {
  const int p[4] = {e0, e1, three_colour ? (e0 + e1 + 1) / 2 : (2 * e0 + e1 + 1) / 3, (e0 + 2 * e1 + 1) / 3};
  int error = 0;
  for (int k = 0; k < (three_colour ? 3 : 4); ++k) error += h.count[k] * p[k] * p[k] - 2 * p[k] * h.sum[k][ch];
  return error;
}

}  // namespace

bool solve_endpoints(const Block& block, const uint8_t indices[16], bool three_colour, uint16_t& c0, uint16_t& c1) {
  // Weight of endpoint c0 in each palette entry, scaled to integers: four-colour thirds
  // (1, 0, 2/3, 1/3), three-colour halves (1, 0, 1/2).
  static constexpr int kFour[4] = {3, 0, 2, 1}, kThree[4] = {2, 0, 1, 0};
  const int* alpha = three_colour ? kThree : kFour;
  const int scale = three_colour ? 2 : 3;
  const IndexHistogram h = histogram(block, indices);
  int aa = 0, ab = 0, bb = 0, ax[3] = {0, 0, 0}, bx[3] = {0, 0, 0};
  for (int k = 0; k < (three_colour ? 3 : 4); ++k) {
    const int a = alpha[k], b = scale - a;
    aa += h.count[k] * a * a, ab += h.count[k] * a * b, bb += h.count[k] * b * b;
    for (int ch = 0; ch < 3; ++ch) ax[ch] += a * h.sum[k][ch], bx[ch] += b * h.sum[k][ch];
  }
  const int det = aa * bb - ab * ab;
  if (det == 0) return false;
  const float f = float(scale) / float(det);
  // Rounding each solution to its nearest code is not the best pair of codes: with the indices
  // held, each channel's error is separate, so try the two codes around each solution.
  const Tables& t = tables();
  int code0[3], code1[3];
  for (int ch = 0; ch < 3; ++ch) {
    const auto& below = ch == 1 ? t.below6 : t.below5;
    const int top = ch == 1 ? 63 : 31;
    const int q0 = below[size_t(clamp_byte(float(bb * ax[ch] - ab * bx[ch]) * f))];
    const int q1 = below[size_t(clamp_byte(float(aa * bx[ch] - ab * ax[ch]) * f))];
    int best = INT_MAX;
    for (int a = q0; a <= std::min(top, q0 + 1); ++a)
      for (int b = q1; b <= std::min(top, q1 + 1); ++b) {
        const int ea = ch == 1 ? expand6(a) : expand5(a), eb = ch == 1 ? expand6(b) : expand5(b);
        const int e = channel_error(h, ch, ea, eb, three_colour);
        if (e < best) best = e, code0[ch] = a, code1[ch] = b;
      }
  }
  c0 = pack565(code0[0], code0[1], code0[2]);
  c1 = pack565(code1[0], code1[1], code1[2]);
  return true;
}

bool refine_least_squares(const Block& block, Fit& fit, bool four_colour_only) {
  uint16_t c0 = 0, c1 = 0;
  if (!solve_endpoints(block, fit.indices, fit.three_colour, c0, c1)) return false;
  if ((c0 == fit.c0 && c1 == fit.c1) || (c0 == fit.c1 && c1 == fit.c0)) return false;
  const Fit candidate = evaluate(block, c0, c1, fit.three_colour, four_colour_only);
  if (candidate.error >= fit.error) return false;
  fit = candidate;
  return true;
}

}  // namespace specula::compress::bc1
