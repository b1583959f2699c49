#pragma once
// Everything tracing one frame needs, built once from FrameData: the Embree scene, the decoded
// textures, the environment and the Tracer over them. Commands build one and then trace images
// or bake probes with it. When the frame's objects move, refit() carries the tracer over to the
// next frame in place instead of building a new one.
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

  // Moves this tracer to `frame` in place when the frame differs only in what a refit carries:
  // transforms (the instances re-set and the top-level BVH recommitted, the primitives' BVHs and
  // decoded textures kept), material factors, lights, the ambient term, projectors' placements.
  // The draws must be the same primitives with the same textures, and the environment and the
  // projectors' images the same; otherwise nothing changes and this returns nullopt (build a new
  // FrameTracer). The cost is the top level's (TraceScene::update).
  std::optional<UpdateCost> refit(const frame::FrameData& frame);

  const Tracer& tracer() const { return *tracer_; }
  const TraceScene& scene() const { return scene_; }
  const frame::FrameData& frame() const { return frame_; }

 private:
  frame::FrameData frame_;
  TraceScene scene_;
  TextureCache textures_;
  EnvironmentRadiance environment_;
  bool environment_from_frame_ = true;  // false: given in memory, frame.environment never read
  std::vector<frame::ProjectorLight> projectors_;  // frame.projectors with their decoded images
  TraceSettings settings_;
  std::optional<Tracer> tracer_;  // made again by refit (it holds the frame's lights by value)
};

}  // namespace specula::raytrace
