#pragma once
// One surface pipeline (lit or reflective, for one kind of pass) in its variants: face culling
// (frame/face_culling.h: back faces culled or not, front faces wound as the pass draws an
// unmirrored mesh or reversed) times shader variant (shader_variant.h: the material's features
// and the frame's light and projector counts). Each is made the first time a frame needs it (the
// prepare stage for the camera's pass, the probes stage for a probe pass kind) and kept for the
// renderer's life; recording only reads them.
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "frame/face_culling.h"
#include "gpu/pipeline.h"
#include "render/shader_variant.h"

namespace specula::render {

class SurfacePipelines {
 public:
  // Makes the pipeline with a given primitive state (cull mode, front face) and fragment constants.
  using Make = std::function<gpu::RenderPipeline(const gpu::PrimitiveState&, std::vector<gpu::SpecializationConstant>)>;
  // `pass_front`: the winding of an unmirrored mesh's front faces as this pass rasterizes them
  // (clockwise for cube faces and the front paraboloid half, which are mirror images of a view).
  SurfacePipelines(Make make, gpu::FrontFace pass_front) : make_(std::move(make)), pass_front_(pass_front) {}

  // The pipeline for `culling` and `variant`, made on first use.
  const gpu::RenderPipeline& prepare(frame::FaceCulling culling, const ShaderVariant& variant = {});
  // One that prepare() made; throws std::logic_error for one it did not.
  const gpu::RenderPipeline& prepared(frame::FaceCulling culling, const ShaderVariant& variant = {}) const;

  // The variants made so far, in key order.
  struct Made {
    frame::FaceCulling culling;
    ShaderVariant variant;
  };
  std::vector<Made> made() const;
  size_t size() const { return pipelines_.size(); }

 private:
  static uint64_t key(frame::FaceCulling culling, const ShaderVariant& variant) {
    return uint64_t(variant.key()) << 2 | culling.index();
  }
  struct Entry {
    Made made;
    gpu::RenderPipeline pipeline;
  };
  Make make_;
  gpu::FrontFace pass_front_;
  std::map<uint64_t, Entry> pipelines_;  // by key(); map nodes stay where they are
};

// The primitive state of a variant: cull back faces of single-sided materials; mirrored meshes
// reverse the pass's front face.
gpu::PrimitiveState face_culling_state(frame::FaceCulling culling, gpu::FrontFace pass_front);

}  // namespace specula::render
