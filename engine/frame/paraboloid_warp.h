#pragma once
// The error bound of the direct dual-paraboloid warp (docs/probes.md, "The direct warp's error
// bound"): the warp moves only vertices, so each triangle edge is drawn as the straight chord of
// its true image, a circular arc. For an edge that subtends θ at the probe, no drawn point is
// farther from the true image than
//   E(θ) = (N / 2) · (1 − cos(ℓ / 2)) texels,  ℓ = θ / (1 − sin θ)  (θ < 90°; unbounded beyond),
// on a map of N × N texels per half. The renderer warps directly only while E of the largest edge
// angle the probe sees stays within kParaboloidWarpToleranceTexels, and converts from the cube
// otherwise. Pure CPU over FrameData.
#include <cstdint>
#include <vector>

#include "frame/frame_data.h"

namespace specula::frame {

// Half a texel: a drawn edge then lands on the texels its true image covers, up to rounding.
inline constexpr double kParaboloidWarpToleranceTexels = 0.5;

// E(θ) above, for a map of `size` texels per half; infinity where it has no bound (ℓ >= π, θ >= 90°).
double paraboloid_warp_error_texels(double edge_radians, int size);

// The largest angle (radians, 0..π) that an edge of any triangle of the items probe
// `probe_index` sees (probe_sees with the paraboloid's two faces) subtends at the probe.
double largest_edge_angle(const FrameData& frame, int probe_index);

struct ParaboloidWarpBound {
  double edge_radians = 0.0;  // largest_edge_angle
  double error_texels = 0.0;  // paraboloid_warp_error_texels of it at the probe's size
  bool direct() const { return error_texels <= kParaboloidWarpToleranceTexels; }
};

// One probe's bound, kept across frames: the triangles are walked again only when the probe
// moved or the items it sees changed (moved, came, went, or became other geometry).
class ParaboloidWarpCheck {
 public:
  ParaboloidWarpBound bound(const FrameData& frame, int probe_index);
  // Whether the last bound() walked the triangles (false: the cached angle was reused).
  bool recomputed() const { return recomputed_; }

 private:
  struct Seen {
    const scene::ImportedScene* asset;
    uint32_t mesh, primitive;
    glm::mat4 world;
    bool operator==(const Seen&) const = default;
  };
  bool valid_ = false, recomputed_ = false;
  glm::vec3 position_{0.0f};
  std::vector<Seen> seen_, scratch_;
  double edge_radians_ = 0.0;
};

}  // namespace specula::frame
