#pragma once
// One surface pipeline (lit or reflective, for one kind of pass) in its face-culling variants
// (frame/face_culling.h): back faces culled or not, front faces wound as the pass draws an
// unmirrored mesh or reversed. Each variant is made the first time a frame needs it (the prepare
// stage for the camera's pass, the probes stage for a probe pass kind); recording only reads them.
#include <array>
#include <functional>
#include <optional>

#include "frame/face_culling.h"
#include "gpu/pipeline.h"

namespace specula::render {

class SurfacePipelines {
 public:
  // Makes the pipeline with a given primitive state (cull mode, front face).
  using Make = std::function<gpu::RenderPipeline(const gpu::PrimitiveState&)>;
  // `pass_front`: the winding of an unmirrored mesh's front faces as this pass rasterizes them
  // (clockwise for cube faces and the front paraboloid half, which are mirror images of a view).
  SurfacePipelines(Make make, gpu::FrontFace pass_front) : make_(std::move(make)), pass_front_(pass_front) {}

  // The variant for `culling`, made on first use.
  const gpu::RenderPipeline& prepare(frame::FaceCulling culling);
  // A variant that prepare() made; throws std::logic_error for one it did not.
  const gpu::RenderPipeline& prepared(uint32_t variant) const;

 private:
  Make make_;
  gpu::FrontFace pass_front_;
  std::array<std::optional<gpu::RenderPipeline>, frame::kFaceCullingVariants> variants_;
};

// The primitive state of a variant: cull back faces of single-sided materials; mirrored meshes
// reverse the pass's front face.
gpu::PrimitiveState face_culling_state(frame::FaceCulling culling, gpu::FrontFace pass_front);

}  // namespace specula::render
