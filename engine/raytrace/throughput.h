#pragma once
// Throughput measurements for `specula bench-trace`: the same rays traced raw (rtcIntersect1 and
// nothing else) and through the whole bake (shading included), on a given number of threads.
#include <span>
#include <vector>

#include "raytrace/bake_probe.h"
#include "raytrace/trace_scene.h"

namespace specula::raytrace {

// The bake's primary rays of a probe: one per texel centre of every layer of `mapping` at `size`.
std::vector<Ray> probe_texel_rays(const ProbePlacement& placement, envmap::Mapping mapping, int size);

struct Throughput {
  double mrays_per_second = 0;
  double seconds = 0;     // of all passes
  uint64_t rays = 0;      // traced in all passes
  uint64_t hits = 0;      // raw only: how many of them hit (a sanity check that the rays do work)
};

// rtcIntersect1 over `rays` on `threads` threads, repeated until at least `min_seconds` have passed.
Throughput raw_intersect_throughput(const TraceScene& scene, std::span<const Ray> rays, float t_near, float t_far,
                                    int threads, double min_seconds);

// bake_probe repeated until at least `min_seconds`; counts primary rays (texels x spp^2), so the
// mirror bounces a bake traces count as shading cost.
Throughput bake_throughput(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options,
                           double min_seconds);

}  // namespace specula::raytrace
