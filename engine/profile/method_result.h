#pragma once
// One row of the speed-against-accuracy table (docs/probes.md): a probe method at one map
// size, evaluated on one frame against the ray-traced reference.
#include <cstdint>
#include <optional>
#include <string>

namespace specula::profile {

struct MethodResult {           // one probe method at one size, evaluated on one frame
  std::string mapping;           // envmap mapping name, e.g. "cube", "dual-paraboloid"
  int size = 0;                  // texels: the layer size N of envmap::layer_extent
  bool parallax = false;         // box parallax correction on
  // The roughness every mirror reading a probe was given (evaluate --roughness); none: the scene's.
  std::optional<double> roughness;
  double psnr_db = 0, rmse = 0;  // frame vs the ray-traced reference, over the reflective pixels
  double map_psnr_db = 0;        // probe map vs its bake
  double update_ms = 0;          // probe update time per frame (GPU timestamps)
  uint64_t memory_bytes = 0;      // the probe's textures: map, the cube it is converted from, depth

  friend bool operator==(const MethodResult&, const MethodResult&) = default;
};

}  // namespace specula::profile
