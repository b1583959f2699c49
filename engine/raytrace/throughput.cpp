#include "raytrace/throughput.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <chrono>

#include "envmap/envmap.h"
#include "raytrace/parallel.h"

namespace specula::raytrace {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Rays per parallel task: large enough that task overhead vanishes, small enough to balance.
constexpr size_t kRayGrain = 1024;

}  // namespace

std::vector<Ray> probe_texel_rays(const ProbePlacement& placement, envmap::Mapping mapping, int size) {
  const envmap::LayerExtent extent = envmap::layer_extent(mapping, size);
  std::vector<Ray> rays;
  rays.reserve(size_t(envmap::layer_count(mapping)) * size_t(extent.width) * size_t(extent.height));
  for (int layer = 0; layer < envmap::layer_count(mapping); ++layer)
    for (int y = 0; y < extent.height; ++y)
      for (int x = 0; x < extent.width; ++x) {
        const glm::vec2 uv((float(x) + 0.5f) / float(extent.width), (float(y) + 0.5f) / float(extent.height));
        rays.push_back({placement.centre, envmap::inverse<float>(mapping, layer, uv)});
      }
  return rays;
}

Throughput raw_intersect_throughput(const TraceScene& scene, std::span<const Ray> rays, float t_near, float t_far,
                                    int threads, double min_seconds) {
  Throughput out;
  const auto start = Clock::now();
  run_on_threads(threads, [&] {
    do {
      out.hits += tbb::parallel_reduce(
          tbb::blocked_range<size_t>(0, rays.size(), kRayGrain), uint64_t(0),
          [&](const tbb::blocked_range<size_t>& r, uint64_t hits) {
            for (size_t i = r.begin(); i < r.end(); ++i)
              hits += scene.intersect(rays[i].origin, rays[i].direction, t_near, t_far).has_value() ? 1 : 0;
            return hits;
          },
          [](uint64_t a, uint64_t b) { return a + b; });
      out.rays += rays.size();
    } while (seconds_since(start) < min_seconds);
  });
  out.seconds = seconds_since(start);
  out.mrays_per_second = double(out.rays) / out.seconds * 1e-6;
  return out;
}

Throughput bake_throughput(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options,
                           double min_seconds) {
  const envmap::LayerExtent extent = envmap::layer_extent(options.mapping, options.size);
  const uint64_t per_bake = uint64_t(envmap::layer_count(options.mapping)) * uint64_t(extent.width) *
                            uint64_t(extent.height) * uint64_t(options.spp) * uint64_t(options.spp);
  Throughput out;
  const auto start = Clock::now();
  do {
    const envmap::EnvMap map = bake_probe(tracer, placement, options);
    out.rays += per_bake;
  } while (seconds_since(start) < min_seconds);
  out.seconds = seconds_since(start);
  out.mrays_per_second = double(out.rays) / out.seconds * 1e-6;
  return out;
}

}  // namespace specula::raytrace
