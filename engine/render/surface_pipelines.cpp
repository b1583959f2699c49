#include "render/surface_pipelines.h"

#include <stdexcept>
#include <string>

namespace specula::render {

gpu::PrimitiveState face_culling_state(frame::FaceCulling culling, gpu::FrontFace pass_front) {
  const gpu::FrontFace reversed = pass_front == gpu::FrontFace::Ccw ? gpu::FrontFace::Cw : gpu::FrontFace::Ccw;
  return {.front_face = culling.mirrored ? reversed : pass_front,
          .cull_mode = culling.cull_back ? gpu::CullMode::Back : gpu::CullMode::None};
}

const gpu::RenderPipeline& SurfacePipelines::prepare(frame::FaceCulling culling) {
  std::optional<gpu::RenderPipeline>& slot = variants_[culling.index()];
  if (!slot) slot = make_(face_culling_state(culling, pass_front_));
  return *slot;
}

const gpu::RenderPipeline& SurfacePipelines::prepared(uint32_t variant) const {
  if (variant >= variants_.size() || !variants_[variant])
    throw std::logic_error("surface pipeline variant " + std::to_string(variant) + " was not prepared");
  return *variants_[variant];
}

}  // namespace specula::render
