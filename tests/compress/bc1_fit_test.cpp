// The BC1 least-squares step (bc1_fit.h) against a brute force written here: with the indices
// held, each channel's error depends on its two endpoint codes only, so the test tries every pair
// of codes (32 x 32 or 64 x 64) from the texels themselves, decoding each palette entry with the
// formulas of the spec (rounded thirds of the 5:6:5 codes widened by bit replication).
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <random>

#include "compress/bc1_fit.h"

namespace bc1 = specula::compress::bc1;

namespace {

int widen(int code, int bits) { return bits == 6 ? (code << 2) | (code >> 4) : (code << 3) | (code >> 2); }

// Squared error of one channel of the opaque texels with four-colour indices held.
int channel_error(const uint8_t rgba[64], const uint8_t indices[16], int ch, int e0, int e1) {
  const int entry[4] = {e0, e1, (2 * e0 + e1 + 1) / 3, (e0 + 2 * e1 + 1) / 3};
  int error = 0;
  for (int i = 0; i < 16; ++i) {
    const int d = rgba[4 * i + ch] - entry[indices[i]];
    error += d * d;
  }
  return error;
}

int error_of(const uint8_t rgba[64], const uint8_t indices[16], uint16_t c0, uint16_t c1) {
  const int shift[3] = {11, 5, 0}, bits[3] = {5, 6, 5};
  int error = 0;
  for (int ch = 0; ch < 3; ++ch) {
    const int mask = (1 << bits[ch]) - 1;
    error += channel_error(rgba, indices, ch, widen((c0 >> shift[ch]) & mask, bits[ch]), widen((c1 >> shift[ch]) & mask, bits[ch]));
  }
  return error;
}

int brute_force_error(const uint8_t rgba[64], const uint8_t indices[16]) {
  const int bits[3] = {5, 6, 5};
  int error = 0;
  for (int ch = 0; ch < 3; ++ch) {
    int best = INT_MAX;
    for (int a = 0; a < (1 << bits[ch]); ++a)
      for (int b = 0; b < (1 << bits[ch]); ++b)
        best = std::min(best, channel_error(rgba, indices, ch, widen(a, bits[ch]), widen(b, bits[ch])));
    error += best;
  }
  return error;
}

}  // namespace

TEST(Bc1Fit, LeastSquaresEndpointsMatchABruteForceOverEveryCodePair) {
  std::mt19937 random(3);
  int optimal = 0, blocks = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // Texels along a random line with noise: the blocks an encoder meets, not uniform noise.
    uint8_t rgba[64];
    std::uniform_int_distribution<int> byte(0, 255), noise(-12, 12);
    const int from[3] = {byte(random), byte(random), byte(random)}, to[3] = {byte(random), byte(random), byte(random)};
    for (int i = 0; i < 16; ++i) {
      const double t = std::uniform_real_distribution<double>(0, 1)(random);
      for (int ch = 0; ch < 3; ++ch)
        rgba[4 * i + ch] = uint8_t(std::clamp(int(from[ch] + t * (to[ch] - from[ch])) + noise(random), 0, 255));
      rgba[4 * i + 3] = 255;
    }
    const bc1::Block block = bc1::load_block(rgba, false);
    // Indices as the encoder would hold them: the nearest entries of some four-colour endpoints.
    const bc1::Fit start = bc1::evaluate(block, bc1::quantise(float(from[0]), float(from[1]), float(from[2])),
                                         bc1::quantise(float(to[0]), float(to[1]), float(to[2])), false, true);
    uint16_t c0 = 0, c1 = 0;
    if (!bc1::solve_endpoints(block, start.indices, false, c0, c1)) continue;
    ++blocks;
    const int ours = error_of(rgba, start.indices, c0, c1), best = brute_force_error(rgba, start.indices);
    EXPECT_GE(ours, best);
    // The two codes around each least-squares solution hold the optimum nearly always; never far.
    EXPECT_LE(ours, best + best / 20 + 16) << "trial " << trial;
    optimal += ours == best;
  }
  ASSERT_GT(blocks, 250);
  EXPECT_GE(optimal, blocks * 9 / 10) << optimal << " of " << blocks << " blocks at the brute-force optimum";
}
