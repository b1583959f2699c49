#include "raytrace/frame_tracer.h"

namespace specula::raytrace {
namespace {
std::vector<frame::ProjectorLight> projector_lights(const frame::FrameData& frame) {
  std::vector<frame::ProjectorLight> out;
  for (const frame::ProjectorData& p : frame.projectors) out.push_back(frame::make_projector_light(p.projector));
  return out;
}
}  // namespace

FrameTracer::FrameTracer(const frame::FrameData& frame, const TraceSettings& settings,
                         const TraceSceneOptions& scene_options)
    : FrameTracer(frame, EnvironmentRadiance(frame.environment), settings, scene_options) {}

FrameTracer::FrameTracer(const frame::FrameData& frame, EnvironmentRadiance environment, const TraceSettings& settings,
                         const TraceSceneOptions& scene_options)
    : frame_(frame),
      scene_(frame_, scene_options),
      textures_(scene_),
      environment_(std::move(environment)),
      projectors_(projector_lights(frame_)),
      tracer_(scene_, textures_, environment_, frame_.lights, frame_.ambient, settings, projectors_) {}

}  // namespace specula::raytrace
