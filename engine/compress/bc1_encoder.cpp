#include "compress/bc1_encoder.h"

#include <algorithm>
#include <cmath>

#include "compress/bc1_fit.h"
#include "compress/bc1_tables.h"

namespace specula::compress {

namespace {

using bc1::Block;
using bc1::Fit;
using bc1::Plan;

bool single_colour(const Block& block, int& first) {
  first = -1;
  for (int i = 0; i < 16; ++i) {
    if (block.weight[i] == 0) continue;
    if (first < 0) first = i;
    else if (block.r[i] != block.r[first] || block.g[i] != block.g[first] || block.b[i] != block.b[first]) return false;
  }
  return true;
}

// The pair of endpoints whose interpolated entry is nearest the colour, per channel.
uint16_t single_colour_endpoint(const Block& block, int texel, bool three_colour, bool second) {
  const bc1::Tables& t = bc1::tables();
  const auto& t5 = three_colour ? t.single3_5 : t.single4_5;
  const auto& t6 = three_colour ? t.single3_6 : t.single4_6;
  const auto pick = [second](const bc1::EndpointPair& p) { return second ? p.e1 : p.e0; };
  return bc1::pack565(pick(t5[size_t(block.r[texel])]), pick(t6[size_t(block.g[texel])]),
                      pick(t5[size_t(block.b[texel])]));
}

Fit fit_single_colour(const Block& block, int texel, bool three_colour, bool four_colour_only) {
  return bc1::evaluate(block, single_colour_endpoint(block, texel, three_colour, false),
                       single_colour_endpoint(block, texel, three_colour, true), three_colour, four_colour_only);
}

void refine(const Block& block, Fit& fit, int iterations, bool four_colour_only);

// The principal axis of the block's colours (power iteration on the covariance) through their mean:
// each texel's position along it, and the quantised endpoints at the extreme positions.
struct Axis {
  float mean[3];
  float t[16];
  float t_min, t_max;
  float norm2;  // squared length of the axis vector: t^2 * norm2 is a squared distance in 8-bit units
  uint16_t high, low;
};

Axis principal_axis(const Block& block) {
  Axis axis;
  float* mean = axis.mean;
  mean[0] = mean[1] = mean[2] = 0;
  for (int i = 0; i < 16; ++i) {
    mean[0] += block.r[i] * block.weight[i];
    mean[1] += block.g[i] * block.weight[i];
    mean[2] += block.b[i] * block.weight[i];
  }
  for (int c = 0; c < 3; ++c) mean[c] /= float(block.opaque);
  float cov[6] = {0, 0, 0, 0, 0, 0};  // rr rg rb gg gb bb
  for (int i = 0; i < 16; ++i) {
    const float r = (block.r[i] - mean[0]) * block.weight[i], g = (block.g[i] - mean[1]) * block.weight[i],
                b = (block.b[i] - mean[2]) * block.weight[i];
    cov[0] += r * r, cov[1] += r * g, cov[2] += r * b, cov[3] += g * g, cov[4] += g * b, cov[5] += b * b;
  }
  // Start from the covariance column of the largest variance: never orthogonal to the axis.
  float v[3];
  if (cov[0] >= cov[3] && cov[0] >= cov[5]) v[0] = cov[0], v[1] = cov[1], v[2] = cov[2];
  else if (cov[3] >= cov[5]) v[0] = cov[1], v[1] = cov[3], v[2] = cov[4];
  else v[0] = cov[2], v[1] = cov[4], v[2] = cov[5];
  for (int iteration = 0; iteration < 4; ++iteration) {
    const float x = cov[0] * v[0] + cov[1] * v[1] + cov[2] * v[2];
    const float y = cov[1] * v[0] + cov[3] * v[1] + cov[4] * v[2];
    const float z = cov[2] * v[0] + cov[4] * v[1] + cov[5] * v[2];
    const float m = std::max(std::fabs(x), std::max(std::fabs(y), std::fabs(z)));
    if (m <= 0) break;
    const float inverse = 1.0f / m;  // one division on the iteration's dependency chain, not three
    v[0] = x * inverse, v[1] = y * inverse, v[2] = z * inverse;
  }
  float norm2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (norm2 < 1e-12f) v[0] = v[1] = v[2] = 1, norm2 = 3;  // no spread: any axis
  float t_min = 1e30f, t_max = -1e30f;
  const float inverse_norm2 = 1.0f / norm2;
  for (int i = 0; i < 16; ++i) {
    const float t = ((block.r[i] - mean[0]) * v[0] + (block.g[i] - mean[1]) * v[1] + (block.b[i] - mean[2]) * v[2]) * inverse_norm2;
    axis.t[i] = t;
    // Transparent texels take no part in the extremes.
    t_min = std::min(t_min, block.weight[i] != 0 ? t : 1e30f);
    t_max = std::max(t_max, block.weight[i] != 0 ? t : -1e30f);
  }
  axis.t_min = t_min, axis.t_max = t_max;
  axis.norm2 = norm2;
  axis.high = bc1::quantise(mean[0] + v[0] * t_max, mean[1] + v[1] * t_max, mean[2] + v[2] * t_max);
  axis.low = bc1::quantise(mean[0] + v[0] * t_min, mean[1] + v[1] * t_min, mean[2] + v[2] * t_min);
  return axis;
}

// Least squares before any quantisation: texels binned by their position between the extremes
// (as many bins as the mode has entries on the line), the endpoints solved for those bins.
bool projected_fit(const Block& block, const Axis& axis, bool three_colour, bool four_colour_only, Fit& fit) {
  const float span = axis.t_max - axis.t_min;
  if (span <= 0) return false;
  // Bin 0 is the low end (c1, index 1), the top bin the high end (c0, index 0).
  static constexpr uint8_t kFour[4] = {1, 3, 2, 0}, kThree[3] = {1, 2, 0};
  const int top = three_colour ? 2 : 3;
  const float to_bin = float(top) / span;
  uint8_t indices[16];
  for (int i = 0; i < 16; ++i) {
    const int bin = int(std::clamp((axis.t[i] - axis.t_min) * to_bin + 0.5f, 0.0f, float(top)));
    indices[i] = three_colour ? kThree[bin] : kFour[bin];
  }
  return bc1::solve_and_evaluate(block, indices, three_colour, four_colour_only, fit);
}

// The block's mean colour, fitted as a single colour: wins on nearly uniform blocks, where the
// extremes quantise to one code.
Fit mean_colour_fit(const Block& block, const Axis& axis, bool three_colour, bool four_colour_only) {
  const bc1::Tables& t = bc1::tables();
  const auto& t5 = three_colour ? t.single3_5 : t.single4_5;
  const auto& t6 = three_colour ? t.single3_6 : t.single4_6;
  const auto& r = t5[size_t(axis.mean[0] + 0.5f)];  // means of 8-bit values: in 0..255
  const auto& g = t6[size_t(axis.mean[1] + 0.5f)];
  const auto& b = t5[size_t(axis.mean[2] + 0.5f)];
  return bc1::evaluate(block, bc1::pack565(r.e0, g.e0, b.e0), bc1::pack565(r.e1, g.e1, b.e1), three_colour,
                       four_colour_only);
}

void keep_better(Fit& best, const Fit& candidate) {
  if (candidate.error < best.error) best = candidate;
}

// The best starting point of one mode, refined by least squares.
Fit fit_mode(const Block& block, const Axis& axis, bool three_colour, const Plan& plan, bool four_colour_only) {
  Fit best;
  const bool projected = projected_fit(block, axis, three_colour, four_colour_only, best);
  if (!projected || plan.extremes) keep_better(best, bc1::evaluate(block, axis.high, axis.low, three_colour, four_colour_only));
  // Nearly uniform blocks: the extremes fall within a step or two of 5:6:5 of each other.
  const float span = axis.t_max - axis.t_min;
  const bool nearly_uniform = span * span * axis.norm2 < 144.0f;
  if (plan.always_mean || nearly_uniform) keep_better(best, mean_colour_fit(block, axis, three_colour, four_colour_only));
  refine(block, best, plan.iterations, four_colour_only);
  return best;
}

void refine(const Block& block, Fit& fit, int iterations, bool four_colour_only) {
  for (int i = 0; i < iterations; ++i)
    if (!bc1::refine_least_squares(block, fit, four_colour_only)) break;
}

// Greedy descent over one-step changes of each endpoint channel, re-fitting indices each time.
void perturb(const Block& block, Fit& fit, int passes, bool four_colour_only) {
  static constexpr int kShift[3] = {11, 5, 0}, kMax[3] = {31, 63, 31};
  for (int pass = 0; pass < passes; ++pass) {
    bool improved = false;
    for (int endpoint = 0; endpoint < 2; ++endpoint)
      for (int ch = 0; ch < 3; ++ch)
        for (int delta : {-1, 1}) {
          uint16_t c[2] = {fit.c0, fit.c1};
          const int value = ((c[endpoint] >> kShift[ch]) & kMax[ch]) + delta;
          if (value < 0 || value > kMax[ch]) continue;
          c[endpoint] = uint16_t((c[endpoint] & ~(kMax[ch] << kShift[ch])) | (value << kShift[ch]));
          const Fit candidate = bc1::evaluate(block, c[0], c[1], fit.three_colour, four_colour_only);
          if (candidate.error < fit.error) fit = candidate, improved = true;
        }
    if (!improved) break;
    refine(block, fit, 1, four_colour_only);
  }
}

void write_block(const Fit& fit, uint8_t out[8]) {
  uint32_t bits = 0;
  for (int i = 0; i < 16; ++i) bits |= uint32_t(fit.indices[i]) << (2 * i);
  out[0] = uint8_t(fit.c0), out[1] = uint8_t(fit.c0 >> 8), out[2] = uint8_t(fit.c1), out[3] = uint8_t(fit.c1 >> 8);
  for (int i = 0; i < 4; ++i) out[4 + i] = uint8_t(bits >> (8 * i));
}

}  // namespace

void encode_bc1_block(const uint8_t rgba[64], const Bc1Options& options, uint8_t out[8]) {
  const Block block = bc1::load_block(rgba, options.punch_through_alpha && !options.four_colour_only);
  if (block.opaque == 0) {  // all transparent: equal endpoints (three-colour), every index 3
    Fit fit;
    for (auto& index : fit.indices) index = 3;
    return write_block(fit, out);
  }
  const bool must_three = block.opaque < 16;  // punch-through texels exist only in three-colour blocks
  const bool try_four = !must_three;
  const bool try_three = must_three || (options.quality != Quality::Fast && !options.four_colour_only);
  Fit best;
  int texel = 0;
  if (single_colour(block, texel)) {
    if (try_four) best = fit_single_colour(block, texel, false, options.four_colour_only);
    if (try_three && best.error > 0) {
      const Fit three = fit_single_colour(block, texel, true, false);
      if (three.error < best.error) best = three;
    }
    return write_block(best, out);
  }
  const Plan plan = bc1::plan_for(options.quality);
  const Axis axis = principal_axis(block);
  if (try_four) best = fit_mode(block, axis, false, plan, options.four_colour_only);
  const bool three_colour_may_win =
      plan.three_colour_above >= 0 && !options.four_colour_only && best.error > plan.three_colour_above * block.opaque;
  if (must_three || three_colour_may_win) keep_better(best, fit_mode(block, axis, true, plan, false));
  if (best.error > plan.perturb_above * block.opaque) perturb(block, best, plan.perturb_passes, options.four_colour_only);
  write_block(best, out);
}

}  // namespace specula::compress
