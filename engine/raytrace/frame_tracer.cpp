#include "raytrace/frame_tracer.h"

namespace specula::raytrace {

FrameTracer::FrameTracer(const render::FrameData& frame, const TraceSettings& settings)
    : FrameTracer(frame, EnvironmentRadiance(frame.environment), settings) {}

FrameTracer::FrameTracer(const render::FrameData& frame, EnvironmentRadiance environment, const TraceSettings& settings)
    : frame_(frame),
      scene_(frame_),
      textures_(scene_),
      environment_(std::move(environment)),
      tracer_(scene_, textures_, environment_, frame_.lights, frame_.ambient, settings) {}

}  // namespace specula::raytrace
