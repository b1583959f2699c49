#include "profile/traced_probes.h"

#include <algorithm>

namespace specula::profile {
namespace {

// Changes whenever the tracer's scene would: a transform moved (the latest changed_tick grows),
// an item came or went.
uint64_t geometry_key(const frame::FrameData& frame) {
  uint64_t latest = 0;
  for (const frame::DrawItem& d : frame.draws) latest = std::max(latest, d.changed_tick);
  return latest * 1000003u ^ frame.draws.size();
}

}  // namespace

const envmap::EnvMap& TracedProbes::probe_map(const frame::FrameData& frame, size_t probe) {
  const uint64_t key = geometry_key(frame);
  if (!tracer_ || key != geometry_key_) {
    tracer_ = std::make_unique<raytrace::FrameTracer>(frame);
    geometry_key_ = key;
  }
  const frame::ProbeData& p = frame.probes[probe];
  const raytrace::BakeOptions options{.mapping = p.probe.mapping, .size = p.probe.size, .threads = threads_,
                                      .label = "probe '" + p.name + "'",
                                      .world_from_map = raytrace::map_frame(frame, p.probe.mapping)};
  Baked& baked = probes_[p.name];
  if (!baked.rays || !baked.rays->fits(tracer_->tracer(), options))
    baked.rays = std::make_unique<raytrace::BakeRays>(tracer_->tracer(), options);
  raytrace::bake_probe_into(tracer_->tracer(), raytrace::placement_of(frame, probe), options, *baked.rays, baked.map);
  return baked.map;
}

}  // namespace specula::profile
