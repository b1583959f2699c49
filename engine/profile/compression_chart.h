#pragma once
// The block-compression race as a chart (specula bench-compress --chart): pooled PSNR against
// encode speed, one panel per format, each titled with the format's bits per texel.
#include <filesystem>
#include <string>
#include <vector>

namespace specula::profile {

// One row of the race: an encoder at one quality level on one format.
struct CompressionPoint {
  std::string format;   // "bc1", ...
  std::string encoder;  // "specula", "libsquish", ...
  std::string quality;  // the encoder's own name for the level
  double bits_per_texel = 0;
  double psnr_db = 0;
  double mpix_s = 0;  // single-thread encode speed
};

// A panel per format (in order of first appearance, up to four: a 2x2 grid): PSNR (y) against
// speed (x, logarithmic), colour by encoder, each point labelled with its quality. Drawn by
// gnuplot like plot_tradeoff (.png or .svg, written atomically). Throws InputError naming
// `output` for no points, more than four formats, a non-finite or non-positive speed or PSNR.
void plot_compression(const std::filesystem::path& output, const std::vector<CompressionPoint>& points,
                      const std::string& title);

}  // namespace specula::profile
