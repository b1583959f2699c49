#pragma once
// Everything tracing one frame needs, built once from FrameData: the Embree scene, the decoded
// textures, the environment and the Tracer over them. Commands build one and then trace images
// or bake probes with it.
#include <optional>
#include <vector>

#include "raytrace/environment_radiance.h"
#include "raytrace/texture_cache.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracer.h"
#include "render/frame_data.h"

namespace specula::raytrace {

class FrameTracer {
 public:
  // Loads frame.environment's image (InputError when unreadable).
  FrameTracer(const render::FrameData& frame, const TraceSettings& settings = {},
              const TraceSceneOptions& scene_options = {});
  // With an environment already in memory (tests), ignoring frame.environment.
  FrameTracer(const render::FrameData& frame, EnvironmentRadiance environment, const TraceSettings& settings = {},
              const TraceSceneOptions& scene_options = {});

  const Tracer& tracer() const { return tracer_; }
  const TraceScene& scene() const { return scene_; }
  const render::FrameData& frame() const { return frame_; }

 private:
  render::FrameData frame_;
  TraceScene scene_;
  TextureCache textures_;
  EnvironmentRadiance environment_;
  std::vector<render::ProjectorLight> projectors_;  // frame.projectors with their decoded images
  Tracer tracer_;
};

}  // namespace specula::raytrace
