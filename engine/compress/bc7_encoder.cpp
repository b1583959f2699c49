#include "compress/bc7_encoder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "compress/bc7_tables.h"

namespace specula::compress {

namespace {

using Texels = std::array<std::array<int, 4>, 16>;
using Endpoint = std::array<int, 4>;  // 8-bit RGBA as decoded: 2 * code + p-bit
using Endpointf = std::array<float, 4>;

struct Candidate {
  Endpoint e0{}, e1{};
  std::array<uint8_t, 16> indices{};
  int error = 0;
};

// Every texel's nearest of the 16 decoded palette entries, by squared RGBA error (the decoder's
// exact palette, as every candidate is judged).
void assign_indices(const Texels& texels, Candidate& c) {
  int palette[16][4];
  for (int i = 0; i < 16; ++i)
    for (int ch = 0; ch < 4; ++ch) palette[i][ch] = bc7::interpolate(c.e0[size_t(ch)], c.e1[size_t(ch)], bc7::kWeights4[size_t(i)]);
  int total = 0;
  for (size_t t = 0; t < 16; ++t) {
    int best = 1 << 30, best_index = 0;
    for (int i = 0; i < 16; ++i) {
      int d = 0;
      for (size_t ch = 0; ch < 4; ++ch) {
        const int diff = texels[t][ch] - palette[i][ch];
        d += diff * diff;
      }
      if (d < best) best = d, best_index = i;
    }
    c.indices[t] = uint8_t(best_index);
    total += best;
  }
  c.error = total;
}

// The 8-bit endpoint nearest `v` per channel whose lowest bit is `pbit`.
Endpoint quantize(const Endpointf& v, int pbit) {
  Endpoint e{};
  for (size_t ch = 0; ch < 4; ++ch) {
    const int code = std::clamp(int(std::lround((v[ch] - float(pbit)) / 2.0f)), 0, 127);
    e[ch] = 2 * code + pbit;
  }
  return e;
}

// Of the four p-bit pairs, the quantised endpoints (with their indices) that err least. An opaque
// block must decode to alpha 255 exactly, which only alpha code 127 with p-bit 1 gives, so its
// endpoints take p-bits 1 and 1 (the p-bit is shared with the colour channels).
Candidate best_quantised(const Texels& texels, const Endpointf& e0, const Endpointf& e1, bool opaque) {
  Candidate best;
  best.error = 1 << 30;
  for (int p0 = opaque ? 1 : 0; p0 < 2; ++p0)
    for (int p1 = opaque ? 1 : 0; p1 < 2; ++p1) {
      Candidate c{.e0 = quantize(e0, p0), .e1 = quantize(e1, p1)};
      if (opaque) c.e0[3] = c.e1[3] = 255;
      assign_indices(texels, c);
      if (c.error < best.error) best = c;
    }
  return best;
}

// The endpoints that fit the texels best for the candidate's indices (least squares, the 2x2
// normal equations shared by the four channels); false when every texel has the same weight.
bool least_squares(const Texels& texels, const Candidate& c, Endpointf& e0, Endpointf& e1) {
  float aa = 0, ab = 0, bb = 0;
  Endpointf ra{}, rb{};
  for (size_t t = 0; t < 16; ++t) {
    const float w = float(bc7::kWeights4[c.indices[t]]) / 64.0f, v = 1.0f - w;
    aa += v * v, ab += v * w, bb += w * w;
    for (size_t ch = 0; ch < 4; ++ch) ra[ch] += v * float(texels[t][ch]), rb[ch] += w * float(texels[t][ch]);
  }
  const float det = aa * bb - ab * ab;
  if (std::abs(det) < 1e-6f) return false;
  for (size_t ch = 0; ch < 4; ++ch) {
    e0[ch] = std::clamp((bb * ra[ch] - ab * rb[ch]) / det, 0.0f, 255.0f);
    e1[ch] = std::clamp((aa * rb[ch] - ab * ra[ch]) / det, 0.0f, 255.0f);
  }
  return true;
}

// The first endpoints: the extremes of the texels' projections on their principal axis (power
// iteration on the RGBA covariance).
void principal_extremes(const Texels& texels, Endpointf& e0, Endpointf& e1) {
  Endpointf mean{};
  for (const auto& t : texels)
    for (size_t ch = 0; ch < 4; ++ch) mean[ch] += float(t[ch]) / 16.0f;
  float cov[4][4] = {};
  for (const auto& t : texels)
    for (size_t i = 0; i < 4; ++i)
      for (size_t j = 0; j < 4; ++j) cov[i][j] += (float(t[i]) - mean[i]) * (float(t[j]) - mean[j]);
  Endpointf axis{1, 1, 1, 1};
  for (int step = 0; step < 8; ++step) {
    Endpointf next{};
    for (size_t i = 0; i < 4; ++i)
      for (size_t j = 0; j < 4; ++j) next[i] += cov[i][j] * axis[j];
    const float norm = std::sqrt(next[0] * next[0] + next[1] * next[1] + next[2] * next[2] + next[3] * next[3]);
    if (norm < 1e-6f) break;
    for (size_t i = 0; i < 4; ++i) axis[i] = next[i] / norm;
  }
  float lo = 1e30f, hi = -1e30f;
  for (const auto& t : texels) {
    float d = 0;
    for (size_t ch = 0; ch < 4; ++ch) d += (float(t[ch]) - mean[ch]) * axis[ch];
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  for (size_t ch = 0; ch < 4; ++ch) {
    e0[ch] = std::clamp(mean[ch] + lo * axis[ch], 0.0f, 255.0f);
    e1[ch] = std::clamp(mean[ch] + hi * axis[ch], 0.0f, 255.0f);
  }
}

// One-step changes of each endpoint channel's 7-bit code (its p-bit held), kept where the error
// falls, until a pass finds none or `passes` run out.
// Alpha is left alone in an opaque block (it stays 255).
void endpoint_search(const Texels& texels, Candidate& best, int passes, bool opaque) {
  for (int pass = 0; pass < passes; ++pass) {
    bool improved = false;
    for (int which = 0; which < 2; ++which)
      for (size_t ch = 0; ch < (opaque ? 3u : 4u); ++ch)
        for (int step : {-2, 2}) {
          Candidate c = best;
          int& v = (which == 0 ? c.e0 : c.e1)[ch];
          if (v + step < 0 || v + step > 255) continue;
          v += step;
          assign_indices(texels, c);
          if (c.error < best.error) best = c, improved = true;
        }
    if (!improved) return;
  }
}

class BitWriter {
 public:
  explicit BitWriter(uint8_t out[16]) : out_(out) { std::memset(out_, 0, 16); }
  void write(int value, int bits) {
    for (int i = 0; i < bits; ++i, ++position_)
      out_[position_ >> 3] = uint8_t(out_[position_ >> 3] | (((value >> i) & 1) << (position_ & 7)));
  }

 private:
  uint8_t* out_;
  int position_ = 0;
};

// Mode 6's layout: mode bits 0000001, R0 R1 G0 G1 B0 B1 A0 A1 (7 bits each), p-bits P0 P1, then
// sixteen 4-bit indices, texel 0's (the anchor) in 3 bits: its top bit must be 0, so the
// endpoints are swapped (and the indices mirrored) when it is not.
void write_mode6(Candidate c, uint8_t out[16]) {
  if (c.indices[0] & 8) {
    std::swap(c.e0, c.e1);
    for (uint8_t& i : c.indices) i = uint8_t(15 - i);
  }
  BitWriter bits(out);
  bits.write(1 << 6, 7);
  for (size_t ch = 0; ch < 4; ++ch) bits.write(c.e0[ch] >> 1, 7), bits.write(c.e1[ch] >> 1, 7);
  bits.write(c.e0[0] & 1, 1);
  bits.write(c.e1[0] & 1, 1);
  bits.write(c.indices[0], 3);
  for (size_t t = 1; t < 16; ++t) bits.write(c.indices[t], 4);
}

}  // namespace

void encode_bc7_block(const uint8_t rgba[64], Quality quality, uint8_t out[16]) {
  Texels texels;
  bool opaque = true;
  for (size_t t = 0; t < 16; ++t) {
    for (size_t ch = 0; ch < 4; ++ch) texels[t][ch] = rgba[4 * t + ch];
    opaque = opaque && texels[t][3] == 255;
  }
  Endpointf e0, e1;
  principal_extremes(texels, e0, e1);
  Candidate best = best_quantised(texels, e0, e1, opaque);
  // Least squares on the indices, requantised with the p-bits chosen again, while it helps.
  const int refinements = quality == Quality::Fast ? 1 : quality == Quality::Normal ? 3 : 8;
  for (int r = 0; r < refinements && best.error > 0; ++r) {
    if (!least_squares(texels, best, e0, e1)) break;
    const Candidate next = best_quantised(texels, e0, e1, opaque);
    if (next.error >= best.error) break;
    best = next;
  }
  if (quality != Quality::Fast && best.error > 0) endpoint_search(texels, best, quality == Quality::Best ? 8 : 1, opaque);
  write_mode6(best, out);
}

}  // namespace specula::compress
