#pragma once
// The building blocks of the BC1 encoder (bc1_encoder.cpp): one block's texels as integer
// structure-of-arrays (so the 16-texel loops vectorise), evaluating a pair of endpoints exactly as
// the decoder decodes them, and one least-squares step over a fixed index assignment.
#include <climits>
#include <cstdint>

#include "compress/bc_format.h"

namespace specula::compress::bc1 {

// Floats hold the 8-bit values and every squared error exactly (all below 2^24), and their
// multiplies vectorise on baseline x86-64 (SSE2 has no 32-bit integer multiply).
struct Block {
  alignas(16) float r[16], g[16], b[16];
  alignas(16) float weight[16];  // 1: the texel counts; 0: transparent (index 3, no colour error)
  int opaque = 0;
  // Per opaque texel r | g << 16 | b << 32 | 1 << 48 (0 for transparent ones), and their sum: the
  // per-entry sums of the least-squares step add these.
  uint64_t packed[16] = {};
  uint64_t packed_total = 0;
};

// 16 RGBA texels (row-major) as a Block; `punch_through`: alpha < 128 is transparent.
Block load_block(const uint8_t rgba[64], bool punch_through);

// Endpoints in the order the block stores them, their indices and the squared RGB error.
struct Fit {
  uint16_t c0 = 0, c1 = 0;
  bool three_colour = false;
  uint8_t indices[16] = {};
  int error = INT_MAX;
  // The endpoints are the least-squares solution for these very indices: refining cannot move them.
  bool settled = false;
};

// Orders the endpoints for the mode (four-colour c0 > c1, three-colour c0 <= c1), picks each
// opaque texel's nearest palette entry and sums the error; transparent texels get index 3.
// `four_colour_only`: the BC3 rule (the palette is four-colour whatever the order).
Fit evaluate(const Block& block, uint16_t c0, uint16_t c1, bool three_colour, bool four_colour_only);

// The endpoints minimising the squared error with `indices` held (transparent texels left out):
// least squares per channel, then of the 5:6:5 codes around each solution the pair whose decoded
// palette errs least (with the indices held the channels are independent). False when the
// indices leave the system singular (every texel on one endpoint).
bool solve_endpoints(const Block& block, const uint8_t indices[16], bool three_colour, uint16_t& c0, uint16_t& c1);

// solve_endpoints for `indices`, then evaluate: false when the system is singular. Marks the fit
// settled when the evaluated indices are the ones solved for.
bool solve_and_evaluate(const Block& block, const uint8_t indices[16], bool three_colour, bool four_colour_only, Fit& fit);

// Solves for the endpoints that minimise the error with `fit`'s indices held (the 2x2 normal
// equations per channel), quantises them to 5:6:5 and keeps them if they evaluate lower.
// Returns whether `fit` improved.
bool refine_least_squares(const Block& block, Fit& fit, bool four_colour_only);

// What each quality level tries (docs/compression.md, "How our encoders work").
struct Plan {
  bool extremes;     // the quantised extremes as a candidate, beside the projected least squares
  bool always_mean;  // the mean colour as a candidate on every block, not only nearly uniform ones
  int iterations;    // least-squares refinements over the assigned indices
  // Opaque blocks are also fitted in three-colour mode when the four-colour fit errs more than
  // this per texel (squared RGB); negative: never. Blocks fitted well already rarely gain from it.
  int three_colour_above;
  // Greedy one-step endpoint search: at most this many passes (0: none), on blocks whose fit errs
  // more than `perturb_above` per texel.
  int perturb_passes;
  int perturb_above;
};
Plan plan_for(Quality q);

// Endpoints from unquantised RGB (0..255, any real value): the nearest 5:6:5 code per channel.
uint16_t quantise(float r, float g, float b);

}  // namespace specula::compress::bc1
