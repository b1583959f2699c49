#pragma once
// The roughness chart of `specula evaluate --roughness` (docs/probes.md, "Glossy reflections"):
// the frame's PSNR (antialiased reference) against the mirrors' roughness, one line per method, size and parallax.
#include <filesystem>
#include <string>
#include <vector>

#include "profile/method_result.h"
#include "profile/tradeoff_plot.h"

namespace specula::profile {

// psnr_aa_db (y: against the antialiased reference, which averages the GGX lobe) against roughness (x), a line per mapping, size and parallax through its results in
// roughness order: colour by mapping, dash by size, marker by parallax (circle: off, triangle:
// on); a non-finite PSNR (identical frames) is left out of its line. Drawn by gnuplot as
// plot_tradeoff is, written atomically. Throws InputError naming `output` (one line) for another
// extension, no results, a result without a roughness, a size out of range, gnuplot missing or
// failing.
void plot_roughness(const std::filesystem::path& output, const std::vector<MethodResult>& results, const std::string& title,
                    PlotSize size = {});

}  // namespace specula::profile
