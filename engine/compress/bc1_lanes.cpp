#include "compress/bc1_lanes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "compress/bc1_fit.h"
#include "compress/bc1_tables.h"

// Every step below mirrors its counterpart in bc1_encoder.cpp / bc1_fit.cpp operation for operation, so that
// the floats round the same way in each lane as in the scalar code (this file is compiled with
// -ffp-contract=off: a fused multiply-add in one clone would round differently). Integer-valued
// floats (palette distances, least-squares terms) are exact in any order.

namespace specula::compress {

namespace {

constexpr int kLanes = 16;
using f16 = float __attribute__((vector_size(64)));
using i16 = int32_t __attribute__((vector_size(64)));

// Helpers take vectors by reference and are always inlined into the cloned function that calls
// them: a vector passed by value has a different ABI in each clone.
#define LANE_INLINE [[gnu::always_inline]] inline

// Sixteen blocks: per texel and channel a vector holding that texel of each block.
struct Group {
  f16 r[16], g[16], b[16];
  f16 norm[16];  // r^2 + g^2 + b^2
};

// bc1::Fit in lanes.
struct LaneFit {
  i16 c0, c1;  // in the order the block stores them
  i16 index[16];
  f16 error;    // squared RGB error, a whole number
  i16 settled;  // -1 where the endpoints are the least-squares solution for these very indices
};

struct LaneAxis {
  f16 mean[3];
  f16 t[16];
  f16 t_min, t_max, norm2;
};

// Per palette entry: the texels that chose it and the sums of their channels (whole numbers).
struct LaneHistogram {
  f16 count[4];
  f16 sum[4][3];
};

// Lane c of the result is lane idx[c] of a:b (0-15 a, 16-31 b). GCC's __builtin_shuffle takes
// the indices as a vector; clang (the fuzz build) has no such builtin, and takes a lane loop. A
// macro, not a function: GCC rejects a vector returned by a function of the baseline target.
#if defined(__clang__)
#define LANE_SHUFFLE(a, b, idx)                                                                     \
  ([&] {                                                                                            \
    i16 shuffled_;                                                                                  \
    for (int c_ = 0; c_ < 16; ++c_) shuffled_[c_] = (idx)[c_] < 16 ? (a)[(idx)[c_]] : (b)[(idx)[c_] - 16]; \
    return shuffled_;                                                                               \
  }())
#else
#define LANE_SHUFFLE(a, b, idx) __builtin_shuffle(a, b, idx)
#endif

// Whether any lane is set: halves folded onto each other (one shuffle each) rather than sixteen
// lane extractions.
LANE_INLINE bool any(const i16& mask) {
  i16 m = mask | LANE_SHUFFLE(mask, mask, (i16{8, 9, 10, 11, 12, 13, 14, 15, 0, 1, 2, 3, 4, 5, 6, 7}));
  m |= LANE_SHUFFLE(m, m, (i16{4, 5, 6, 7, 0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3}));
  m |= LANE_SHUFFLE(m, m, (i16{2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1}));
  m |= LANE_SHUFFLE(m, m, (i16{1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0}));
  return m[0] != 0;
}

// `to` takes `from` in the lanes set in `take`. Bitwise rather than `take ? from : to`: GCC
// lowers a vector ?: whose condition is not a comparison in place lane by lane.
LANE_INLINE void keep(const i16& take, const i16& from, i16& to) { to = (from & take) | (to & ~take); }
LANE_INLINE void keep(const i16& take, const f16& from, f16& to) { to = (f16)(((i16)from & take) | ((i16)to & ~take)); }

LANE_INLINE void select_fit(const i16& take, const LaneFit& from, LaneFit& to) {
  keep(take, from.c0, to.c0);
  keep(take, from.c1, to.c1);
  for (int i = 0; i < 16; ++i) keep(take, from.index[i], to.index[i]);
  keep(take, from.error, to.error);
  keep(take, from.settled, to.settled);
}

// 5-bit (red, blue) or 6-bit (green: ch 1) codes widened to 8 bits by bit replication.
LANE_INLINE void expand_code(const i16& c, int ch, i16& out) { out = ch == 1 ? (c << 2) | (c >> 4) : (c << 3) | (c >> 2); }

// A channel of 5:6:5 endpoints (0 red, 1 green, 2 blue) widened to 8 bits.
LANE_INLINE void expand_channel(const i16& endpoint, int ch, i16& out) {
  expand_code(ch == 0 ? (endpoint >> 11) & 31 : ch == 1 ? (endpoint >> 5) & 63 : endpoint & 31, ch, out);
}

// n/3 truncated, as bc1_fit.cpp's best_pair computes it (exact for n <= 766).
LANE_INLINE void third(const f16& n, f16& out) {
  out = __builtin_convertvector(__builtin_convertvector(n * (1.0f / 3.0f), i16), f16);
}

// bc1::evaluate for one mode: orders the endpoints, decodes the palette, nearest entry per texel.
// Equal endpoints outside BC3 decode as three-colour there; every entry then equals the endpoint
// in both modes, so the indices (all 0) and the error are the same as here.
template <bool Three>
LANE_INLINE void evaluate(const Group& g, const i16& first, const i16& second, LaneFit& fit) {
  const i16 swap = Three ? first > second : first < second;
  fit.c0 = first, fit.c1 = second;
  keep(swap, second, fit.c0), keep(swap, first, fit.c1);
  constexpr int kEntries = Three ? 3 : 4;
  f16 palette[4][3];
  for (int ch = 0; ch < 3; ++ch) {
    i16 a, b;
    expand_channel(fit.c0, ch, a);
    expand_channel(fit.c1, ch, b);
    palette[0][ch] = __builtin_convertvector(a, f16);
    palette[1][ch] = __builtin_convertvector(b, f16);
    if (Three) {
      palette[2][ch] = __builtin_convertvector((a + b + 1) >> 1, f16);
    } else {
      third(__builtin_convertvector(2 * a + b + 1, f16), palette[2][ch]);
      third(__builtin_convertvector(a + 2 * b + 1, f16), palette[3][ch]);
    }
  }
  // |x - p|^2 = |x|^2 + (|p|^2 - 2 x.p): the bracket decides the nearest entry, |x|^2 is the
  // texel's own. Every term is a whole number below 2^24, so this is exactly the scalar distance.
  f16 twice[4][3], norm[4];
  for (int k = 0; k < kEntries; ++k) {
    norm[k] = palette[k][0] * palette[k][0] + palette[k][1] * palette[k][1] + palette[k][2] * palette[k][2];
    for (int ch = 0; ch < 3; ++ch) twice[k][ch] = 2.0f * palette[k][ch];
  }
  f16 error = {};
  for (int i = 0; i < 16; ++i) {
    f16 best = norm[0] - (g.r[i] * twice[0][0] + g.g[i] * twice[0][1] + g.b[i] * twice[0][2]);
    i16 chosen = {};
    for (int k = 1; k < kEntries; ++k) {
      const f16 d = norm[k] - (g.r[i] * twice[k][0] + g.g[i] * twice[k][1] + g.b[i] * twice[k][2]);
      const i16 closer = d < best;
      keep(closer, d, best);
      keep(closer, i16{} + k, chosen);
    }
    fit.index[i] = chosen;
    error += best + g.norm[i];
  }
  fit.error = error;
  fit.settled = i16{};
}

template <bool Three>
LANE_INLINE void histogram(const Group& g, const i16 index[16], LaneHistogram& h) {
  constexpr int kEntries = Three ? 3 : 4;
  for (int k = 0; k < 4; ++k) h.count[k] = h.sum[k][0] = h.sum[k][1] = h.sum[k][2] = f16{};
  for (int i = 0; i < 16; ++i)
    for (int k = 0; k < kEntries; ++k) {
      const i16 on = index[i] == k;
      h.count[k] -= __builtin_convertvector(on, f16);  // on is -1
      h.sum[k][0] += (f16)((i16)g.r[i] & on);
      h.sum[k][1] += (f16)((i16)g.g[i] & on);
      h.sum[k][2] += (f16)((i16)g.b[i] & on);
    }
}

// bc1_tables' below5/below6: the largest code whose expansion is at most v. v >> 3 (v >> 2)
// expands to at least 8x (4x) of itself, and one code less always expands to at most v.
LANE_INLINE void below(const i16& v, int ch, i16& code) {
  if (ch == 1) {
    code = v >> 2;
    code += ((code << 2) | (code >> 4)) > v;  // a true comparison is -1
  } else {
    code = v >> 3;
    code += ((code << 3) | (code >> 2)) > v;
  }
}

// bc1_fit.cpp's clamp_byte.
LANE_INLINE void clamp_byte(const f16& v, i16& out) {
  const f16 clamped = v < 0.0f ? f16{} : (255.0f < v ? f16{} + 255.0f : v);
  out = __builtin_convertvector(clamped + 0.5f, i16);
}

// bc1_fit.cpp's best_pair: of the four code pairs around (q0, q1), the first whose decoded
// entries err least with the indices held.
template <bool Three>
LANE_INLINE void best_pair(const LaneHistogram& h, int ch, const i16& q0, const i16& q1, i16& code0, i16& code1) {
  const int top = ch == 1 ? 63 : 31;
  f16 ea[2], eb[2];
  for (int step = 0; step < 2; ++step) {
    const i16 a = q0 + step, b = q1 + step;
    i16 wide;
    expand_code(a < top ? a : i16{} + top, ch, wide);
    ea[step] = __builtin_convertvector(wide, f16);
    expand_code(b < top ? b : i16{} + top, ch, wide);
    eb[step] = __builtin_convertvector(wide, f16);
  }
  f16 error[4];
  for (int j = 0; j < 4; ++j) {
    const f16& pa = ea[j >> 1];
    const f16& pb = eb[j & 1];
    f16 e = pa * (h.count[0] * pa - 2.0f * h.sum[0][ch]) + pb * (h.count[1] * pb - 2.0f * h.sum[1][ch]);
    f16 p;
    if (Three) {
      p = __builtin_convertvector(__builtin_convertvector((pa + pb + 1.0f) * 0.5f, i16), f16);
      e += p * (h.count[2] * p - 2.0f * h.sum[2][ch]);
    } else {
      third(2.0f * pa + pb + 1.0f, p);
      e += p * (h.count[2] * p - 2.0f * h.sum[2][ch]);
      third(pa + 2.0f * pb + 1.0f, p);
      e += p * (h.count[3] * p - 2.0f * h.sum[3][ch]);
    }
    error[j] = e;
  }
  const f16 out_a = q0 >= top ? f16{} + 1e30f : f16{}, out_b = q1 >= top ? f16{} + 1e30f : f16{};
  const f16 e0 = error[0], e1 = error[1] + out_b, e2 = error[2] + out_a, e3 = error[3] + out_a + out_b;
  const i16 low = e1 < e0 ? i16{} + 1 : i16{}, high = e3 < e2 ? i16{} + 3 : i16{} + 2;
  const f16 min01 = e1 < e0 ? e1 : e0, min23 = e3 < e2 ? e3 : e2;  // std::min(a, b): b < a ? b : a
  const i16 best = min23 < min01 ? high : low;
  code0 = q0 + (best >> 1), code1 = q1 + (best & 1);
}

// bc1::solve_endpoints; `solvable` is 0 where the indices leave the system singular.
template <bool Three>
LANE_INLINE void solve(const Group& g, const i16 index[16], i16& c0, i16& c1, i16& solvable) {
  static constexpr int kFour[4] = {3, 0, 2, 1}, kThree[4] = {2, 0, 1, 0};
  const int* alpha = Three ? kThree : kFour;
  constexpr int kScale = Three ? 2 : 3;
  LaneHistogram h;
  histogram<Three>(g, index, h);
  i16 aa = {}, ab = {}, bb = {}, ax[3] = {}, bx[3] = {};
  for (int k = 0; k < (Three ? 3 : 4); ++k) {
    const int a = alpha[k], b = kScale - a;
    const i16 n = __builtin_convertvector(h.count[k], i16);
    aa += n * (a * a), ab += n * (a * b), bb += n * (b * b);
    for (int ch = 0; ch < 3; ++ch) {
      const i16 s = __builtin_convertvector(h.sum[k][ch], i16);
      ax[ch] += a * s, bx[ch] += b * s;
    }
  }
  const i16 det = aa * bb - ab * ab;
  solvable = det != 0;
  const f16 f = float(kScale) / __builtin_convertvector(det, f16);
  i16 code0[3], code1[3];
  for (int ch = 0; ch < 3; ++ch) {
    i16 v0, v1, q0, q1;
    clamp_byte(__builtin_convertvector(bb * ax[ch] - ab * bx[ch], f16) * f, v0);
    clamp_byte(__builtin_convertvector(aa * bx[ch] - ab * ax[ch], f16) * f, v1);
    below(v0, ch, q0);
    below(v1, ch, q1);
    best_pair<Three>(h, ch, q0, q1, code0[ch], code1[ch]);
  }
  c0 = (code0[0] << 11) | (code0[1] << 5) | code0[2];
  c1 = (code1[0] << 11) | (code1[1] << 5) | code1[2];
}

// bc1_fit.cpp's evaluate_solved: evaluates and marks the lanes whose indices are the solved ones.
template <bool Three>
LANE_INLINE void evaluate_solved(const Group& g, const i16 index[16], const i16& c0, const i16& c1, LaneFit& fit) {
  const i16 swapped = Three ? c0 > c1 : c0 < c1;
  evaluate<Three>(g, c0, c1, fit);
  i16 settled = i16{} - 1;
  for (int i = 0; i < 16; ++i) {
    const i16 k = index[i];
    i16 expected = k;
    keep(swapped, Three ? (k >= 2 ? k : k ^ 1) : k ^ 1, expected);
    settled &= fit.index[i] == expected;
  }
  fit.settled = settled;
}

// bc1_encoder.cpp's principal_axis (every texel opaque: the weights are 1).
LANE_INLINE void principal_axis(const Group& g, LaneAxis& axis) {
  f16 m0 = {}, m1 = {}, m2 = {};
  for (int i = 0; i < 16; ++i) m0 += g.r[i], m1 += g.g[i], m2 += g.b[i];
  m0 /= 16.0f, m1 /= 16.0f, m2 /= 16.0f;
  axis.mean[0] = m0, axis.mean[1] = m1, axis.mean[2] = m2;
  f16 c00 = {}, c01 = {}, c02 = {}, c11 = {}, c12 = {}, c22 = {};
  for (int i = 0; i < 16; ++i) {
    const f16 r = g.r[i] - m0, gr = g.g[i] - m1, b = g.b[i] - m2;
    c00 += r * r, c01 += r * gr, c02 += r * b, c11 += gr * gr, c12 += gr * b, c22 += b * b;
  }
  const i16 first = (c00 >= c11) & (c00 >= c22), second = ~first & (c11 >= c22);
  f16 v0 = c02, v1 = c12, v2 = c22;
  keep(second, c01, v0), keep(second, c11, v1), keep(second, c12, v2);
  keep(first, c00, v0), keep(first, c01, v1), keep(first, c02, v2);
  for (int iteration = 0; iteration < 4; ++iteration) {
    const f16 x = c00 * v0 + c01 * v1 + c02 * v2;
    const f16 y = c01 * v0 + c11 * v1 + c12 * v2;
    const f16 z = c02 * v0 + c12 * v1 + c22 * v2;
    // |x| by clearing the sign bit (std::fabs).
    const f16 ax = (f16)((i16)x & 0x7fffffff), ay = (f16)((i16)y & 0x7fffffff), az = (f16)((i16)z & 0x7fffffff);
    const f16 myz = ay < az ? az : ay;  // std::max(a, b): a < b ? b : a
    const f16 m = ax < myz ? myz : ax;
    const i16 moving = m > 0.0f;  // the scalar loop stops where m <= 0: v stays
    const f16 inverse = 1.0f / m;
    keep(moving, x * inverse, v0), keep(moving, y * inverse, v1), keep(moving, z * inverse, v2);
  }
  f16 norm2 = v0 * v0 + v1 * v1 + v2 * v2;
  const i16 flat = norm2 < 1e-12f;
  keep(flat, f16{} + 1.0f, v0), keep(flat, f16{} + 1.0f, v1), keep(flat, f16{} + 1.0f, v2);
  keep(flat, f16{} + 3.0f, norm2);
  const f16 inverse_norm2 = 1.0f / norm2;
  f16 t_min = f16{} + 1e30f, t_max = f16{} - 1e30f;
  for (int i = 0; i < 16; ++i) {
    const f16 t = ((g.r[i] - m0) * v0 + (g.g[i] - m1) * v1 + (g.b[i] - m2) * v2) * inverse_norm2;
    axis.t[i] = t;
    t_min = t < t_min ? t : t_min;
    t_max = t_max < t ? t : t_max;
  }
  axis.t_min = t_min, axis.t_max = t_max;
  axis.norm2 = norm2;
}

// bc1_encoder.cpp's refine in the lanes set in `active`: least squares over the fit's indices
// while it lowers the error.
template <bool Three>
LANE_INLINE void refine(const Group& g, int iterations, const i16& lanes, LaneFit& best) {
  i16 active = lanes;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    active &= ~best.settled;
    if (!any(active)) break;
    i16 s0, s1, solvable;
    solve<Three>(g, best.index, s0, s1, solvable);
    const i16 same = ((s0 == best.c0) & (s1 == best.c1)) | ((s0 == best.c1) & (s1 == best.c0));
    active &= solvable & ~same;
    LaneFit candidate;
    evaluate_solved<Three>(g, best.index, s0, s1, candidate);
    active &= candidate.error < best.error;
    select_fit(active, candidate, best);
  }
}

// bc1_encoder.cpp's fit_mode for the fast and normal plans: the projected least squares, the
// mean colour on nearly uniform blocks, refinements. `fitted` is 0 where the projected fit has no
// solution (the scalar code then starts from the extremes: those blocks go to it).
template <bool Three>
LANE_INLINE void fit_mode(const Group& g, const LaneAxis& axis, int iterations, LaneFit& best, i16& fitted) {
  const f16 span = axis.t_max - axis.t_min;
  fitted = span > 0.0f;
  constexpr int kTop = Three ? 2 : 3;
  const f16 to_bin = float(kTop) / span;
  i16 index[16];
  for (int i = 0; i < 16; ++i) {
    const f16 v = (axis.t[i] - axis.t_min) * to_bin + 0.5f;
    const i16 bin = __builtin_convertvector(v < 0.0f ? f16{} : (float(kTop) < v ? f16{} + float(kTop) : v), i16);
    // Bin 0 is the low end (c1, index 1), the top bin the high end (c0, index 0).
    if (Three) index[i] = bin == 0 ? i16{} + 1 : bin == 1 ? i16{} + 2 : i16{};
    else index[i] = bin == 0 ? i16{} + 1 : bin == 1 ? i16{} + 3 : bin == 2 ? i16{} + 2 : i16{};
  }
  i16 c0, c1, solvable;
  solve<Three>(g, index, c0, c1, solvable);
  fitted &= solvable;
  evaluate_solved<Three>(g, index, c0, c1, best);

  const i16 nearly_uniform = span * span * axis.norm2 < 144.0f;
  if (any(nearly_uniform)) {
    const bc1::Tables& t = bc1::tables();
    const auto& t5 = Three ? t.single3_5 : t.single4_5;
    const auto& t6 = Three ? t.single3_6 : t.single4_6;
    i16 m0 = {}, m1 = {};
    for (int l = 0; l < kLanes; ++l) {
      if (!nearly_uniform[l]) continue;
      const auto& r = t5[size_t(axis.mean[0][l] + 0.5f)];  // means of 8-bit values: in 0..255
      const auto& gr = t6[size_t(axis.mean[1][l] + 0.5f)];
      const auto& b = t5[size_t(axis.mean[2][l] + 0.5f)];
      m0[l] = bc1::pack565(r.e0, gr.e0, b.e0), m1[l] = bc1::pack565(r.e1, gr.e1, b.e1);
    }
    LaneFit mean;
    evaluate<Three>(g, m0, m1, mean);
    select_fit(nearly_uniform & (mean.error < best.error), mean, best);
  }

  refine<Three>(g, iterations, i16{} - 1, best);
}

// Sixteen blocks of 64 bytes into lanes; `single` is -1 where a block has one colour.
// A 16x16 transpose of the texels (a block per row to a texel per row) in four stages, each
// exchanging one bit of the row number with that bit of the column through two-vector shuffles.
LANE_INLINE void load(const uint8_t* rgba, Group& g, i16& single) {
  i16 w[16];
  for (int l = 0; l < kLanes; ++l) std::memcpy(&w[l], rgba + 64 * l, 64);
  for (int bit = 1; bit < 16; bit <<= 1) {
    i16 low, high;  // picks for the row without `bit` and the row with it, from (A, B) = 0..15, 16..31
    for (int c = 0; c < 16; ++c) {
      const bool set = (c & bit) != 0;
      low[c] = set ? 16 + c - bit : c;
      high[c] = set ? 16 + c : c + bit;
    }
    for (int row = 0; row < 16; ++row) {
      if (row & bit) continue;
      const i16 a = w[row], b = w[row + bit];
      w[row] = LANE_SHUFFLE(a, b, low);
      w[row + bit] = LANE_SHUFFLE(a, b, high);
    }
  }
  single = i16{} - 1;
  for (int i = 0; i < 16; ++i) {
    const i16 rgb = w[i] & 0xffffff;  // alpha is ignored
    single &= rgb == (w[0] & 0xffffff);
    g.r[i] = __builtin_convertvector(rgb & 255, f16);
    g.g[i] = __builtin_convertvector((rgb >> 8) & 255, f16);
    g.b[i] = __builtin_convertvector(rgb >> 16, f16);
    g.norm[i] = g.r[i] * g.r[i] + g.g[i] * g.g[i] + g.b[i] * g.b[i];
  }
}

LANE_INLINE void store(const LaneFit& fit, const i16& to_scalar, uint8_t* out, bool scalar[kLanes]) {
  i16 bits = {};
  for (int i = 0; i < 16; ++i) bits |= fit.index[i] << (2 * i);
  for (int l = 0; l < kLanes; ++l) {
    scalar[l] = to_scalar[l] != 0;
    uint8_t* block = out + 8 * l;
    const uint32_t c0 = uint32_t(fit.c0[l]), c1 = uint32_t(fit.c1[l]), b = uint32_t(bits[l]);
    block[0] = uint8_t(c0), block[1] = uint8_t(c0 >> 8), block[2] = uint8_t(c1), block[3] = uint8_t(c1 >> 8);
    for (int k = 0; k < 4; ++k) block[4 + k] = uint8_t(b >> (8 * k));
  }
}

// Fits sixteen blocks (alpha ignored) as bc1_encoder.cpp does up to its perturbation, for plans
// without the three-colour trial: their blocks, squared errors, and in `scalar` the lanes it
// leaves to the scalar encoder.
__attribute__((target_clones("avx512f", "avx2", "default")))
void encode_group(const uint8_t* rgba, const bc1::Plan& plan, uint8_t* out, bool scalar[kLanes], int error[kLanes]) {
  Group g;
  i16 single;
  load(rgba, g, single);
  LaneAxis axis;
  principal_axis(g, axis);
  LaneFit best;
  i16 fitted;
  fit_mode<false>(g, axis, plan.iterations, best, fitted);
  store(best, single | ~fitted, out, scalar);
  for (int l = 0; l < kLanes; ++l) error[l] = int(best.error[l]);
}

// bc1_encoder.cpp's perturb on sixteen four-colour blocks whose fits have endpoints c0, c1 (as
// stored: c0 > c1, or in BC3 c0 >= c1). A step to equal endpoints outside BC3 makes a
// three-colour fit that the scalar code goes on searching in three-colour mode: those blocks are
// left to it.
__attribute__((target_clones("avx512f", "avx2", "default")))
void perturb_group(const uint8_t* rgba, const int32_t first[kLanes], const int32_t second[kLanes], int passes,
                   bool four_colour_only, uint8_t* out, bool scalar[kLanes]) {
  Group g;
  i16 single, c0, c1;
  load(rgba, g, single);
  std::memcpy(&c0, first, sizeof c0);
  std::memcpy(&c1, second, sizeof c1);
  LaneFit fit;
  evaluate<false>(g, c0, c1, fit);
  i16 to_scalar = {};
  static constexpr int kShift[3] = {11, 5, 0}, kMax[3] = {31, 63, 31};
  i16 active = ~to_scalar;
  for (int pass = 0; pass < passes; ++pass) {
    i16 improved = {};
    for (int endpoint = 0; endpoint < 2; ++endpoint)
      for (int ch = 0; ch < 3; ++ch)
        for (int delta : {-1, 1}) {
          i16 c[2] = {fit.c0, fit.c1};
          const i16 value = ((c[endpoint] >> kShift[ch]) & kMax[ch]) + delta;
          const i16 valid = active & (value >= 0) & (value <= kMax[ch]);
          if (!any(valid)) continue;
          c[endpoint] = (c[endpoint] & ~(kMax[ch] << kShift[ch])) | (value << kShift[ch]);
          LaneFit candidate;
          evaluate<false>(g, c[0], c[1], candidate);
          const i16 take = valid & (candidate.error < fit.error);
          if (!four_colour_only) to_scalar |= take & (candidate.c0 == candidate.c1);
          select_fit(take, candidate, fit);
          improved |= take;
        }
    active &= improved & ~to_scalar;
    if (!any(active)) break;
    refine<false>(g, 1, active, fit);
  }
  store(fit, to_scalar, out, scalar);
}

}  // namespace

void encode_bc1_blocks(const uint8_t* rgba, size_t count, const Bc1Options& options, uint8_t* out) {
  const bool punch_through = options.punch_through_alpha && !options.four_colour_only;
  const bc1::Plan plan = bc1::plan_for(options.quality);
  // The lanes fit four-colour blocks from the projected least squares: a plan that also starts
  // from the extremes or tries three-colour blocks (best), and punch-through texels, are the
  // scalar encoder's.
  const bool tries_three_colour = plan.three_colour_above >= 0 && !options.four_colour_only;
  if (plan.extremes || plan.always_mean || tries_three_colour || punch_through) {
    for (size_t i = 0; i < count; ++i) encode_bc1_block(rgba + 64 * i, options, out + 8 * i);
    return;
  }
  // Blocks whose fit errs enough to be searched further, gathered so that the search fills its lanes.
  std::vector<size_t> search;
  uint8_t blocks[8 * kLanes];
  bool scalar[kLanes];
  int error[kLanes];
  for (size_t first = 0; first < count; first += kLanes) {
    const size_t n = std::min<size_t>(kLanes, count - first);
    uint8_t in[64 * kLanes];
    for (size_t l = 0; l < kLanes; ++l) std::memcpy(in + 64 * l, rgba + 64 * (first + std::min(l, n - 1)), 64);
    encode_group(in, plan, blocks, scalar, error);
    for (size_t l = 0; l < n; ++l) {
      if (scalar[l]) encode_bc1_block(in + 64 * l, options, out + 8 * (first + l));
      else std::memcpy(out + 8 * (first + l), blocks + 8 * l, 8);
      if (scalar[l] || plan.perturb_passes == 0 || error[l] <= plan.perturb_above * kBlockTexels) continue;
      // perturb_group searches four-colour blocks: a three-colour one (c0 <= c1 outside BC3) goes
      // to the scalar encoder, which searches it in its own mode.
      const uint8_t* stored = out + 8 * (first + l);
      const bool three_colour = !options.four_colour_only && (stored[0] | stored[1] << 8) <= (stored[2] | stored[3] << 8);
      if (three_colour) encode_bc1_block(in + 64 * l, options, out + 8 * (first + l));
      else search.push_back(first + l);
    }
  }
  for (size_t first = 0; first < search.size(); first += kLanes) {
    const size_t n = std::min<size_t>(kLanes, search.size() - first);
    // A partial group repeats its last block in the spare lanes.
    uint8_t in[64 * kLanes];
    int32_t c0[kLanes], c1[kLanes];
    for (size_t l = 0; l < kLanes; ++l) {
      const size_t block = search[first + std::min(l, n - 1)];
      std::memcpy(in + 64 * l, rgba + 64 * block, 64);
      const uint8_t* stored = out + 8 * block;
      c0[l] = stored[0] | stored[1] << 8, c1[l] = stored[2] | stored[3] << 8;
    }
    perturb_group(in, c0, c1, plan.perturb_passes, options.four_colour_only, blocks, scalar);
    for (size_t l = 0; l < n; ++l) {
      uint8_t* block = out + 8 * search[first + l];
      if (scalar[l]) encode_bc1_block(in + 64 * l, options, block);
      else std::memcpy(block, blocks + 8 * l, 8);
    }
  }
}

}  // namespace specula::compress
