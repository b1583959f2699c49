#pragma once
// Sampling statistics of a mapping, computed numerically from our own formulas (double precision
// for the geometry, float for the round trip as the engine runs it):
//
//   solid_angle_ratio  max/min over used texels of (texel solid angle) / (texel area in uv). Texel
//                      solid angles are exact spherical-triangle areas: each texel is split into two
//                      triangles along the diagonal parallel to the octahedral fold in its quadrant,
//                      so that for cube (gnomonic faces) and octahedral (flat faces) every triangle
//                      edge is a great-circle arc and the area is exact; for the other mappings the
//                      edges are curved and the error is O(texel²). Texel averages miss pointwise
//                      extremes at corners by O(1/N) (cube: ≈ 2/N): the values converge to the
//                      analytic pointwise ratio as N grows (0.4% at N = 512 for the cube).
//                      Disc maps count only texels lying wholly inside the disc.
//   solid_angle_ratio_extrapolated  2 r(N) - r(N/2): Richardson's step for the c/N error above,
//                      the estimate of the pointwise ratio (for equirect, which is unbounded, it
//                      only grows with N as the raw value does).
//   max_anisotropy     max over the same texels of σ_max/σ_min of the inverse map's Jacobian, by
//                      central differences of half a texel at the texel centre.
//   texel_use          fraction of texels whose centre maps to a direction (disc maps: centre
//                      inside the disc; → π/4), all others 1.
//   max_roundtrip_error_rad  max over used texel centres of the angle between inverse(centre) and
//                      inverse(forward(inverse(centre))), in float.
#include "envmap/mapping.h"

namespace specula::envmap {

struct MappingStats {
  Mapping mapping = Mapping::Cube;
  int size = 0;
  double solid_angle_ratio = 0;
  double solid_angle_ratio_extrapolated = 0;
  double max_anisotropy = 0;
  double texel_use = 0;
  double max_roundtrip_error_rad = 0;
  double total_solid_angle = 0;  // over used texels; 4π for a complete mapping (sanity check)
};

MappingStats compute_stats(Mapping mapping, int size);

// The size the statistics use unless told otherwise: large enough that cube and octahedral, whose
// extremes sit at texel corners, are within 0.5% of their analytic ratios. Even, and a multiple of
// 6, so that the cube face centre and the octahedral face centres lie on texel corners.
inline constexpr int kDefaultStatsSize = 516;

}  // namespace specula::envmap
