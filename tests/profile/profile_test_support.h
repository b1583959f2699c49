#pragma once
// Shared by the tests of tests/profile: a small, varied results table and a scratch directory.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "profile/method_result.h"

namespace specula::profile::testing {

// Four mappings at three sizes with and without parallax: times and errors from a simple model
// (time grows with texels, error shrinks with size, parallax costs time and lowers the error).
inline std::vector<MethodResult> sample_results() {
  std::vector<MethodResult> out;
  const char* mappings[] = {"cube", "dual-paraboloid", "octahedral", "equi,rect \"quoted\""};
  for (int m = 0; m < 4; ++m)
    for (int size : {32, 128, 512})
      for (bool parallax : {false, true}) {
        const double texels = double(size) * size * (m == 0 ? 6 : 2);
        const double rmse = (0.3 + 0.05 * m) / std::sqrt(double(size)) * (parallax ? 0.4 : 1.0);
        out.push_back({.mapping = mappings[m], .size = size, .parallax = parallax,
                       .psnr_db = -20.0 * std::log10(rmse), .rmse = rmse,
                       .psnr_aa_db = -20.0 * std::log10(0.8 * rmse), .rmse_aa = 0.8 * rmse, .map_psnr_db = 30.0 + m + size / 64.0,
                       .update_ms = texels * 1e-5 * (1.0 + 0.3 * m) + (parallax ? 0.05 : 0.0),
                       .memory_bytes = uint64_t(texels) * 8});
      }
  return out;
}

// A fresh directory for one test, under the build tree.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(SPECULA_BINARY_DIR) / "tests/profile/scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace specula::profile::testing
