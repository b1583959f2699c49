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

Block load_block(const uint8_t rgba[64], bool punch_through) {
  Block block;
  for (int i = 0; i < 16; ++i) {
    block.r[i] = rgba[4 * i + 0];
    block.g[i] = rgba[4 * i + 1];
    block.b[i] = rgba[4 * i + 2];
    const bool opaque = !punch_through || rgba[4 * i + 3] >= 128;
    block.weight[i] = opaque ? 1.0f : 0.0f;
    block.opaque += opaque;
    block.packed[i] = opaque ? uint64_t(rgba[4 * i]) | uint64_t(rgba[4 * i + 1]) << 16 | uint64_t(rgba[4 * i + 2]) << 32 | uint64_t(1) << 48 : 0;
    block.packed_total += block.packed[i];
  }
  return block;
}

Plan plan_for(Quality q) {
  switch (q) {
    case Quality::Fast: return {false, false, 0, -1, 0, 0};
    case Quality::Normal: return {false, false, 2, -1, 1, 16};
    case Quality::Best: return {true, true, 4, 0, 8, 0};
  }
  return {};
}

uint16_t quantise(float r, float g, float b) {
  const Tables& t = tables();
  return pack565(t.nearest5[size_t(clamp_byte(r))], t.nearest6[size_t(clamp_byte(g))], t.nearest5[size_t(clamp_byte(b))]);
}

// The nearest of four palette entries for all 16 texels at once, and the weighted squared error.
// One 16-lane vector per channel: GCC splits it into the vectors of the target, and the clones let
// AVX-512 machines take the whole block in one register (AVX2: two, baseline SSE2: four).
__attribute__((target_clones("avx512f", "avx2", "default")))
int nearest_entries(const Block& block, const float palette[4][3], uint8_t indices[16]) {
  using f16 = float __attribute__((vector_size(64)));
  using i16 = int32_t __attribute__((vector_size(64)));
  f16 r, g, b, w;
  std::memcpy(&r, block.r, sizeof r);
  std::memcpy(&g, block.g, sizeof g);
  std::memcpy(&b, block.b, sizeof b);
  std::memcpy(&w, block.weight, sizeof w);
  f16 best = {};
  i16 chosen = {};
  for (int k = 0; k < 4; ++k) {  // no helper returning a vector: its ABI would differ between the clones
    const f16 dr = r - palette[k][0], dg = g - palette[k][1], db = b - palette[k][2];
    const f16 d = dr * dr + dg * dg + db * db;
    const i16 closer = k == 0 ? (i16{} - 1) : d < best;
    best = closer ? d : best;
    chosen = closer ? (i16{} + k) : chosen;
  }
  // Transparent texels (weight 0) take index 3 and add no error.
  chosen = w != 0 ? chosen : (i16{} + 3);
  best *= w;
  float error = 0;
  for (int i = 0; i < 16; ++i) error += best[i], indices[i] = uint8_t(chosen[i]);
  return int(error);
}

Fit evaluate(const Block& block, uint16_t c0, uint16_t c1, bool three_colour, bool four_colour_only) {
  if (three_colour ? c0 > c1 : c0 < c1) std::swap(c0, c1);
  const Bc1Palette p = bc1_palette(c0, c1, four_colour_only);
  // Equal endpoints outside BC3 decode as three-colour: entry 3 is black there, so leave it out
  // (far outside the colour cube, no texel picks it).
  const bool three_entries = three_colour || (c0 == c1 && !four_colour_only);
  float palette[4][3];
  for (int k = 0; k < 4; ++k)
    for (int ch = 0; ch < 3; ++ch) palette[k][ch] = k == 3 && three_entries ? 1e4f : float(p[size_t(k)][size_t(ch)]);
  Fit fit;
  fit.c0 = c0;
  fit.c1 = c1;
  fit.three_colour = three_entries && !four_colour_only;
  fit.error = nearest_entries(block, palette, fit.indices);
  return fit;
}

namespace {

// Per palette entry: how many opaque texels chose it and the sum of their values per channel.
struct IndexHistogram {
  int count[4] = {0, 0, 0, 0};
  int sum[4][3] = {};
};

// Per-entry sums from bit planes of the indices rather than a scalar loop adding into
// h.sum[index] (consecutive texels on one entry would chain every add through memory): the sums
// over texels with index bit 0 set, bit 1 set and both set give all four entries with the block's
// total. Each texel's channels and a count of 1 share a 64-bit lane (16-bit fields; sums < 2^13).
__attribute__((target_clones("avx512f", "avx2", "default")))
void bit_plane_sums(const uint64_t packed[16], const uint8_t indices[16], uint64_t sums[3]) {
  uint64_t low = 0, high = 0, both = 0;
  for (int i = 0; i < 16; ++i) {
    const uint64_t bit0 = -uint64_t(indices[i] & 1), bit1 = -uint64_t(indices[i] >> 1);
    low += packed[i] & bit0, high += packed[i] & bit1, both += packed[i] & bit0 & bit1;
  }
  sums[0] = low, sums[1] = high, sums[2] = both;
}

IndexHistogram histogram(const Block& block, const uint8_t indices[16]) {
  uint64_t planes[3];
  bit_plane_sums(block.packed, indices, planes);
  const uint64_t entry3 = planes[2], entry1 = planes[0] - entry3, entry2 = planes[1] - entry3;
  const uint64_t entry[4] = {block.packed_total - entry1 - entry2 - entry3, entry1, entry2, entry3};
  IndexHistogram h;
  for (int k = 0; k < 4; ++k) {
    const uint64_t e = entry[k];
    h.sum[k][0] = int(e & 0xffff), h.sum[k][1] = int((e >> 16) & 0xffff), h.sum[k][2] = int((e >> 32) & 0xffff);
    h.count[k] = int(e >> 48);
  }
  return h;
}

// Of the four code pairs around (q0, q1) in one channel, the one whose decoded entries err least
// with the indices held: the error up to a constant is the sum over entries of n*p^2 - 2*p*S, each
// entry p decoded exactly as block_decoder.h does. The four pairs are the lanes of one vector (all
// terms are integers below 2^24, exact in floats); lanes past the top code never win.
void best_pair(const IndexHistogram& h, int ch, int q0, int q1, bool three_colour, int& code0, int& code1) {
  using f4 = float __attribute__((vector_size(16)));
  using i4 = int32_t __attribute__((vector_size(16)));
  const int top = ch == 1 ? 63 : 31;
  const auto expand = [ch, top](int c) { return float(ch == 1 ? expand6(std::min(c, top)) : expand5(std::min(c, top))); };
  const f4 ea = {expand(q0), expand(q0), expand(q0 + 1), expand(q0 + 1)};
  const f4 eb = {expand(q1), expand(q1 + 1), expand(q1), expand(q1 + 1)};
  const auto truncate = [](f4 v) { return __builtin_convertvector(__builtin_convertvector(v, i4), f4); };
  const auto term = [&](int k, f4 p) { return p * (float(h.count[k]) * p - float(2 * h.sum[k][ch])); };
  f4 error = term(0, ea) + term(1, eb);
  if (three_colour) {
    error += term(2, truncate((ea + eb + 1.0f) * 0.5f));
  } else {
    // n/3 truncated: 1/3 as a float is slightly above a third and n <= 766, so multiples of 3 stay whole.
    error += term(2, truncate((2.0f * ea + eb + 1.0f) * (1.0f / 3.0f)));
    error += term(3, truncate((ea + 2.0f * eb + 1.0f) * (1.0f / 3.0f)));
  }
  // The first lane of least error, without branches (their outcome is a coin toss per block).
  const float out_a = q0 >= top ? 1e30f : 0.0f, out_b = q1 >= top ? 1e30f : 0.0f;
  const float e0 = error[0], e1 = error[1] + out_b, e2 = error[2] + out_a, e3 = error[3] + out_a + out_b;
  const int low = e1 < e0 ? 1 : 0, high = e3 < e2 ? 3 : 2;
  const int best = std::min(e2, e3) < std::min(e0, e1) ? high : low;
  code0 = q0 + (best >> 1), code1 = q1 + (best & 1);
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
    const int q0 = below[size_t(clamp_byte(float(bb * ax[ch] - ab * bx[ch]) * f))];
    const int q1 = below[size_t(clamp_byte(float(aa * bx[ch] - ab * ax[ch]) * f))];
    best_pair(h, ch, q0, q1, three_colour, code0[ch], code1[ch]);
  }
  c0 = pack565(code0[0], code0[1], code0[2]);
  c1 = pack565(code1[0], code1[1], code1[2]);
  return true;
}

namespace {

// evaluate() orders the endpoints for the mode; swapping them exchanges entries 0 and 1 (and,
// four-colour, 2 and 3). Settled: the evaluated indices are the ones the endpoints were solved for.
Fit evaluate_solved(const Block& block, const uint8_t indices[16], uint16_t c0, uint16_t c1, bool three_colour,
                    bool four_colour_only) {
  const bool swapped = three_colour ? c0 > c1 : c0 < c1;
  Fit fit = evaluate(block, c0, c1, three_colour, four_colour_only);
  fit.settled = fit.three_colour == three_colour;
  for (int i = 0; i < 16 && fit.settled; ++i) {
    const int k = indices[i];
    fit.settled = fit.indices[i] == (!swapped || (three_colour && k >= 2) ? k : k ^ 1);
  }
  return fit;
}

}  // namespace

bool solve_and_evaluate(const Block& block, const uint8_t indices[16], bool three_colour, bool four_colour_only, Fit& fit) {
  uint16_t c0 = 0, c1 = 0;
  if (!solve_endpoints(block, indices, three_colour, c0, c1)) return false;
  fit = evaluate_solved(block, indices, c0, c1, three_colour, four_colour_only);
  return true;
}

bool refine_least_squares(const Block& block, Fit& fit, bool four_colour_only) {
  if (fit.settled) return false;  // solving again would give the same endpoints
  uint16_t c0 = 0, c1 = 0;
  if (!solve_endpoints(block, fit.indices, fit.three_colour, c0, c1)) return false;
  if ((c0 == fit.c0 && c1 == fit.c1) || (c0 == fit.c1 && c1 == fit.c0)) return false;
  const Fit candidate = evaluate_solved(block, fit.indices, c0, c1, fit.three_colour, four_colour_only);
  if (candidate.error >= fit.error) return false;
  fit = candidate;
  return true;
}

}  // namespace specula::compress::bc1
