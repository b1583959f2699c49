#pragma once
// Everything tracing one frame needs, built once from FrameData: the Embree scene, the decoded
// textures, the environment and the Tracer over them. Commands build one and then trace images
// or bake probes with it.
#include <optional>
#include <vector>

#include "frame/frame_data.h"
#include "raytrace/environment_radiance.h"
#include "raytrace/texture_cache.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracer.h"

namespace specula::raytrace {

class FrameTracer {
 public:
  // Loads frame.environment's image (InputError when unreadable).
  FrameTracer(const frame::FrameData& frame, const TraceSettings& settings = {},
              const TraceSceneOptions& scene_options = {});
  // With an environment already in memory (tests), ignoring frame.environment.
  FrameTracer(const frame::FrameData& frame, EnvironmentRadiance environment, const TraceSettings& settings = {},
              const TraceSceneOptions& scene_options = {});

  const Tracer& tracer() const { return tracer_; }
  const TraceScene& scene() const { return scene_; }
  const frame::FrameData& frame() const { return frame_; }

 private:
  frame::FrameData frame_;
  TraceScene scene_;
  TextureCache textures_;
  EnvironmentRadiance environment_;
  std::vector<frame::ProjectorLight> projectors_;  // frame.projectors with their decoded images
  Tracer tracer_;
};

}  // namespace specula::raytrace
