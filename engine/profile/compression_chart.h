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

// A panel per format (in order of first appearance, up to six: a 2x2 grid, 2x3 past four): PSNR (y) against
// speed (x, logarithmic), colour by encoder, each point labelled with its quality. Drawn by
// gnuplot like plot_tradeoff (.png or .svg, written atomically). Throws InputError naming
// `output` for no points, more than four formats, a non-finite or non-positive speed or PSNR.
void plot_compression(const std::filesystem::path& output, const std::vector<CompressionPoint>& points,
                      const std::string& title);

// One panel: PSNR (y) against bits per texel (x), every point one row, colour by encoder, point
// shape by format, labelled with its format, quality and speed (Mpix/s on one thread). The rows of
// one bit rate are spread side by side around it, in the order given, so their labels do not
// overlap. Written like plot_compression; throws InputError for the same faults.
void plot_compression_bits(const std::filesystem::path& output, const std::vector<CompressionPoint>& points,
                           const std::string& title);

}  // namespace specula::profile
