#include "profile/traced_probes.h"

#include <algorithm>
#include <chrono>

namespace specula::profile {
namespace {

// Changes whenever the tracer's scene would: a transform moved (the latest changed_tick grows),
// an item came or went, or what the tracer copies when it is made changed: lights, projectors,
// the ambient term, the environment, the items' materials. FNV-1a over those values.
uint64_t scene_key(const frame::FrameData& frame) {
  uint64_t key = 1469598103934665603ull;
  const auto add = [&](const void* data, size_t bytes) {
    for (size_t i = 0; i < bytes; ++i) key = (key ^ static_cast<const unsigned char*>(data)[i]) * 1099511628211ull;
  };
  const auto add_value = [&](const auto& v) { add(&v, sizeof v); };
  uint64_t latest = 0;
  for (const frame::DrawItem& d : frame.draws) {
    latest = std::max(latest, d.changed_tick);
    add_value(d.material.base_color_factor);
    add_value(d.material.emissive_factor);
  }
  add_value(latest);
  add_value(frame.draws.size());
  for (const frame::LightData& l : frame.lights) {
    add_value(l.position);
    add_value(l.direction);
    add_value(l.light.color);
    add_value(l.light.intensity);
  }
  add_value(frame.projectors.size());
  add_value(frame.ambient);
  if (frame.environment) {
    const std::string image = frame.environment->image_path.string();
    add(image.data(), image.size());
    add_value(frame.environment->intensity);
    add_value(frame.environment->rotation);
  }
  return key;
}

}  // namespace

const envmap::EnvMap& TracedProbes::probe_map(const frame::FrameData& frame, size_t probe) {
  const uint64_t key = scene_key(frame);
  last_update_ = {};
  if (!tracer_ || key != scene_key_) {
    const auto start = std::chrono::steady_clock::now();
    if (tracer_ && tracer_->refit(frame)) {
      last_update_.kind = render::SceneUpdate::Kind::Refit;
    } else {
      last_update_.kind = tracer_ ? render::SceneUpdate::Kind::Rebuilt : render::SceneUpdate::Kind::Built;
      tracer_ = std::make_unique<raytrace::FrameTracer>(frame);
    }
    last_update_.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    scene_key_ = key;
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
