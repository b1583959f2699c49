#include "raytrace/bake_probe.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "envmap/envmap.h"
#include "raytrace/parallel.h"
#include "raytrace/progress.h"
#include "raytrace/rgb_pixel.h"
#include "raytrace/sample_hash.h"

namespace specula::raytrace {
namespace {

glm::vec3 direction_at(envmap::Mapping mapping, int layer, double u, double v) {
  return envmap::inverse<float>(mapping, layer, glm::vec2(float(u), float(v)));
}

// The rays through the texel's centre and its right and lower neighbours' centres (left and upper
// on the last column and row: only the length of the difference matters to the LOD).
RayFootprint texel_footprint(envmap::Mapping mapping, int layer, int x, int y, int w, int h, const glm::vec3& origin) {
  const double cu = (x + 0.5) / w, cv = (y + 0.5) / h;
  const double du = (x + 1 < w ? 1.0 : -1.0) / w, dv = (y + 1 < h ? 1.0 : -1.0) / h;
  return {.base = {origin, direction_at(mapping, layer, cu, cv)},
          .dx = {origin, direction_at(mapping, layer, cu + du, cv)},
          .dy = {origin, direction_at(mapping, layer, cu, cv + dv)},
          .valid = true};
}

}  // namespace

ProbePlacement placement_of(const render::ProbeData& probe) {
  return {.centre = probe.position, .near = probe.probe.near, .far = probe.probe.far};
}

envmap::EnvMap bake_probe(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options) {
  envmap::EnvMap map = envmap::make_envmap(options.mapping, options.size, 3);
  const int layers = int(map.layers.size()), w = map.width(), h = map.height();
  const uint32_t strata = std::max(options.spp, 1u);
  Progress progress(options.label, uint64_t(layers) * uint64_t(h), options.progress);
  run_on_threads(options.threads, [&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, layers * h), [&](const tbb::blocked_range<int>& rows) {
      for (int row = rows.begin(); row < rows.end(); ++row) {
        const int layer = row / h, y = row % h;
        for (int x = 0; x < w; ++x) {
          const RayFootprint footprint = texel_footprint(options.mapping, layer, x, y, w, h, placement.centre);
          glm::vec3 sum(0.0f);
          for (uint32_t j = 0; j < strata; ++j)
            for (uint32_t i = 0; i < strata; ++i) {
              Uniform2 jitter;  // the centre for S = 1
              if (strata > 1) jitter = sample_uniform2(uint32_t(layer), uint64_t(y) * uint64_t(w) + uint64_t(x), j * strata + i);
              const double u = (x + (i + jitter.x) / strata) / w, v = (y + (j + jitter.y) / strata) / h;
              const Ray ray{placement.centre, direction_at(options.mapping, layer, u, v)};
              sum += tracer.radiance(ray, placement.near, placement.far, footprint);
            }
          store_rgb(map.layers[size_t(layer)].at(x, y), sum / float(strata * strata));
        }
        progress.advance();
      }
    });
  });
  progress.finish();
  return map;
}

}  // namespace specula::raytrace
