#pragma once
// Throughput measurements for `specula bench-trace`: the same rays traced raw (rtcIntersect1 and
// nothing else) and through the whole bake (shading included), on a given number of threads.
#include <span>

#include "raytrace/bake_probe.h"
#include "raytrace/trace_scene.h"

namespace specula::raytrace {

struct Throughput {
  double mrays_per_second = 0;
  double seconds = 0;     // of all passes, wall clock
  double cpu_seconds = 0; // CPU time the process spent meanwhile, all threads (others' load does not count)
  double mrays_per_cpu_second = 0;
  uint64_t rays = 0;      // traced in all passes
  uint64_t hits = 0;      // raw and raw packets only: how many of them hit (a sanity check that the rays do work)
};

// rtcIntersect1 of the rays from `origin` along `directions` (the bake's texel centres,
// BakeRays::centres) with ray mask `mask` (the bake's: Tracer::ray_mask), on `threads` threads,
// repeated until at least `min_seconds` have passed.
Throughput raw_intersect_throughput(const TraceScene& scene, const glm::vec3& origin,
                                    std::span<const glm::vec3> directions, float t_near, float t_far, uint32_t mask,
                                    int threads, double min_seconds);

// The same rays (rays.centres()) as packets, in the tiles a bake traces them in (texel_tiles.h),
// each packet filled as the bake fills its own (BakeRays::tile_rays). What traversal costs the
// bake itself.
Throughput raw_coherent_throughput(const TraceScene& scene, const glm::vec3& origin, const BakeRays& rays, float t_near,
                                   float t_far, uint32_t mask, int threads, double min_seconds);

// bake_probe repeated until at least `min_seconds`, with `rays` built once and the map baked in
// place (bake_probe_into), or with `rays` nullptr as a one-off `specula bake` does: rays and map
// made anew every time. Counts primary rays (texels x spp^2), so the
// mirror bounces a bake traces count as shading cost.
Throughput bake_throughput(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options,
                           const BakeRays* rays, double min_seconds);

}  // namespace specula::raytrace
