#include "raytrace/throughput.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <chrono>

#include "raytrace/parallel.h"

namespace specula::raytrace {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Rays per parallel task: large enough that task overhead vanishes, small enough to balance.
constexpr size_t kRayGrain = 1024;

}  // namespace

Throughput raw_intersect_throughput(const TraceScene& scene, const glm::vec3& origin,
                                    std::span<const glm::vec3> directions, float t_near, float t_far, uint32_t mask,
                                    int threads, double min_seconds) {
  Throughput out;
  const auto start = Clock::now();
  run_on_threads(threads, [&] {
    do {
      out.hits += tbb::parallel_reduce(
          tbb::blocked_range<size_t>(0, directions.size(), kRayGrain), uint64_t(0),
          [&](const tbb::blocked_range<size_t>& r, uint64_t hits) {
            for (size_t i = r.begin(); i < r.end(); ++i)
              hits += scene.intersect(origin, directions[i], t_near, t_far, mask).has_value() ? 1 : 0;
            return hits;
          },
          [](uint64_t a, uint64_t b) { return a + b; });
      out.rays += directions.size();
    } while (seconds_since(start) < min_seconds);
  });
  out.seconds = seconds_since(start);
  out.mrays_per_second = double(out.rays) / out.seconds * 1e-6;
  return out;
}

Throughput bake_throughput(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options,
                           const BakeRays* rays, double min_seconds) {
  const envmap::LayerExtent extent = envmap::layer_extent(options.mapping, options.size);
  const uint64_t per_bake = uint64_t(envmap::layer_count(options.mapping)) * uint64_t(extent.width) *
                            uint64_t(extent.height) * uint64_t(options.spp) * uint64_t(options.spp);
  Throughput out;
  const auto start = Clock::now();
  do {
    const envmap::EnvMap map = rays ? bake_probe(tracer, placement, options, *rays) : bake_probe(tracer, placement, options);
    out.rays += per_bake;
  } while (seconds_since(start) < min_seconds);
  out.seconds = seconds_since(start);
  out.mrays_per_second = double(out.rays) / out.seconds * 1e-6;
  return out;
}

}  // namespace specula::raytrace
