#include "profile/map_error.h"

#include <cmath>

#include "envmap/mapping.h"
#include "frame/shading_model.h"

namespace specula::profile {

double map_mse(const envmap::EnvMap& probe, const envmap::EnvMap& bake) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t l = 0; l < probe.layers.size(); ++l) {
    const Image& a = probe.layers[l];
    const Image& b = bake.layers[l];
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        if (!envmap::uv_in_use(probe.mapping, {(x + 0.5) / a.width, (y + 0.5) / a.height})) continue;
        const float* pa = a.at(x, y);
        const float* pb = b.at(x, y);
        const glm::vec3 da = frame::tone_map({pa[0], pa[1], pa[2]});
        const glm::vec3 db = frame::tone_map({pb[0], pb[1], pb[2]});
        for (int c = 0; c < 3; ++c) sum += double(da[c] - db[c]) * double(da[c] - db[c]);
        ++n;
      }
  }
  return n ? sum / double(3 * n) : 0.0;
}

double psnr_db(double mse) { return mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : INFINITY; }

}  // namespace specula::profile
