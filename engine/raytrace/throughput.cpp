#include "raytrace/throughput.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <bit>
#include <chrono>
#include <ctime>
#include <functional>

#include "raytrace/parallel.h"
#include "raytrace/ray_lanes.h"
#include "raytrace/texel_tiles.h"

namespace specula::raytrace {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Wall-clock and CPU-time rates of a finished measurement that started at (start, cpu_start).
void finish(Throughput& out, Clock::time_point start, double cpu_start) {
  out.seconds = seconds_since(start);
  out.cpu_seconds = process_cpu_seconds() - cpu_start;
  out.mrays_per_second = double(out.rays) / out.seconds * 1e-6;
  out.mrays_per_cpu_second = double(out.rays) / out.cpu_seconds * 1e-6;
}

// Rays per parallel task: large enough that task overhead vanishes, small enough to balance.
constexpr size_t kRayGrain = 1024;

// Runs `pass` (which traces every ray once and returns how many hit) on `threads` threads until at
// least `min_seconds` have passed.
template <typename Pass>
Throughput measure_passes(size_t rays_per_pass, int threads, double min_seconds, const Pass& pass) {
  Throughput out;
  const double cpu_start = process_cpu_seconds();
  const auto start = Clock::now();
  run_on_threads(threads, [&] {
    do {
      out.hits += pass();
      out.rays += rays_per_pass;
    } while (seconds_since(start) < min_seconds);
  });
  finish(out, start, cpu_start);
  return out;
}

}  // namespace

Throughput raw_intersect_throughput(const TraceScene& scene, const glm::vec3& origin,
                                    std::span<const glm::vec3> directions, float t_near, float t_far, uint32_t mask,
                                    int threads, double min_seconds) {
  return measure_passes(directions.size(), threads, min_seconds, [&] {
    return tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, directions.size(), kRayGrain), uint64_t(0),
        [&](const tbb::blocked_range<size_t>& r, uint64_t hits) {
          for (size_t i = r.begin(); i < r.end(); ++i)
            hits += scene.intersect(origin, directions[i], t_near, t_far, mask).has_value() ? 1 : 0;
          return hits;
        },
        std::plus<uint64_t>());
  });
}

Throughput raw_coherent_throughput(const TraceScene& scene, const glm::vec3& origin, const BakeRays& rays, float t_near,
                                   float t_far, uint32_t mask, int threads, double min_seconds) {
  const TexelBands bands(rays.layers(), rays.width(), rays.height());
  return measure_passes(rays.centres().size(), threads, min_seconds, [&] {
    return tbb::parallel_reduce(
        tbb::blocked_range<int>(0, bands.count()), uint64_t(0),
        [&](const tbb::blocked_range<int>& range, uint64_t hits) {
          RayLanes lanes;  // the origins set once, as the bake sets its packet's
          lanes.set_origins(origin);
          for (int band = range.begin(); band < range.end(); ++band)
            bands.for_each_tile(band, [&](const TexelTile& tile) {
              HitLanes h;
              const size_t n = rays.tile_rays(tile, lanes);
              scene.intersect_coherent(lanes, n, t_near, t_far, mask, h);
              hits += uint64_t(std::popcount(h.hit & lanes_below(n)));
            });
          return hits;
        },
        std::plus<uint64_t>());
  });
}

Throughput bake_throughput(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options,
                           const BakeRays* rays, double min_seconds) {
  const envmap::LayerExtent extent = envmap::layer_extent(options.mapping, options.size);
  const uint64_t per_bake = uint64_t(envmap::layer_count(options.mapping)) * uint64_t(extent.width) *
                            uint64_t(extent.height) * uint64_t(options.spp) * uint64_t(options.spp);
  envmap::EnvMap map;  // rebaked in place with reused rays, as a probe updated every frame is
  // One arena for all passes, as raw has: each bake then runs in it instead of making its own.
  return measure_passes(per_bake, options.threads, min_seconds, [&] {
    if (rays)
      bake_probe_into(tracer, placement, options, *rays, map);
    else
      map = bake_probe(tracer, placement, options);
    return uint64_t(0);
  });
}

}  // namespace specula::raytrace
