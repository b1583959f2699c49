#pragma once
// How far a rendered probe map is from its bake (`specula bake`, the ground truth): the squared
// error of both tone mapped, over the texels the mapping uses (the disc of a disc map), and its
// PSNR. `specula evaluate` and `specula bench-probes --lod` report it as map PSNR.
#include "envmap/env_map.h"

namespace specula::profile {

// Mean over the used texels and the three channels; both maps of the same mapping and size.
double map_mse(const envmap::EnvMap& probe, const envmap::EnvMap& bake);
// 10 log10(1 / mse) for values in 0..1; infinite when they are equal.
double psnr_db(double mse);

}  // namespace specula::profile
